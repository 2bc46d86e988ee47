#include "geom/patches.h"

#include <cmath>

#include "rib/class_counts.h"

namespace geom {
namespace {

float safe_w(float w) {
  if (std::fabs(w) >= 1e-30f) return w;
  return w < 0 ? -1e-30f : 1e-30f;
}

}  // namespace

BezierPatch::BezierPatch(BezierData hull, std::shared_ptr<const SurfaceShared> shared,
                         FaceVars vars, float u0, float u1, float v0, float v1, Imath::V3f fallback)
    : SurfacePrimitive(std::move(shared), std::move(vars)),
      hull_(std::move(hull)),
      fallback_(fallback) {
  u0_ = u0;
  u1_ = u1;
  v0_ = v0;
  v1_ = v1;
}

std::unique_ptr<SurfacePrimitive> BezierPatch::clone() const {
  return std::make_unique<BezierPatch>(*this);
}

void BezierPatch::split_geometry(bool along_u, SurfacePrimitive& lo, SurfacePrimitive& hi) const {
  auto& l = static_cast<BezierPatch&>(lo);
  auto& h = static_cast<BezierPatch&>(hi);
  if (along_u)
    hull_.split_u(l.hull_, h.hull_);
  else
    hull_.split_v(l.hull_, h.hull_);
}

Imath::Box3f BezierPatch::bound() const {
  Imath::Box3f box;
  bool positive = true;
  for (int j = 0; j < hull_.nv; ++j)
    for (int i = 0; i < hull_.nu; ++i) {
      const float* c = hull_.point(i, j);
      if (!(c[3] > 0)) positive = false;
      const float w = safe_w(c[3]);
      box.extendBy(Imath::V3f(c[0] / w, c[1] / w, c[2] / w));
    }
  if (!positive) {
    // Weights of both signs: the projected hull says nothing; sample densely instead.
    box.makeEmpty();
    constexpr int n = 16;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) box.extendBy(position(float(i) / n, float(j) / n));
    Imath::V3f pad = 0.01f * box.size();
    box.min -= pad;
    box.max += pad;
  }
  return padded(box);
}

Imath::V3f BezierPatch::position(float s, float t) const {
  float h[4];
  hull_.eval(s, t, h);
  const float w = safe_w(h[3]);
  return Imath::V3f(h[0] / w, h[1] / w, h[2] / w);
}

void BezierPatch::eval(float s, float t, Imath::V3f* P, Imath::V3f* dPds, Imath::V3f* dPdt) const {
  float h[4], hs[4], ht[4];
  hull_.eval(s, t, h, hs, ht);
  const float w = safe_w(h[3]);
  const Imath::V3f p(h[0] / w, h[1] / w, h[2] / w);
  *P = p;
  // d(x/w) = (dx - p dw) / w
  *dPds = (Imath::V3f(hs[0], hs[1], hs[2]) - p * hs[3]) / w;
  *dPdt = (Imath::V3f(ht[0], ht[1], ht[2]) - p * ht[3]) / w;
}

void BezierPatch::eval_grid(int nu, int nv, Imath::V3f* P, Imath::V3f* dPds,
                            Imath::V3f* dPdt) const {
  const size_t n = static_cast<size_t>(nu + 1) * static_cast<size_t>(nv + 1);
  std::vector<float> h(4 * n), hs(4 * n), ht(4 * n);
  hull_.eval_grid(nu, nv, h.data(), hs.data(), ht.data());
  for (size_t k = 0; k < n; ++k) {
    const float* a = &h[4 * k];
    const float* b = &hs[4 * k];
    const float* c = &ht[4 * k];
    const float w = safe_w(a[3]), iw = 1 / w;
    const Imath::V3f p(a[0] * iw, a[1] * iw, a[2] * iw);
    P[k] = p;
    dPds[k] = (Imath::V3f(b[0], b[1], b[2]) - p * b[3]) * iw;
    dPdt[k] = (Imath::V3f(c[0], c[1], c[2]) - p * c[3]) * iw;
  }
}

