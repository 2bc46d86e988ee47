#include "geom/group.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

namespace geom {

PrimitiveGroup::PrimitiveGroup(std::vector<std::unique_ptr<SurfacePrimitive>> parts)
    : parts_(std::move(parts)) {
  for (const auto& p : parts_) bound_.extendBy(p->bound());
}

Imath::Box3f PrimitiveGroup::bound() const {
  return bound_;
}

RasterSize PrimitiveGroup::estimate(const DiceContext& ctx) const {
  RasterSize size;
  for (const auto& p : parts_) {
    const RasterSize s = p->estimate(ctx);
    size.lu = std::max(size.lu, s.lu);
    size.lv = std::max(size.lv, s.lv);
  }
  return size;
}

void PrimitiveGroup::split(const DiceContext&, std::vector<std::unique_ptr<Primitive>>& out) const {
  for (const auto& p : parts_) out.push_back(p->copy());
}

Grid PrimitiveGroup::dice(int, int) const {
  throw std::logic_error(
      "geom::PrimitiveGroup::dice: a group is split into its parts, never diced");
}

void group_surfaces(std::vector<std::unique_ptr<Primitive>>& prims) {
  if (prims.size() < 2) return;
  // Stitching between parts needs them on distinct cells of one lattice.
  std::set<std::pair<int64_t, int64_t>> cells;
  for (const auto& p : prims) {
    const auto* s = dynamic_cast<const SurfacePrimitive*>(p.get());
    if (!s || !cells.insert({s->lattice().u0, s->lattice().v0}).second) return;
  }
  std::vector<std::unique_ptr<SurfacePrimitive>> parts;
  for (auto& p : prims) parts.emplace_back(static_cast<SurfacePrimitive*>(p.release()));
  prims.clear();
  prims.push_back(std::make_unique<PrimitiveGroup>(std::move(parts)));
}

}  // namespace geom
