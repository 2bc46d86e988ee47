// The hider's kernels: the fill rule on fans of micropolygons meeting at one vertex (through the
// 4-wide split-quad path and the general two-triangle path), and the fast paths against the
// general path on the same grids (bit-identical resolved samples).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "reyes/hider.h"
#include "reyes/sampling.h"
#include "reyes_test_util.h"

namespace {

using reyes::sample_layout::depth;
using reyes::sample_layout::opacity;

// One sample per pixel at the pixel centre: samples sit exactly on every edge through two
// points of the half-integer lattice.
reyes::HiderSettings centre_settings() {
  reyes::HiderSettings s;
  s.xsamples = 1;
  s.ysamples = 1;
  s.jitter = false;
  return s;
}

void set_vertex(reyes::ShadedGrid& g, int v, float x, float y, float z, float opacity_value) {
  g.p[3 * v] = x;
  g.p[3 * v + 1] = y;
  g.p[3 * v + 2] = z;
  for (int c = 0; c < 3; ++c) {
    g.ci[3 * v + c] = 0.5f * opacity_value;
    g.oi[3 * v + c] = opacity_value;
  }
}

// Twice the signed area of (a, b, c) in exact integer arithmetic on doubled coordinates.
int64_t cross(const int (&a)[2], const int (&b)[2], const int (&c)[2]) {
  return static_cast<int64_t>(b[0] - a[0]) * (c[1] - a[1]) -
         static_cast<int64_t>(b[1] - a[1]) * (c[0] - a[0]);
}

// Whether pixel centre (px + ½, py + ½) lies strictly inside the convex polygon `ring`
// (doubled coordinates, counter-clockwise on screen with y down means cross < 0 throughout).
bool strictly_inside(const std::vector<std::array<int, 2>>& ring, int px, int py) {
  const int q[2] = {2 * px + 1, 2 * py + 1};
  int sign = 0;
  for (size_t k = 0; k < ring.size(); ++k) {
    const int a[2] = {ring[k][0], ring[k][1]};
    const int b[2] = {ring[(k + 1) % ring.size()][0], ring[(k + 1) % ring.size()][1]};
    const int64_t c = cross(a, b, q);
    if (c == 0) return false;
    const int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

// Renders `grid` (opacity ½) into a 24 × 24 region and checks that every pixel centre is
// covered at most once (opacity 0 or ½; twice would give ¾), and exactly once when strictly inside
// the convex outline `ring` — centres on the internal shared edges and on the common vertex
// included.
void expect_each_sample_once(const reyes::ShadedGrid& grid, const reyes::HiderSettings& s,
                             const std::vector<std::array<int, 2>>& ring) {
  const reyes::SamplePattern pattern(s.xsamples, s.ysamples, s.jitter, s.seed);
  reyes::BucketHider hider(s, pattern, reyes::PixelRect{0, 0, 24, 24});
  hider.add(grid, 0);
  hider.resolve();
  int inside = 0;
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 24; ++x) {
      const float a = hider.resolved(x, y, 0)[opacity];
      // Smooth shading interpolates the (equal) opacities bilinearly: within rounding.
      ASSERT_TRUE(a == 0.0f || std::fabs(a - 0.5f) < 1e-6f) << x << "," << y << ": " << a;
      if (strictly_inside(ring, x, y)) {
        EXPECT_NEAR(a, 0.5f, 1e-6f) << x << "," << y;
        ++inside;
      }
    }
  }
  EXPECT_GT(inside, 40);
}

// Four quads around the vertex (12.5, 12.5), a pixel centre, with the outer vertices on the
// half-integer lattice too: the shared edges and diagonals run through many pixel centres.
reyes::ShadedGrid four_quad_fan(float z_centre) {
  reyes::ShadedGrid g = reyes::ShadedGrid::sized(3, 3);
  // Doubled coordinates of the 3 × 3 vertices (row-major), a convex, sheared outline.
  static constexpr int xy[9][2] = {{5, 3},   {25, 1}, {41, 5},  {3, 23}, {25, 25},
                                   {45, 21}, {7, 43}, {27, 47}, {43, 41}};
  for (int v = 0; v < 9; ++v) {
    const float z = v == 4 ? z_centre : 5.0f + 0.25f * static_cast<float>(v);
    set_vertex(g, v, 0.5f * static_cast<float>(xy[v][0]), 0.5f * static_cast<float>(xy[v][1]), z,
               0.5f);
  }
  return g;
}

const std::vector<std::array<int, 2>> four_quad_ring = {{5, 3},   {25, 1},  {41, 5}, {45, 21},
                                                        {43, 41}, {27, 47}, {7, 43}, {3, 23}};

TEST(HiderKernel, FillRuleOnAFanOfQuads) {
  for (bool fast : {true, false}) {
    for (bool perspective : {false, true}) {
      for (auto interpolation :
           {reyes::ShadingInterpolation::constant, reyes::ShadingInterpolation::smooth}) {
        reyes::HiderSettings s = centre_settings();
        s.fast_paths = fast;
        s.perspective = perspective;
        reyes::ShadedGrid g = four_quad_fan(6);
        g.interpolation = interpolation;
        SCOPED_TRACE(testing::Message()
                     << "fast " << fast << " perspective " << perspective << " smooth "
                     << (interpolation == reyes::ShadingInterpolation::smooth));
        expect_each_sample_once(g, s, four_quad_ring);
      }
    }
  }
}

TEST(HiderKernel, FillRuleOnAFanOfTriangles) {
  // A 13 × 2 grid whose first row collapses onto the centre (12.5, 12.5): twelve triangles
  // around one vertex (each quad's first triangle is degenerate), on the general path.
  static constexpr int ring_xy[13][2] = {{45, 25}, {41, 39}, {31, 45}, {17, 47}, {7, 39},
                                         {3, 25},  {5, 13},  {13, 5},  {25, 3},  {37, 5},
                                         {43, 13}, {45, 19}, {45, 25}};
  reyes::ShadedGrid g = reyes::ShadedGrid::sized(13, 2);
  for (int i = 0; i < 13; ++i) {
    set_vertex(g, i, 12.5f, 12.5f, 5, 0.5f);
    set_vertex(g, 13 + i, 0.5f * static_cast<float>(ring_xy[i][0]),
               0.5f * static_cast<float>(ring_xy[i][1]), 5, 0.5f);
  }
  std::vector<std::array<int, 2>> ring;
  for (int i = 0; i < 12; ++i) ring.push_back({ring_xy[i][0], ring_xy[i][1]});
  expect_each_sample_once(g, centre_settings(), ring);
}

// A jumble of sheared, tilted, partly transparent, constant and smooth grids with AOVs.
std::vector<reyes::ShadedGrid> jumble() {
  std::vector<reyes::ShadedGrid> grids;
  uint32_t state = 987;
  auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  };
  for (int k = 0; k < 24; ++k) {
    const float x0 = next() * 40 - 4;
    const float y0 = next() * 40 - 4;
    const float opacity_value = k % 3 == 0 ? 0.4f + 0.5f * next() : 1.0f;
    auto g =
        reyes_test::rect_grid(x0, y0, x0 + 3 + next() * 14, y0 + 3 + next() * 14, 2 + 6 * next(),
                              {next(), next(), next()}, opacity_value, 4 + k % 9);
    for (size_t v = 0; v < g.vertex_count(); ++v) {
      g.p[3 * v] += 0.4f * next() - 0.2f;  // jitter every vertex: non-planar, non-rectangular
      g.p[3 * v + 1] += 0.4f * next() - 0.2f;
      g.p[3 * v + 2] += 0.03f * g.p[3 * v];
      g.ci[3 * v + 1] *= next();
    }
    if (k == 7) {  // a bow-tie: two vertices swapped
      std::swap(g.p[3 * 6], g.p[3 * 7]);
      std::swap(g.p[3 * 6 + 1], g.p[3 * 7 + 1]);
    }
    g.interpolation =
        k % 2 ? reyes::ShadingInterpolation::smooth : reyes::ShadingInterpolation::constant;
    g.matte = k % 10 == 4;
    g.cull = k % 5 == 3 ? reyes::FaceCull::negative_area : reyes::FaceCull::none;
    reyes::GridAov aov;
    aov.name = "mask";
    aov.size = 1;
    aov.values.assign(g.vertex_count(), 0.0f);
    for (float& a : aov.values) a = next();
    g.aovs.push_back(aov);
    grids.push_back(std::move(g));
  }
  return grids;
}

