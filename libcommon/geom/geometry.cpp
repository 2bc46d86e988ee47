#include "geom/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "geom/stitch.h"
#include "geom/surface.h"

namespace geom {
namespace {

Imath::V4f homogeneous(const Imath::V3f& p, const Imath::M44f& m) {
  const Imath::V4f h(p.x, p.y, p.z, 1.0f);
  return h * m;
}

int round_up_pow2(int n) {
  int p = 1;
  while (p < n && p < (1 << 20)) p <<= 1;
  return p;
}

}  // namespace

bool outside_frustum(const Imath::Box3f& box, const DiceContext& ctx) {
  if (box.isEmpty()) return true;
  if (box.max.z < ctx.near || box.min.z > ctx.far) return true;
  // Each window edge is a linear function of the homogeneous raster point, so the box is
  // outside when all eight corners are on the wrong side of one edge. Points behind the eye
  // (h.w < 0) are invisible anyway, so the test stays conservative for them.
  Imath::V4f h[8];
  for (int k = 0; k < 8; ++k) {
    Imath::V3f c((k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y,
                 (k & 4) ? box.max.z : box.min.z);
    h[k] = homogeneous(c, ctx.camera_to_raster);
  }
  const Imath::Box2f& w = ctx.raster_window;
  auto all_negative = [&](auto f) {
    for (const Imath::V4f& p : h)
      if (!(f(p) < 0)) return false;
    return true;
  };
  return all_negative([&](const Imath::V4f& p) { return p.x - w.min.x * p.w; }) ||
         all_negative([&](const Imath::V4f& p) { return w.max.x * p.w - p.x; }) ||
         all_negative([&](const Imath::V4f& p) { return p.y - w.min.y * p.w; }) ||
         all_negative([&](const Imath::V4f& p) { return w.max.y * p.w - p.y; });
}

void dice_rates(const RasterSize& size, const DiceContext& ctx, int* nu, int* nv) {
  const float step = std::sqrt(std::max(ctx.shading_rate, 1e-6f));
  auto rate = [&](float length) {
    float n = std::ceil(length / step);
    if (!(n >= 1)) return 1;  // also NaN
    return n > float(1 << 20) ? (1 << 20) : static_cast<int>(n);
  };
  *nu = rate(size.lu);
  *nv = rate(size.lv);
  if (ctx.binary_dicing) {
    *nu = round_up_pow2(*nu);
    *nv = round_up_pow2(*nv);
  }
}

Decision decide(const Primitive& prim, const DiceContext& ctx) {
  return decide(prim, ctx, nullptr);
}

Decision decide(const Primitive& prim, const DiceContext& ctx, Measure* measured) {
  Decision d;
  Measure local;
  Measure& m = measured ? *measured : local;
  m = Measure{};
  m.bound = prim.bound();
  const Imath::Box3f& box = m.bound;
  if (outside_frustum(box, ctx)) return d;
  if (prim.always_split()) {
    d.action = Action::split;
    return d;
  }
  if (ctx.perspective && box.min.z < ctx.near) {
    if (prim.eyesplits() < ctx.eyesplits && prim.depth() < ctx.max_split_depth) {
      d.action = Action::split;
      return d;
    }
    // Out of eye splits: raster sizes mean nothing across the eye plane, so dice as finely as
    // one grid allows and leave the clipping to the micropolygons.
    d.crosses_near = true;
    d.nu = d.nv = std::max(1, static_cast<int>(std::sqrt(double(ctx.grid_size))));
    d.action = Action::dice;
    return d;
  }
  m.size = prim.estimate(ctx);
  m.has_size = true;
  dice_rates(m.size, ctx, &d.nu, &d.nv);
  int min_nu = 1, min_nv = 1;
  prim.minimum_rates(&min_nu, &min_nv);
  d.nu = std::max(d.nu, min_nu);
  d.nv = std::max(d.nv, min_nv);
  const double mpolys = double(d.nu) * double(d.nv);
  if (mpolys > ctx.grid_size) {
    if (prim.depth() < ctx.max_split_depth) {
      d.action = Action::split;
      return d;
    }
    // Out of splits: shrink the rates to the grid limit, keeping their ratio.
    const double scale = std::sqrt(ctx.grid_size / mpolys);
    d.nu = std::max(1, static_cast<int>(d.nu * scale));
    d.nv = std::max(1, static_cast<int>(d.nv * scale));
  }
  d.action = Action::dice;
  return d;
}

namespace {

struct Leaf {
  const Primitive* prim;
  Decision decision;
  Imath::Box3f bound;
};

// The walk's state: the vector of pieces of each depth is kept and reused (cleared), so a
// split costs no vector allocation once the walk has been that deep.
struct Collector {
  const DiceContext& ctx;
  std::vector<std::unique_ptr<Primitive>>& owned;
  std::vector<Leaf>& leaves;
  RefineStats& st;
  std::vector<std::vector<std::unique_ptr<Primitive>>> levels;

  // Depth first, lower halves first. Only the pieces to dice are kept (in `owned`); split and
  // culled pieces are freed as soon as their children are done. True when `prim` is a leaf.
  bool collect(const Primitive& prim, size_t level) {
    Measure m;
    const Decision d = decide(prim, ctx, &m);
    switch (d.action) {
      case Action::cull:
        ++st.culled;
        return false;
      case Action::split: {
        ++st.splits;
        if (levels.size() <= level) levels.resize(level + 1);
        // Taken out while the children run (they may grow `levels`), put back afterwards.
        std::vector<std::unique_ptr<Primitive>> pieces = std::move(levels[level]);
        pieces.clear();
        prim.split_measured(ctx, m, pieces);
        for (auto& piece : pieces)
          if (collect(*piece, level + 1)) owned.push_back(std::move(piece));
        pieces.clear();
        levels[level] = std::move(pieces);
        return false;
      }
      case Action::dice:
        leaves.push_back(Leaf{&prim, d, m.bound});
        return true;
    }
    return false;
  }
};

int nearest_pow2(int n) {
  // Nearest in log scale: 2^k when n < 2^k·√2.
  int p = 1;
  while (p < (1 << 20) && double(p) * std::numbers::sqrt2 < double(n)) p <<= 1;
  return p;
}

// decide()'s rates as powers of two, at most ctx.grid_size micropolygons when possible.
void power_of_two_rates(const DiceContext& ctx, Decision& d) {
  const int nu = d.nu, nv = d.nv;
  d.nu = ctx.binary_dicing ? round_up_pow2(nu) : nearest_pow2(nu);
  d.nv = ctx.binary_dicing ? round_up_pow2(nv) : nearest_pow2(nv);
  while (double(d.nu) * double(d.nv) > double(std::max(ctx.grid_size, 1)) &&
         (d.nu > 1 || d.nv > 1)) {
    // Halve the rate that grew most relative to what was asked.
    if (d.nv <= 1 || (d.nu > 1 && double(d.nu) / nu >= double(d.nv) / nv))
      d.nu /= 2;
    else
      d.nv /= 2;
  }
}

}  // namespace

RefinePlan::RefinePlan() = default;
RefinePlan::~RefinePlan() = default;
RefinePlan::RefinePlan(RefinePlan&&) noexcept = default;
RefinePlan& RefinePlan::operator=(RefinePlan&&) noexcept = default;

size_t RefinePlan::stitch(size_t k, Grid& grid) const {
  if (!stitcher_ || k >= piece_of_.size() || piece_of_[k] == SIZE_MAX) return 0;
  return stitcher_->stitch(piece_of_[k], grid);
}

RefinePlan plan_refinement(const Primitive& prim, const DiceContext& ctx, RefineStats* stats) {
  RefineStats local;
  RefineStats& st = stats ? *stats : local;
  RefinePlan plan;
  std::vector<Leaf> leaves;
  Collector{ctx, plan.owned_, leaves, st, {}}.collect(prim, 0);
  std::vector<StitchPiece> pieces;
  plan.piece_of_.assign(leaves.size(), SIZE_MAX);
  plan.leaves.reserve(leaves.size());
  for (size_t k = 0; k < leaves.size(); ++k) {
    power_of_two_rates(ctx, leaves[k].decision);
    if (const auto* s = dynamic_cast<const SurfacePrimitive*>(leaves[k].prim)) {
      plan.piece_of_[k] = pieces.size();
      pieces.push_back(StitchPiece{s, leaves[k].decision.nu, leaves[k].decision.nv});
    }
    plan.leaves.push_back(RefinePlan::Leaf{leaves[k].prim, leaves[k].decision, leaves[k].bound});
  }
  // Seams are stitched only for one closed surface; a group's parts (a periodic PatchMesh) are
  // stitched between each other but not across the mesh's wrap.
  bool closed_u = false, closed_v = false;
  SurfacePrimitive::Lattice extent;
  if (const auto* root = dynamic_cast<const SurfacePrimitive*>(&prim)) {
    Stitcher::closure(*root, &closed_u, &closed_v);
    extent = root->lattice();
  }
  if (!pieces.empty())
    plan.stitcher_ = std::make_unique<Stitcher>(std::move(pieces), extent, closed_u, closed_v);
  return plan;
}

void refine(const Primitive& prim, const DiceContext& ctx,
            const std::function<void(Grid&&, const Primitive&, const Decision&)>& sink,
            RefineStats* stats) {
  RefineStats local;
  RefineStats& st = stats ? *stats : local;
  const RefinePlan plan = plan_refinement(prim, ctx, &st);
  for (size_t k = 0; k < plan.leaves.size(); ++k) {
    const Decision& d = plan.leaves[k].decision;
    ++st.grids;
    st.micropolygons += static_cast<size_t>(d.nu) * static_cast<size_t>(d.nv);
    if (d.crosses_near) ++st.crossing_near;
    Grid g = plan.leaves[k].prim->dice(d.nu, d.nv);
    st.stitched_vertices += plan.stitch(k, g);
    sink(std::move(g), *plan.leaves[k].prim, d);
  }
}

}  // namespace geom
