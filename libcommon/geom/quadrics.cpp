#include "geom/quadrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace geom {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

// Box of the annular sector ρ ∈ [r0, r1], angle ∈ [a0, a1] (radians) in the xy plane.
void sector_box(float r0, float r1, float a0, float a1, Imath::Box3f& box, float z0, float z1) {
  if (r0 < 0 || a1 - a0 >= 2 * std::numbers::pi_v<float>) {
    const float r = std::max(std::fabs(r0), std::fabs(r1));
    box.extendBy(Imath::V3f(-r, -r, z0));
    box.extendBy(Imath::V3f(r, r, z1));
    return;
  }
  auto add = [&](float r, float a) {
    box.extendBy(Imath::V3f(r * std::cos(a), r * std::sin(a), z0));
    box.extendBy(Imath::V3f(r * std::cos(a), r * std::sin(a), z1));
  };
  for (float r : {r0, r1}) {
    add(r, a0);
    add(r, a1);
  }
  const float quarter = 0.5f * std::numbers::pi_v<float>;
  // At most four quarter angles fit in less than a full turn; the count also guards against
  // angles so large that float steps stall.
  const double first = std::ceil(double(a0) / quarter);
  for (int n = 0; n < 5 && (first + n) * quarter <= a1; ++n) add(r1, float((first + n) * quarter));
}

}  // namespace

Quadric::Quadric(const QuadricParams& params, const Imath::M44f& object_to_camera,
                 std::shared_ptr<const SurfaceShared> shared, FaceVars vars)
    : SurfacePrimitive(std::move(shared), std::move(vars)),
      p_(params),
      to_camera_(object_to_camera) {
  if (p_.kind == QuadricKind::sphere) {
    const float r = p_.a[0];
    auto clamp_z = [&](float z) {
      const float ar = std::fabs(r);
      return std::clamp(z, -ar, ar);
    };
    const float zmin = clamp_z(p_.a[1]), zmax = clamp_z(p_.a[2]);
    phi0_ = r != 0 ? std::asin(std::clamp(zmin / r, -1.0f, 1.0f)) : 0;
    phi1_ = r != 0 ? std::asin(std::clamp(zmax / r, -1.0f, 1.0f)) : 0;
  } else if (p_.kind == QuadricKind::torus) {
    phi0_ = p_.a[2] * kDeg;
    phi1_ = p_.a[3] * kDeg;
  }
}

std::unique_ptr<SurfacePrimitive> Quadric::clone() const {
  return std::make_unique<Quadric>(*this);
}

float Quadric::thetamax_rad() const {
  switch (p_.kind) {
    case QuadricKind::cone:
    case QuadricKind::disk:
      return p_.a[2] * kDeg;
    case QuadricKind::hyperboloid:
      return p_.a[6] * kDeg;
    case QuadricKind::torus:
      return p_.a[4] * kDeg;
    default:
      return p_.a[3] * kDeg;
  }
}

void Quadric::minimum_rates(int* nu, int* nv) const {
  const double quarter = std::numbers::pi / 2;
  auto turns = [&](double angle) {
    const double n = std::ceil(std::fabs(angle) / quarter - 1e-6);
    return std::isfinite(n) ? static_cast<int>(std::clamp(n, 1.0, 64.0)) : 1;
  };
  *nu = turns(double(thetamax_rad()) * (u1_ - u0_));
  *nv = 1;
  if (p_.kind == QuadricKind::sphere || p_.kind == QuadricKind::torus)
    *nv = turns(double(phi1_ - phi0_) * (v1_ - v0_));
}

