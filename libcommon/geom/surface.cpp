#include "geom/surface.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

namespace geom {
namespace {

constexpr int kSamples = 5;  // per direction, for the size estimate

// In double: squared lengths of large geometry would overflow a float.
// `ulps`: how many float epsilons of the coordinates a derivative must exceed to count.
// Written without early exits (every test is evaluated and the results or-ed), so the loop
// over a grid in dice() stays free of unpredictable branches; the answer is the same.
inline bool degenerate(const Imath::V3f& n, const Imath::V3f& a, const Imath::V3f& b,
                       const Imath::V3f& p, double ulps = 16) {
  const double la = Imath::V3d(a).length2(), lb = Imath::V3d(b).length2(),
               ln = Imath::V3d(n).length2();
  // !(ln > 0) || !isfinite(ln): NaN fails both comparisons.
  bool bad = !(ln > 0 && ln <= DBL_MAX);
  // A derivative no longer than the rounding of the position it was computed from is noise
  // (a collapsed row split by de Casteljau keeps differences of a few ulps): its cross product
  // points anywhere. Bézier derivatives are differences of control points, so the noise is a
  // few float epsilons of the coordinates' magnitude.
  const float ax = std::fabs(p.x), ay = std::fabs(p.y), az = std::fabs(p.z);
  // std::max's choice, NaN included: the first argument unless a later one is greater.
  float m = ax;
  m = m < ay ? ay : m;
  m = m < az ? az : m;
  const double noise = ulps * FLT_EPSILON * double(m);
  const double noise2 = noise * noise;
  bad |= la <= noise2;
  bad |= lb <= noise2;
  // Parallel or one vanishing derivative: the cross product is mostly rounding noise.
  bad |= ln <= 1e-12 * la * lb;
  bad |= la <= 1e-14 * lb;
  bad |= lb <= 1e-14 * la;
  return bad;
}

}  // namespace

bool orientation_flip(bool orientation_right_handed, const Imath::M44f& object_to_camera) {
  const Imath::M44f& m = object_to_camera;
  const float det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const bool object_right_handed = det < 0;
  return orientation_right_handed != object_right_handed;
}

std::shared_ptr<SurfaceShared> make_shared_state(const PrimitiveAttributes& attrs) {
  auto shared = std::make_shared<SurfaceShared>();
  shared->flip_orientation =
      orientation_flip(attrs.orientation_right_handed, attrs.object_to_camera);
  shared->st = attrs.texture_coordinates;
  shared->bound_padding = std::max(attrs.displacement_bound, 0.0f);
  return shared;
}

Imath::Box3f SurfacePrimitive::padded(Imath::Box3f box) const {
  if (shared_->bound_padding > 0 && !box.isEmpty()) {
    box.min -= Imath::V3f(shared_->bound_padding);
    box.max += Imath::V3f(shared_->bound_padding);
  }
  return box;
}

Imath::V3f SurfacePrimitive::position(float s, float t) const {
  Imath::V3f p, ds, dt;
  eval(s, t, &p, &ds, &dt);
  return p;
}

void SurfacePrimitive::eval_grid(int nu, int nv, Imath::V3f* P, Imath::V3f* dPds,
                                 Imath::V3f* dPdt) const {
  size_t k = 0;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i, ++k)
      eval(float(i) / float(nu), float(j) / float(nv), &P[k], &dPds[k], &dPdt[k]);
}

void SurfacePrimitive::position_grid(int nu, int nv, Imath::V3f* P) const {
  const size_t n = (static_cast<size_t>(nu) + 1) * (static_cast<size_t>(nv) + 1);
  std::vector<Imath::V3f> ds(n), dt(n);
  eval_grid(nu, nv, P, ds.data(), dt.data());
}

RasterSize SurfacePrimitive::estimate(const DiceContext& ctx) const {
  Imath::V2f r[kSamples][kSamples];
  bool ok[kSamples][kSamples];
  Imath::V3f pts[kSamples * kSamples];
  position_grid(kSamples - 1, kSamples - 1, pts);
  for (int j = 0; j < kSamples; ++j)
    for (int i = 0; i < kSamples; ++i) {
      const Imath::V3f& p = pts[j * kSamples + i];
      ok[j][i] = !ctx.perspective || p.z >= ctx.near;
      Imath::V4f h = Imath::V4f(p.x, p.y, p.z, 1) * ctx.camera_to_raster;
      float w = h.w != 0 ? h.w : 1e-30f;
      r[j][i] = Imath::V2f(h.x / w, h.y / w);
    }
  RasterSize size;
  for (int j = 0; j < kSamples; ++j) {
    float lu = 0, lv = 0;
    for (int i = 0; i + 1 < kSamples; ++i) {
      if (ok[j][i] && ok[j][i + 1]) lu += (r[j][i + 1] - r[j][i]).length();
      if (ok[i][j] && ok[i + 1][j]) lv += (r[i + 1][j] - r[i][j]).length();
    }
    size.lu = std::max(size.lu, lu);
    size.lv = std::max(size.lv, lv);
  }
  return size;
}

