// The stability suite: scenes in scenes/ that break naive renderers, each rendered through the
// whole pipeline (reyes::render_stream) with its displays redirected to a fresh directory, and
// checked against what the scene's comment predicts. Every float image must be free of NaN and
// Inf (empty depth is FLT_MAX, which is finite).
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "../unit/render_analytic/render_util.h"

namespace {

using render_test::all_finite;
using render_test::Rendered;

// The scene with every Display name put in the render's directory ("+name" keeps its "+").
Rendered render_scene(const std::string& name, bool expect_no_errors = true) {
  std::ifstream in(std::string(RIBKIT_STABILITY_DIR) + "/scenes/" + name + ".rib");
  std::stringstream text;
  text << in.rdbuf();
  std::string rib = text.str();
  EXPECT_FALSE(rib.empty()) << name;
  std::string out;
  const std::string key = "Display \"";
  size_t at = 0;
  for (size_t hit = rib.find(key); hit != std::string::npos; hit = rib.find(key, at)) {
    out.append(rib, at, hit + key.size() - at);
    at = hit + key.size();
    if (at < rib.size() && rib[at] == '+') {
      out += '+';
      ++at;
    }
    out += "%DIR%/";
  }
  out.append(rib, at, std::string::npos);
  Rendered r = render_test::render_rib("stability_" + name, out);
  if (expect_no_errors) {
    EXPECT_EQ(r.errors, 0u) << r.text();
  }
  return r;
}

image::Image read_finite(const Rendered& r, const std::string& file) {
  image::Image img = r.read(file);
  EXPECT_TRUE(all_finite(img)) << file << " has NaN or Inf";
  return img;
}

// Screen coordinates of pixel centres: ScreenWindow [-w, w]² on a square frame of `res`.
double sx_of(int x, int res, double w = 1) {
  return ((x + 0.5) / (res / 2.0) - 1) * w;
}
double sy_of(int y, int res, double w = 1) {
  return (1 - (y + 0.5) / (res / 2.0)) * w;
}

TEST(Stability, EyePlaneCrossingPlaneShowsOnlyItsVisiblePart) {
  const Rendered r = render_scene("eye_plane");
  ASSERT_EQ(r.frames.size(), 2u);  // no lost frame
  const image::Image img = read_finite(r, "eye_plane_1.exr");
  constexpr int res = 64;
  int covered = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      // fov 90: the ray (sx, sy, 1)·z meets y = -1 at z = -1/sy when sy < 0, inside the plane
      // (|x|, z <= 100) for every pixel of this frame once sy < -0.01.
      const double top = 1 - y / (res / 2.0), bottom = 1 - (y + 1) / (res / 2.0);
      if (top < -0.011) {
        ASSERT_EQ(img.at(x, y, 3), 1.0f) << x << "," << y;
        // Depth is one of the pixel's samples (the nearest): within the pixel, z = -1/sy runs
        // from -1/top (its top edge, farthest) to -1/bottom (nearest).
        EXPECT_GE(img.at(x, y, 4), -1 / bottom * (1 - 1e-4)) << x << "," << y;
        EXPECT_LE(img.at(x, y, 4), -1 / top * (1 + 1e-4)) << x << "," << y;
        ++covered;
      }
      // Above the horizon: the plane's part behind the eye must not appear.
      if (bottom > 0) {
        ASSERT_EQ(img.at(x, y, 3), 0.0f) << x << "," << y;
      }
    }
  EXPECT_GT(covered, 1800);
}

TEST(Stability, EyeInsideASphereSeesItEverywhereWithoutCracks) {
  const Rendered r = render_scene("eye_plane");
  ASSERT_EQ(r.frames.size(), 2u);
  const image::Image img = read_finite(r, "eye_plane_2.exr");
  constexpr int res = 64;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      ASSERT_EQ(img.at(x, y, 3), 1.0f) << "crack or hole at " << x << "," << y;
      // The nearest of the pixel's samples: depth 10 / |(sx, sy, 1)| is largest at the pixel
      // corner nearest the centre of the frame and smallest at the farthest one.
      auto z = [](double sx, double sy) { return 10 / std::sqrt(sx * sx + sy * sy + 1); };
      const double x0 = x / 32.0 - 1, x1 = (x + 1) / 32.0 - 1;
      const double y0 = 1 - y / 32.0, y1 = 1 - (y + 1) / 32.0;
      const double far_x = std::fabs(x0) > std::fabs(x1) ? x0 : x1;
      const double far_y = std::fabs(y0) > std::fabs(y1) ? y0 : y1;
      // Facets are chords: a little farther than the sphere, never nearer than the corner.
      EXPECT_GE(img.at(x, y, 4), z(far_x, far_y) * (1 - 1e-4)) << x << "," << y;
      EXPECT_LE(img.at(x, y, 4), 10.0f) << x << "," << y;
    }
}