void Quadric::profile(float v, float* rho, float* z, float* drho, float* dz) const {
  const auto& a = p_.a;
  switch (p_.kind) {
    case QuadricKind::sphere: {
      const float phi = phi0_ + v * (phi1_ - phi0_), dphi = phi1_ - phi0_;
      *rho = a[0] * std::cos(phi);
      *z = a[0] * std::sin(phi);
      *drho = -a[0] * std::sin(phi) * dphi;
      *dz = a[0] * std::cos(phi) * dphi;
      return;
    }
    case QuadricKind::cylinder:
      *rho = a[0];
      *z = a[1] + v * (a[2] - a[1]);
      *drho = 0;
      *dz = a[2] - a[1];
      return;
    case QuadricKind::cone:
      *rho = a[1] * (1 - v);
      *z = v * a[0];
      *drho = -a[1];
      *dz = a[0];
      return;
    case QuadricKind::disk:
      *rho = a[1] * (1 - v);
      *z = a[0];
      *drho = -a[1];
      *dz = 0;
      return;
    case QuadricKind::paraboloid: {
      const float zmax = a[2];
      *z = a[1] + v * (a[2] - a[1]);
      *dz = a[2] - a[1];
      const float q = zmax != 0 ? std::max(*z / zmax, 0.0f) : 0;
      *rho = a[0] * std::sqrt(q);
      // d/dv sqrt(z/zmax) is infinite at the apex; keep it finite (the normal there comes from
      // the interior anyway).
      const float root = std::sqrt(std::max(q, 1e-12f));
      *drho = zmax != 0 ? a[0] * (*dz / zmax) / (2 * root) : 0;
      return;
    }
    case QuadricKind::torus: {
      const float phi = phi0_ + v * (phi1_ - phi0_), dphi = phi1_ - phi0_;
      *rho = a[0] + a[1] * std::cos(phi);
      *z = a[1] * std::sin(phi);
      *drho = -a[1] * std::sin(phi) * dphi;
      *dz = a[1] * std::cos(phi) * dphi;
      return;
    }
    case QuadricKind::hyperboloid:
      break;  // not a pure profile: handled by eval_object
  }
  *rho = *z = *drho = *dz = 0;
}

void Quadric::eval_object(float u, float v, Imath::V3f* P, Imath::V3f* dPdu,
                          Imath::V3f* dPdv) const {
  const float tmax = thetamax_rad();
  const float theta = u * tmax;
  const float c = std::cos(theta), s = std::sin(theta);
  if (p_.kind == QuadricKind::hyperboloid) {
    const auto& a = p_.a;
    const Imath::V3f p1(a[0], a[1], a[2]), p2(a[3], a[4], a[5]);
    const Imath::V3f d = p2 - p1;
    const Imath::V3f q = p1 + v * d;
    *P = Imath::V3f(q.x * c - q.y * s, q.x * s + q.y * c, q.z);
    *dPdu = tmax * Imath::V3f(-q.x * s - q.y * c, q.x * c - q.y * s, 0);
    *dPdv = Imath::V3f(d.x * c - d.y * s, d.x * s + d.y * c, d.z);
    return;
  }
  float rho, z, drho, dz;
  profile(v, &rho, &z, &drho, &dz);
  *P = Imath::V3f(rho * c, rho * s, z);
  *dPdu = tmax * Imath::V3f(-rho * s, rho * c, 0);
  *dPdv = Imath::V3f(drho * c, drho * s, dz);
}

Imath::V3f Quadric::position(float s, float t) const {
  // eval() without the derivatives, operation for operation.
  const float su = u1_ - u0_, sv = v1_ - v0_;
  const float u = u0_ + s * su, v = v0_ + t * sv;
  const float theta = u * thetamax_rad();
  const float c = std::cos(theta), sn = std::sin(theta);
  Imath::V3f p;
  if (p_.kind == QuadricKind::hyperboloid) {
    const auto& a = p_.a;
    const Imath::V3f p1(a[0], a[1], a[2]), p2(a[3], a[4], a[5]);
    const Imath::V3f q = p1 + v * (p2 - p1);
    p = Imath::V3f(q.x * c - q.y * sn, q.x * sn + q.y * c, q.z);
  } else {
    float rho, z, drho, dz;
    profile(v, &rho, &z, &drho, &dz);
    p = Imath::V3f(rho * c, rho * sn, z);
  }
  Imath::V3f out;
  to_camera_.multVecMatrix(p, out);
  return out;
}

