// The hider's vector kernel on the micropolygons a real render makes (a fraction of a pixel,
// a few sample columns wide, tested by quarters of four columns, two rows at a time where the
// instruction set allows), on narrow regions whose sample rows are shorter than a vector, on
// grids crossing bucket boundaries, and the per-vertex set-up (side codes, non-finite vertices).
#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "reyes/hider.h"
#include "reyes/sampling.h"
#include "reyes_test_util.h"

namespace {

using reyes::sample_layout::opacity;

// A small deterministic generator (an LCG), so the scenes are the same on every machine.
struct Lcg {
  uint32_t state;
  float next() {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  }
};

// Rotated, sheared, jittered grids of micropolygons from 0.3 to 3 pixels on a side (the big ones
// span more sample columns than a vector holds), over [−3, 35]², with depth tilts (so that
// perspective 1/z varies), transparent, matte, smooth, culled and bow-tie members.
std::vector<reyes::ShadedGrid> fine_grids(uint32_t seed) {
  Lcg rng{seed};
  std::vector<reyes::ShadedGrid> grids;
  for (int k = 0; k < 30; ++k) {
    const int nu = 3 + static_cast<int>(rng.next() * 14);
    const int nv = 3 + static_cast<int>(rng.next() * 14);
    const float side = k % 7 == 6 ? 1.5f + 1.5f * rng.next() : 0.3f + 0.6f * rng.next();
    const float angle = 6.2831853f * rng.next();
    const float shear = 0.6f * rng.next() - 0.3f;
    const float cx = rng.next() * 38 - 3;
    const float cy = rng.next() * 38 - 3;
    const float z0 = 2 + 8 * rng.next();
    const float opacity_value = k % 4 == 1 ? 0.3f + 0.5f * rng.next() : 1.0f;
    const std::array<float, 3> color = {rng.next(), rng.next(), rng.next()};
    reyes::ShadedGrid g = reyes::ShadedGrid::sized(nu, nv);
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        const size_t v = static_cast<size_t>(j * nu + i);
        const float u = side * (static_cast<float>(i) - 0.5f * static_cast<float>(nu));
        const float w = side * (static_cast<float>(j) - 0.5f * static_cast<float>(nv));
        const float du = 0.15f * side * (rng.next() - 0.5f);
        const float dw = 0.15f * side * (rng.next() - 0.5f);
        g.p[3 * v] = cx + std::cos(angle) * (u + shear * w) - std::sin(angle) * w + du;
        g.p[3 * v + 1] = cy + std::sin(angle) * (u + shear * w) + std::cos(angle) * w + dw;
        g.p[3 * v + 2] = z0 + 0.05f * u - 0.03f * w;
        for (int c = 0; c < 3; ++c) {
          const float shade = 0.5f + 0.5f * rng.next();
          g.ci[3 * v + static_cast<size_t>(c)] =
              color[static_cast<size_t>(c)] * shade * opacity_value;
          g.oi[3 * v + static_cast<size_t>(c)] = opacity_value;
        }
      }
    }
    if (k == 9) {  // a bow-tie: two vertices swapped
      std::swap(g.p[3 * 1], g.p[3 * 2]);
      std::swap(g.p[3 * 1 + 1], g.p[3 * 2 + 1]);
    }
    g.interpolation =
        k % 3 == 2 ? reyes::ShadingInterpolation::smooth : reyes::ShadingInterpolation::constant;
    g.matte = k % 11 == 5;
    g.cull = k % 5 == 3 ? reyes::FaceCull::positive_area : reyes::FaceCull::none;
    grids.push_back(std::move(g));
  }
  return grids;
}