void SurfacePrimitive::split(const DiceContext& ctx,
                             std::vector<std::unique_ptr<Primitive>>& out) const {
  Measure m;
  m.bound = bound();
  split_measured(ctx, m, out);
}

void SurfacePrimitive::split_measured(const DiceContext& ctx, const Measure& m,
                                      std::vector<std::unique_ptr<Primitive>>& out) const {
  const Imath::Box3f& box = m.bound;
  const bool crossing = ctx.perspective && box.min.z < ctx.near;
  // Halve the direction that is longer on screen; across the eye plane, where raster sizes
  // mean nothing, the one longer in camera space.
  float lu = 0, lv = 0;
  if (crossing) {
    for (float f : {0.0f, 0.5f, 1.0f}) {
      lu = std::max(lu, (position(1, f) - position(0.5f, f)).length() +
                            (position(0.5f, f) - position(0, f)).length());
      lv = std::max(lv, (position(f, 1) - position(f, 0.5f)).length() +
                            (position(f, 0.5f) - position(f, 0)).length());
    }
  } else {
    const RasterSize r = m.has_size ? m.size : estimate(ctx);
    lu = r.lu;
    lv = r.lv;
  }
  const bool along_u = !(lv > lu);
  std::unique_ptr<SurfacePrimitive> lo = clone(), hi = clone();
  split_geometry(along_u, *lo, *hi);
  for (size_t k = 0; k < vars_.data.size(); ++k) {
    if (along_u)
      vars_.data[k].split_u(lo->vars_.data[k], hi->vars_.data[k]);
    else
      vars_.data[k].split_v(lo->vars_.data[k], hi->vars_.data[k]);
  }
  if (along_u) {
    const float mid = 0.5f * (u0_ + u1_);
    lo->u1_ = hi->u0_ = mid;
    lo->lattice_.u1 = hi->lattice_.u0 = lattice_.u0 + (lattice_.u1 - lattice_.u0) / 2;
  } else {
    const float mid = 0.5f * (v0_ + v1_);
    lo->v1_ = hi->v0_ = mid;
    lo->lattice_.v1 = hi->lattice_.v0 = lattice_.v0 + (lattice_.v1 - lattice_.v0) / 2;
  }
  for (SurfacePrimitive* p : {lo.get(), hi.get()}) {
    p->depth_ = depth_ + 1;
    p->eyesplits_ = eyesplits_ + (crossing ? 1 : 0);
  }
  out.push_back(std::move(lo));
  out.push_back(std::move(hi));
}

Imath::V3f SurfacePrimitive::interior_normal(float s, float t) const {
  // A collapsed edge (sphere pole, cone apex, the teapot's lid): take the normal slightly
  // inside the piece, where the surface is regular, moving further in until the derivatives
  // stand well clear of rounding noise (256 ulps: the normal is then good to about 1 %); a
  // piece too small for that takes the first merely non-degenerate one.
  Imath::V3f usable(0, 0, 0);
  for (float step : {1e-4f, 1e-3f, 1e-2f, 1e-1f, 0.5f}) {
    Imath::V3f p, ds, dt;
    eval(s + (0.5f - s) * step, t + (0.5f - t) * step, &p, &ds, &dt);
    Imath::V3f m = ds.cross(dt);
    if (!degenerate(m, ds, dt, p, 256)) return m;
    if (usable.length2() == 0 && !degenerate(m, ds, dt, p)) usable = m;
  }
  if (usable.length2() > 0) return usable;
  Imath::V3f f = fallback_normal();
  if (f.length() > 0) return f;
  // Nothing better: face the camera, so shading stays finite.
  return Imath::V3f(0, 0, -1);
}

namespace {

// One row of the parameters: u, and s, t from the TextureCoordinates at (u, v).
void param_row(int nu, float u0, float su, float v, const std::array<float, 8>& st,
               float* __restrict gu, float* __restrict gs, float* __restrict gt) {
  const float st0 = st[0], st1 = st[1], st2 = st[2], st3 = st[3], st4 = st[4], st5 = st[5],
              st6 = st[6], st7 = st[7];
  const float fnu = float(nu);
  for (int i = 0; i <= nu; ++i) {
    const float u = u0 + float(i) / fnu * su;
    gu[i] = u;
    const float w00 = (1 - u) * (1 - v), w10 = u * (1 - v), w01 = (1 - u) * v, w11 = u * v;
    gs[i] = w00 * st0 + w10 * st2 + w01 * st4 + w11 * st6;
    gt[i] = w00 * st1 + w10 * st3 + w01 * st5 + w11 * st7;
  }
}

}  // namespace

