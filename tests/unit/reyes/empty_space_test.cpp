// The hider's and the filter's fast paths for empty space: buckets no grid reaches, pixels no
// fragment touched and pixels whose whole filter neighbourhood is empty. Expected values are
// worked out by hand (box filters weigh every sample in their window 1, so a pixel's value is
// the covered share of its window's samples) or by a direct double-precision filter in the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <vector>

#include "math/filter.h"
#include "reyes/framebuffer.h"
#include "reyes/hider.h"
#include "reyes/sampling.h"
#include "reyes_test_util.h"

namespace {

namespace layout = reyes::sample_layout;
using reyes_test::rect_grid;
using reyes_test::render;

constexpr std::array<float, 3> kColor{0.8f, 0.4f, 0.2f};

// res × res pixels, 2 × 2 samples at the sub-cell centres (offsets 0.25 and 0.75), a box filter
// `width` wide, 16 × 16 buckets.
reyes::RenderSettings box_settings(int res, float width, reyes::DepthFilter depth) {
  reyes::RenderSettings s;
  s.xres = res;
  s.yres = res;
  s.filter = math::PixelFilter{math::FilterType::box, width, width};
  s.hider.xsamples = 2;
  s.hider.ysamples = 2;
  s.hider.jitter = false;
  s.depth_filter = depth;
  return s;
}

// Colour, opacity and AOVs exactly +0, depth FLT_MAX, the padding float untouched (0).
void expect_empty(const reyes::Framebuffer& fb, int x, int y) {
  const float* p = fb.pixel(x, y);
  for (int c = 0; c < fb.channels; ++c) {
    const float want = c == layout::depth ? FLT_MAX : 0.0f;
    EXPECT_EQ(p[c], want) << "pixel " << x << "," << y << " channel " << c;
    EXPECT_FALSE(std::signbit(p[c])) << "pixel " << x << "," << y << " channel " << c;
  }
}

// Colour kColor · share, opacity share.
void expect_share(const reyes::Framebuffer& fb, int x, int y, double share) {
  const float* p = fb.pixel(x, y);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(p[layout::color + c], kColor[static_cast<size_t>(c)] * share, 1e-6)
        << "pixel " << x << "," << y;
    EXPECT_NEAR(p[layout::opacity + c], share, 1e-6) << "pixel " << x << "," << y;
  }
}

const reyes::DepthFilter kDepthFilters[] = {reyes::DepthFilter::min, reyes::DepthFilter::max,
                                            reyes::DepthFilter::average};

TEST(EmptySpace, HiderWithoutGridsTouchesNothing) {
  reyes::HiderSettings hs;
  hs.aovs = {{"id", 1, false}};
  const reyes::SamplePattern pattern(2, 2, true, 5);
  reyes::BucketHider hider(hs, pattern, reyes::PixelRect{0, 0, 6, 4});
  hider.resolve();
  EXPECT_FALSE(hider.any_touched());
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      EXPECT_FALSE(hider.touched(x, y));
      for (int s = 0; s < 4; ++s) {
        const float* r = hider.resolved(x, y, s);
        for (int c = 0; c < hider.stride(); ++c) {
          if (c == 7) continue;  // padding
          EXPECT_EQ(r[c], c == layout::depth ? FLT_MAX : 0.0f) << x << "," << y << " " << c;
        }
      }
      // The pattern is known without laying the storage out.
      EXPECT_EQ(hider.pattern_at(x, y), pattern.pattern_of(x, y));
    }
  }
}

