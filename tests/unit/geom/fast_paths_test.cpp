// The shortcuts of splitting and dicing against the plain per-point definitions they replace,
// bit for bit: a quadric's position() and position_grid() against eval(), a hyperboloid's
// separable eval_grid() against eval() at every vertex, dice()'s normals and derivatives
// against the cross product of eval_grid()'s derivatives, split_measured() against split(),
// and decide()'s measure against bound() and estimate().
#include <cstring>
#include <numbers>

#include "geom/quadrics.h"
#include "geom_test_util.h"

namespace {

using geomtest::build;
using Imath::V3f;

bool same_bits(const V3f& a, const V3f& b) {
  return std::memcmp(&a, &b, sizeof(V3f)) == 0;
}

// One quadric of each kind, under a rotation and offset so no matrix entry is trivial; without
// `apex`, only those with no collapsed edge (no cone apex or disk centre).
std::vector<std::unique_ptr<geom::Primitive>> quadrics(bool apex = true) {
  geom::PrimitiveAttributes attrs;
  Imath::M44f rot, move;
  rot.setAxisAngle(V3f(1, 2, 3).normalized(), 0.7f);
  move.setTranslation(V3f(0.3f, -0.2f, 6));
  attrs.object_to_camera = rot * move;
  std::vector<std::unique_ptr<geom::Primitive>> out;
  for (const char* rib : {"Sphere 1 -0.7 0.9 300", "Cylinder 0.5 -1 1 270", "Cone 1.5 0.8 330",
                          "Disk 0.2 1 200", "Hyperboloid 1 0.2 -0.5  0.3 1.1 0.8  310",
                          "Paraboloid 1 0.1 1.5 280", "Torus 1 0.3 -60 250 320"}) {
    if (!apex && (rib[0] == 'C' && rib[1] == 'o')) continue;
    if (!apex && rib[0] == 'D') continue;
    auto prims = build(rib, attrs);
    for (auto& p : prims) out.push_back(std::move(p));
  }
  EXPECT_EQ(out.size(), apex ? 7u : 5u);
  return out;
}

// A piece of `prim` away from its own parameter origin: three splits, alternating.
std::unique_ptr<geom::Primitive> inner_piece(const geom::Primitive& prim) {
  geom::DiceContext ctx;
  std::vector<std::unique_ptr<geom::Primitive>> pieces;
  prim.split(ctx, pieces);
  std::unique_ptr<geom::Primitive> p = std::move(pieces.back());
  for (int k = 0; k < 2; ++k) {
    pieces.clear();
    p->split(ctx, pieces);
    p = std::move(pieces[static_cast<size_t>(k)]);
  }
  return p;
}

TEST(FastPaths, QuadricPositionIsEvalsPoint) {
  for (const auto& prim : quadrics()) {
    auto piece = inner_piece(*prim);
    const auto& s = geomtest::surface(piece);
    for (float a : {0.0f, 0.125f, 0.3f, 0.5f, 0.77f, 1.0f})
      for (float b : {0.0f, 0.2f, 0.5f, 0.9f, 1.0f}) {
        V3f p, ds, dt;
        s.eval(a, b, &p, &ds, &dt);
        EXPECT_TRUE(same_bits(s.position(a, b), p)) << a << " " << b;
      }
  }
}

TEST(FastPaths, PositionGridIsEvalGridsP) {
  for (const auto& prim : quadrics()) {
    auto piece = inner_piece(*prim);
    const auto& s = geomtest::surface(piece);
    for (auto [nu, nv] : {std::pair{4, 4}, std::pair{16, 8}, std::pair{1, 3}, std::pair{70, 2}}) {
      const size_t n = size_t(nu + 1) * size_t(nv + 1);
      std::vector<V3f> P(n), ds(n), dt(n), Q(n);
      s.eval_grid(nu, nv, P.data(), ds.data(), dt.data());
      s.position_grid(nu, nv, Q.data());
      for (size_t k = 0; k < n; ++k) ASSERT_TRUE(same_bits(P[k], Q[k])) << k;
    }
  }
}

TEST(FastPaths, HyperboloidGridIsEvalAtEveryVertex) {
  geom::PrimitiveAttributes attrs;
  attrs.object_to_camera.setTranslation(V3f(0.5f, 0, 4));
  auto prims = build("Hyperboloid 1 0.2 -0.5  0.3 1.1 0.8  310", attrs);
  ASSERT_EQ(prims.size(), 1u);
  auto piece = inner_piece(*prims[0]);
  const auto& s = geomtest::surface(piece);
  // 70 columns: more than one chunk of the row loops.
  const int nu = 70, nv = 5;
  const size_t n = size_t(nu + 1) * size_t(nv + 1);
  std::vector<V3f> P(n), ds(n), dt(n);
  s.eval_grid(nu, nv, P.data(), ds.data(), dt.data());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      V3f p, a, b;
      s.eval(float(i) / float(nu), float(j) / float(nv), &p, &a, &b);
      const size_t k = size_t(j) * size_t(nu + 1) + size_t(i);
      ASSERT_TRUE(same_bits(P[k], p) && same_bits(ds[k], a) && same_bits(dt[k], b))
          << i << " " << j;
    }
}

