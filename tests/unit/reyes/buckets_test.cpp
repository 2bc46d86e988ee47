// Bucket rendering: identical results for any thread count and bucket size, crop windows,
// bounded sample memory, finished-bucket callbacks.
#include <gtest/gtest.h>

#include <atomic>
#include <cfloat>
#include <cstdint>
#include <cstring>
#include <set>

#include "reyes/framebuffer.h"
#include "reyes/hider.h"
#include "reyes_test_util.h"

namespace {

using reyes_test::rect_grid;
using reyes_test::render;

// A deterministic jumble of overlapping, partly transparent, tilted, smooth-shaded grids.
std::vector<reyes::ShadedGrid> busy_scene(int res) {
  std::vector<reyes::ShadedGrid> grids;
  uint32_t state = 12345;
  auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  };
  const float r = static_cast<float>(res);
  for (int k = 0; k < 40; ++k) {
    const float x0 = next() * r * 1.2f - 0.1f * r;
    const float y0 = next() * r * 1.2f - 0.1f * r;
    const float w = 2 + next() * r * 0.4f;
    const float h = 2 + next() * r * 0.4f;
    const float opacity = k % 3 == 0 ? 1.0f : 0.3f + 0.6f * next();
    auto g = rect_grid(x0, y0, x0 + w, y0 + h, 1 + 10 * next(), {next(), next(), next()}, opacity,
                       3 + k % 5);
    for (size_t v = 0; v < g.vertex_count(); ++v) {
      g.p[3 * v] += 0.3f * g.p[3 * v + 1] * next() * 0.1f;  // shear: non-rectangular quads
      g.p[3 * v + 2] += 0.05f * g.p[3 * v];                 // tilt in depth
      g.ci[3 * v + 1] *= next();
    }
    g.interpolation =
        k % 2 ? reyes::ShadingInterpolation::smooth : reyes::ShadingInterpolation::constant;
    g.matte = k % 11 == 5;
    grids.push_back(std::move(g));
  }
  return grids;
}

reyes::RenderSettings busy_settings(int res) {
  reyes::RenderSettings s;
  s.xres = res;
  s.yres = res;
  s.hider.xsamples = 3;
  s.hider.ysamples = 3;
  s.hider.seed = 3;
  s.filter = {math::FilterType::catmull_rom, 3, 3};
  s.bucket_width = 8;
  s.bucket_height = 8;
  return s;
}

TEST(Buckets, IdenticalForAnyThreadCount) {
  const auto grids = busy_scene(48);
  auto s = busy_settings(48);
  s.threads = 1;
  const auto one = render(s, grids);
  s.threads = 2;
  const auto two = render(s, grids);
  s.threads = 3;
  const auto three = render(s, grids);
  EXPECT_EQ(one.data, two.data);
  EXPECT_EQ(one.data, three.data);
  // The scene is not trivially empty or uniform.
  std::set<float> distinct(one.data.begin(), one.data.end());
  EXPECT_GT(distinct.size(), 500u);
}

TEST(Buckets, IdenticalForAnyBucketSize) {
  const auto grids = busy_scene(40);
  auto s = busy_settings(40);
  const auto base = render(s, grids);
  for (auto [w, h] : {std::pair{16, 16}, std::pair{5, 7}, std::pair{64, 1}}) {
    s.bucket_width = w;
    s.bucket_height = h;
    s.threads = 2;
    EXPECT_EQ(render(s, grids).data, base.data) << w << "x" << h;
  }
}

TEST(Buckets, CropRect) {
  // ceil(16·0.25) = 4 … ceil(16·0.75) − 1 = 11; ceil(10·0.3) = 3 … ceil(10·0.95) − 1 = 9.
  const reyes::PixelRect r = reyes::crop_rect(16, 10, {0.25f, 0.75f, 0.3f, 0.95f});
  EXPECT_EQ(r, (reyes::PixelRect{4, 3, 12, 10}));
  EXPECT_EQ(reyes::crop_rect(640, 480, {0, 1, 0, 1}), (reyes::PixelRect{0, 0, 640, 480}));
  EXPECT_TRUE(reyes::crop_rect(16, 16, {0.5f, 0.5f, 0, 1}).empty());
}