TEST(EmptySpace, HiderMarksExactlyThePixelsFragmentsReach) {
  reyes::HiderSettings hs;
  hs.jitter = false;
  const reyes::SamplePattern pattern(2, 2, false, 0);
  reyes::BucketHider hider(hs, pattern, reyes::PixelRect{0, 0, 8, 8});
  hider.add(rect_grid(2, 2, 3, 3, 4, kColor), 0);              // pixel (2, 2), opaque
  hider.add(rect_grid(5, 5, 6, 6, 4, kColor, 0.5f), 1);        // pixel (5, 5), transparent
  hider.add(rect_grid(6.3f, 6.3f, 6.6f, 6.6f, 4, kColor), 2);  // between samples 6.25, 6.75
  hider.add(rect_grid(1, 5, 1.5f, 6, 4, kColor), 3);           // the left samples of (1, 5)
  hider.resolve();
  EXPECT_TRUE(hider.any_touched());
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool want = (x == 2 && y == 2) || (x == 5 && y == 5) || (x == 1 && y == 5);
      EXPECT_EQ(hider.touched(x, y), want) << x << "," << y;
    }
  }
  // Pixel (1, 5): samples 0 and 2 (x = 1.25) covered, 1 and 3 (x = 1.75) empty.
  EXPECT_EQ(hider.resolved(1, 5, 0)[layout::depth], 4.0f);
  EXPECT_EQ(hider.resolved(1, 5, 1)[layout::depth], FLT_MAX);
  EXPECT_EQ(hider.resolved(1, 5, 1)[layout::opacity], 0.0f);
  EXPECT_EQ(hider.resolved(1, 5, 3)[layout::color], 0.0f);
  // The transparent fragment over nothing: half its colour and opacity, no depth (zthreshold).
  EXPECT_NEAR(hider.resolved(5, 5, 2)[layout::opacity], 0.5f, 1e-7f);
  EXPECT_NEAR(hider.resolved(5, 5, 2)[layout::color], kColor[0] * 0.5f, 1e-7f);
  EXPECT_EQ(hider.resolved(5, 5, 2)[layout::depth], FLT_MAX);
  EXPECT_EQ(hider.resolved(6, 6, 0)[layout::depth], FLT_MAX);

  // The next region starts untouched, whatever the previous one held.
  hider.reset(reyes::PixelRect{0, 0, 8, 8});
  hider.resolve();
  EXPECT_FALSE(hider.any_touched());
  EXPECT_FALSE(hider.touched(2, 2));
  EXPECT_EQ(hider.resolved(2, 2, 0)[layout::depth], FLT_MAX);
  EXPECT_EQ(hider.resolved(2, 2, 0)[layout::opacity], 0.0f);
}

// One opaque pixel, (5, 5), at depth 2 and half of pixel (10, 5) (its samples at x = 10.25) at
// depth 3, in a 32 × 32 frame of four buckets: three of them get no grid.
std::vector<reyes::ShadedGrid> two_pieces() {
  return {rect_grid(5, 5, 6, 6, 2, kColor), rect_grid(10, 5, 10.5f, 6, 3, kColor)};
}

TEST(EmptySpace, MarginZeroBoxOne) {
  for (reyes::DepthFilter df : kDepthFilters) {
    const reyes::Framebuffer fb = render(box_settings(32, 1, df), two_pieces());
    expect_share(fb, 5, 5, 1);
    EXPECT_EQ(fb.pixel(5, 5)[layout::depth], 2.0f);
    expect_empty(fb, 6, 5);
    expect_empty(fb, 4, 5);
    expect_empty(fb, 5, 4);
    expect_share(fb, 10, 5, 0.5);
    // Two samples at 3, two empty (FLT_MAX): min 3, max FLT_MAX, average of the set ones 3.
    EXPECT_EQ(fb.pixel(10, 5)[layout::depth], df == reyes::DepthFilter::max ? FLT_MAX : 3.0f);
    expect_empty(fb, 11, 5);
    for (int y = 0; y < 32; ++y) {
      for (int x = 0; x < 32; ++x) {
        if (x >= 16 || y >= 16) expect_empty(fb, x, y);  // the grid-less buckets
      }
    }
  }
}

TEST(EmptySpace, MarginOneBoxThree) {
  for (reyes::DepthFilter df : kDepthFilters) {
    // |dx| ≤ 1.5 takes every sample of the 3 × 3 pixels around: 36, of which pixel (5, 5)'s 4.
    const reyes::Framebuffer fb = render(box_settings(32, 3, df), two_pieces());
    for (int y = 4; y <= 6; ++y) {
      for (int x = 4; x <= 6; ++x) expect_share(fb, x, y, 4.0 / 36);
    }
    EXPECT_EQ(fb.pixel(5, 5)[layout::depth], 2.0f);
    // Next to the covered pixel: colour from it, depth only from its own (empty) samples.
    EXPECT_EQ(fb.pixel(6, 5)[layout::depth], FLT_MAX);
    expect_empty(fb, 7, 5);
    expect_empty(fb, 3, 5);
    expect_empty(fb, 5, 7);
    expect_share(fb, 9, 5, 2.0 / 36);
    expect_share(fb, 11, 4, 2.0 / 36);
    expect_empty(fb, 12, 5);
    EXPECT_EQ(fb.pixel(10, 5)[layout::depth], df == reyes::DepthFilter::max ? FLT_MAX : 3.0f);
    for (int y = 16; y < 32; ++y) {
      for (int x = 0; x < 32; ++x) expect_empty(fb, x, y);
    }
  }
}

