// The Reyes primitive contract (the book's section 2.3): a primitive bounds itself in camera
// space, splits into smaller primitives and dices into a Grid; `decide` turns a bound and a
// raster-size estimate into cull / split / dice under an explicit DiceContext, and `refine`
// runs that loop for one primitive. The renderer works in camera space ("current" = "camera").
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <Imath/ImathBox.h>
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>

#include "geom/grid.h"

namespace geom {

// Everything the bound/split/dice decisions depend on; passed explicitly, never global.
struct DiceContext {
  // Camera → raster, row-vector convention (Imath: h = [x y z 1] · M; raster = h.xy / h.w).
  // For a perspective projection h.w must be the camera-space z (as Imath's projection of
  // a standard perspective matrix gives), for orthographic h.w = 1.
  Imath::M44f camera_to_raster;
  bool perspective = false;
  float near = 1e-10f;  // Clipping hither (RI_EPSILON by default)
  float far = 1e30f;    // Clipping yon
  // The raster region that can receive samples (the crop window padded by the filter width);
  // primitives projecting outside it are culled.
  Imath::Box2f raster_window{Imath::V2f(0, 0), Imath::V2f(640, 480)};
  float shading_rate = 1;      // pixels per micropolygon (area)
  int grid_size = 256;         // Option "limits" "gridsize": most micropolygons per grid
  bool binary_dicing = false;  // Attribute "dice" "binary"
  int eyesplits = 10;          // Option "limits" "eyesplits"
  int max_split_depth = 40;    // safety net against data that never gets small (NaN, huge)
};
using SplitContext = DiceContext;

// Raster-space lengths of a primitive along u and v (the longest iso-line in each direction).
struct RasterSize {
  float lu = 0;
  float lv = 0;
};

// What decide() measured of a primitive: its bound, and its raster size when that was taken
// (decide() skips it for pieces culled or crossing the near plane).
struct Measure {
  Imath::Box3f bound;
  bool has_size = false;
  RasterSize size;
};

class Primitive {
 public:
  virtual ~Primitive() = default;

  // A box in camera space containing every point of the primitive (conservative).
  virtual Imath::Box3f bound() const = 0;
  // Raster lengths along u and v. Only meaningful when the bound lies in front of the near
  // plane; parts at z <= near are left out of the measure.
  virtual RasterSize estimate(const DiceContext& ctx) const = 0;
  // Appends two or more primitives that together cover exactly this one.
  virtual void split(const DiceContext& ctx,
                     std::vector<std::unique_ptr<Primitive>>& out) const = 0;
  // split() for a caller that has just measured this primitive: `m` holds bound() and, when
  // m.has_size, estimate(ctx). Appends exactly the pieces split() would; primitives that
  // measure themselves again cost nothing more than split().
  virtual void split_measured(const DiceContext& ctx, const Measure& m,
                              std::vector<std::unique_ptr<Primitive>>& out) const {
    (void)m;
    split(ctx, out);
  }
  // A grid of (nu + 1) × (nv + 1) vertices, nu × nv micropolygons, nu, nv >= 1.
  virtual Grid dice(int nu, int nv) const = 0;
  // True for a group of primitives (a PatchMesh's patches): never diced as a whole, always
  // split into its parts (unless culled), so one refine() sees every part.
  virtual bool always_split() const { return false; }
  // The fewest micropolygons per direction that still give the piece an area: a full sphere
  // diced 1 × 1 is a degenerate sliver whatever the ShadingRate. 1 × 1 by default.
  virtual void minimum_rates(int* nu, int* nv) const {
    *nu = 1;
    *nv = 1;
  }

  // Splits made while the bound crossed the near plane, and splits in all, from the original.
  int eyesplits() const { return eyesplits_; }
  int depth() const { return depth_; }

