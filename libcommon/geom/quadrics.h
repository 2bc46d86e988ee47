// The seven quadrics of RenderMan (rib.md 5.6), evaluated analytically: surfaces of revolution
// about z swept by θ = u · thetamax, with the profile given by v. Splitting narrows the (u, v)
// range; bounds come from the profile's extreme points and the swept sector.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "geom/factory.h"
#include "geom/surface.h"

namespace geom {

enum class QuadricKind { sphere, cylinder, cone, disk, hyperboloid, paraboloid, torus };

// The arguments of each request as given (angles in degrees):
//   sphere: radius zmin zmax thetamax       cylinder: radius zmin zmax thetamax
//   cone: height radius thetamax            disk: height radius thetamax
//   hyperboloid: x1 y1 z1 x2 y2 z2 thetamax paraboloid: rmax zmin zmax thetamax
//   torus: majorradius minorradius phimin phimax thetamax
struct QuadricParams {
  QuadricKind kind = QuadricKind::sphere;
  std::array<float, 7> a{};
};

class Quadric final : public SurfacePrimitive {
 public:
  Quadric(const QuadricParams& params, const Imath::M44f& object_to_camera,
          std::shared_ptr<const SurfaceShared> shared, FaceVars vars);

  Imath::Box3f bound() const override;
  void eval(float s, float t, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const override;
  Imath::V3f position(float s, float t) const override;  // eval()'s P, without derivatives
  void eval_grid(int nu, int nv, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const override;
  void position_grid(int nu, int nv, Imath::V3f* P) const override;
  // One micropolygon per quarter turn of the piece's sweep (and of a sphere's or torus's
  // profile angle), so a coarse dicing is still a solid, never a flat sliver.
  void minimum_rates(int* nu, int* nv) const override;

  // Object-space position and derivatives with respect to the primitive's own u and v.
  void eval_object(float u, float v, Imath::V3f* P, Imath::V3f* dPdu, Imath::V3f* dPdv) const;

 private:
  std::unique_ptr<SurfacePrimitive> clone() const override;
  void split_geometry(bool, SurfacePrimitive&, SurfacePrimitive&) const override {}
  // eval_grid(), or only P when dPds is null (the same P either way).
  void grid(int nu, int nv, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const;
  // (radius from the axis, z) of the profile at v, and d/dv of both.
  void profile(float v, float* rho, float* z, float* drho, float* dz) const;
  // The sweep thetamax in radians.
  float thetamax_rad() const;

  QuadricParams p_;
  Imath::M44f to_camera_;
  // Derived constants: sphere φmin, φmax; torus φmin, φmax (radians).
  float phi0_ = 0, phi1_ = 0;
};

// Quadric from a Sphere/Cylinder/Cone/Disk/Hyperboloid/Paraboloid/Torus call.
bool make_quadric(const rib::Call& call, const PrimitiveAttributes& attrs, base::Diagnostics& diag,
                  std::vector<std::unique_ptr<Primitive>>& out);

}  // namespace geom