// Every resolved float of every sample of `region`, grids added in order.
std::vector<float> resolve_region(const reyes::HiderSettings& s,
                                  const std::vector<reyes::ShadedGrid>& grids,
                                  reyes::PixelRect region, reyes::HiderStats* stats = nullptr) {
  const reyes::SamplePattern pattern(s.xsamples, s.ysamples, s.jitter, s.seed);
  reyes::BucketHider hider(s, pattern, region);
  for (size_t g = 0; g < grids.size(); ++g) hider.add(grids[g], static_cast<uint32_t>(g));
  hider.resolve();
  if (stats) *stats = hider.stats();
  std::vector<float> out;
  for (int y = region.y0; y < region.y1; ++y) {
    for (int x = region.x0; x < region.x1; ++x) {
      for (int k = 0; k < pattern.per_pixel(); ++k) {
        const float* r = hider.resolved(x, y, k);
        out.insert(out.end(), r, r + hider.stride());
      }
    }
  }
  return out;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(HiderQuarters, FineMicropolygonsMatchTheGeneralPathBitForBit) {
  const std::vector<reyes::ShadedGrid> grids = fine_grids(4242);
  const reyes::PixelRect region{-1, 0, 33, 31};
  for (const auto& [xs, ys] :
       {std::pair{6, 6}, std::pair{5, 3}, std::pair{1, 1}, std::pair{3, 7}, std::pair{8, 2}}) {
    for (bool perspective : {false, true}) {
      reyes::HiderSettings s;
      s.xsamples = xs;
      s.ysamples = ys;
      s.seed = 3;
      s.perspective = perspective;
      reyes::HiderStats fast_stats;
      reyes::HiderStats general_stats;
      const std::vector<float> fast = resolve_region(s, grids, region, &fast_stats);
      s.fast_paths = false;
      const std::vector<float> general = resolve_region(s, grids, region, &general_stats);
      EXPECT_TRUE(same_bits(fast, general)) << xs << "x" << ys << " perspective " << perspective;
      EXPECT_EQ(fast_stats.sample_hits, general_stats.sample_hits);
      EXPECT_EQ(fast_stats.micropolygons, general_stats.micropolygons);
      EXPECT_EQ(fast_stats.culled, general_stats.culled);
      // Not trivial: thousands of samples found, some culled micropolygons.
      EXPECT_GT(fast_stats.sample_hits, 1000u * static_cast<unsigned>(xs * ys));
      EXPECT_GT(fast_stats.culled, 10u);
    }
  }
}

TEST(HiderQuarters, GridsCrossingFourBucketsGiveTheSamplesOfOneRegion) {
  // The per-region set-up (side codes, 1/z) and candidate search must not depend on the region:
  // the 32 × 32 pixels hidden at once and as four 16 × 16 buckets (each grown by a pixel, as the
  // filter margin does) give the same bits for every sample.
  const std::vector<reyes::ShadedGrid> grids = fine_grids(77);
  for (bool perspective : {false, true}) {
    reyes::HiderSettings s;
    s.xsamples = 6;
    s.ysamples = 6;
    s.seed = 9;
    s.perspective = perspective;
    const reyes::SamplePattern pattern(s.xsamples, s.ysamples, s.jitter, s.seed);
    const reyes::PixelRect whole{0, 0, 32, 32};
    reyes::BucketHider one(s, pattern, whole);
    for (size_t g = 0; g < grids.size(); ++g) one.add(grids[g], static_cast<uint32_t>(g));
    one.resolve();
    uint64_t bucket_hits = 0;
    int differing = 0;
    for (int by = 0; by < 2; ++by) {
      for (int bx = 0; bx < 2; ++bx) {
        const reyes::PixelRect own{16 * bx, 16 * by, 16 * bx + 16, 16 * by + 16};
        reyes::BucketHider bucket(s, pattern, own.grown(1, 1));
        for (size_t g = 0; g < grids.size(); ++g) bucket.add(grids[g], static_cast<uint32_t>(g));
        bucket.resolve();
        for (int y = own.y0; y < own.y1; ++y) {
          for (int x = own.x0; x < own.x1; ++x) {
            for (int k = 0; k < pattern.per_pixel(); ++k) {
              differing += std::memcmp(one.resolved(x, y, k), bucket.resolved(x, y, k),
                                       static_cast<size_t>(one.stride()) * sizeof(float)) != 0;
            }
          }
        }
        // Hits on the bucket's own pixels only, from a region without the margin.
        reyes::BucketHider exact(s, pattern, own);
        for (size_t g = 0; g < grids.size(); ++g) exact.add(grids[g], static_cast<uint32_t>(g));
        bucket_hits += exact.stats().sample_hits;
      }
    }
    EXPECT_EQ(differing, 0) << "perspective " << perspective;
    EXPECT_EQ(bucket_hits, one.stats().sample_hits);
    EXPECT_GT(one.stats().sample_hits, 10000u);
  }
}

TEST(HiderQuarters, NarrowRegionsFindExactlyTheSamplesInsideARectangle) {
  // Regions one to three pixels wide have sample rows shorter than a quarter: the lanes past a
  // row's end hold the next row's samples and must be left out. An opaque axis-aligned
  // rectangle of small micropolygons covers exactly the samples strictly inside it (none of
  // this seed lies on its edges), counted from the pattern's own offsets.
  for (const auto& [xs, ys] : {std::pair{3, 3}, std::pair{1, 2}, std::pair{6, 6}}) {
    for (int width : {1, 2, 3}) {
      reyes::HiderSettings s;
      s.xsamples = xs;
      s.ysamples = ys;
      s.seed = 21;
      const reyes::SamplePattern pattern(xs, ys, true, 21);
      const reyes::PixelRect region{5, 2, 5 + width, 14};
      reyes::BucketHider hider(s, pattern, region);
      const float x0 = 5.3f;
      const float x1 = 7.45f;
      const float y0 = 3.2f;
      const float y1 = 11.6f;
      hider.add(reyes_test::rect_grid(x0, y0, x1, y1, 4, {1, 1, 1}, 1, 12), 0);
      hider.resolve();
      uint64_t inside = 0;
      for (int y = region.y0; y < region.y1; ++y) {
        for (int x = region.x0; x < region.x1; ++x) {
          const float* off = pattern.offsets(pattern.pattern_of(x, y));
          for (int k = 0; k < xs * ys; ++k) {
            const float sx = static_cast<float>(x) + off[2 * k];
            const float sy = static_cast<float>(y) + off[2 * k + 1];
            const bool in = sx > x0 && sx < x1 && sy > y0 && sy < y1;
            inside += in;
            EXPECT_EQ(hider.resolved(x, y, k)[opacity], in ? 1.0f : 0.0f)
                << xs << "x" << ys << " width " << width << " at " << x << "," << y << " " << k;
          }
        }
      }
      EXPECT_EQ(hider.stats().sample_hits, inside);
      EXPECT_GT(inside, 0u);
    }
  }
}

TEST(HiderQuarters, NonFiniteVerticesCullTheirMicropolygonsWhereverTheyAre) {
  // The side codes are computed four vertices at a time with a scalar tail: a bad vertex in
  // either part culls exactly the micropolygons that use it. A 7 × 6-vertex grid (42 vertices:
  // 40 in the vector part, 2 in the tail) over [2, 14] × [2, 12], wholly inside the region.
  const float bad_values[3] = {std::numeric_limits<float>::quiet_NaN(),
                               std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity()};
  for (int vertex : {8, 17, 40, 41}) {
    for (int coordinate = 0; coordinate < 3; ++coordinate) {
      for (float bad : bad_values) {
        reyes::ShadedGrid g = reyes::ShadedGrid::sized(7, 6);
        for (int j = 0; j < 6; ++j) {
          for (int i = 0; i < 7; ++i) {
            const size_t v = static_cast<size_t>(j * 7 + i);
            g.p[3 * v] = 2 + 2 * static_cast<float>(i);
            g.p[3 * v + 1] = 2 + 2 * static_cast<float>(j);
            g.p[3 * v + 2] = 5;
            for (int c = 0; c < 3; ++c) g.oi[3 * v + static_cast<size_t>(c)] = 1;
          }
        }
        g.p[3 * static_cast<size_t>(vertex) + static_cast<size_t>(coordinate)] = bad;
        // The micropolygons using vertex (vi, vj): those at (vi − 1 … vi, vj − 1 … vj) that
        // exist in the 6 × 5 micropolygon grid.
        const int vi = vertex % 7;
        const int vj = vertex / 7;
        uint64_t users = 0;
        for (int j = vj - 1; j <= vj; ++j) {
          for (int i = vi - 1; i <= vi; ++i) users += i >= 0 && i < 6 && j >= 0 && j < 5;
        }
        for (bool perspective : {false, true}) {
          reyes::HiderSettings s;
          s.xsamples = 2;
          s.ysamples = 2;
          s.perspective = perspective;
          const reyes::SamplePattern pattern(2, 2, true, 0);
          reyes::BucketHider hider(s, pattern, reyes::PixelRect{0, 0, 16, 16});
          hider.add(g, 0);
          hider.resolve();
          EXPECT_EQ(hider.stats().culled, users)
              << "vertex " << vertex << " coordinate " << coordinate << " value " << bad;
          EXPECT_EQ(hider.stats().micropolygons, 30 - users);
        }
      }
    }
  }
}

TEST(HiderQuarters, LatticeQuadsOfEitherOrientationMatchTheGeneralPathPastEveryRegionEdge) {
  // The edges of a micropolygon are set up side by side in vector lanes (line, orientation,
  // tie ownership) and its candidate columns and rows found against sentinels at the ends of
  // the region: quads on a quarter-pixel lattice (samples of the unjittered 4 × 4 pattern lie
  // on their horizontal, vertical and diagonal edges), wound either way (mirrored in x or y),
  // sheared, and overhanging the region on every side, against the general path bit for bit.
  // Each sample is covered exactly once where the grid's outline strictly contains it.
  for (bool jitter : {false, true}) {
    for (int mirror = 0; mirror < 4; ++mirror) {
      reyes::HiderSettings s;
      s.xsamples = 4;
      s.ysamples = 4;
      s.jitter = jitter;
      s.seed = 3;
      const reyes::SamplePattern pattern(4, 4, jitter, 3);
      const reyes::PixelRect region{3, 2, 9, 7};
      const int n = 14;
      reyes::ShadedGrid g = reyes::ShadedGrid::sized(n + 1, n + 1);
      for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
          const size_t v = static_cast<size_t>(j * (n + 1) + i);
          const int ii = mirror & 1 ? n - i : i;
          const int jj = mirror & 2 ? n - j : j;
          // 0.5-pixel steps from (2, 1) to (9, 8), every other row sheared by ¼ pixel.
          g.p[3 * v] = 2 + 0.5f * static_cast<float>(ii) + (jj % 2 ? 0.25f : 0.0f);
          g.p[3 * v + 1] = 1 + 0.5f * static_cast<float>(jj);
          g.p[3 * v + 2] = 5 + 0.01f * static_cast<float>(i + j);
          for (int c = 0; c < 3; ++c) {
            g.ci[3 * v + static_cast<size_t>(c)] = 0.25f;
            g.oi[3 * v + static_cast<size_t>(c)] = 0.5f;
          }
        }
      }
      std::vector<float> resolved[2];
      uint64_t hits[2] = {0, 0};
      for (int fast = 0; fast < 2; ++fast) {
        s.fast_paths = fast != 0;
        reyes::BucketHider hider(s, pattern, region);
        hider.add(g, 0);
        hider.resolve();
        hits[fast] = hider.stats().sample_hits;
        for (int y = region.y0; y < region.y1; ++y) {
          for (int x = region.x0; x < region.x1; ++x) {
            for (int k = 0; k < 16; ++k) {
              const float* r = hider.resolved(x, y, k);
              // Opacity ½ once; twice would composite to ¾.
              if (fast) {
                EXPECT_EQ(r[opacity], 0.5f)
                    << "jitter " << jitter << " mirror " << mirror << " " << x << "," << y;
              }
              resolved[fast].insert(resolved[fast].end(), r, r + hider.stride());
            }
          }
        }
      }
      ASSERT_EQ(resolved[0].size(), resolved[1].size());
      EXPECT_EQ(
          std::memcmp(resolved[0].data(), resolved[1].data(), resolved[0].size() * sizeof(float)),
          0)
          << "jitter " << jitter << " mirror " << mirror;
      // Every sample of the 6 × 5-pixel region, once.
      EXPECT_EQ(hits[1], 6u * 5u * 16u);
      EXPECT_EQ(hits[0], hits[1]);
    }
  }
}