void Quadric::eval(float s, float t, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const {
  const float su = u1_ - u0_, sv = v1_ - v0_;
  Imath::V3f p, du, dv;
  eval_object(u0_ + s * su, v0_ + t * sv, &p, &du, &dv);
  to_camera_.multVecMatrix(p, *P);
  to_camera_.multDirMatrix(du * su, *dPds);
  to_camera_.multDirMatrix(dv * sv, *dPdt);
}

namespace {

// Imath's multVecMatrix and multDirMatrix, operation for operation (the same bits), with the
// matrix in locals: through `this` every store into the output arrays could alias it and
// force a reload per vertex.
struct Xform {
  explicit Xform(const Imath::M44f& m)
      : m00(m[0][0]),
        m01(m[0][1]),
        m02(m[0][2]),
        m03(m[0][3]),
        m10(m[1][0]),
        m11(m[1][1]),
        m12(m[1][2]),
        m13(m[1][3]),
        m20(m[2][0]),
        m21(m[2][1]),
        m22(m[2][2]),
        m23(m[2][3]),
        m30(m[3][0]),
        m31(m[3][1]),
        m32(m[3][2]),
        m33(m[3][3]) {}
  float m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33;
  void point(float x, float y, float z, float* ox, float* oy, float* oz) const {
    const float a = x * m00 + y * m10 + z * m20 + m30;
    const float b = x * m01 + y * m11 + z * m21 + m31;
    const float c = x * m02 + y * m12 + z * m22 + m32;
    const float w = x * m03 + y * m13 + z * m23 + m33;
    *ox = a / w;
    *oy = b / w;
    *oz = c / w;
  }
  void dir(float x, float y, float z, float* ox, float* oy, float* oz) const {
    *ox = x * m00 + y * m10 + z * m20;
    *oy = x * m01 + y * m11 + z * m21;
    *oz = x * m02 + y * m12 + z * m22;
  }
};

// Per-column cosines and sines: on the stack for the usual grid sizes.
class AngleTable {
 public:
  explicit AngleTable(size_t n) {
    if (n > kInline) heap_.resize(2 * n);
    cos_ = n > kInline ? heap_.data() : inline_.data();
    sin_ = cos_ + n;
  }
  float* cos() { return cos_; }
  float* sin() { return sin_; }

 private:
  static constexpr size_t kInline = 1024;
  std::array<float, 2 * kInline> inline_;
  std::vector<float> heap_;
  float* cos_ = nullptr;
  float* sin_ = nullptr;
};

// A row's results in components (x of P for every column, then y, ...) for up to kChunk
// columns: the loops filling it vectorize, which three-float strides would prevent.
constexpr size_t kChunk = 64;
struct RowChunk {
  float v[9][kChunk];
  // Interleaves columns [0, n) into P, dPds, dPdt (three floats per vertex each); only P
  // without kDerivs.
  template <bool kDerivs>
  void store(size_t n, float* __restrict P, float* __restrict ds, float* __restrict dt) const {
    for (size_t i = 0; i < n; ++i) {
      P[3 * i] = v[0][i];
      P[3 * i + 1] = v[1][i];
      P[3 * i + 2] = v[2][i];
      if (!kDerivs) continue;
      ds[3 * i] = v[3][i];
      ds[3 * i + 1] = v[4][i];
      ds[3 * i + 2] = v[5][i];
      dt[3 * i] = v[6][i];
      dt[3 * i + 1] = v[7][i];
      dt[3 * i + 2] = v[8][i];
    }
  }
};

// One row of a surface of revolution: the profile point (rho, z) and its v-derivative swept
// through the columns' angles (positions only without kDerivs).
template <bool kDerivs>
void revolution_row(const Xform& x, size_t n, const float* cs, const float* sn, float rho, float z,
                    float drho, float dz, float ku, float sv, float* P, float* ds, float* dt) {
  RowChunk r;
  for (size_t i0 = 0; i0 < n; i0 += kChunk) {
    const size_t m = std::min(kChunk, n - i0);
    for (size_t i = 0; i < m; ++i) {
      const float c = cs[i0 + i], s = sn[i0 + i];
      x.point(rho * c, rho * s, z, r.v[0] + i, r.v[1] + i, r.v[2] + i);
      if (!kDerivs) continue;
      x.dir(-rho * s * ku, rho * c * ku, 0 * ku, r.v[3] + i, r.v[4] + i, r.v[5] + i);
      x.dir(drho * c * sv, drho * s * sv, dz * sv, r.v[6] + i, r.v[7] + i, r.v[8] + i);
    }
    r.store<kDerivs>(m, P + 3 * i0, ds + 3 * i0, dt + 3 * i0);
  }
}

// One row of a hyperboloid: the segment point q and its direction d rotated by the columns'
// angles, in eval()'s order of operations (positions only without kDerivs).
template <bool kDerivs>
void hyperboloid_row(const Xform& x, size_t n, const float* cs, const float* sn,
                     const Imath::V3f& q, const Imath::V3f& d, float tmax, float su, float sv,
                     float* P, float* ds, float* dt) {
  const float qx = q.x, qy = q.y, qz = q.z, dx = d.x, dy = d.y, dz = d.z;
  RowChunk r;
  for (size_t i0 = 0; i0 < n; i0 += kChunk) {
    const size_t m = std::min(kChunk, n - i0);
    for (size_t i = 0; i < m; ++i) {
      const float c = cs[i0 + i], s = sn[i0 + i];
      x.point(qx * c - qy * s, qx * s + qy * c, qz, r.v[0] + i, r.v[1] + i, r.v[2] + i);
      if (!kDerivs) continue;
      x.dir(tmax * (-qx * s - qy * c) * su, tmax * (qx * c - qy * s) * su, tmax * 0.0f * su,
            r.v[3] + i, r.v[4] + i, r.v[5] + i);
      x.dir((dx * c - dy * s) * sv, (dx * s + dy * c) * sv, dz * sv, r.v[6] + i, r.v[7] + i,
            r.v[8] + i);
    }
    r.store<kDerivs>(m, P + 3 * i0, ds + 3 * i0, dt + 3 * i0);
  }
}

}  // namespace

void Quadric::eval_grid(int nu, int nv, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const {
  grid(nu, nv, P, dPds, dPdt);
}

void Quadric::position_grid(int nu, int nv, Imath::V3f* P) const {
  grid(nu, nv, P, nullptr, nullptr);
}

void Quadric::grid(int nu, int nv, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const {
  const bool derivs = dPds != nullptr;
  const float u0 = u0_, v0 = v0_;
  const float su = u1_ - u0, sv = v1_ - v0;
  const float tmax = thetamax_rad();
  const Xform x(to_camera_);
  const size_t columns = static_cast<size_t>(nu) + 1;
  AngleTable angles(columns);
  float* const cs = angles.cos();
  float* const sn = angles.sin();
  // Imath's Vec3 is three packed floats: rows are written through float pointers.
  float* const p = &P[0].x;
  float* const ds = derivs ? &dPds[0].x : nullptr;
  float* const dt = derivs ? &dPdt[0].x : nullptr;
  const size_t stride = 3 * columns;
  if (p_.kind == QuadricKind::hyperboloid) {
    // Separable too, but with eval()'s own arithmetic (local s, then u, then the angle), so the
    // grid holds exactly what eval() gives at each vertex.
    for (size_t i = 0; i < columns; ++i) {
      const float theta = (u0 + float(i) / float(nu) * su) * tmax;
      cs[i] = std::cos(theta);
      sn[i] = std::sin(theta);
    }
    const auto& a = p_.a;
    const Imath::V3f p1(a[0], a[1], a[2]), p2(a[3], a[4], a[5]);
    const Imath::V3f d = p2 - p1;
    for (int j = 0; j <= nv; ++j) {
      const Imath::V3f q = p1 + (v0 + float(j) / float(nv) * sv) * d;
      const size_t row = static_cast<size_t>(j) * stride;
      if (derivs)
        hyperboloid_row<true>(x, columns, cs, sn, q, d, tmax, su, sv, p + row, ds + row, dt + row);
      else
        hyperboloid_row<false>(x, columns, cs, sn, q, d, tmax, su, sv, p + row, nullptr, nullptr);
    }
    return;
  }
  // Separable: the angle depends on the column only, the profile on the row only.
  for (size_t i = 0; i < columns; ++i) {
    const float theta = (u0 + su * float(i) / float(nu)) * tmax;
    cs[i] = std::cos(theta);
    sn[i] = std::sin(theta);
  }
  const float ku = tmax * su;
  for (int j = 0; j <= nv; ++j) {
    float rho, z, drho, dz;
    profile(v0 + sv * float(j) / float(nv), &rho, &z, &drho, &dz);
    const size_t row = static_cast<size_t>(j) * stride;
    if (derivs)
      revolution_row<true>(x, columns, cs, sn, rho, z, drho, dz, ku, sv, p + row, ds + row,
                           dt + row);
    else
      revolution_row<false>(x, columns, cs, sn, rho, z, drho, dz, ku, sv, p + row, nullptr,
                            nullptr);
  }
}

Imath::Box3f Quadric::bound() const {
  // Angles covered by this piece.
  const float tmax = thetamax_rad();
  float a0 = u0_ * tmax, a1 = u1_ * tmax;
  if (a0 > a1) std::swap(a0, a1);
  float r0 = 0, r1 = 0, z0 = 0, z1 = 0;
  if (p_.kind == QuadricKind::hyperboloid) {
    // The segment q(v) from p1 to p2: its distance from the axis is convex in v (minimum at the
    // closest point) and its polar angle moves monotonically between the ends.
    const auto& a = p_.a;
    const Imath::V3f p1(a[0], a[1], a[2]), d(a[3] - a[0], a[4] - a[1], a[5] - a[2]);
    const Imath::V3f q0 = p1 + v0_ * d, q1 = p1 + v1_ * d;
    auto rho_at = [&](const Imath::V3f& q) { return std::hypot(q.x, q.y); };
    r0 = std::min(rho_at(q0), rho_at(q1));
    r1 = std::max(rho_at(q0), rho_at(q1));
    const float dd = d.x * d.x + d.y * d.y;
    if (dd > 0) {
      const float vc = -(p1.x * d.x + p1.y * d.y) / dd;
      if (vc > std::min(v0_, v1_) && vc < std::max(v0_, v1_)) r0 = rho_at(p1 + vc * d);
    }
    z0 = std::min(q0.z, q1.z);
    z1 = std::max(q0.z, q1.z);
    const float al0 = std::atan2(q0.y, q0.x);
    float turn = std::atan2(q0.x * q1.y - q0.y * q1.x, q0.x * q1.x + q0.y * q1.y);
    if (r0 <= 0) turn = 2 * std::numbers::pi_v<float>;  // through the axis: no angle bound
    const float al1 = al0 + turn;
    a0 += std::min(al0, al1);
    a1 += std::max(al0, al1);
  } else {
    // The ends, a sphere's equator and at most five torus quarter angles (no heap: a bound is
    // taken for every piece).
    std::array<float, 8> vs{v0_, v1_};
    size_t nvs = 2;
    std::array<float, 4> extra_rho, extra_z;  // profile points given directly
    size_t nextra = 0;
    const float lo = std::min(v0_, v1_), hi = std::max(v0_, v1_);
    auto critical = [&](float phi) {
      const float dphi = phi1_ - phi0_;
      if (dphi == 0) return;
      const float v = (phi - phi0_) / dphi;
      if (v > lo && v < hi && nvs < vs.size()) vs[nvs++] = v;
    };
    if (p_.kind == QuadricKind::sphere) critical(0);
    if (p_.kind == QuadricKind::torus) {
      // The quarter angles inside this piece's φ range (all four once it spans a full turn).
      const float quarter = 0.5f * std::numbers::pi_v<float>;
      const float pa = phi0_ + lo * (phi1_ - phi0_), pb = phi0_ + hi * (phi1_ - phi0_);
      const float f0 = std::min(pa, pb), f1 = std::max(pa, pb);
      if (f1 - f0 >= 4 * quarter) {
        for (int k = 0; k < 4; ++k) {
          const float phi = float(k) * quarter;
          const float rho = p_.a[0] + p_.a[1] * std::cos(phi), z = p_.a[1] * std::sin(phi);
          extra_rho[nextra] = rho;
          extra_z[nextra] = z;
          ++nextra;
        }
      } else {
        const double first = std::ceil(double(f0) / quarter);
        for (int n = 0; n < 5 && (first + n) * quarter <= f1; ++n)
          critical(float((first + n) * quarter));
      }
    }
    bool first = true;
    for (size_t n = 0; n < nvs; ++n) {
      const float v = vs[n];
      float rho, z, drho, dz;
      profile(v, &rho, &z, &drho, &dz);
      if (first) {
        r0 = r1 = rho;
        z0 = z1 = z;
        first = false;
      }
      r0 = std::min(r0, rho);
      r1 = std::max(r1, rho);
      z0 = std::min(z0, z);
      z1 = std::max(z1, z);
    }
    for (size_t k = 0; k < nextra; ++k) {
      r0 = std::min(r0, extra_rho[k]);
      r1 = std::max(r1, extra_rho[k]);
      z0 = std::min(z0, extra_z[k]);
      z1 = std::max(z1, extra_z[k]);
    }
  }
  Imath::Box3f object;
  sector_box(r0, r1, a0, a1, object, z0, z1);
  // A little slack for the rounding of the trigonometry.
  const float pad = 1e-5f * std::max({std::fabs(r1), std::fabs(r0), std::fabs(z0), std::fabs(z1)});
  object.min -= Imath::V3f(pad);
  object.max += Imath::V3f(pad);
  Imath::Box3f camera;
  for (int k = 0; k < 8; ++k) {
    Imath::V3f c((k & 1) ? object.max.x : object.min.x, (k & 2) ? object.max.y : object.min.y,
                 (k & 4) ? object.max.z : object.min.z);
    Imath::V3f out;
    to_camera_.multVecMatrix(c, out);
    camera.extendBy(out);
  }
  return padded(camera);
}

bool make_quadric(const rib::Call& call, const PrimitiveAttributes& attrs, base::Diagnostics& diag,
                  std::vector<std::unique_ptr<Primitive>>& out) {
  QuadricParams params;
  size_t n = 0;
  switch (call.id) {
    case rib::RequestId::Sphere:
      params.kind = QuadricKind::sphere;
      n = 4;
      break;
    case rib::RequestId::Cylinder:
      params.kind = QuadricKind::cylinder;
      n = 4;
      break;
    case rib::RequestId::Cone:
      params.kind = QuadricKind::cone;
      n = 3;
      break;
    case rib::RequestId::Disk:
      params.kind = QuadricKind::disk;
      n = 3;
      break;
    case rib::RequestId::Hyperboloid:
      params.kind = QuadricKind::hyperboloid;
      n = 7;
      break;
    case rib::RequestId::Paraboloid:
      params.kind = QuadricKind::paraboloid;
      n = 4;
      break;
    case rib::RequestId::Torus:
      params.kind = QuadricKind::torus;
      n = 5;
      break;
    default:
      return false;
  }
  std::vector<float> values;
  for (const rib::Arg& arg : call.args) {
    if (arg.kind == rib::ArgKind::float_array)
      values.insert(values.end(), arg.floats.begin(), arg.floats.end());
    else if (arg.kind == rib::ArgKind::real)
      values.push_back(arg.f);
    else if (arg.kind == rib::ArgKind::integer)
      values.push_back(static_cast<float>(arg.i));
  }
  std::string message(call.name());
  if (values.size() != n) {
    message += ": expected " + std::to_string(n) + " arguments, got ";
    message += std::to_string(values.size());
    diag.error(base::ErrorCode::consistency, call.loc, std::move(message));
    return false;
  }
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(values[k])) {
      message += ": argument " + std::to_string(k + 1);
      message += " is not a finite number";
      diag.error(base::ErrorCode::range, call.loc, std::move(message));
      return false;
    }
    params.a[k] = values[k];
  }
  rib::ClassCounts counts;
  counts.varying = counts.vertex = counts.facevarying = 4;
  auto vars = collect_primvars(call, counts, attrs.object_to_camera, attrs.ncolor, diag);
  if (!vars) return false;
  auto shared = make_shared_state(attrs);
  FaceIndices face;
  face.varying = face.facevarying = face.vertex = {0, 1, 2, 3};
  auto prim = std::make_unique<Quadric>(params, attrs.object_to_camera, shared,
                                        face_vars(*vars, var_info(*vars), face));
  // A zero sweep or a zero-size profile has no area: nothing to render.
  Imath::V3f p, du, dv;
  bool area = false;
  for (float v : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
    prim->eval_object(0.5f, v, &p, &du, &dv);
    if (du.cross(dv).length() > 0) area = true;
  }
  if (!area) return true;
  out.push_back(std::move(prim));
  return true;
}

}  // namespace geom
