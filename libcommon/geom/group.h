// Several surfaces refined as one (the patches of a PatchMesh): a group is always split into
// its parts, so one geom::refine call sees every piece of the mesh and can stitch the cracks
// between neighbouring patches (geom/stitch.h) as well as inside each.
#pragma once

#include <memory>
#include <vector>

#include "geom/geometry.h"
#include "geom/surface.h"

namespace geom {

class PrimitiveGroup final : public Primitive {
 public:
  explicit PrimitiveGroup(std::vector<std::unique_ptr<SurfacePrimitive>> parts);

  Imath::Box3f bound() const override;  // the union of the parts' bounds
  // The largest of the parts' sizes (a group is never diced; this only informs callers).
  RasterSize estimate(const DiceContext& ctx) const override;
  // Copies of the parts.
  void split(const DiceContext& ctx, std::vector<std::unique_ptr<Primitive>>& out) const override;
  // A group has no grid of its own: throws std::logic_error (refine always splits it).
  Grid dice(int nu, int nv) const override;
  bool always_split() const override { return true; }

  size_t size() const { return parts_.size(); }

 private:
  std::vector<std::unique_ptr<SurfacePrimitive>> parts_;
  Imath::Box3f bound_;
};

// Replaces the primitives of one request by a single group when there are two or more, all
// are surfaces and each sits on its own lattice cell (a PatchMesh's patches); otherwise leaves
// `prims` as they are.
void group_surfaces(std::vector<std::unique_ptr<Primitive>>& prims);

}  // namespace geom