 protected:
  Primitive() = default;
  Primitive(const Primitive&) = default;
  Primitive& operator=(const Primitive&) = default;
  int eyesplits_ = 0;
  int depth_ = 0;
};

enum class Action { cull, split, dice };

struct Decision {
  Action action = Action::cull;
  int nu = 0;
  int nv = 0;
  // The primitive still crosses the near plane after the eyesplit limit (perspective only): it
  // is diced anyway at the finest rates one grid allows (√gridsize each way), and the renderer
  // must drop micropolygons with a vertex at z < near.
  bool crosses_near = false;
};

// True when `box` is certainly invisible: behind the near plane, beyond the far plane or
// outside the raster window (each tested as a half-space on the box corners).
bool outside_frustum(const Imath::Box3f& box, const DiceContext& ctx);

// nu, nv for raster lengths: ceil(L / sqrt(shading rate)), at least 1, powers of two with
// binary dicing. (decide() raises them to the primitive's minimum_rates.)
void dice_rates(const RasterSize& size, const DiceContext& ctx, int* nu, int* nv);

// Cull, split or dice (with its rates), in that order of tests: empty or outside the frustum →
// cull; a group → split; crossing the near plane in perspective → split until ctx.eyesplits; a dice
// estimate of more than ctx.grid_size micropolygons → split (until ctx.max_split_depth); otherwise
// dice.
Decision decide(const Primitive& prim, const DiceContext& ctx);
// decide(), also handing back what it measured (for split_measured()).
Decision decide(const Primitive& prim, const DiceContext& ctx, Measure* measured);

struct RefineStats {
  size_t culled = 0;
  size_t splits = 0;
  size_t grids = 0;
  size_t micropolygons = 0;
  size_t crossing_near = 0;      // grids diced while still crossing the near plane
  size_t stitched_vertices = 0;  // boundary vertices moved onto a coarser neighbour's edge
};

// Splits `prim` depth first until every piece is culled or diced, handing each grid (with the
// piece it came from and the decision) to `sink`. Deterministic order: lower halves first.
// Crack-free dicing: every piece is diced at power-of-two rates (decide()'s rates rounded to
// the nearest power of two in log scale, or up with binary dicing, then halved while over the
// grid size), so along an edge shared by two pieces of one surface the coarser piece's vertices
// are a subset of the finer piece's; the finer piece's other boundary vertices are moved onto
// the coarser piece's chords (geom/stitch.h), which closes the T-junction cracks. The decision
// handed to `sink` carries the rates actually used.
void refine(const Primitive& prim, const DiceContext& ctx,
            const std::function<void(Grid&&, const Primitive&, const Decision&)>& sink,
            RefineStats* stats = nullptr);

// refine() in two halves, for a renderer that dices pieces later and elsewhere (bucket by
// bucket): plan_refinement() splits and culls `prim` completely (no dicing) and fixes each
// leaf's power-of-two rates; stitch() then closes leaf k's T-junctions once it is diced at
// leaves[k].decision's rates. Leaves point at `prim` itself or at pieces the plan owns, so the
// plan (and `prim`) must outlive every use of its leaves. stitch() may be called concurrently.
class Stitcher;
struct RefinePlan {
  struct Leaf {
    const Primitive* prim = nullptr;
    Decision decision;   // action dice, with the rates actually used
    Imath::Box3f bound;  // prim->bound(), as decide() took it
  };
  std::vector<Leaf> leaves;  // depth first, lower halves first (refine()'s order)

  RefinePlan();
  ~RefinePlan();
  RefinePlan(RefinePlan&&) noexcept;
  RefinePlan& operator=(RefinePlan&&) noexcept;
  // Moves the boundary vertices of `grid` (diced from leaves[k]) onto coarser neighbours'
  // edges; returns how many moved (0 for pieces that are not parametric surfaces).
  size_t stitch(size_t k, Grid& grid) const;

 private:
  friend RefinePlan plan_refinement(const Primitive&, const DiceContext&, RefineStats*);
  std::vector<std::unique_ptr<Primitive>> owned_;
  std::vector<size_t> piece_of_;  // leaf → stitcher piece, SIZE_MAX for none
  std::unique_ptr<Stitcher> stitcher_;
};

// Counts culls and splits into `stats` (not grids: those are counted when diced).
RefinePlan plan_refinement(const Primitive& prim, const DiceContext& ctx,
                           RefineStats* stats = nullptr);

}  // namespace geom
