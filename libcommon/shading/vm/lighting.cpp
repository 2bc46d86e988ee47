// The lighting functions (shading.md 2.5) and message passing (1.12): the ShaderHooks side of
// the Machine. The lights themselves are run by the Environment (grid_runner.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "math/bit_select.h"
#include "shading/vm/machine.h"

namespace shading::vm {

namespace {

float dot3(const float* a, const float* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void normalize3(const float* a, float* out) {
  const float len = std::sqrt(dot3(a, a));
  const float k = len > 0.0f ? 1.0f / len : 0.0f;
  out[0] = a[0] * k;
  out[1] = a[1] * k;
  out[2] = a[2] * k;
}

float lobe_exponent(builtins::SpecularModel model, float roughness) {
  const float r = std::max(roughness, 1e-6f);
  switch (model) {
    case builtins::SpecularModel::ri:
      return 1.0f / r;
    case builtins::SpecularModel::pixie:
      return 10.0f / r;
    case builtins::SpecularModel::prman:
      break;
  }
  return 8.0f / r;
}

void zero_result(const builtins::CallContext& ctx, const builtins::Value& result) {
  for (int i = 0; i < ctx.count; ++i) {
    if (!ctx.active(i)) continue;
    float* r = result.at(i);
    r[0] = r[1] = r[2] = 0.0f;
  }
}

enum LobeKind { kDiffuse, kSpecular, kPhong };

// r += (w · f) · Cl, the light's contribution at one point.
inline void accumulate(float* r, const float* cl, float w, float f) {
  const float k = w * f;
  r[0] += k * cl[0];
  r[1] += k * cl[1];
  r[2] += k * cl[2];
}

}  // namespace

void Machine::ambient(builtins::CallContext& ctx, const builtins::Value& result) {
  zero_result(ctx, result);
  if (opt_.environment == nullptr) return;
  // Grown, never shrunk: resize() after a smaller grid would zero the difference again.
  if (scratch_f_.size() < static_cast<size_t>(npoints_) * 3) {
    scratch_f_.resize(static_cast<size_t>(npoints_) * 3);
  }
  if (!opt_.environment->ambient(global(Global::P), ctx.mask, scratch_f_.data())) return;
  for (int i = 0; i < ctx.count; ++i) {
    if (!ctx.active(i)) continue;
    const float* a = scratch_f_.data() + 3 * i;
    float* r = result.at(i);
    r[0] = a[0];  // not std::copy_n: that is a call of memmove per point here
    r[1] = a[1];
    r[2] = a[2];
  }
}

namespace {

// One light's contribution to the result at the running points (ctx.mask) it reaches, for one
// lobe kind (a template argument, so each kind gets its own loop without per-point branches on
// it).
template <int Kind>
void add_light(const builtins::CallContext& ctx, const builtins::Value& result,
               const LightSample& ls, const float* nn, const float* vn,
               const builtins::Value& param, float w) {
  for (int i = 0; i < ctx.count; ++i) {
    if ((ctx.mask != nullptr && !ctx.mask[i]) || !ls.lit[i]) continue;
    const float* Ln = ls.Ln + 3 * i;
    const float* Nn = nn + 3 * i;
    const float cosine = dot3(Ln, Nn);
    if (cosine < 0.0f) continue;  // outside the PI/2 cone about N
    float f = 0.0f;
    if constexpr (Kind == kDiffuse) {
      f = cosine;
    } else if constexpr (Kind == kSpecular) {
      const float* Vn = vn + 3 * i;
      const float h[3] = {Ln[0] + Vn[0], Ln[1] + Vn[1], Ln[2] + Vn[2]};
      const float hl = std::sqrt(dot3(h, h));
      const float nh = hl > 0.0f ? dot3(Nn, h) / hl : 0.0f;
      const float b = std::max(0.0f, nh);
      f = std::pow(b, lobe_exponent(ctx.specular_model, param.at(i)[0]));
    } else {
      // R = reflect(-V, N) = -V + 2 (V.N) N
      const float* Vn = vn + 3 * i;
      const float p = param.at(i)[0];
      const float d = dot3(Vn, Nn);
      const float R[3] = {-Vn[0] + 2 * d * Nn[0], -Vn[1] + 2 * d * Nn[1], -Vn[2] + 2 * d * Nn[2]};
      f = std::pow(std::max(0.0f, dot3(R, Ln)), p);
    }
    accumulate(result.at(i), ls.Cl + 3 * i, w, f);
  }
}

using math::or_zero;
using math::pick;

// add_light<kSpecular> for a uniform exponent, in two passes: the cosines and lobe bases of every
// point first, without branches (the compiler vectorizes it; the same operations in the same
// order as the one-point loop, so the same floats; what it computes at points that do not run
// is never read), then the powers and sums at the points that run. `scratch`: 3 × ctx.count
// floats. Bases under `below` give exactly 0 (specular_zero_below).
void add_specular(const builtins::CallContext& ctx, const builtins::Value& result,
                  const LightSample& ls, const float* __restrict nn, const float* __restrict vn,
                  float w, float exponent, float below, float* __restrict scratch) {
  const int n = ctx.count;
  float* __restrict cosines = scratch;
  float* __restrict bases = scratch + n;
  const float* __restrict ln = ls.Ln;
  for (int i = 0; i < n; ++i) {
    const float* Ln = ln + 3 * i;
    const float* Nn = nn + 3 * i;
    const float* Vn = vn + 3 * i;
    cosines[i] = Ln[0] * Nn[0] + Ln[1] * Nn[1] + Ln[2] * Nn[2];
    const float h0 = Ln[0] + Vn[0], h1 = Ln[1] + Vn[1], h2 = Ln[2] + Vn[2];
    const float hl = std::sqrt(h0 * h0 + h1 * h1 + h2 * h2);
    const float nh = or_zero(hl > 0.0f, (Nn[0] * h0 + Nn[1] * h1 + Nn[2] * h2) / hl);
    bases[i] = 0.0f < nh ? nh : 0.0f;  // std::max(0.0f, nh)
  }
  if (ctx.mask == nullptr && result.stride == 3) {
    // Every point runs: the powers where they are needed, then the sums of every point without
    // branches (vectorized; a point the light does not reach keeps its sum).
    float* __restrict powers = scratch + 2 * n;
    const uint8_t* lit = ls.lit;
    for (int i = 0; i < n; ++i) {
      const bool on = lit[i] && !(cosines[i] < 0.0f) && !(bases[i] < below);
      powers[i] = on ? std::pow(bases[i], exponent) : 0.0f;
    }
    const float* __restrict cl = ls.Cl;
    float* __restrict r = result.f;
    for (int i = 0; i < n; ++i) {
      const bool on = (lit[i] != 0) & !(cosines[i] < 0.0f);  // & : no branch
      const float k = w * powers[i];
      const float r0 = r[3 * i] + k * cl[3 * i];
      const float r1 = r[3 * i + 1] + k * cl[3 * i + 1];
      const float r2 = r[3 * i + 2] + k * cl[3 * i + 2];
      r[3 * i] = pick(on, r0, r[3 * i]);
      r[3 * i + 1] = pick(on, r1, r[3 * i + 1]);
      r[3 * i + 2] = pick(on, r2, r[3 * i + 2]);
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    if ((ctx.mask != nullptr && !ctx.mask[i]) || !ls.lit[i]) continue;
    if (cosines[i] < 0.0f) continue;  // outside the PI/2 cone about N
    const float b = bases[i];
    accumulate(result.at(i), ls.Cl + 3 * i, w, b < below ? 0.0f : std::pow(b, exponent));
  }
}

// add_light<kDiffuse> when every point runs and the result is varying: the same sums without
// branches (vectorized); a point outside the light or its cone keeps its sum.
void add_diffuse_everywhere(int n, float* __restrict r, const LightSample& ls,
                            const float* __restrict nn, float w) {
  const float* __restrict ln = ls.Ln;
  const float* __restrict cl = ls.Cl;
  const uint8_t* lit = ls.lit;
  for (int i = 0; i < n; ++i) {
    const float* Ln = ln + 3 * i;
    const float* Nn = nn + 3 * i;
    const float cosine = Ln[0] * Nn[0] + Ln[1] * Nn[1] + Ln[2] * Nn[2];
    const bool on = (lit[i] != 0) & !(cosine < 0.0f);  // & : no branch
    // Written out rather than shared with add_specular's loop: through an inline helper GCC
    // 12 versions this loop for aliasing instead of vectorizing it outright.
    const float k = w * cosine;
    const float r0 = r[3 * i] + k * cl[3 * i];
    const float r1 = r[3 * i + 1] + k * cl[3 * i + 1];
    const float r2 = r[3 * i + 2] + k * cl[3 * i + 2];
    r[3 * i] = pick(on, r0, r[3 * i]);
    r[3 * i + 1] = pick(on, r1, r[3 * i + 1]);
    r[3 * i + 2] = pick(on, r2, r[3 * i + 2]);
  }
}

// Unit vectors of `count` points of a varying triple (normalize3 of each), without branches.
void normalize_all(const float* __restrict a, float* __restrict out, int count) {
  for (int i = 0; i < count; ++i) {
    const float* p = a + 3 * i;
    const float len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const float k = or_zero(len > 0.0f, 1.0f / len);
    out[3 * i] = p[0] * k;
    out[3 * i + 1] = p[1] * k;
    out[3 * i + 2] = p[2] * k;
  }
}

}  // namespace

float specular_zero_below(float exponent) {
  // powf(x, e) is 0 once e * log2(x) <= -150 (glibc's powf returns its underflow there; the
  // exact value is below half the smallest denormal). The bound keeps 10 binades of margin for
  // the rounding of the bound itself and of powf's internal log, so every base below it gets
  // exactly the 0 powf would return.
  if (!(exponent > 0.0f) || !std::isfinite(exponent)) return 0.0f;
  return static_cast<float>(std::exp2(-160.0 / static_cast<double>(exponent)));
}

void Machine::light_loop(builtins::CallContext& ctx, const builtins::Value& result,
                         const builtins::Value& N, int kind, const builtins::Value& V,
                         const builtins::Value& param) {
  zero_result(ctx, result);
  Environment* env = opt_.environment;
  if (env == nullptr) return;
  const builtins::Value position = global(Global::P);
  const int nlights = env->light_count();
  // Unit N and V once per point, not once per light.
  // Grown, never shrunk (see ambient()); every value is written before it is read.
  if (scratch_f_.size() < static_cast<size_t>(ctx.count) * 9) {
    scratch_f_.resize(static_cast<size_t>(ctx.count) * 9);
  }
  float* nn = scratch_f_.data();
  float* vn = nn + static_cast<size_t>(ctx.count) * 3;
  float* more = vn + static_cast<size_t>(ctx.count) * 3;
  // Varying N and V of every point: all points at once, those that do not run too (their
  // values are never read); uniform ones point by point.
  const bool flat_n = N.stride == 3 && ctx.count == npoints_;
  const bool flat_v = kind == kDiffuse || (V.stride == 3 && ctx.count == npoints_);
  if (flat_n) normalize_all(N.f, nn, ctx.count);
  if (kind != kDiffuse && flat_v) normalize_all(V.f, vn, ctx.count);
  if (!flat_n || !flat_v) {
    for (int i = 0; i < ctx.count; ++i) {
      if (!ctx.active(i)) continue;
      if (!flat_n) normalize3(N.at(i), nn + 3 * i);
      if (!flat_v) normalize3(V.at(i), vn + 3 * i);
    }
  }
  // The lobe exponent of a uniform roughness, and the bases whose power is 0, once per call.
  float exponent0 = 0.0f, below = 0.0f;
  if (kind == kSpecular) {
    exponent0 = lobe_exponent(ctx.specular_model, param.at(0)[0]);
    below = specular_zero_below(exponent0);
  }
  for (int li = 0; li < nlights; ++li) {
    const float w =
        kind == kDiffuse ? env->light_diffuse_weight(li) : env->light_specular_weight(li);
    if (w == 0.0f) continue;
    const LightSample* ls = env->light(li, position);
    if (ls == nullptr) continue;
    switch (kind) {
      case kDiffuse:
        if (ctx.mask == nullptr && result.stride == 3) {
          add_diffuse_everywhere(ctx.count, result.f, *ls, nn, w);
        } else {
          add_light<kDiffuse>(ctx, result, *ls, nn, vn, param, w);
        }
        break;
      case kSpecular:
        if (param.stride == 0) {
          add_specular(ctx, result, *ls, nn, vn, w, exponent0, below, more);
        } else {
          add_light<kSpecular>(ctx, result, *ls, nn, vn, param, w);
        }
        break;
      default:
        add_light<kPhong>(ctx, result, *ls, nn, vn, param, w);
        break;
    }
  }
}

void Machine::diffuse(builtins::CallContext& ctx, const builtins::Value& result,
                      const builtins::Value& N) {
  light_loop(ctx, result, N, kDiffuse, N, N);
}

void Machine::specular(builtins::CallContext& ctx, const builtins::Value& result,
                       const builtins::Value& N, const builtins::Value& V,
                       const builtins::Value& roughness) {
  light_loop(ctx, result, N, kSpecular, V, roughness);
}

void Machine::phong(builtins::CallContext& ctx, const builtins::Value& result,
                    const builtins::Value& N, const builtins::Value& V,
                    const builtins::Value& size) {
  light_loop(ctx, result, N, kPhong, V, size);
}

namespace {

bool types_match(const TypeSpec& have, const TypeSpec& want) {
  if (have.array_length != want.array_length) return false;
  if (have.type == want.type) return true;
  return is_point_like(have.type) && is_point_like(want.type);
}

}  // namespace

void Machine::message(builtins::CallContext& ctx, std::string_view function,
                      const builtins::Value& result, const builtins::Value& name,
                      const builtins::Value& out) {
  Machine* target = nullptr;
  if (function == "lightsource") {
    target = current_light_;
  } else if (opt_.environment != nullptr &&
             (function == "surface" || function == "displacement" || function == "atmosphere")) {
    target = opt_.environment->shader(function);
  }
  for (int i = 0; i < ctx.count; ++i) {
    if (!ctx.active(i)) continue;
    float found = 0.0f;
    if (target != nullptr) {
      const int p = target->program().find_param(name.str(i));
      if (p >= 0) {
        const int sym = target->program().params[p].symbol;
        const builtins::Value src = target->value(sym);
        if (types_match(src.type, out.type)) {
          found = 1.0f;
          // The source may have another grid size (it should not); read point 0 then.
          const int j = (src.type.is_varying() && i < target->npoints()) ? i : 0;
          if (out.type.type == Type::string) {
            const int len = std::max(1, out.type.array_length);
            std::string* d = out.s + (out.type.is_varying() ? i * len : 0);
            const std::string* s = src.s + (src.type.is_varying() ? j * len : 0);
            std::copy_n(s, len, d);
          } else {
            std::copy_n(src.at(j), out.type.floats(), out.at(i));
          }
        }
      }
    }
    result.at(i)[0] = found;
  }
}

std::string Machine::shader_name(std::string_view type) {
  if (type.empty()) return program().name;
  Machine* m = nullptr;
  if (type == "lightsource") {
    m = current_light_;
  } else if (opt_.environment != nullptr) {
    m = opt_.environment->shader(type);
  }
  return m != nullptr ? m->program().name : std::string();
}

}  // namespace shading::vm
