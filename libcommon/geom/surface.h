// The parametric surface shared by quadrics, patches and polygon pieces: a piece covers the
// parameter rectangle [u0,u1] × [v0,v1] of its primitive, evaluates its position with analytic
// derivatives at local (s, t) ∈ [0,1]², and carries its primitive variables as Bézier data, so
// splitting halves the rectangle and dicing samples it on a regular grid.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "geom/factory.h"
#include "geom/geometry.h"
#include "geom/primvars.h"

namespace geom {

// What all pieces of one request share.
struct SurfaceShared {
  bool flip_orientation = false;  // negate dPdu × dPdv (orientation ≠ handedness)
  // TextureCoordinates s1 t1 s2 t2 s3 t3 s4 t4: (s, t) at (u, v) = (0,0), (1,0), (0,1), (1,1).
  std::array<float, 8> st{0, 0, 1, 0, 0, 1, 1, 1};
  float bound_padding = 0;  // camera-space displacement bound added to every bound
};

// Shared state of a request from its attributes.
std::shared_ptr<SurfaceShared> make_shared_state(const PrimitiveAttributes& attrs);

// Sets the orientation flip from the resolved orientation (true = right-handed) and the
// object→camera matrix, whose negative determinant makes the object system right-handed
// (camera space is left-handed): flip when they differ.
bool orientation_flip(bool orientation_right_handed, const Imath::M44f& object_to_camera);

class SurfacePrimitive : public Primitive {
 public:
  RasterSize estimate(const DiceContext& ctx) const final;
  void split(const DiceContext& ctx, std::vector<std::unique_ptr<Primitive>>& out) const final;
  void split_measured(const DiceContext& ctx, const Measure& m,
                      std::vector<std::unique_ptr<Primitive>>& out) const final;
  Grid dice(int nu, int nv) const final;

  // The piece's rectangle on an integer lattice: the original primitive (or its cell of a patch
  // mesh) spans kLatticeCell units per direction and every split halves a side exactly, so
  // neighbouring pieces of one surface compare their shared edges without rounding.
  static constexpr int64_t kLatticeCell = int64_t(1) << 40;
  struct Lattice {
    int64_t u0 = 0, u1 = kLatticeCell, v0 = 0, v1 = kLatticeCell;
  };
  const Lattice& lattice() const { return lattice_; }
  // Puts the piece in cell (i, j) of its surface's lattice (patch (i, j) of a PatchMesh).
  void set_lattice_cell(int64_t i, int64_t j) {
    lattice_ =
        Lattice{i * kLatticeCell, (i + 1) * kLatticeCell, j * kLatticeCell, (j + 1) * kLatticeCell};
  }

  // An independent copy of this piece.
  std::unique_ptr<SurfacePrimitive> copy() const { return clone(); }

  float u0() const { return u0_; }
  float u1() const { return u1_; }
  float v0() const { return v0_; }
  float v1() const { return v1_; }
  const FaceVars& vars() const { return vars_; }

  // Camera-space position and its derivatives with respect to the local (s, t).
  virtual void eval(float s, float t, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const = 0;
  virtual Imath::V3f position(float s, float t) const;
  // eval at every (i/nu, j/nv), index j·(nu + 1) + i; pieces override it with a separable form.
  virtual void eval_grid(int nu, int nv, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const;
  // eval_grid()'s P alone (the same values); pieces override it when that is cheaper.
  virtual void position_grid(int nu, int nv, Imath::V3f* P) const;

 protected:
  SurfacePrimitive(std::shared_ptr<const SurfaceShared> shared, FaceVars vars)
      : shared_(std::move(shared)), vars_(std::move(vars)) {}
  SurfacePrimitive(const SurfacePrimitive&) = default;

  virtual std::unique_ptr<SurfacePrimitive> clone() const = 0;
  // Restricts the geometry of `lo` and `hi` (clones of this piece) to the lower and upper half
  // of the u (or v) range.
  virtual void split_geometry(bool along_u, SurfacePrimitive& lo, SurfacePrimitive& hi) const = 0;
  // A normal for places where dPdu × dPdv vanishes even after moving towards the interior
  // (a fully degenerate piece); zero when the piece has none.
  virtual Imath::V3f fallback_normal() const { return Imath::V3f(0, 0, 0); }

  std::shared_ptr<const SurfaceShared> shared_;
  FaceVars vars_;
  float u0_ = 0, u1_ = 1, v0_ = 0, v1_ = 1;
  Lattice lattice_;

 private:
  // The normal at local (s, t) where dPds × dPdt is degenerate there: taken further inside
  // the piece, else fallback_normal(), else facing the camera.
  Imath::V3f interior_normal(float s, float t) const;
  void fill_vars(Grid& grid, int nu, int nv) const;

 protected:
  // `box` grown by the displacement bound.
  Imath::Box3f padded(Imath::Box3f box) const;
};

}  // namespace geom