TEST(EmptySpace, MarginTwoBoxFive) {
  for (reyes::DepthFilter df : kDepthFilters) {
    // 5 × 5 pixels, 100 samples.
    const reyes::Framebuffer fb = render(box_settings(32, 5, df), two_pieces());
    for (int x = 3; x <= 7; ++x) expect_share(fb, x, 3, 4.0 / 100);
    expect_empty(fb, 2, 5);
    expect_empty(fb, 5, 8);
    // Pixel 8 reaches the second piece only (pixels 6 … 10).
    expect_share(fb, 8, 5, 2.0 / 100);
    expect_share(fb, 12, 5, 2.0 / 100);
    expect_empty(fb, 13, 5);
    EXPECT_EQ(fb.pixel(7, 5)[layout::depth], FLT_MAX);
    EXPECT_EQ(fb.pixel(5, 5)[layout::depth], 2.0f);
    for (int y = 0; y < 32; ++y) {
      for (int x = 16; x < 32; ++x) expect_empty(fb, x, y);
    }
  }
}

TEST(EmptySpace, AovsOfEmptyAndNeighbouringPixels) {
  reyes::RenderSettings s = box_settings(32, 3, reyes::DepthFilter::min);
  s.hider.aovs = {{"id", 1, false}, {"diffuse", 3, true}};
  std::vector<reyes::ShadedGrid> grids = two_pieces();
  for (reyes::ShadedGrid& g : grids) {
    const size_t n = g.vertex_count();
    g.aovs.push_back({"id", 1, std::vector<float>(n, 7.0f)});
    std::vector<float> d(3 * n);
    for (size_t v = 0; v < n; ++v) {
      d[3 * v] = 0.5f;
      d[3 * v + 1] = 0.25f;
      d[3 * v + 2] = 1.0f;
    }
    g.aovs.push_back({"diffuse", 3, d});
  }
  const reyes::Framebuffer fb = render(s, grids);
  ASSERT_EQ(fb.channels, layout::aovs + 4);
  expect_share(fb, 6, 5, 4.0 / 36);
  // Opaque fragments: AOVs as they are, filtered like colour.
  EXPECT_NEAR(fb.pixel(6, 5)[layout::aovs], 7.0 * 4 / 36, 1e-6);
  EXPECT_NEAR(fb.pixel(6, 5)[layout::aovs + 1], 0.5 * 4 / 36, 1e-6);
  EXPECT_NEAR(fb.pixel(6, 5)[layout::aovs + 3], 1.0 * 4 / 36, 1e-6);
  expect_empty(fb, 7, 5);
  expect_empty(fb, 20, 20);
  expect_empty(fb, 5, 17);
}

TEST(EmptySpace, CropWindowWithTouchedMargin) {
  for (float width : {1.0f, 3.0f}) {
    reyes::RenderSettings s = box_settings(32, width, reyes::DepthFilter::min);
    s.crop = {0.5f, 1, 0.5f, 1};  // pixels 16 … 31
    // Pixel (15, 15) lies outside the window, in its first bucket's margin.
    const reyes::Framebuffer fb = render(s, {rect_grid(15, 15, 16, 16, 2, kColor)});
    ASSERT_EQ(fb.window, (reyes::PixelRect{16, 16, 32, 32}));
    if (width == 1) {
      expect_empty(fb, 16, 16);
    } else {
      expect_share(fb, 16, 16, 4.0 / 36);
      EXPECT_EQ(fb.pixel(16, 16)[layout::depth], FLT_MAX);
      expect_empty(fb, 17, 16);
      expect_empty(fb, 16, 17);
    }
    expect_empty(fb, 31, 31);
  }
}

// A rectangle of constant colour and opacity, as rect_grid() makes it.
struct Rect {
  float x0, y0, x1, y1, z;
  std::array<float, 3> color;
  float opacity;
  reyes::ShadedGrid grid() const { return rect_grid(x0, y0, x1, y1, z, color, opacity); }
};

