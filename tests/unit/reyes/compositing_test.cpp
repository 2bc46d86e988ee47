// shading.md T-23 … T-27 with synthetic grids: one pixel, box 1×1, one centred sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

#include "reyes/hider.h"
#include "reyes_test_util.h"

namespace {

using reyes::sample_layout::color;
using reyes::sample_layout::depth;
using reyes::sample_layout::opacity;
using reyes_test::exact_output;
using reyes_test::exact_settings;
using reyes_test::rect_grid;
using reyes_test::render;
using reyes_test::rgba_codes;

using Codes = std::array<float, 4>;

// The plane of R0 covers the frame: raster [-1, 2]² around the single pixel.
reyes::ShadedGrid plane(float z, std::array<float, 3> c, float alpha = 1) {
  return rect_grid(-1, -1, 2, 2, z, c, alpha);
}

TEST(Compositing, T23HalfOpaqueOverOpaque) {
  const auto fb = render(exact_settings(1, 1), {plane(5, {1, 0, 0}, 0.6f), plane(6, {0, 0, 1})});
  EXPECT_EQ(rgba_codes(fb, exact_output(), 0, 0), (Codes{153, 0, 102, 255}));
  // 0.6·(1,0,0) + 0.4·(0,0,1) exactly (to float rounding).
  EXPECT_NEAR(fb.pixel(0, 0)[color + 0], 0.6f, 1e-6f);
  EXPECT_NEAR(fb.pixel(0, 0)[color + 2], 0.4f, 1e-6f);
  EXPECT_NEAR(fb.pixel(0, 0)[opacity + 1], 1.0f, 1e-6f);
}

TEST(Compositing, OrderOfArrivalDoesNotMatter) {
  const auto a = render(exact_settings(1, 1), {plane(5, {1, 0, 0}, 0.6f), plane(6, {0, 0, 1})});
  const auto b = render(exact_settings(1, 1), {plane(6, {0, 0, 1}), plane(5, {1, 0, 0}, 0.6f)});
  EXPECT_EQ(a.data, b.data);
}

TEST(Compositing, T24NoBackPlane) {
  const auto fb = render(exact_settings(1, 1), {plane(5, {1, 0, 0}, 0.6f)});
  EXPECT_EQ(rgba_codes(fb, exact_output(), 0, 0), (Codes{153, 0, 0, 153}));
  EXPECT_NEAR(fb.pixel(0, 0)[opacity], 0.6f, 1e-6f);
}

TEST(Compositing, T25PartialMatteCutsAHole) {
  auto front = plane(5, {1, 0, 0}, 0.6f);
  front.matte = true;
  const auto fb = render(exact_settings(1, 1), {front, plane(6, {0, 0, 1})});
  EXPECT_EQ(rgba_codes(fb, exact_output(), 0, 0), (Codes{0, 0, 102, 102}));
}

TEST(Compositing, T26OpaqueMatte) {
  auto front = plane(5, {1, 0, 0}, 1);
  front.matte = true;
  const auto fb = render(exact_settings(1, 1), {front, plane(6, {0, 0, 1})});
  EXPECT_EQ(rgba_codes(fb, exact_output(), 0, 0), (Codes{0, 0, 0, 0}));
}

TEST(Compositing, MatteBehindOpaqueIsHidden) {
  auto back = plane(6, {1, 1, 1}, 1);
  back.matte = true;
  const auto fb = render(exact_settings(1, 1), {plane(5, {0.2f, 0.4f, 0.6f}), back});
  EXPECT_EQ(rgba_codes(fb, exact_output(), 0, 0), (Codes{51, 102, 153, 255}));
}

TEST(Compositing, ThreeTransparentLayers) {
  // Front to back: 0.5 red, 0.5 green, 0.5 blue; over nothing.
  // C = 0.5 R + 0.25 G + 0.125 B, O = 0.875.
  const auto fb =
      render(exact_settings(1, 1),
             {plane(7, {0, 0, 1}, 0.5f), plane(5, {1, 0, 0}, 0.5f), plane(6, {0, 1, 0}, 0.5f)});
  const float* p = fb.pixel(0, 0);
  EXPECT_FLOAT_EQ(p[color + 0], 0.5f);
  EXPECT_FLOAT_EQ(p[color + 1], 0.25f);
  EXPECT_FLOAT_EQ(p[color + 2], 0.125f);
  EXPECT_FLOAT_EQ(p[opacity], 0.875f);
}

TEST(Compositing, OpaqueFragmentHidesWhatIsBehind) {
  const auto fb = render(exact_settings(1, 1),
                         {plane(9, {0, 1, 0}, 0.5f), plane(5, {1, 0, 0}), plane(7, {0, 0, 1})});
  const float* p = fb.pixel(0, 0);
  EXPECT_EQ(p[color + 0], 1.0f);
  EXPECT_EQ(p[color + 1], 0.0f);
  EXPECT_EQ(p[color + 2], 0.0f);
  EXPECT_EQ(p[depth], 5.0f);
}

TEST(Compositing, T27DepthIsCameraZ) {
  const auto fb = render(exact_settings(1, 1), {plane(5, {1, 1, 1})});
  EXPECT_EQ(fb.pixel(0, 0)[depth], 5.0f);
  const auto empty = render(exact_settings(1, 1), {});
  EXPECT_EQ(empty.pixel(0, 0)[depth], FLT_MAX);
}

TEST(Compositing, DepthIsInterpolated) {
  // A plane tilted in z: z = 2 + x over raster x ∈ [0, 4]; the centre of pixel 1 is x = 1.5.
  auto g = rect_grid(0, 0, 4, 1, 0, {1, 1, 1});
  for (size_t v = 0; v < g.vertex_count(); ++v) g.p[3 * v + 2] = 2 + g.p[3 * v];
  const auto fb = render(exact_settings(4, 1), {g});
  for (int x = 0; x < 4; ++x) {
    EXPECT_NEAR(fb.pixel(x, 0)[depth], 2.5f + static_cast<float>(x), 1e-5f) << x;
  }
}

TEST(Compositing, ZthresholdGovernsDepth) {
  // A 0.6-opaque plane at z 5 over an opaque one at 6: depth 6 by default, 5 with threshold 0.5.
  const std::vector<reyes::ShadedGrid> grids = {plane(5, {1, 0, 0}, 0.6f), plane(6, {0, 0, 1})};
  auto s = exact_settings(1, 1);
  EXPECT_EQ(render(s, grids).pixel(0, 0)[depth], 6.0f);
  s.hider.zthreshold = {0.5f, 0.5f, 0.5f};
  EXPECT_EQ(render(s, grids).pixel(0, 0)[depth], 5.0f);
  // Without the back plane and the default threshold, no fragment defines depth.
  EXPECT_EQ(render(exact_settings(1, 1), {plane(5, {1, 0, 0}, 0.6f)}).pixel(0, 0)[depth], FLT_MAX);
}

TEST(Compositing, ClippingPlanesDiscardSamples) {
  auto s = exact_settings(1, 1);
  s.hider.near_clip = 5.5f;
  const auto fb = render(s, {plane(5, {1, 0, 0}), plane(6, {0, 0, 1})});
  EXPECT_EQ(fb.pixel(0, 0)[color + 0], 0.0f);
  EXPECT_EQ(fb.pixel(0, 0)[color + 2], 1.0f);
  s.hider.far_clip = 5.9f;
  EXPECT_EQ(render(s, {plane(5, {1, 0, 0}), plane(6, {0, 0, 1})}).pixel(0, 0)[opacity], 0.0f);
}

TEST(Compositing, AovsCompositeAndNearest) {
  auto s = exact_settings(1, 1);
  s.hider.aovs = {{"diffuse", 3, true}, {"id", 1, false}};
  auto front = plane(5, {1, 0, 0}, 0.5f);
  front.aovs = {{"diffuse", 3, std::vector<float>(front.vertex_count() * 3, 0.8f)},
                {"id", 1, std::vector<float>(front.vertex_count(), 7.0f)}};
  auto back = plane(6, {0, 0, 1});
  back.aovs = {{"diffuse", 3, std::vector<float>(back.vertex_count() * 3, 0.4f)},
               {"id", 1, std::vector<float>(back.vertex_count(), 3.0f)}};
  const auto fb = render(s, {back, front});
  const float* a = fb.pixel(0, 0) + reyes::sample_layout::aovs;
  // 0.5·0.8 + 0.5·0.4 = 0.6; "id" is the nearest fragment's.
  EXPECT_FLOAT_EQ(a[0], 0.6f);
  EXPECT_FLOAT_EQ(a[2], 0.6f);
  EXPECT_EQ(a[3], 7.0f);
}

TEST(Compositing, PerspectiveDepthIsExact) {
  // Camera-space plane Z = 4 + X over X, Y ∈ [−1, 1], projected with x = 8·X/Z + 8,
  // y = 8·Y/Z + 8. The ray through raster x has X/Z = k = (x − 8)/8, so Z = 4 / (1 − k).
  reyes::ShadedGrid g = reyes::ShadedGrid::sized(2, 2);
  const float corners[4][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};  // vertex order (i, j)
  for (int v = 0; v < 4; ++v) {
    const float X = corners[v][0];
    const float Y = corners[v][1];
    const float Z = 4 + X;
    g.p[3 * v] = 8 * X / Z + 8;
    g.p[3 * v + 1] = 8 * Y / Z + 8;
    g.p[3 * v + 2] = Z;
    for (int c = 0; c < 3; ++c) g.oi[3 * v + c] = 1;
  }
  auto s = exact_settings(16, 16);
  s.hider.perspective = true;
  const auto fb = render(s, {g});
  for (int x = 6; x <= 9; ++x) {
    const float k = (static_cast<float>(x) + 0.5f - 8) / 8;
    EXPECT_NEAR(fb.pixel(x, 8)[depth], 4 / (1 - k), 2e-5f) << x;
  }
}

TEST(Compositing, DepthFilters) {
  // Two samples per pixel (offsets 0.25 and 0.75): z 5 on the left half, 7 on the right.
  auto s = exact_settings(1, 1);
  s.hider.xsamples = 2;
  const std::vector<reyes::ShadedGrid> grids = {rect_grid(-1, -1, 0.5f, 2, 5, {1, 1, 1}),
                                                rect_grid(0.5f, -1, 2, 2, 7, {1, 1, 1})};
  EXPECT_EQ(render(s, grids).pixel(0, 0)[depth], 5.0f);
  s.depth_filter = reyes::DepthFilter::max;
  EXPECT_EQ(render(s, grids).pixel(0, 0)[depth], 7.0f);
  s.depth_filter = reyes::DepthFilter::average;
  EXPECT_EQ(render(s, grids).pixel(0, 0)[depth], 6.0f);
  // Average skips the empty sample; max sees it as FLT_MAX.
  EXPECT_EQ(render(s, {grids[1]}).pixel(0, 0)[depth], 7.0f);
  s.depth_filter = reyes::DepthFilter::max;
  EXPECT_EQ(render(s, {grids[1]}).pixel(0, 0)[depth], FLT_MAX);
  EXPECT_EQ(reyes::depth_filter_by_name("average"), reyes::DepthFilter::average);
  EXPECT_FALSE(reyes::depth_filter_by_name("midpoint").has_value());
}

}  // namespace