TEST(FastPaths, DiceNormalsAndDerivativesFromTheGrid) {
  for (const auto& prim : quadrics(false)) {
    auto piece = inner_piece(*prim);
    const auto& s = geomtest::surface(piece);
    const int nu = 8, nv = 6;
    const size_t n = size_t(nu + 1) * size_t(nv + 1);
    std::vector<V3f> P(n), ds(n), dt(n);
    s.eval_grid(nu, nv, P.data(), ds.data(), dt.data());
    const geom::Grid g = s.dice(nu, nv);
    ASSERT_EQ(g.size(), n);
    const float su = s.u1() - s.u0(), sv = s.v1() - s.v0();
    // Imath's operations, written out: dPdu = dPds / su as dPds · (1 / su); the normal scale
    // is 1 / |su sv|, negated when exactly one of su, sv is negative (no orientation flip).
    const float inv_su = 1 / su, inv_sv = 1 / sv;
    const float sign = (su < 0) != (sv < 0) ? -1.0f : 1.0f;
    const float nscale = sign * std::fabs(inv_su * inv_sv);
    for (size_t k = 0; k < n; ++k) {
      ASSERT_TRUE(same_bits(g.P[k], P[k])) << k;
      ASSERT_TRUE(same_bits(g.dPdu[k], ds[k] * inv_su)) << k;
      ASSERT_TRUE(same_bits(g.dPdv[k], dt[k] * inv_sv)) << k;
      // These pieces have no collapsed edge: every normal is the plain cross product.
      ASSERT_TRUE(same_bits(g.Ng[k], ds[k].cross(dt[k]) * nscale)) << k;
      ASSERT_TRUE(same_bits(g.N[k], g.Ng[k])) << k;
      const size_t i = k % size_t(nu + 1), j = k / size_t(nu + 1);
      ASSERT_EQ(g.u[k], s.u0() + float(i) / float(nu) * su) << k;
      ASSERT_EQ(g.v[k], s.v0() + float(j) / float(nv) * sv) << k;
      ASSERT_EQ(g.du[k], su / float(nu));
      ASSERT_EQ(g.dv[k], sv / float(nv));
    }
  }
}

TEST(FastPaths, PoleVerticesStillTakeTheInteriorNormal) {
  // A full sphere's top row collapses to the pole: there dPdu vanishes and the normal comes
  // from inside the piece, pointing up the axis (outward); everywhere else it is the cross
  // product.
  auto prims = build("Sphere 1 0 1 360");
  ASSERT_EQ(prims.size(), 1u);
  const geom::Grid g = prims[0]->dice(8, 4);
  for (int i = 0; i <= 8; ++i) {
    const V3f n = g.Ng[g.index(i, 4)];
    ASSERT_GT(n.length(), 0);
    EXPECT_GT(n.normalized().z, 0.99f) << i;
  }
  for (int i = 0; i <= 8; ++i) {
    const size_t k = g.index(i, 2);
    const V3f c = g.dPdu[k].cross(g.dPdv[k]);
    EXPECT_GT(c.normalized().dot(g.Ng[k].normalized()), 0.9999f) << i;
  }
}

TEST(FastPaths, SplitMeasuredMakesTheSamePieces) {
  geom::DiceContext ctx;
  ctx.camera_to_raster =
      Imath::M44f(400, 0, 0, 0, 0, -400, 0, 0, 320, 240, 1, 1, 0, 0, 0, 0);  // fov 90, 640x480
  ctx.perspective = true;
  ctx.shading_rate = 0.25f;
  for (const auto& prim : quadrics()) {
    geom::Measure m;
    const geom::Decision d = geom::decide(*prim, ctx, &m);
    const Imath::Box3f b = prim->bound();
    EXPECT_TRUE(same_bits(m.bound.min, b.min) && same_bits(m.bound.max, b.max));
    ASSERT_TRUE(m.has_size);
    const geom::RasterSize r = prim->estimate(ctx);
    EXPECT_EQ(m.size.lu, r.lu);
    EXPECT_EQ(m.size.lv, r.lv);
    EXPECT_EQ(d.action, geom::decide(*prim, ctx).action);
    std::vector<std::unique_ptr<geom::Primitive>> a, c;
    prim->split(ctx, a);
    prim->split_measured(ctx, m, c);
    ASSERT_EQ(a.size(), c.size());
    for (size_t k = 0; k < a.size(); ++k) {
      const auto& sa = geomtest::surface(a[k]);
      const auto& sc = geomtest::surface(c[k]);
      EXPECT_EQ(sa.u0(), sc.u0());
      EXPECT_EQ(sa.u1(), sc.u1());
      EXPECT_EQ(sa.v0(), sc.v0());
      EXPECT_EQ(sa.v1(), sc.v1());
      EXPECT_EQ(sa.lattice().u1, sc.lattice().u1);
      EXPECT_EQ(sa.lattice().v1, sc.lattice().v1);
    }
  }
}

TEST(FastPaths, PlanLeavesCarryTheirBounds) {
  geom::DiceContext ctx;
  ctx.camera_to_raster = Imath::M44f(400, 0, 0, 0, 0, -400, 0, 0, 320, 240, 1, 1, 0, 0, 0, 0);
  ctx.perspective = true;
  ctx.shading_rate = 0.1f;
  for (const auto& prim : quadrics()) {
    const geom::RefinePlan plan = geom::plan_refinement(*prim, ctx);
    ASSERT_GT(plan.leaves.size(), 1u);
    for (const auto& leaf : plan.leaves) {
      const Imath::Box3f b = leaf.prim->bound();
      EXPECT_TRUE(same_bits(leaf.bound.min, b.min) && same_bits(leaf.bound.max, b.max));
    }
  }
}

}  // namespace