Grid SurfacePrimitive::dice(int nu, int nv) const {
  nu = std::max(nu, 1);
  nv = std::max(nv, 1);
  Grid g;
  g.resize(nu + 1, nv + 1);
  g.flip_orientation = shared_->flip_orientation;
  // Locals, not members: the stores into the grid's float arrays could otherwise alias them
  // and force a reload per vertex.
  const float u0 = u0_, v0 = v0_;
  const float su = u1_ - u0, sv = v1_ - v0;
  const float du = su / float(nu), dv = sv / float(nv);
  const size_t usize = static_cast<size_t>(nu) + 1, n = g.size();
  // dPds, dPdt land in dPdu, dPdv and are rescaled to the primitive's (u, v) below.
  eval_grid(nu, nv, g.P.data(), g.dPdu.data(), g.dPdv.data());
  const float inv_su = su != 0 ? 1 / su : 1, inv_sv = sv != 0 ? 1 / sv : 1;
  const float sign = ((su < 0) != (sv < 0)) != shared_->flip_orientation ? -1.0f : 1.0f;
  const float nscale = sign * std::fabs(inv_su * inv_sv);
  // Ng = dPds × dPdt wherever that is sound; the few vertices where it is not (collapsed
  // edges) are marked and get their normal from the interior afterwards.
  Imath::V3f* const P = g.P.data();
  Imath::V3f* const Ng = g.Ng.data();
  Imath::V3f* const N = g.N.data();
  Imath::V3f* const dPdu = g.dPdu.data();
  Imath::V3f* const dPdv = g.dPdv.data();
  bool any_degenerate = false;
  for (size_t k = 0; k < n; ++k) {
    const Imath::V3f c = dPdu[k].cross(dPdv[k]);
    Ng[k] = c;
    const bool bad = degenerate(c, dPdu[k], dPdv[k], P[k]);
    // Marked by a NaN in N (overwritten below), so no separate array is needed.
    N[k].x = bad ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
    any_degenerate |= bad;
  }
  if (any_degenerate) {
    for (size_t k = 0; k < n; ++k) {
      if (!std::isnan(N[k].x)) continue;
      const size_t i = k % usize, j = k / usize;
      Ng[k] = interior_normal(float(i) / float(nu), float(j) / float(nv));
    }
  }
  for (size_t k = 0; k < n; ++k) {
    const Imath::V3f m = Ng[k] * nscale;
    Ng[k] = m;
    N[k] = m;
    dPdu[k] = dPdu[k] * inv_su;
    dPdv[k] = dPdv[k] * inv_sv;
  }
  for (int j = 0; j <= nv; ++j) {
    const float t = float(j) / float(nv);
    const size_t row = static_cast<size_t>(j) * usize;
    param_row(nu, u0, su, v0 + t * sv, shared_->st, g.u.data() + row, g.s.data() + row,
              g.t.data() + row);
    std::fill_n(g.v.data() + row, usize, v0 + t * sv);
  }
  std::fill(g.du.begin(), g.du.end(), du);
  std::fill(g.dv.begin(), g.dv.end(), dv);
  fill_vars(g, nu, nv);
  return g;
}

void SurfacePrimitive::fill_vars(Grid& g, int nu, int nv) const {
  if (!vars_.info) return;
  const auto& info = *vars_.info;
  std::vector<float> buffer;
  for (size_t k = 0; k < info.size(); ++k) {
    const VarInfo& vi = info[k];
    GridVar var;
    var.name = vi.name;
    var.type = vi.type;
    var.storage = vi.storage;
    var.components = vi.components;
    if (vi.type == rib::ParamType::string) {
      var.strings = vars_.strings[k];
      g.vars.push_back(std::move(var));
      continue;
    }
    const BezierData& b = vars_.data[k];
    var.varying = !(b.nu == 1 && b.nv == 1);
    if (!var.varying) {
      var.values = b.cp;
    } else {
      var.values.resize(g.size() * vi.components);
      b.eval_grid(nu, nv, var.values.data());
    }
    // The standard names feed the grid's own arrays.
    const bool normal3 = vi.components == 3 &&
                         (vi.type == rib::ParamType::normal || vi.type == rib::ParamType::vector ||
                          vi.type == rib::ParamType::point);
    if ((vi.name == "N" || vi.name == "Np") && normal3) {
      for (size_t n = 0; n < g.size(); ++n) {
        const float* e = var.at(n);
        g.N[n] = Imath::V3f(e[0], e[1], e[2]);
      }
      g.user_normals = true;
      continue;
    }
    if ((vi.name == "s" || vi.name == "t") && vi.components == 1) {
      auto& dst = vi.name == "s" ? g.s : g.t;
      for (size_t n = 0; n < g.size(); ++n) dst[n] = var.at(n)[0];
      continue;
    }
    if (vi.name == "st" && vi.components == 2) {
      for (size_t n = 0; n < g.size(); ++n) {
        g.s[n] = var.at(n)[0];
        g.t[n] = var.at(n)[1];
      }
      continue;
    }
    g.vars.push_back(std::move(var));
  }
}

}  // namespace geom