namespace tie_order {

// 6 × 4 pixels, 2 × 2 jittered samples: opaque rectangles level with each other (fast path and,
// with smooth shading, the general path), a transparent one level with them, one in front.
std::vector<reyes::ShadedGrid> level_grids() {
  std::vector<reyes::ShadedGrid> g;
  g.push_back(rect_grid(-1, -1, 4, 5, 7, {1, 0, 0}));
  g.push_back(rect_grid(1, -1, 7, 5, 7, {0, 1, 0}));
  g.push_back(rect_grid(0.5f, 0.5f, 5.5f, 3.5f, 7, {0, 0, 1}));
  g.back().interpolation = reyes::ShadingInterpolation::smooth;
  g.push_back(rect_grid(2, 0, 6, 4, 7, {1, 1, 0}, 0.5f));
  g.push_back(rect_grid(4, 1, 5, 2, 3, {0, 1, 1}));
  return g;
}

std::vector<float> resolve_in(const std::vector<size_t>& order, std::vector<float>* farthest) {
  reyes::HiderSettings hs;
  const reyes::SamplePattern pattern(2, 2, true, 11);
  reyes::BucketHider hider(hs, pattern, reyes::PixelRect{0, 0, 6, 4});
  const std::vector<reyes::ShadedGrid> grids = level_grids();
  // Sequences far apart and above 2^32, as the pipeline's (primitive << 32 | leaf) are.
  for (size_t k : order) hider.add(grids[k], (uint64_t{k} << 32) + 5);
  if (farthest) hider.farthest_opaque_depths(*farthest);
  hider.resolve();
  std::vector<float> out;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      for (int s = 0; s < 4; ++s) {
        const float* r = hider.resolved(x, y, s);
        out.insert(out.end(), r, r + 7);
      }
    }
  }
  return out;
}

}  // namespace tie_order