TEST(HiderQuarters, RowsAndColumnsOutsideTheRegionAreSkippedWithTheSameCounts) {
  // Rows and columns of micropolygons whose vertices all share a side code are left out of the
  // loops at once: the counters and samples must be those of the per-micropolygon test. Unit
  // micropolygons over [x0, x0 + 40] × [y0, y0 + 40] and the 16 × 16 region [0, 16)², one
  // sample at each pixel centre: each pixel's micropolygon holds its one sample. A vertex
  // far outside (NaN x above the region, +inf x beside it) rejects by its side like its
  // neighbours; one with NaN y in a row crossing the region culls its four micropolygons.
  for (const auto& [x0, y0] : {std::pair{-12, -12}, std::pair{-30, 4}, std::pair{3, -27}}) {
    reyes::HiderSettings s;
    s.xsamples = 1;
    s.ysamples = 1;
    s.jitter = false;
    const reyes::SamplePattern pattern(1, 1, false, 0);
    const int n = 40;
    reyes::ShadedGrid g = reyes::ShadedGrid::sized(n + 1, n + 1);
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        const size_t v = static_cast<size_t>(j * (n + 1) + i);
        g.p[3 * v] = static_cast<float>(x0 + i);
        g.p[3 * v + 1] = static_cast<float>(y0 + j);
        g.p[3 * v + 2] = 5;
        for (int c = 0; c < 3; ++c) g.oi[3 * v + static_cast<size_t>(c)] = 1;
      }
    }
    uint64_t expect_culled = 0;
    // (i, j) of vertices: in a row wholly above the region, in a column wholly beside it.
    if (y0 + 2 < 0) g.p[3 * static_cast<size_t>(2 * (n + 1) + 20)] = std::nanf("");
    if (x0 + 38 >= 16) g.p[3 * static_cast<size_t>(20 * (n + 1) + 38)] = INFINITY;
    // A vertex with a pixel of the region on each side of it, whatever the offset.
    const int ci = 8 - x0;
    const int cj = 8 - y0;
    if (ci >= 1 && ci < n && cj >= 1 && cj < n) {
      g.p[3 * static_cast<size_t>(cj * (n + 1) + ci) + 1] = std::nanf("");
      expect_culled = 4;
    }
    reyes::BucketHider hider(s, pattern, reyes::PixelRect{0, 0, 16, 16});
    hider.add(g, 0);
    hider.resolve();
    // The region's pixels the grid covers.
    const int covered_x = std::min(16, x0 + n) - std::max(0, x0);
    const int covered_y = std::min(16, y0 + n) - std::max(0, y0);
    const uint64_t pixels = static_cast<uint64_t>(covered_x * covered_y);
    EXPECT_EQ(hider.stats().culled, expect_culled) << x0 << "," << y0;
    EXPECT_EQ(hider.stats().micropolygons, pixels - expect_culled) << x0 << "," << y0;
    EXPECT_EQ(hider.stats().sample_hits, pixels - expect_culled) << x0 << "," << y0;
    EXPECT_GT(pixels, 100u);
  }
}