TEST(Buckets, CropMatchesTheFullFrame) {
  const auto grids = busy_scene(40);
  auto s = busy_settings(40);
  const auto full = render(s, grids);
  s.crop = {0.3f, 0.8f, 0.1f, 0.55f};
  const auto crop = render(s, grids);
  const reyes::PixelRect expect = reyes::crop_rect(40, 40, s.crop);
  ASSERT_EQ(crop.window, expect);
  EXPECT_EQ(crop.window.width(), 20);  // 12 … 31
  for (int y = crop.window.y0; y < crop.window.y1; ++y) {
    for (int x = crop.window.x0; x < crop.window.x1; ++x) {
      for (int c = 0; c < full.channels; ++c) {
        ASSERT_EQ(crop.pixel(x, y)[c], full.pixel(x, y)[c]) << x << "," << y << " " << c;
      }
    }
  }
}

TEST(Buckets, FilterMargin) {
  EXPECT_EQ(reyes::filter_margin(1), 0);
  EXPECT_EQ(reyes::filter_margin(2), 1);
  EXPECT_EQ(reyes::filter_margin(3), 1);
  EXPECT_EQ(reyes::filter_margin(4), 2);
  EXPECT_EQ(reyes::filter_margin(1.2f), 1);
}

TEST(Buckets, SampleRegionIncludesTheMargin) {
  auto s = busy_settings(32);  // catmull-rom 3 → margin 1
  s.crop = {0.5f, 1, 0, 0.5f};
  const reyes::BucketRenderer r(s);
  EXPECT_EQ(r.sample_region(), (reyes::PixelRect{15, -1, 33, 17}));
}

TEST(Buckets, GridsJustOutsideTheFrameStillFilterIn) {
  // An opaque strip at raster x ∈ [16, 17], right of a 16-pixel frame; with gaussian 2×2 the
  // last column sees it, with box 1×1 it does not.
  auto s = reyes_test::exact_settings(16, 4);
  s.hider.xsamples = s.hider.ysamples = 4;
  s.hider.jitter = true;
  s.filter = {math::FilterType::gaussian, 2, 2};
  const auto g = rect_grid(16, -2, 17, 6, 5, {1, 1, 1});
  EXPECT_GT(render(s, {g}).pixel(15, 1)[reyes::sample_layout::opacity], 0.01f);
  s.filter = {math::FilterType::box, 1, 1};
  EXPECT_EQ(render(s, {g}).pixel(15, 1)[reyes::sample_layout::opacity], 0.0f);
}

TEST(Buckets, SampleMemoryIsBoundedByBucketSize) {
  // A frame-filling opaque plane: every bucket holds the same samples whatever the frame size.
  auto peak = [](int res) {
    auto s = busy_settings(res);
    base::CollectingSink sink;
    base::Diagnostics d(sink);
    reyes::BucketRenderer r(s);
    const float big = static_cast<float>(res) + 4;
    r.add_grid(rect_grid(-4, -4, big, big, 5, {1, 1, 1}, 1, 16), d, {});
    r.render();
    EXPECT_EQ(r.stats().buckets, static_cast<uint64_t>((res / 8) * (res / 8)));
    return r.stats().peak_bucket_bytes;
  };
  const size_t small = peak(32);
  const size_t large = peak(512);
  // The samples' storage is the same whatever the frame size. On top of it a bucket keeps one
  // 8-float record per opaque micropolygon that won one of its samples (BucketHider's
  // opaque_records_): the 16 × 16 micropolygons are 2.5 pixels wide in the small frame, so a
  // bucket meets a few dozen of them, and one or two in the large one.
  EXPECT_GE(small, large);
  EXPECT_LE(small - large, 16u * 16u * 8 * sizeof(float));
  // (8 + 2)² pixels × 9 samples; well under 64 bytes per sample.
  EXPECT_GT(large, 900u * 7 * sizeof(float));
  EXPECT_LT(small, 900u * 64);
}