TEST(Stability, FarSphereThroughATinyFovFillsThePredictedCircle) {
  const Rendered r = render_scene("far_sphere");
  const image::Image img = read_finite(r, "far_sphere.exr");
  constexpr int res = 64;
  // Silhouette half-angle asin(1e-5); on the screen (tan(fov/2) = 2e-5 ↔ 32 pixels) a circle of
  // tan(asin(1e-5)) / 2e-5 · 32 = 16.0000 pixels around the centre.
  const double radius = std::tan(std::asin(1e-5)) / 2e-5 * 32;
  int inside = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double d = std::hypot(x + 0.5 - 32, y + 0.5 - 32);
      if (d < radius - 1) {
        ASSERT_EQ(img.at(x, y, 3), 1.0f) << x << "," << y;
        // The near side of the sphere: z between 1e5 - 1 and 1e5.
        EXPECT_GE(img.at(x, y, 4), 99999.0f - 0.01f);
        EXPECT_LE(img.at(x, y, 4), 100000.0f);
        ++inside;
      }
      if (d > radius + 1) {
        ASSERT_EQ(img.at(x, y, 3), 0.0f) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 600);
}

TEST(Stability, SphereTranslatedTenMillionUnitsLooksTheSame) {
  const image::Image a = read_finite(render_scene("translated_origin"), "translated_origin.exr");
  const image::Image b = read_finite(render_scene("translated_far"), "translated_far.exr");
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  double coverage = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(a.at(x, y, c), b.at(x, y, c), 1e-3) << x << "," << y;
      coverage += a.at(x, y, 3);
    }
  EXPECT_GT(coverage, 500);  // the sphere is really there
}

TEST(Stability, PatchMeshHasNoCracks) {
  const Rendered r = render_scene("crack_patchmesh");
  const image::Image img = read_finite(r, "crack_patchmesh.exr");
  constexpr int res = 96;
  const double half = 0.25 / std::tan(15 * std::numbers::pi / 180);  // silhouette in screen units
  const double pixel = 2.0 / res;
  int inside = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double sx = sx_of(x, res), sy = sy_of(y, res);
      if (std::fabs(sx) < half - pixel && std::fabs(sy) < half - pixel) {
        ASSERT_EQ(img.at(x, y, 3), 1.0f) << "crack at " << x << "," << y;
        ++inside;
      }
      if (std::fabs(sx) > half + pixel || std::fabs(sy) > half + pixel) {
        ASSERT_EQ(img.at(x, y, 3), 0.0f) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 7000);
  EXPECT_GT(r.frames.at(0).grids, 8u);  // really several grids of different rates
}

TEST(Stability, DegeneratePatchCornersShadeSmoothly) {
  const Rendered r = render_scene("degenerate_dome");
  const image::Image img = read_finite(r, "degenerate_dome.exr");
  // The apex projects to the frame's centre, the corner shared by pixels (31..32, 31..32). Its
  // normal is the axis, so N.L = 1 there: Kd = 0.8. Within two pixels (0.0625 units) of it the
  // dome is nearly flat (its top rows lie at the apex height): N.L >= 0.99.
  for (int y = 30; y <= 33; ++y)
    for (int x = 30; x <= 33; ++x) {
      EXPECT_EQ(img.at(x, y, 3), 1.0f);
      EXPECT_NEAR(img.at(x, y, 0), 0.8, 0.008) << x << "," << y;
    }
  // Smooth: the four pixels around the apex agree (symmetry), and no pixel of the dome differs
  // from the mean of its four neighbours by more than the shading's own slope allows.
  const float c = img.at(31, 31, 0);
  EXPECT_NEAR(img.at(32, 31, 0), c, 2e-3);
  EXPECT_NEAR(img.at(31, 32, 0), c, 2e-3);
  EXPECT_NEAR(img.at(32, 32, 0), c, 2e-3);
  for (int y = 8; y < 56; ++y)
    for (int x = 8; x < 56; ++x) {
      if (std::hypot(x + 0.5 - 32, y + 0.5 - 32) > 20) continue;
      const float mean = 0.25f * (img.at(x - 1, y, 0) + img.at(x + 1, y, 0) + img.at(x, y - 1, 0) +
                                  img.at(x, y + 1, 0));
      EXPECT_NEAR(img.at(x, y, 0), mean, 0.02) << "shading spike at " << x << "," << y;
    }
}

