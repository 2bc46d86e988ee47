// A constant-shaded square through the whole renderer: every pixel equals the colour times the
// filter-weighted fraction of its sub-pixel samples that fall inside the square, computed here
// from the sample positions (sub-cell centres without jitter) and the filter's definition.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "render_util.h"

namespace {

using render_test::preamble;
using render_test::render_rib;

constexpr int kRes = 32;
constexpr int kSamples = 4;
// The square's raster edges: chosen between sub-cell centres (multiples of 1/8 plus 1/16 and
// more away), so the rounding of the projection cannot move a sample across an edge.
constexpr double kX0 = 8.3, kX1 = 23.6, kY0 = 8.55, kY1 = 24.7;

// Raster → screen for Format 32 32 and ScreenWindow -1 1 -1 1 (raster y runs down).
double screen_x(double rx) {
  return rx / (kRes / 2.0) - 1;
}
double screen_y(double ry) {
  return 1 - ry / (kRes / 2.0);
}

bool inside(double rx, double ry) {
  return rx > kX0 && rx < kX1 && ry > kY0 && ry < kY1;
}

// Σ w·inside / Σ w over the samples of the pixels within the filter's reach.
double filtered_coverage(int px, int py, double half_width,
                         const std::function<double(double, double)>& weight) {
  double sum = 0, wsum = 0;
  const int reach = static_cast<int>(std::ceil(half_width));
  for (int y = py - reach; y <= py + reach; ++y)
    for (int x = px - reach; x <= px + reach; ++x)
      for (int j = 0; j < kSamples; ++j)
        for (int i = 0; i < kSamples; ++i) {
          const double sx = x + (i + 0.5) / kSamples, sy = y + (j + 0.5) / kSamples;
          const double dx = sx - (px + 0.5), dy = sy - (py + 0.5);
          if (std::fabs(dx) > half_width || std::fabs(dy) > half_width) continue;
          const double w = weight(dx, dy);
          wsum += w;
          if (inside(sx, sy)) sum += w;
        }
  return sum / wsum;
}

std::string square_rib(const std::string& projection, double z, const std::string& filter) {
  std::string rib = preamble(kRes, kRes, kSamples, "Display \"%DIR%/sq.exr\" \"file\" \"rgba\"");
  rib += filter + "\n";
  rib += projection + "\n";
  rib += "WorldBegin\nColor [0.2 0.4 0.6]\nSurface \"constant\"\n";
  // Perspective with fov 90 maps camera (x, y, z) to screen (x/z, y/z): scale by z.
  const double s = projection.find("perspective") != std::string::npos ? z : 1;
  const double x0 = screen_x(kX0) * s, x1 = screen_x(kX1) * s;
  const double y0 = screen_y(kY0) * s, y1 = screen_y(kY1) * s;
  std::ostringstream poly;
  poly.precision(9);
  poly << "Polygon \"P\" [" << x0 << " " << y0 << " " << z << "  " << x1 << " " << y0 << " " << z
       << "  " << x1 << " " << y1 << " " << z << "  " << x0 << " " << y1 << " " << z << "]\n";
  rib += poly.str();
  rib += "WorldEnd\n";
  return rib;
}

void expect_square(const image::Image& img, double half_width,
                   const std::function<double(double, double)>& weight, double tol, bool exact) {
  ASSERT_EQ(img.width, kRes);
  ASSERT_EQ(img.channels, 4);
  const float color[3] = {0.2f, 0.4f, 0.6f};
  int partial = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      const double cov = filtered_coverage(x, y, half_width, weight);
      if (cov > 0 && cov < 1) ++partial;
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(img.at(x, y, c), color[c] * cov, tol) << "pixel " << x << "," << y;
      ASSERT_NEAR(img.at(x, y, 3), cov, tol) << "pixel " << x << "," << y;
      // Exactness where the answer is a clean 0 (beyond the filter's reach) and, with box
      // weights, within 4 ulps of the colour where every sample holds it (the filter sums
      // 16 floats in float, so 16 × 0.2f / 16 is not always 0.2f bit for bit).
      if (cov == 0) {
        ASSERT_EQ(img.at(x, y, 3), 0.0f) << x << "," << y;
      }
      if (cov == 1 && exact) {
        ASSERT_FLOAT_EQ(img.at(x, y, 0), color[0]) << x << "," << y;
        ASSERT_EQ(img.at(x, y, 3), 1.0f) << x << "," << y;
      }
    }
  EXPECT_GT(partial, 50);  // the edges were really exercised
}

TEST(AnalyticCoverage, OrthographicBoxFilterIsExactSampleCoverage) {
  auto r = render_rib("square_ortho", square_rib("Projection \"orthographic\"", 5, ""));
  ASSERT_EQ(r.errors, 0u) << r.text();
  const image::Image img = r.read("sq.exr");
  // Box 1 1: the pixel's own 16 samples with weight 1. Edge pixels are k/16 exactly; the
  // corner pixel (8, 8) is 3/4 · 2/4.
  EXPECT_FLOAT_EQ(img.at(8, 15, 3), 0.75f);
  EXPECT_FLOAT_EQ(img.at(23, 15, 3), 0.5f);
  EXPECT_FLOAT_EQ(img.at(15, 8, 3), 0.5f);
  EXPECT_FLOAT_EQ(img.at(15, 24, 3), 0.75f);
  EXPECT_FLOAT_EQ(img.at(8, 8, 3), 0.375f);
  expect_square(
      img, 0.5, [](double, double) { return 1.0; }, 1e-6, true);
}

TEST(AnalyticCoverage, PerspectiveBoxFilterIsExactSampleCoverage) {
  auto r = render_rib("square_persp", square_rib("Projection \"perspective\" \"fov\" [90]", 7, ""));
  ASSERT_EQ(r.errors, 0u) << r.text();
  expect_square(
      r.read("sq.exr"), 0.5, [](double, double) { return 1.0; }, 1e-6, true);
}

TEST(AnalyticCoverage, TriangleFilterWeightsNeighbourSamples) {
  // Triangle 2 2: weight (1 - |dx|)(1 - |dy|) over samples within one pixel of the centre,
  // normalized by the total weight; pixels farther than 1 from the square are exactly 0.
  auto r = render_rib("square_tri",
                      square_rib("Projection \"orthographic\"", 5, "PixelFilter \"triangle\" 2 2"));
  ASSERT_EQ(r.errors, 0u) << r.text();
  expect_square(
      r.read("sq.exr"), 1.0,
      [](double dx, double dy) { return (1 - std::fabs(dx)) * (1 - std::fabs(dy)); }, 2e-6, false);
}

}  // namespace
