// Depth output against the camera-space z of the analytic surface at each pixel centre: a tilted
// plane in perspective (the "rgbz" EXR, the "z" display and the raw "zfile") and an orthographic
// sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "render_util.h"

namespace {

using render_test::preamble;
using render_test::render_rib;

// The raw zfile, parsed here byte by byte (shading.md 4.5): magic, width, height, two matrices,
// then the depths, little-endian.
struct ZFile {
  uint32_t magic = 0;
  int width = 0, height = 0;
  std::vector<float> z;
};

ZFile read_raw_zfile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  ZFile f;
  if (b.size() < 8 + 128) return f;
  f.magic = uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
  f.width = b[4] | b[5] << 8;
  f.height = b[6] | b[7] << 8;
  const size_t n = static_cast<size_t>(f.width) * static_cast<size_t>(f.height);
  if (b.size() != 8 + 128 + 4 * n) return f;
  f.z.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char* p = b.data() + 136 + 4 * i;
    const uint32_t bits =
        uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
    std::memcpy(&f.z[i], &bits, 4);
  }
  return f;
}

constexpr int kRes = 16;
// The plane z = 5 + a·x + b·y (camera space).
constexpr double kA = 0.2, kB = 0.1;

double plane_z(double x, double y) {
  return 5 + kA * x + kB * y;
}

TEST(AnalyticDepth, TiltedPlaneInPerspective) {
  std::string rib = preamble(kRes, kRes, 1, "Display \"%DIR%/c.exr\" \"file\" \"rgbz\"");
  rib += "Display \"+%DIR%/z.exr\" \"file\" \"z\"\n";
  rib += "Display \"+%DIR%/d.zfile\" \"zfile\" \"z\"\n";
  rib += "Projection \"perspective\" \"fov\" [90]\nWorldBegin\nSurface \"constant\"\n";
  rib += "Polygon \"P\" [";
  for (auto [x, y] : {std::pair{-12, -12}, {-12, 12}, {12, 12}, {12, -12}})
    rib += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(plane_z(x, y)) + " ";
  rib += "]\nWorldEnd\n";
  auto r = render_rib("zplane", rib);
  ASSERT_EQ(r.errors, 0u) << r.text();
  const image::Image rgbz = r.read("c.exr"), z = r.read("z.exr");
  const ZFile zf = read_raw_zfile(r.path("d.zfile"));
  ASSERT_EQ(rgbz.channels, 4);
  ASSERT_EQ(rgbz.channel_name(3), "Z");
  ASSERT_EQ(z.channels, 1);
  ASSERT_EQ(zf.magic, 0x2f0867abu);
  ASSERT_EQ(zf.width, kRes);
  ASSERT_EQ(zf.z.size(), size_t(kRes * kRes));
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      // fov 90: the ray through screen (sx, sy) is (sx·z, sy·z, z); on the plane
      // z = 5 / (1 − a·sx − b·sy).
      const double sx = (x + 0.5) / (kRes / 2.0) - 1, sy = 1 - (y + 0.5) / (kRes / 2.0);
      const double expect = 5 / (1 - kA * sx - kB * sy);
      const double tol = 2e-6 * expect;
      EXPECT_NEAR(rgbz.at(x, y, 3), expect, tol) << x << "," << y;
      EXPECT_NEAR(z.at(x, y, 0), expect, tol) << x << "," << y;
      EXPECT_NEAR(zf.z[static_cast<size_t>(y * kRes + x)], expect, tol) << x << "," << y;
    }
}

void sphere_depth(const std::string& rate_text, double rate) {
  constexpr int res = 64;
  constexpr double radius = 0.8;
  std::string rib = preamble(res, res, 1, "Display \"%DIR%/z.exr\" \"file\" \"z\"");
  rib += "Projection \"orthographic\"\nShadingRate ";
  rib += rate_text;
  rib += "\nWorldBegin\nSurface \"constant\"\n";
  rib += "Translate 0 0 5\nSphere 0.8 -0.8 0.8 360\nWorldEnd\n";
  auto r = render_rib("zsphere", rib);
  ASSERT_EQ(r.errors, 0u) << r.text();
  const image::Image z = r.read("z.exr");
  int checked = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double sx = (x + 0.5) / (res / 2.0) - 1, sy = 1 - (y + 0.5) / (res / 2.0);
      const double rho2 = sx * sx + sy * sy;
      if (std::sqrt(rho2) > radius + 1.5 / (res / 2.0)) {
        EXPECT_EQ(z.at(x, y, 0), FLT_MAX) << x << "," << y;  // empty: FLT_MAX (REC)
        continue;
      }
      if (rho2 >= radius * radius) continue;
      const double nz = std::sqrt(radius * radius - rho2) / radius;
      if (nz < 0.5) continue;
      // The diced facets are chords of the sphere. Dicing is uniform in the parameters with
      // rates from the average raster length of the piece, so a micropolygon edge is up to
      // about 2·√rate pixels on screen (measured: 0.92 px at rate 0.25, where the meridians
      // foreshorten) = h camera units across the screen, and 1/|N.z| times that along the
      // direction that tilts away from the eye. A chord of length c sits c²/(8r) inside the
      // sphere along the normal, so the facet lies at most (h² + (h/|N.z|)²)/(8r) inside, which
      // is 1/|N.z| more along z.
      const double h = 2 * std::sqrt(rate) / (res / 2.0);
      const double tol = (h * h + h * h / (nz * nz)) / (8 * radius) / nz;
      const double expect = 5 - std::sqrt(radius * radius - rho2);
      const double err = z.at(x, y, 0) - expect;
      EXPECT_NEAR(z.at(x, y, 0), expect, tol) << x << "," << y;
      EXPECT_GE(err, -1e-5);  // chords lie inside the sphere, never in front of it
      ++checked;
    }
  EXPECT_GT(checked, 1500);
}

TEST(AnalyticDepth, SphereInOrthographic) {
  sphere_depth("1", 1);
  sphere_depth("0.25", 0.25);
  sphere_depth("0.0625", 0.0625);
}

}  // namespace