TEST(Stability, TinyAndHugeShadingRates) {
  const Rendered r = render_scene("shading_rates");
  ASSERT_EQ(r.frames.size(), 2u);
  const image::Image tiny = read_finite(r, "rate_tiny.exr");
  const image::Image huge = read_finite(r, "rate_huge.exr");
  constexpr int res = 16;
  const double radius = 0.75, pixel = 2.0 / res;
  int covered = 0, huge_covered = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double rho = std::hypot(sx_of(x, res), sy_of(y, res));
      if (rho < radius - pixel) {
        ASSERT_EQ(tiny.at(x, y, 3), 1.0f) << x << "," << y;
        ++covered;
      }
      if (rho > radius + pixel) {
        ASSERT_EQ(tiny.at(x, y, 3), 0.0f) << x << "," << y;
        // A coarse dicing is a polyhedron inscribed in the sphere: never outside it.
        ASSERT_EQ(huge.at(x, y, 3), 0.0f) << x << "," << y;
      }
      if (rho < 0.3) huge_covered += huge.at(x, y, 3) == 1.0f ? 1 : 0;
    }
  EXPECT_GT(covered, 70);  // π·(0.625/0.125)² ≈ 78 pixel centres lie within radius - 1 px
  EXPECT_GT(r.frames[0].micropolygons, 100000u);  // the tiny rate was honoured
  // Even one micropolygon per piece must not lose the sphere: its middle stays covered.
  EXPECT_GT(huge_covered, 8) << "the sphere vanished at ShadingRate 10000";
}

TEST(Stability, ZeroAreaPolygonsAndScaleZero) {
  const Rendered r = render_scene("degenerate_input");
  const image::Image img = read_finite(r, "degenerate_input.exr");
  constexpr int res = 32;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double sx = sx_of(x, res), sy = sy_of(y, res);
      const double pixel = 2.0 / res;
      if (sx < -pixel) {
        ASSERT_EQ(img.at(x, y, 3), 1.0f) << x << "," << y;  // the good quad
      }
      const bool near_sphere = std::hypot(sx - 0.5, sy - 0.5) < 0.3 + pixel;
      if (sx > pixel && !near_sphere) {
        ASSERT_EQ(img.at(x, y, 3), 0.0f) << x << "," << y;
      }
      if (std::hypot(sx - 0.5, sy - 0.5) < 0.3 - pixel) {
        ASSERT_EQ(img.at(x, y, 3), 1.0f);
      }
    }
}

TEST(Stability, TorusWithTinyMinorRadius) {
  const Rendered r = render_scene("thin_torus");
  const image::Image img = read_finite(r, "thin_torus.exr");
  constexpr int res = 96;
  const double w = 0.0012, pixel = 2 * w / res;
  int inside = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double sx = sx_of(x, res, w), sy = sy_of(y, res, w);
      const double rho = std::hypot(sx, sy);
      double angle = std::atan2(sy, sx) * 180 / std::numbers::pi;
      if (angle < 0) angle += 360;
      const double slack = pixel / rho * 180 / std::numbers::pi;  // a pixel, in degrees
      const bool in_sweep = angle > slack && angle < 270 - slack;
      const bool out_sweep = angle > 270 + slack && angle < 360 - slack;
      if (rho > 0.9e-3 + pixel && rho < 1.1e-3 - pixel && in_sweep) {
        ASSERT_EQ(img.at(x, y, 3), 1.0f) << x << "," << y;
        // Depth: the near side of the tube, 5 - sqrt(r² - (rho - R)²), up to the chords' sag.
        // Micropolygon edges are up to 2 pixels (ShadingRate 1, uniform in the parameters),
        // h = 2·pixel; a facet sits (h² + (h/|N.z|)²)/(8r) inside along the normal, 1/|N.z|
        // more along z (as in tests/unit/render_analytic/depth_test.cpp).
        const double d = rho - 1e-3, nz = std::sqrt(std::max(0.0, 1 - d * d / 1e-8));
        if (nz >= 0.5) {
          const double h = 2 * pixel;
          const double tol = (h * h + h * h / (nz * nz)) / (8 * 1e-4) / nz + 1e-6;
          EXPECT_NEAR(img.at(x, y, 4), 5 - std::sqrt(1e-8 - d * d), tol) << x << "," << y;
        }
        ++inside;
      }
      if (rho < 0.9e-3 - pixel || rho > 1.1e-3 + pixel || out_sweep) {
        ASSERT_EQ(img.at(x, y, 3), 0.0f) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 1000);
}

TEST(Stability, EdgeOnDiskCoversOnlyItsLine) {
  const Rendered r = render_scene("edge_on_disk");
  const image::Image img = read_finite(r, "edge_on_disk.exr");
  constexpr int res = 64;
  const double t = std::tan(30 * std::numbers::pi / 180);  // fov 60: screen 1 = tan 30°
  double sliver = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double sy = sy_of(y, res) * t;  // y/z of the pixel centre
      // The edge-on disk lies on y/z = 0, the tilted one around y/z = -1/z for z in 4..6.
      const bool near_edge_on = std::fabs(sy) < 1.5 * t * 2 / res;
      const bool near_tilted = sy < -1.0 / 6.2 + 0 && sy > -1.0 / 3.8;
      if (!near_edge_on && !near_tilted) {
        ASSERT_EQ(img.at(x, y, 3), 0.0f) << x << "," << y;
      }
      if (near_tilted) sliver += img.at(x, y, 3);
    }
  EXPECT_GT(sliver, 10);  // the tilted disk is there
}

}  // namespace