bool make_patches(const rib::Call& call, const PrimitiveAttributes& attrs, base::Diagnostics& diag,
                  std::vector<std::unique_ptr<Primitive>>& out) {
  auto fail = [&](base::ErrorCode code, const std::string& what) {
    std::string message(call.name());
    message += ": ";
    message += what;
    diag.error(code, call.loc, std::move(message));
    return false;
  };
  const bool mesh = call.id == rib::RequestId::PatchMesh;
  const std::string& type = call.args[0].s;
  const bool cubic = type == "bicubic";
  if (!cubic && type != "bilinear")
    return fail(base::ErrorCode::badtoken, "unknown patch type \"" + type + "\"");
  const int nu = mesh ? call.args[1].i : (cubic ? 4 : 2);
  const int nv = mesh ? call.args[3].i : (cubic ? 4 : 2);
  const bool uper = mesh && call.args[2].s == "periodic";
  const bool vper = mesh && call.args[4].s == "periodic";
  rib::BasisSteps steps{attrs.ubasis.step, attrs.vbasis.step, true};
  std::string error;
  base::ErrorCode code = base::ErrorCode::none;
  auto counts = rib::primitive_counts(call, steps, &error, &code);
  if (!counts) return fail(code, error);
  if (nu < 1 || nv < 1) return fail(base::ErrorCode::consistency, "empty patch mesh");
  const size_t npoints = static_cast<size_t>(nu) * static_cast<size_t>(nv);

  // Check the sizes before allocating anything from the counts in the file.
  const rib::Param* P = call.find("P");
  const rib::Param* Pw = call.find("Pw");
  const rib::Param* Pz = call.find("Pz");
  const bool have_p = P && P->floats.size() == npoints * 3;
  const bool have_pw = !have_p && Pw && Pw->floats.size() == npoints * 4;
  const bool have_pz = !have_p && !have_pw && Pz && Pz->floats.size() == npoints;
  if (!have_p && !have_pw && !have_pz)
    return fail(base::ErrorCode::missingdata,
                "needs " + std::to_string(npoints) + " positions in \"P\", \"Pw\" or \"Pz\"");
  // Homogeneous object-space control points.
  std::vector<float> hp(npoints * 4);
  const bool rational = have_pw;
  if (have_p) {
    for (size_t k = 0; k < npoints; ++k) {
      for (size_t c = 0; c < 3; ++c) hp[4 * k + c] = P->floats[3 * k + c];
      hp[4 * k + 3] = 1;
    }
  } else if (have_pw) {
    hp = Pw->floats;
  } else {
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const size_t k = static_cast<size_t>(j) * nu + i;
        hp[4 * k] = nu > 1 ? float(i) / float(nu - 1) : 0;
        hp[4 * k + 1] = nv > 1 ? float(j) / float(nv - 1) : 0;
        hp[4 * k + 2] = Pz->floats[k];
        hp[4 * k + 3] = 1;
      }
  }
  for (size_t k = 0; k < npoints; ++k) {
    for (size_t c = 0; c < 4; ++c)
      if (!std::isfinite(hp[4 * k + c]))
        return fail(base::ErrorCode::range, "position " + std::to_string(k) + " is not finite");
  }
  auto vars = collect_primvars(call, *counts, attrs.object_to_camera, attrs.ncolor, diag);
  if (!vars) return false;
  auto info = var_info(*vars);
  auto shared = make_shared_state(attrs);

  const int ustep = cubic ? attrs.ubasis.step : 1;
  const int vstep = cubic ? attrs.vbasis.step : 1;
  int nup, nvp;
  if (!mesh) {
    nup = nvp = 1;  // a single Patch has one segment whatever the steps say
  } else if (cubic) {
    nup = uper ? nu / ustep : (nu - 4) / ustep + 1;
    nvp = vper ? nv / vstep : (nv - 4) / vstep + 1;
  } else {
    nup = uper ? nu : nu - 1;
    nvp = vper ? nv : nv - 1;
  }
  // Varying values sit at the patch corners: nup(+1) × nvp(+1) of them.
  const int vary_u = uper ? nup : nup + 1;
  const int vary_v = vper ? nvp : nvp + 1;
  const Mat4 cu = to_bezier(attrs.ubasis), cv = to_bezier(attrs.vbasis);
  auto point = [&](int i, int j) {
    return static_cast<int64_t>(j % nv) * nu + static_cast<int64_t>(i % nu);
  };
  std::vector<std::unique_ptr<Primitive>> made;
  for (int pj = 0; pj < nvp; ++pj) {
    for (int pi = 0; pi < nup; ++pi) {
      FaceIndices face;
      face.uniform = static_cast<int64_t>(pj) * nup + pi;
      auto vcorner = [&](int di, int dj) {
        return static_cast<int64_t>((pj + dj) % vary_v) * vary_u + (pi + di) % vary_u;
      };
      face.varying = {vcorner(0, 0), vcorner(1, 0), vcorner(0, 1), vcorner(1, 1)};
      for (size_t k = 0; k < 4; ++k) face.facevarying[k] = 4 * face.uniform + int64_t(k);
      BezierData hull;
      if (cubic) {
        face.vertex_cubic = true;
        face.cu = &cu;
        face.cv = &cv;
        std::array<const float*, 16> g{};
        for (int l = 0; l < 4; ++l)
          for (int k = 0; k < 4; ++k) {
            const int64_t idx = point(pi * ustep + k, pj * vstep + l);
            face.vertex16[static_cast<size_t>(4 * l + k)] = idx;
            g[static_cast<size_t>(4 * l + k)] = hp.data() + 4 * idx;
          }
        hull = bicubic(g, 4, cu, cv);
      } else {
        face.vertex = {point(pi, pj), point(pi + 1, pj), point(pi, pj + 1), point(pi + 1, pj + 1)};
        face.varying = face.vertex;
        hull =
            BezierData::bilinear(hp.data() + 4 * face.vertex[0], hp.data() + 4 * face.vertex[1],
                                 hp.data() + 4 * face.vertex[2], hp.data() + 4 * face.vertex[3], 4);
      }
      // Cartesian points interpolate x, y, z with the basis and keep w = 1 (a basis need not sum
      // to one: power, custom matrices); only "Pw" interpolates the weights. Then to camera
      // space, exact for Bézier control points even under a projective transformation.
      for (int j = 0; j < hull.nv; ++j)
        for (int i = 0; i < hull.nu; ++i) {
          float* c = hull.point(i, j);
          if (!rational) c[3] = 1;
          Imath::V4f h = Imath::V4f(c[0], c[1], c[2], c[3]) * attrs.object_to_camera;
          c[0] = h.x;
          c[1] = h.y;
          c[2] = h.z;
          c[3] = h.w;
        }
      auto patch = std::make_unique<BezierPatch>(
          std::move(hull), shared, face_vars(*vars, info, face), float(pi) / nup,
          float(pi + 1) / nup, float(pj) / nvp, float(pj + 1) / nvp);
      // Cells of 2^40 lattice units: meshes up to 2^22 patches a side fit in int64 (larger
      // ones keep one cell per patch and are not grouped, see group_surfaces).
      if (nup < (1 << 22) && nvp < (1 << 22)) patch->set_lattice_cell(pi, pj);
      made.push_back(std::move(patch));
    }
  }
  for (auto& m : made) out.push_back(std::move(m));
  return true;
}

}  // namespace geom