TEST(Compositing, EqualDepthsGoToTheLowerSequenceWhateverTheOrderOfAdding) {
  std::vector<size_t> order = {0, 1, 2, 3, 4};
  const std::vector<float> want = tie_order::resolve_in(order, nullptr);
  // Where the red and green rectangles overlap (pixel 2, 2) red's lower sequence wins.
  EXPECT_EQ(want[(2 * 6 + 2) * 4 * 7 + color + 1], 0.0f);
  EXPECT_GT(want[(2 * 6 + 2) * 4 * 7 + color + 0], 0.0f);
  int permutations = 0;
  while (std::next_permutation(order.begin(), order.end())) {
    ASSERT_EQ(tie_order::resolve_in(order, nullptr), want) << "permutation " << permutations;
    ++permutations;
  }
  EXPECT_EQ(permutations, 119);
}

TEST(Compositing, FarthestOpaqueDepthsPerPixel) {
  std::vector<float> farthest;
  tie_order::resolve_in({0, 1, 2, 3, 4}, &farthest);
  ASSERT_EQ(farthest.size(), 24u);
  // Every pixel is covered by an opaque rectangle at 7, and (4, 1) by the one at 3 in front.
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      // (Interpolated across each micropolygon: level to within rounding.)
      EXPECT_FLOAT_EQ(farthest[static_cast<size_t>(y * 6 + x)], x == 4 && y == 1 ? 3.0f : 7.0f)
          << x << "," << y;
    }
  }
  // Only the green rectangle: column 0 is uncovered, so it has no opaque depth.
  reyes::HiderSettings hs;
  const reyes::SamplePattern pattern(2, 2, true, 11);
  reyes::BucketHider hider(hs, pattern, reyes::PixelRect{0, 0, 6, 4});
  hider.farthest_opaque_depths(farthest);
  EXPECT_EQ(farthest, std::vector<float>(24, INFINITY));  // nothing added yet
  hider.add(tie_order::level_grids()[1], 0);
  hider.farthest_opaque_depths(farthest);
  EXPECT_EQ(farthest[0], INFINITY);
  EXPECT_EQ(farthest[6], INFINITY);
  EXPECT_FLOAT_EQ(farthest[2], 7.0f);
}