// Every resolved float of every sample of a 40 × 36 region (two buckets' worth, jittered).
std::vector<float> resolve_all(reyes::HiderSettings s, bool fast, bool with_aov) {
  s.fast_paths = fast;
  if (with_aov) s.aovs = {reyes::AovChannel{"mask", 1, true}};
  const reyes::SamplePattern pattern(s.xsamples, s.ysamples, s.jitter, s.seed);
  const reyes::PixelRect region{-2, -1, 38, 35};
  reyes::BucketHider hider(s, pattern, region);
  const auto grids = jumble();
  for (size_t g = 0; g < grids.size(); ++g) hider.add(grids[g], static_cast<uint32_t>(g));
  hider.resolve();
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

TEST(HiderKernel, FastPathsMatchTheGeneralPathBitForBit) {
  for (bool perspective : {false, true}) {
    for (bool with_aov : {false, true}) {
      reyes::HiderSettings s;
      s.xsamples = 5;
      s.ysamples = 3;
      s.seed = 11;
      s.perspective = perspective;
      const std::vector<float> fast = resolve_all(s, true, with_aov);
      const std::vector<float> general = resolve_all(s, false, with_aov);
      ASSERT_EQ(fast.size(), general.size());
      // Bits, not values: NaN-free data, and -0 vs 0 would be a real difference in the paths.
      EXPECT_EQ(std::memcmp(fast.data(), general.data(), fast.size() * sizeof(float)), 0)
          << "perspective " << perspective << " aov " << with_aov;
      // The scene is not trivial: some opaque, some composited, some empty samples.
      int empty = 0, opaque = 0, partial = 0;
      const size_t stride = fast.size() / (40 * 36 * 15);
      for (size_t k = 0; k < fast.size(); k += stride) {
        const float a = fast[k + opacity];
        if (fast[k + depth] == FLT_MAX && a == 0) {
          ++empty;
        } else if (a == 1) {
          ++opaque;
        } else {
          ++partial;
        }
      }
      EXPECT_GT(empty, 100);
      EXPECT_GT(opaque, 1000);
      EXPECT_GT(partial, 1000);
    }
  }
}

TEST(HiderKernel, CandidateRectanglesFindEverySampleInside) {
  // A quad whose bound edges fall exactly on sub-cell boundaries for 4 × 4 samples
  // (x = 4 + k/4): the candidate columns come from the samples' real extents, so none of the
  // samples inside is lost. 5 × 3 checks the sample positions of a width that is not a
  // multiple of the 4-wide copies. Expected coverage from the pattern's own offsets.
  for (const auto& [xs, ys] : {std::pair{4, 4}, std::pair{5, 3}}) {
    reyes::HiderSettings s;
    s.xsamples = xs;
    s.ysamples = ys;
    s.seed = 5;
    const reyes::SamplePattern pattern(xs, ys, true, 5);
    reyes::BucketHider hider(s, pattern, reyes::PixelRect{0, 0, 12, 12});
    hider.add(reyes_test::rect_grid(4.25f, 4.5f, 7.75f, 8.25f, 5, {1, 1, 1}, 1, 7), 0);
    hider.resolve();
    int covered = 0;
    for (int y = 0; y < 12; ++y) {
      for (int x = 0; x < 12; ++x) {
        const float* off = pattern.offsets(pattern.pattern_of(x, y));
        for (int k = 0; k < xs * ys; ++k) {
          const float sx = static_cast<float>(x) + off[2 * k];
          const float sy = static_cast<float>(y) + off[2 * k + 1];
          // Hand rule: inside the axis-aligned rectangle (no jittered sample of this seed
          // lies exactly on its edges).
          const bool in = sx > 4.25f && sx < 7.75f && sy > 4.5f && sy < 8.25f;
          covered += in;
          EXPECT_EQ(hider.resolved(x, y, k)[opacity], in ? 1.0f : 0.0f)
              << xs << "x" << ys << " " << x << "," << y << " " << k;
        }
      }
    }
    // 3.5 × 3.75 pixels of xs·ys samples each, within the stratification error.
    EXPECT_NEAR(covered, 3.5 * 3.75 * xs * ys, 0.1 * 3.5 * 3.75 * xs * ys);
  }
}

}  // namespace