TEST(HiderQuarters, TrimmedSamplesStayEmptyAndTheOthersMatchTheWholeRegion) {
  // A trim cuts sub-cell columns and rows off the region's edges: their samples must stay
  // empty, those left must get the bits the untrimmed hider gives them (whichever path), and
  // the depth snapshot must count only them.
  const std::vector<reyes::ShadedGrid> grids = fine_grids(515);
  const reyes::PixelRect region{2, 1, 30, 27};
  const reyes::SampleTrim trims[] = {{3, 3, 3, 3}, {0, 5, 1, 0}, {7, 0, 0, 8}, {0, 0, 0, 0}};
  for (const auto& [xs, ys] : {std::pair{6, 6}, std::pair{5, 3}, std::pair{3, 7}}) {
    for (bool perspective : {false, true}) {
      for (bool fast : {true, false}) {
        reyes::HiderSettings s;
        s.xsamples = xs;
        s.ysamples = ys;
        s.seed = 5;
        s.perspective = perspective;
        s.fast_paths = fast;
        const reyes::SamplePattern pattern(xs, ys, s.jitter, s.seed);
        reyes::BucketHider whole(s, pattern, region);
        for (size_t g = 0; g < grids.size(); ++g) whole.add(grids[g], g);
        std::vector<float> whole_depths;
        whole.farthest_opaque_depths(whole_depths);
        whole.resolve();
        reyes::BucketHider empty(s, pattern, region);
        empty.resolve();
        for (const reyes::SampleTrim& trim : trims) {
          reyes::BucketHider cut(s, pattern, reyes::PixelRect{});
          cut.reset(region, trim);
          for (size_t g = 0; g < grids.size(); ++g) cut.add(grids[g], g);
          std::vector<float> depths;
          cut.farthest_opaque_depths(depths);
          cut.resolve();
          const int kx0 = trim.left;
          const int kx1 = region.width() * xs - 1 - trim.right;
          const int ky0 = trim.top;
          const int ky1 = region.height() * ys - 1 - trim.bottom;
          int kept = 0, differing = 0, not_empty = 0, wrong_depth = 0, wrong_touch = 0;
          for (int y = region.y0; y < region.y1; ++y) {
            for (int x = region.x0; x < region.x1; ++x) {
              float farthest = -INFINITY;
              bool any_fragment = false;
              for (int k = 0; k < pattern.per_pixel(); ++k) {
                const int kx = (x - region.x0) * xs + k % xs;
                const int ky = (y - region.y0) * ys + k / xs;
                const size_t bytes = static_cast<size_t>(cut.stride()) * sizeof(float);
                if (kx >= kx0 && kx <= kx1 && ky >= ky0 && ky <= ky1) {
                  ++kept;
                  differing +=
                      std::memcmp(cut.resolved(x, y, k), whole.resolved(x, y, k), bytes) != 0;
                  const float z = whole.resolved(x, y, k)[reyes::sample_layout::depth];
                  // Only opaque fragments set depth here (zthreshold 1); FLT_MAX is none.
                  farthest = std::max(farthest, z == FLT_MAX ? INFINITY : z);
                  any_fragment |=
                      std::memcmp(whole.resolved(x, y, k), empty.resolved(x, y, k), bytes) != 0;
                } else {
                  not_empty +=
                      std::memcmp(cut.resolved(x, y, k), empty.resolved(x, y, k), bytes) != 0;
                }
              }
              const size_t p =
                  static_cast<size_t>((y - region.y0) * region.width() + (x - region.x0));
              wrong_depth += !(depths[p] == farthest);
              // A kept sample with a visible fragment makes its pixel touched; cut samples never
              // do.
              wrong_touch += cut.touched(x, y) && !whole.touched(x, y);
              wrong_touch += any_fragment && !cut.touched(x, y);
            }
          }
          const std::string what = std::to_string(xs) + "x" + std::to_string(ys) + " trim " +
                                   std::to_string(trim.left) + "," + std::to_string(trim.right) +
                                   "," + std::to_string(trim.top) + "," +
                                   std::to_string(trim.bottom) + " persp " +
                                   std::to_string(perspective) + " fast " + std::to_string(fast);
          EXPECT_EQ(differing, 0) << what;
          EXPECT_EQ(not_empty, 0) << what;
          EXPECT_EQ(wrong_depth, 0) << what;
          EXPECT_EQ(wrong_touch, 0) << what;
          EXPECT_GT(kept, region.width() * region.height() * xs * ys / 2) << what;
          if (trim.left + trim.right + trim.top + trim.bottom == 0) {
            EXPECT_EQ(cut.stats().sample_hits, whole.stats().sample_hits) << what;
            EXPECT_EQ(depths, whole_depths) << what;
          } else {
            EXPECT_LT(cut.stats().sample_hits, whole.stats().sample_hits) << what;
          }
        }
      }
    }
  }
}

TEST(HiderQuarters, ATrimLeavingNoSampleHidesNothing) {
  const std::vector<reyes::ShadedGrid> grids = fine_grids(99);
  reyes::HiderSettings s;
  s.xsamples = 4;
  s.ysamples = 4;
  const reyes::SamplePattern pattern(4, 4, s.jitter, s.seed);
  const reyes::PixelRect region{0, 0, 8, 8};
  reyes::BucketHider cut(s, pattern, reyes::PixelRect{});
  cut.reset(region, reyes::SampleTrim{20, 12, 0, 0});  // 32 columns, all cut
  for (size_t g = 0; g < grids.size(); ++g) cut.add(grids[g], g);
  std::vector<float> depths;
  cut.farthest_opaque_depths(depths);
  cut.resolve();
  EXPECT_FALSE(cut.any_touched());
  EXPECT_EQ(cut.stats().sample_hits, 0u);
  ASSERT_EQ(depths.size(), 64u);
  for (float d : depths) EXPECT_EQ(d, -INFINITY);
}

}  // namespace