// The definition, in double precision and without the hider: each sample's value composited
// front to back from the rectangles containing it, weighted by the filter at its offset from
// the pixel centre, normalised by the weights' sum.
std::vector<double> reference_color(const reyes::RenderSettings& s, std::vector<Rect> rects,
                                    int margin) {
  const reyes::SamplePattern pattern(s.hider.xsamples, s.hider.ysamples, s.hider.jitter,
                                     s.hider.seed);
  std::sort(rects.begin(), rects.end(), [](const Rect& a, const Rect& b) { return a.z < b.z; });
  std::vector<double> out;
  for (int y = 0; y < s.yres; ++y) {
    for (int x = 0; x < s.xres; ++x) {
      double acc[6] = {0, 0, 0, 0, 0, 0};
      double wsum = 0;
      for (int qy = y - margin; qy <= y + margin; ++qy) {
        for (int qx = x - margin; qx <= x + margin; ++qx) {
          const float* off = pattern.offsets(pattern.pattern_of(qx, qy));
          for (int k = 0; k < pattern.per_pixel(); ++k) {
            const double sx = qx + off[2 * k];
            const double sy = qy + off[2 * k + 1];
            const double dx = sx - (x + 0.5);
            const double dy = sy - (y + 0.5);
            if (std::fabs(dx) > s.filter.xwidth / 2 || std::fabs(dy) > s.filter.ywidth / 2) {
              continue;
            }
            double value[6] = {0, 0, 0, 0, 0, 0};
            double t = 1;
            for (const Rect& r : rects) {
              if (!(sx > r.x0 && sx < r.x1 && sy > r.y0 && sy < r.y1)) continue;
              for (int c = 0; c < 3; ++c) {
                value[c] += t * r.color[static_cast<size_t>(c)] * r.opacity;
                value[3 + c] += t * r.opacity;
              }
              t *= 1 - r.opacity;
            }
            const double w = s.filter(static_cast<float>(dx), static_cast<float>(dy));
            wsum += w;
            for (int c = 0; c < 6; ++c) acc[c] += w * value[c];
          }
        }
      }
      for (double a : acc) out.push_back(wsum != 0 ? a / wsum : 0);
    }
  }
  return out;
}

TEST(EmptySpace, FilterMatchesTheDefinitionAndTheAovPath) {
  reyes::RenderSettings s;
  s.xres = 37;  // rows of 16 + 16 + 5 pixels: groups of four and a remainder
  s.yres = 23;
  s.filter = math::PixelFilter{math::FilterType::gaussian, 2.5f, 2.5f};
  s.hider.xsamples = 3;
  s.hider.ysamples = 3;
  s.hider.seed = 11;
  s.bucket_width = 16;
  s.bucket_height = 8;
  const std::vector<Rect> rects = {{3.3f, 2.2f, 12.7f, 9.4f, 5, {0.9f, 0.1f, 0.3f}, 1},
                                   {8.1f, 6.6f, 20.2f, 17.9f, 4, {0.2f, 0.7f, 0.5f}, 0.4f},
                                   {30.5f, 1.5f, 33.0f, 21.5f, 6, {0.5f, 0.5f, 1.0f}, 0.8f},
                                   {0.6f, 19.2f, 1.4f, 20.1f, 3, {1.0f, 1.0f, 0.0f}, 1}};
  std::vector<reyes::ShadedGrid> grids;
  for (const Rect& r : rects) grids.push_back(r.grid());
  const int margin = reyes::filter_margin(s.filter.xwidth);
  ASSERT_EQ(margin, 1);
  const reyes::Framebuffer fb = render(s, grids);
  const std::vector<double> ref = reference_color(s, rects, margin);
  for (int y = 0; y < s.yres; ++y) {
    for (int x = 0; x < s.xres; ++x) {
      for (int c = 0; c < 6; ++c) {
        EXPECT_NEAR(fb.pixel(x, y)[c], ref[static_cast<size_t>((y * s.xres + x) * 6 + c)], 5e-6)
            << x << "," << y << " channel " << c;
      }
    }
  }
  // With an AOV the filter takes its one-pixel path: colour, opacity and depth keep their bits.
  reyes::RenderSettings sa = s;
  sa.hider.aovs = {{"id", 1, false}};
  const reyes::Framebuffer fa = render(sa, grids);
  for (int y = 0; y < s.yres; ++y) {
    for (int x = 0; x < s.xres; ++x) {
      for (int c = 0; c < 7; ++c) {
        ASSERT_EQ(fa.pixel(x, y)[c], fb.pixel(x, y)[c]) << x << "," << y << " channel " << c;
      }
    }
  }
}

TEST(EmptySpace, NegativeLobesLeaveEmptyPixelsZero) {
  // catmull-rom weighs some samples negatively: an empty neighbourhood still filters to +0.
  reyes::RenderSettings s = box_settings(40, 4, reyes::DepthFilter::min);
  s.filter = math::PixelFilter{math::FilterType::catmull_rom, 4, 4};
  s.hider.jitter = true;
  const reyes::Framebuffer fb = render(s, {rect_grid(5, 5, 7, 7, 2, kColor)});
  expect_empty(fb, 9, 5);
  expect_empty(fb, 30, 30);
  EXPECT_GT(fb.pixel(5, 5)[layout::opacity], 0.5f);
}

}  // namespace
