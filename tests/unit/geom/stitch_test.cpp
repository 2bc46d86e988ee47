// Crack-free dicing: pieces of one surface diced at power-of-two rates, T-junctions stitched
// (geom/stitch.h), PatchMesh patches refined as one group; degenerate normals and minimum rates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "geom/group.h"
#include "geom/stitch.h"
#include "geom_test_util.h"

namespace {

using geomtest::build;
using Imath::V3f;

geom::DiceContext camera(float fov_degrees, int w, int h) {
  geom::DiceContext ctx;
  const float t = std::tan(0.5f * fov_degrees * 3.14159265f / 180);
  const float hw = 0.5f * float(w), hh = 0.5f * float(h);
  ctx.camera_to_raster = Imath::M44f(hw / t, 0, 0, 0, 0, -hw / t, 0, 0, hw, hh, 1, 1, 0, 0, 0, 0);
  ctx.perspective = true;
  ctx.near = 0.1f;
  ctx.raster_window = Imath::Box2f(Imath::V2f(0, 0), Imath::V2f(float(w), float(h)));
  return ctx;
}

struct Diced {
  std::vector<geom::Grid> grids;
  std::vector<geom::SurfacePrimitive::Lattice> lattice;
  std::vector<geom::Decision> decisions;
};

Diced refine_all(const geom::Primitive& p, const geom::DiceContext& ctx) {
  Diced out;
  geom::refine(p, ctx, [&](geom::Grid&& g, const geom::Primitive& piece, const geom::Decision& d) {
    out.grids.push_back(std::move(g));
    out.lattice.push_back(dynamic_cast<const geom::SurfacePrimitive&>(piece).lattice());
    out.decisions.push_back(d);
  });
  return out;
}

double distance_to_segment(const V3f& p, const V3f& a, const V3f& b) {
  const Imath::V3d pd(p), ad(a), bd(b), ab = bd - ad;
  const double len2 = ab.length2();
  const double t = len2 > 0 ? std::clamp((pd - ad).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (pd - (ad + ab * t)).length();
}

// The boundary of grid g as a closed list of vertex indices (bottom, right, top, left).
std::vector<size_t> boundary(const geom::Grid& g) {
  std::vector<size_t> b;
  for (int i = 0; i < g.usize - 1; ++i) b.push_back(g.index(i, 0));
  for (int j = 0; j < g.vsize - 1; ++j) b.push_back(g.index(g.usize - 1, j));
  for (int i = g.usize - 1; i > 0; --i) b.push_back(g.index(i, g.vsize - 1));
  for (int j = g.vsize - 1; j > 0; --j) b.push_back(g.index(0, j));
  return b;
}

// Watertight: every boundary vertex of every grid lies on the boundary polyline of another grid
// (to `tol`), except vertices on the surface's own open boundary (`open(k, vertex)`).
template <class Open>
size_t count_crack_vertices(const Diced& d, double tol, Open open) {
  std::vector<Imath::Box3f> boxes;
  for (const auto& g : d.grids) {
    Imath::Box3f b;
    for (const V3f& p : g.P) b.extendBy(p);
    b.min -= V3f(float(tol));
    b.max += V3f(float(tol));
    boxes.push_back(b);
  }
  size_t cracks = 0;
  for (size_t k = 0; k < d.grids.size(); ++k) {
    const geom::Grid& g = d.grids[k];
    for (size_t v : boundary(g)) {
      if (open(k, v)) continue;
      const V3f p = g.P[v];
      bool on_neighbour = false;
      for (size_t n = 0; n < d.grids.size() && !on_neighbour; ++n) {
        if (n == k || !boxes[n].intersects(p)) continue;
        const geom::Grid& h = d.grids[n];
        const std::vector<size_t> hb = boundary(h);
        for (size_t e = 0; e < hb.size() && !on_neighbour; ++e)
          on_neighbour = distance_to_segment(p, h.P[hb[e]], h.P[hb[(e + 1) % hb.size()]]) <= tol;
      }
      if (!on_neighbour) ++cracks;
    }
  }
  return cracks;
}

bool power_of_two(int n) {
  return n >= 1 && (n & (n - 1)) == 0;
}

TEST(Stitch, SphereGridsAreWatertight) {
  // A sphere close to the eye, wholly in view: pieces nearer the camera are diced finer, so
  // neighbours differ in rate. Closed surface: every boundary vertex has a neighbour, across
  // the u seam too (the poles are points shared by all their grids).
  geom::DiceContext ctx = camera(60, 160, 120);
  ctx.grid_size = 64;
  geom::PrimitiveAttributes attrs;
  attrs.object_to_camera.setTranslation(V3f(0.3f, 0.2f, 3.0f));
  auto prims = build("Sphere 1 -1 1 360", attrs);
  const Diced d = refine_all(*prims[0], ctx);
  ASSERT_GT(d.grids.size(), 20u);
  int differ = 0;
  for (const auto& dec : d.decisions) {
    EXPECT_TRUE(power_of_two(dec.nu) && power_of_two(dec.nv)) << dec.nu << "x" << dec.nv;
    differ += dec.nu != d.decisions[0].nu || dec.nv != d.decisions[0].nv;
  }
  EXPECT_GT(differ, 0);  // really different rates
  EXPECT_EQ(count_crack_vertices(d, 1e-5, [](size_t, size_t) { return false; }), 0u);
}

TEST(Stitch, PatchMeshGroupIsWatertightAcrossPatches) {
  // A 2 × 2 bicubic mesh with uneven bumps (as tests/stability/scenes/crack_patchmesh.rib).
  std::string pts;
  const float xs[7] = {-1, -0.8f, -0.45f, 0.05f, 0.4f, 0.85f, 1};
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i) {
      const bool edge = i == 0 || i == 6 || j == 0 || j == 6;
      const float z = 4 + (edge ? 0 : float((i * 7 + j * 3) % 5) * 0.5f);
      pts += std::to_string(xs[i]) + " " + std::to_string(xs[j]) + " " + std::to_string(z) + " ";
    }
  auto prims =
      build("PatchMesh \"bicubic\" 7 \"nonperiodic\" 7 \"nonperiodic\" \"P\" [" + pts + "]");
  ASSERT_EQ(prims.size(), 4u);
  geom::group_surfaces(prims);
  ASSERT_EQ(prims.size(), 1u);
  EXPECT_TRUE(prims[0]->always_split());
  geom::DiceContext ctx = camera(30, 96, 96);
  ctx.grid_size = 64;
  const Diced d = refine_all(*prims[0], ctx);
  ASSERT_GT(d.grids.size(), 8u);
  // The mesh's outer boundary is open: lattice lines 0 and 2 cells.
  const int64_t cell = geom::SurfacePrimitive::kLatticeCell;
  auto open = [&](size_t k, size_t v) {
    const geom::Grid& g = d.grids[k];
    const auto& l = d.lattice[k];
    const int i = int(v % size_t(g.usize)), j = int(v / size_t(g.usize));
    return (i == 0 && l.u0 == 0) || (i == g.usize - 1 && l.u1 == 2 * cell) ||
           (j == 0 && l.v0 == 0) || (j == g.vsize - 1 && l.v1 == 2 * cell);
  };
  EXPECT_EQ(count_crack_vertices(d, 1e-5, open), 0u);
}

TEST(Stitch, ClosureOfQuadrics) {
  bool cu = false, cv = false;
  auto sphere = build("Sphere 1 -1 1 360");
  geom::Stitcher::closure(geomtest::surface(sphere[0]), &cu, &cv);
  EXPECT_TRUE(cu);
  EXPECT_FALSE(cv);  // pole to pole
  auto torus = build("Torus 1 0.25 0 360 270");
  geom::Stitcher::closure(geomtest::surface(torus[0]), &cu, &cv);
  EXPECT_FALSE(cu);  // a 270° sweep
  EXPECT_TRUE(cv);   // the full tube
}

TEST(Stitch, HugeShadingRateKeepsASolidSphere) {
  // ShadingRate 1e4 asks for one micropolygon; a full sphere needs one per quarter turn around
  // and per half meridian to have any area (an octahedron).
  geom::DiceContext ctx = camera(60, 64, 64);
  ctx.shading_rate = 1e4f;
  geom::PrimitiveAttributes attrs;
  attrs.object_to_camera.setTranslation(V3f(0, 0, 5));
  auto prims = build("Sphere 1 -1 1 360", attrs);
  const geom::Decision d = geom::decide(*prims[0], ctx);
  EXPECT_EQ(d.action, geom::Action::dice);
  EXPECT_GE(d.nu, 4);
  EXPECT_GE(d.nv, 2);
}

TEST(Stitch, CollapsedPatchRowHasTheLimitNormal) {
  // A bicubic patch whose last row collapses to the apex (0, 0, 5.4) and whose third row lies
  // at the apex height: the tangent plane at the apex is z = 5.4, the normal ±z, at every
  // vertex of the collapsed row — also after splits, where de Casteljau leaves the row's
  // points a few ulps apart.
  const char* patch =
      "Patch \"bicubic\" \"P\" [0.8 0 6  0.8 0.4418 6  0.4418 0.8 6  0 0.8 6  "
      "0.8 0 5.65  0.8 0.4418 5.65  0.4418 0.8 5.65  0 0.8 5.65  "
      "0.45 0 5.4  0.45 0.2485 5.4  0.2485 0.45 5.4  0 0.45 5.4  "
      "0 0 5.4  0 0 5.4  0 0 5.4  0 0 5.4]";
  auto prims = build(patch);
  geom::DiceContext ctx;
  ctx.camera_to_raster = Imath::M44f(32, 0, 0, 0, 0, -32, 0, 0, 0, 0, 1, 0, 32, 32, 0, 1);
  ctx.raster_window = Imath::Box2f(Imath::V2f(0, 0), Imath::V2f(64, 64));
  ctx.shading_rate = 0.5f;
  int checked = 0;
  geom::refine(*prims[0], ctx, [&](geom::Grid&& g, const geom::Primitive&, const geom::Decision&) {
    for (size_t k = 0; k < g.size(); ++k) {
      if (std::hypot(g.P[k].x, g.P[k].y) > 1e-6f) continue;
      const V3f n = g.Ng[k].normalized();
      EXPECT_NEAR(std::fabs(n.z), 1.0f, 1e-3f) << n.x << " " << n.y << " " << n.z;
      ++checked;
    }
  });
  EXPECT_GT(checked, 8);
}

}  // namespace

namespace {

TEST(Stitch, OnlyPartsOnDistinctCellsAreGrouped) {
  // Two Polygon pieces share the default lattice cell: stitching them as neighbours would be
  // wrong, so they stay separate primitives.
  auto prims = build("PointsPolygons [3 3] [0 1 2 0 2 3] \"P\" [0 0 5 1 0 5 1 1 5 0 1 5]");
  ASSERT_EQ(prims.size(), 2u);
  geom::group_surfaces(prims);
  EXPECT_EQ(prims.size(), 2u);
}

}  // namespace