TEST(Buckets, CallbackSeesEveryPixelOnce) {
  auto s = busy_settings(30);
  s.threads = 2;
  s.bucket_width = 7;
  s.bucket_height = 4;
  base::CollectingSink sink;
  base::Diagnostics d(sink);
  reyes::BucketRenderer r(s);
  for (auto& g : busy_scene(30)) r.add_grid(g, d, {});
  std::vector<int> hits(30 * 30, 0);
  int calls = 0;
  r.render([&](const reyes::Framebuffer& fb, const reyes::PixelRect& rect) {
    ++calls;
    EXPECT_EQ(fb.window.intersect(rect), rect);
    for (int y = rect.y0; y < rect.y1; ++y) {
      for (int x = rect.x0; x < rect.x1; ++x) ++hits[static_cast<size_t>(y * 30 + x)];
    }
  });
  EXPECT_EQ(calls, 5 * 8);  // ceil(30/7) × ceil(30/4)
  for (int h : hits) ASSERT_EQ(h, 1);
}

TEST(Buckets, BadGridIsReported) {
  base::CollectingSink sink;
  base::Diagnostics d(sink);
  reyes::BucketRenderer r(busy_settings(8));
  reyes::ShadedGrid g = reyes::ShadedGrid::sized(3, 3);
  g.ci.pop_back();
  r.add_grid(g, d, {});
  ASSERT_EQ(sink.messages.size(), 1u);
  EXPECT_NE(sink.messages[0].message.find("Ci"), std::string::npos);
  EXPECT_EQ(r.stats().grids, 0u);
}

// The framebuffer is allocated without being zeroed: every float of every window pixel
// (padding included) must be written by its bucket's filter_bucket. Freed heap blocks of the
// framebuffer's size are filled with a marker first, so that an unwritten float would show as
// a difference between two markers. Crop window, empty buckets (the gaussian's all-empty
// shortcut), AOVs (the one-pixel path) and both thread counts.
TEST(Buckets, UnzeroedFramebufferIsWrittenEverywhere) {
  for (int aov : {0, 1}) {
    reyes::RenderSettings s;
    s.xres = 64;
    s.yres = 48;
    s.crop = {0.1f, 0.8f, 0.2f, 0.95f};
    s.bucket_width = 8;
    s.bucket_height = 8;
    std::vector<reyes::ShadedGrid> grids = {rect_grid(10, 12, 30, 25, 2, {0.5f, 0.25f, 1})};
    if (aov) {
      s.hider.aovs = {{"diffuse", 3, true}, {"id", 1, false}};
      reyes::ShadedGrid& g = grids[0];
      g.aovs = {{"diffuse", 3, std::vector<float>(g.vertex_count() * 3, 0.75f)},
                {"id", 1, std::vector<float>(g.vertex_count(), 3.0f)}};
    }
    std::vector<std::vector<float>> runs;
    for (float marker : {-7.0f, 12345.0f}) {
      for (int threads : {1, 2}) {
        s.threads = threads;
        const reyes::PixelRect w = reyes::crop_rect(s.xres, s.yres, s.crop);
        const size_t floats =
            static_cast<size_t>(w.width()) * static_cast<size_t>(w.height()) * (aov ? 12u : 8u);
        {
          std::vector<std::vector<float>> poison;
          for (int k = 0; k < 4; ++k) poison.emplace_back(floats, marker);
        }
        base::CollectingSink sink;
        base::Diagnostics d(sink);
        reyes::BucketRenderer r(s);
        for (const auto& g : grids) r.add_grid(g, d, {});
        r.render();
        const reyes::Framebuffer& fb = r.framebuffer();
        ASSERT_EQ(fb.data.size(), floats);
        for (int y = w.y0; y < w.y1; ++y) {
          for (int x = w.x0; x < w.x1; ++x) {
            ASSERT_EQ(fb.pixel(x, y)[7], 0.0f) << x << "," << y;  // the padding
            for (int c = 0; c < fb.channels; ++c) ASSERT_NE(fb.pixel(x, y)[c], marker);
          }
        }
        runs.emplace_back(fb.data.begin(), fb.data.end());
      }
    }
    for (size_t k = 1; k < runs.size(); ++k) {
      ASSERT_EQ(runs[k].size(), runs[0].size());
      EXPECT_EQ(0, std::memcmp(runs[k].data(), runs[0].data(), runs[0].size() * sizeof(float)))
          << "aov " << aov << " run " << k;
    }
    // Empty pixels far from the rectangle: colour 0, depth FLT_MAX.
    const reyes::Framebuffer fb = render(s, grids);
    EXPECT_EQ(fb.pixel(50, 40)[0], 0.0f);
    EXPECT_EQ(fb.pixel(50, 40)[reyes::sample_layout::depth], FLT_MAX);
    EXPECT_GT(fb.pixel(20, 18)[2], 0.5f);
  }
}

