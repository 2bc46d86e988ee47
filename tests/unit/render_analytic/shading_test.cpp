// Shading and compositing against closed forms: a matte sphere under one distant light
// (Kd·I·max(0, N·L) from the analytic normal at each pixel centre) and a half-transparent plane
// over an opaque one (c_front·α + c_back·(1 − α), alpha exact).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render_util.h"

namespace {

using render_test::preamble;
using render_test::render_rib;

constexpr int kRes = 64;
constexpr double kRadius = 0.8, kKd = 0.8, kIntensity = 1.5;

std::string matte_sphere_rib(const std::string& interpolation, double rate) {
  std::string rib = preamble(kRes, kRes, 1, "Display \"%DIR%/matte.exr\" \"file\" \"rgba\"");
  rib += "Projection \"orthographic\"\n";
  rib += "WorldBegin\n";
  rib += "LightSource \"distantlight\" 1 \"from\" [0 0 0] \"to\" [1 -1 2] \"intensity\" [1.5]\n";
  rib += "Surface \"matte\" \"Kd\" [0.8]\n";
  rib += "ShadingInterpolation \"" + interpolation + "\"\n";
  rib += "ShadingRate ";
  rib += std::to_string(rate);
  rib += "\n";
  rib += "Translate 0 0 5\nSphere 0.8 -0.8 0.8 360\nWorldEnd\n";
  return rib;
}

struct SphereCheck {
  int checked = 0;
  double worst = 0;
};

// Pixels whose centre sees the sphere with |N.z| >= min_nz (so the whole pixel footprint is well
// inside the silhouette) and away from the terminator, where max(0, ·) has a kink.
SphereCheck check_matte_sphere(const image::Image& img, double min_nz, double tol) {
  // L points from the surface to the light: against the light's direction `to - from`.
  const double lx = -1, ly = 1, lz = -2, ll = std::sqrt(lx * lx + ly * ly + lz * lz);
  SphereCheck out;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      const double sx = (x + 0.5) / (kRes / 2.0) - 1, sy = 1 - (y + 0.5) / (kRes / 2.0);
      const double rho2 = sx * sx + sy * sy;
      if (rho2 >= kRadius * kRadius) {
        // Beyond the silhouette by more than a pixel's half diagonal: nothing at all.
        if (std::sqrt(rho2) > kRadius + 1.5 / (kRes / 2.0)) {
          EXPECT_EQ(img.at(x, y, 3), 0.0f) << x << "," << y;
        }
        continue;
      }
      const double nz = -std::sqrt(kRadius * kRadius - rho2) / kRadius;  // faces the eye
      if (-nz < min_nz) continue;
      const double ndotl = (sx / kRadius * lx + sy / kRadius * ly + nz * lz) / ll;
      if (std::fabs(ndotl) < 0.05) continue;
      const double expect = kKd * kIntensity * std::max(0.0, ndotl);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(x, y, c), expect, tol) << x << "," << y;
      EXPECT_EQ(img.at(x, y, 3), 1.0f) << x << "," << y;
      out.worst = std::max(out.worst, std::fabs(img.at(x, y, 0) - expect));
      ++out.checked;
    }
  return out;
}

TEST(AnalyticShading, MatteSphereSmoothMatchesLambert) {
  // ShadingRate 0.25: micropolygons about h = 0.5 pixel = 1/64 screen unit on a side. Shading
  // happens at their vertices and is interpolated bilinearly, so the error is about
  // h²/8 · |∂²(N·L)| ≈ (1/64)²/8 / (r² |N.z|³) · Kd·I ≈ 1.4e-3 at |N.z| = 0.5 (plus the flat
  // facets' position error, smaller). Tolerance 2e-3.
  auto r = render_rib("matte_smooth", matte_sphere_rib("smooth", 0.25));
  ASSERT_EQ(r.errors, 0u) << r.text();
  const SphereCheck c = check_matte_sphere(r.read("matte.exr"), 0.5, 2e-3);
  EXPECT_GT(c.checked, 1500);
  RecordProperty("worst_error", std::to_string(c.worst));
}

TEST(AnalyticShading, MatteSphereConstantShadingWithinOneMicropolygon) {
  // Constant (flat) shading takes one vertex's colour for the whole micropolygon: the error is
  // first order, |∇(N·L)| · h·√2 ≤ Kd·I · (1/(r |N.z|)) · √2/64 ≈ 0.066 at |N.z| = 0.5, halved
  // with ShadingRate 0.0625 (h = 1/128): tolerance 0.035.
  auto r = render_rib("matte_constant", matte_sphere_rib("constant", 0.0625));
  ASSERT_EQ(r.errors, 0u) << r.text();
  const SphereCheck c = check_matte_sphere(r.read("matte.exr"), 0.5, 0.035);
  EXPECT_GT(c.checked, 1500);
}

std::string planes_rib(bool back_first, bool with_back) {
  std::string rib = preamble(4, 4, 2, "Display \"%DIR%/stack.exr\" \"file\" \"rgba\"");
  rib += "Projection \"orthographic\"\nWorldBegin\nSurface \"constant\"\n";
  const std::string front =
      "AttributeBegin\nColor [1 0.5 0.25]\nOpacity [0.5 0.5 0.5]\n"
      "Polygon \"P\" [-2 -2 5  -2 2 5  2 2 5  2 -2 5]\nAttributeEnd\n";
  const std::string back =
      "AttributeBegin\nColor [0.2 0.4 0.8]\n"
      "Polygon \"P\" [-2 -2 6  -2 2 6  2 2 6  2 -2 6]\nAttributeEnd\n";
  if (with_back && back_first) rib += back;
  rib += front;
  if (with_back && !back_first) rib += back;
  rib += "WorldEnd\n";
  return rib;
}

TEST(AnalyticCompositing, HalfOpaquePlaneOverOpaquePlane) {
  const float cf[3] = {1, 0.5f, 0.25f}, cb[3] = {0.2f, 0.4f, 0.8f};
  for (bool back_first : {false, true}) {
    auto r = render_rib("stack", planes_rib(back_first, true));
    ASSERT_EQ(r.errors, 0u) << r.text();
    const image::Image img = r.read("stack.exr");
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        for (int c = 0; c < 3; ++c)
          EXPECT_FLOAT_EQ(img.at(x, y, c), 0.5f * cf[c] + 0.5f * cb[c]) << x << "," << y;
        EXPECT_EQ(img.at(x, y, 3), 1.0f);
      }
  }
}

TEST(AnalyticCompositing, HalfOpaquePlaneAlone) {
  auto r = render_rib("stack_front", planes_rib(false, false));
  ASSERT_EQ(r.errors, 0u) << r.text();
  const image::Image img = r.read("stack.exr");
  const float cf[3] = {1, 0.5f, 0.25f};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(img.at(x, y, c), 0.5f * cf[c]);
      EXPECT_EQ(img.at(x, y, 3), 0.5f);
    }
}

}  // namespace