// set_on_filtered: called once per bucket, unserialised, with pixels that are already final.
TEST(Buckets, OnFilteredSeesFinalPixelsOfEveryBucket) {
  auto s = busy_settings(30);
  s.threads = 2;
  s.bucket_width = 7;
  s.bucket_height = 4;
  base::CollectingSink sink;
  base::Diagnostics d(sink);
  reyes::BucketRenderer r(s);
  for (auto& g : busy_scene(30)) r.add_grid(g, d, {});
  std::vector<float> seen(30 * 30 * 8, -1.0f);
  std::atomic<int> calls{0};
  r.set_on_filtered([&](const reyes::Framebuffer& fb, const reyes::PixelRect& rect) {
    ++calls;
    for (int y = rect.y0; y < rect.y1; ++y) {
      for (int x = rect.x0; x < rect.x1; ++x) {
        std::memcpy(&seen[static_cast<size_t>(y * 30 + x) * 8], fb.pixel(x, y), 8 * sizeof(float));
      }
    }
  });
  r.render();
  EXPECT_EQ(calls.load(), 5 * 8);
  EXPECT_EQ(0, std::memcmp(seen.data(), r.framebuffer().data.data(), seen.size() * sizeof(float)));
}

// keep_framebuffer(false): each bucket's pixels arrive in a framebuffer of the bucket's own,
// the same bits the kept frame holds, and the frame itself holds none.
TEST(Buckets, UnkeptFramebufferHandsOnTheSamePixelsBucketByBucket) {
  for (int threads : {1, 2}) {
    auto s = busy_settings(30);
    s.threads = threads;
    s.bucket_width = 7;
    s.bucket_height = 4;
    base::CollectingSink sink;
    base::Diagnostics d(sink);
    reyes::BucketRenderer kept(s);
    reyes::BucketRenderer unkept(s);
    unkept.keep_framebuffer(false);
    for (auto& g : busy_scene(30)) {
      kept.add_grid(g, d, {});
      unkept.add_grid(g, d, {});
    }
    kept.render();
    std::vector<float> seen(30 * 30 * 8, -1.0f);
    std::atomic<int> calls{0}, own{0};
    unkept.set_on_filtered([&](const reyes::Framebuffer& fb, const reyes::PixelRect& rect) {
      ++calls;
      own += fb.window == rect && fb.data.size() == static_cast<size_t>(rect.width()) *
                                                        static_cast<size_t>(rect.height()) * 8;
      for (int y = rect.y0; y < rect.y1; ++y) {
        for (int x = rect.x0; x < rect.x1; ++x) {
          std::memcpy(&seen[static_cast<size_t>(y * 30 + x) * 8], fb.pixel(x, y),
                      8 * sizeof(float));
        }
      }
    });
    unkept.render();
    EXPECT_EQ(calls.load(), 5 * 8);
    EXPECT_EQ(own.load(), 5 * 8);
    EXPECT_TRUE(unkept.framebuffer().data.empty());
    EXPECT_EQ(unkept.framebuffer().window, kept.framebuffer().window);
    ASSERT_EQ(kept.framebuffer().data.size(), seen.size());
    EXPECT_EQ(0,
              std::memcmp(seen.data(), kept.framebuffer().data.data(), seen.size() * sizeof(float)))
        << threads;
  }
}

TEST(Buckets, TrimmedMarginsGiveThePixelsOfWholeOnes) {
  // The margin sub-cells beyond every filter's reach are trimmed from the hiders: each bucket
  // filtered from its trimmed hider (hide_bucket) must equal the same bucket filtered from a
  // hider of the whole region.
  struct Case {
    math::PixelFilter filter;
    int samples;
    reyes::SampleTrim expect;
  };
  const Case cases[] = {
      {{math::FilterType::gaussian, 2, 2}, 6, {3, 3, 3, 3}},     // reach 1 px: half the margin
      {{math::FilterType::catmull_rom, 3, 3}, 3, {0, 0, 0, 0}},  // reach 1.5 px: all of it
      {{math::FilterType::box, 1, 1}, 4, {0, 0, 0, 0}},          // no margin
      {{math::FilterType::sinc, 4, 2}, 4, {2, 2, 2, 2}},         // margins 2 and 1
  };
  for (const Case& c : cases) {
    auto s = busy_settings(40);
    s.filter = c.filter;
    s.hider.xsamples = c.samples;
    s.hider.ysamples = c.samples;
    reyes::BucketRenderer r(s);
    const reyes::SampleTrim& trim = r.sample_trim();
    EXPECT_EQ(trim.left, c.expect.left) << c.filter.xwidth;
    EXPECT_EQ(trim.right, c.expect.right) << c.filter.xwidth;
    EXPECT_EQ(trim.top, c.expect.top) << c.filter.ywidth;
    EXPECT_EQ(trim.bottom, c.expect.bottom) << c.filter.ywidth;
    const std::vector<reyes::ShadedGrid> grids = busy_scene(40);
    std::vector<const reyes::ShadedGrid*> list;
    for (const reyes::ShadedGrid& g : grids) list.push_back(&g);
    reyes::BucketHider hider = r.make_hider();
    reyes::RenderStats local;
    const int buckets = 5 * 5;  // 40 × 40 in 8 × 8 buckets
    int differing = 0;
    for (int b = 0; b < buckets; ++b) {
      hider.reset(r.hider_region(b));
      for (size_t k = 0; k < list.size(); ++k) hider.add(*list[k], k);
      r.resolve_bucket(hider, local);
      r.filter_bucket(b, hider, local);
      const reyes::PixelRect rect = r.bucket_rect(b);
      std::vector<float> whole;
      for (int y = rect.y0; y < rect.y1; ++y) {
        for (int x = rect.x0; x < rect.x1; ++x) {
          const float* p = r.framebuffer().pixel(x, y);
          whole.insert(whole.end(), p, p + r.framebuffer().channels);
        }
      }
      r.hide_bucket(b, list, hider, local);
      r.filter_bucket(b, hider, local);
      size_t at = 0;
      for (int y = rect.y0; y < rect.y1; ++y) {
        for (int x = rect.x0; x < rect.x1; ++x) {
          const float* p = r.framebuffer().pixel(x, y);
          differing +=
              std::memcmp(p, whole.data() + at,
                          static_cast<size_t>(r.framebuffer().channels) * sizeof(float)) != 0;
          at += static_cast<size_t>(r.framebuffer().channels);
        }
      }
    }
    EXPECT_EQ(differing, 0) << c.filter.xwidth;
  }
}

}  // namespace
