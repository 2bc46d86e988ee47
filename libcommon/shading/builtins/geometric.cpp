// The geometric builtins of shading.md 2.2 (transforms and depth are in transforms.cpp; area
// and calculatenormal, which read the grid, in derivatives.cpp).
#include <cmath>
#include <limits>

#include "math/bit_select.h"
#include "shading/builtins/families.h"
#include "shading/builtins/kernel_util.h"

namespace shading::builtins {

namespace {

using namespace detail;
using Imath::V3f;

template <int C>
void k_getcomp(CallContext& ctx, const Value* a, int) {
  for_each_point(ctx, [&](int i) { a[0].at(i)[0] = a[1].at(i)[C]; });
}

template <int C>
void k_setcomp_fixed(CallContext& ctx, const Value* a, int) {
  for_each_point(ctx, [&](int i) { a[0].at(i)[C] = a[1].at(i)[0]; });
}

void k_comp(CallContext& ctx, const Value* a, int) {
  bool bad = false;
  for_each_point(
      ctx, [&](int i) { a[0].at(i)[0] = a[1].at(i)[component_index(a[2].at(i)[0], 3, bad)]; });
  report_index(ctx, bad, "comp");
}

void k_setcomp(CallContext& ctx, const Value* a, int) {
  bool bad = false;
  for_each_point(
      ctx, [&](int i) { a[0].at(i)[component_index(a[1].at(i)[0], 3, bad)] = a[2].at(i)[0]; });
  report_index(ctx, bad, "setcomp");
}

void k_length(CallContext& ctx, const Value* a, int) {
  for_each_point(ctx, [&](int i) { a[0].at(i)[0] = load3(a[1].at(i)).length(); });
}

// REC: the zero vector normalizes to zero.
V3f normalized(const V3f& v) {
  const float l = v.length();
  return l > 0 ? v / l : V3f(0, 0, 0);
}

using math::or_zero;

// Every point runs and both operands are varying triples of their own storage.
bool flat_triples(const CallContext& ctx, const Value& out, const Value& in) {
  return ctx.mask == nullptr && ctx.count == ctx.npoints && out.stride == 3 && in.stride == 3 &&
         out.f != in.f;
}

void k_normalize(CallContext& ctx, const Value* a, int) {
  if (!flat_triples(ctx, a[0], a[1])) {
    for_each_point(ctx, [&](int i) { store3(a[0].at(i), normalized(load3(a[1].at(i)))); });
    return;
  }
  // normalized() of the whole grid without branches (vectorized): v / |v|, the same operations
  // in the same order. Imath's length() takes another path below 2 * FLT_MIN (and NaN takes
  // neither): those points are done again by normalized() itself.
  const float* __restrict src = a[1].f;
  float* __restrict dst = a[0].f;
  constexpr float kTiny = 2.0f * std::numeric_limits<float>::min();
  int tiny = 0;
  for (int i = 0; i < ctx.count; ++i) {
    const float x = src[3 * i], y = src[3 * i + 1], z = src[3 * i + 2];
    const float l2 = x * x + y * y + z * z;
    const float l = std::sqrt(l2);
    const bool keep = l > 0.0f;
    dst[3 * i] = or_zero(keep, x / l);
    dst[3 * i + 1] = or_zero(keep, y / l);
    dst[3 * i + 2] = or_zero(keep, z / l);
    tiny |= static_cast<int>(l2 < kTiny);
  }
  if (tiny == 0) return;
  for (int i = 0; i < ctx.count; ++i) {
    const V3f v = load3(src + 3 * i);
    if (v.dot(v) < kTiny) store3(dst + 3 * i, normalized(v));
  }
}

void k_distance(CallContext& ctx, const Value* a, int) {
  for_each_point(ctx,
                 [&](int i) { a[0].at(i)[0] = (load3(a[1].at(i)) - load3(a[2].at(i))).length(); });
}

// Distance from q to the segment p0-p1.
void k_ptlined(CallContext& ctx, const Value* a, int) {
  for_each_point(ctx, [&](int i) {
    const V3f p0 = load3(a[1].at(i)), p1 = load3(a[2].at(i)), q = load3(a[3].at(i));
    const V3f d = p1 - p0;
    const float dd = d.dot(d);
    const float t = dd > 0 ? std::clamp((q - p0).dot(d) / dd, 0.0f, 1.0f) : 0.0f;
    a[0].at(i)[0] = (q - (p0 + t * d)).length();
  });
}

// Rotation of q by `angle` about the axis p0→p1, right-handed (Rodrigues' formula).
void k_rotate(CallContext& ctx, const Value* a, int) {
  for_each_point(ctx, [&](int i) {
    const V3f q = load3(a[1].at(i));
    const float angle = a[2].at(i)[0];
    const V3f p0 = load3(a[3].at(i)), p1 = load3(a[4].at(i));
    const V3f axis = normalized(p1 - p0);
    const V3f v = q - p0;
    const float c = std::cos(angle), s = std::sin(angle);
    const V3f r = v * c + axis.cross(v) * s + axis * (axis.dot(v) * (1 - c));
    store3(a[0].at(i), p0 + r);
  });
}

float sign_plus(float x) {
  return x < 0 ? -1.0f : 1.0f;
}  // sign with sign(0) = +1

// faceforward(N, I): judged by Ng (shading.md 2.2); without Ng (imagers, or a zero Ng) by N
// itself.
void k_faceforward2(CallContext& ctx, const Value* a, int) {
  const bool have_ng = ctx.Ng.f != nullptr;
  if (ctx.mask == nullptr && ctx.count == ctx.npoints && a[0].stride == 3 && a[1].stride == 3 &&
      a[2].stride == 3 && (!have_ng || ctx.Ng.stride == 3)) {
    // The loop below over the whole grid without branches (vectorized), the same operations.
    // Each point reads only its own values before writing them: the result may be an operand.
    const float* n3 = a[1].f;
    const float* d3 = a[2].f;
    const float* g3 = have_ng ? ctx.Ng.f : a[1].f;
    float* o3 = a[0].f;
    for (int i = 0; i < ctx.count; ++i) {
      const float nx = n3[3 * i], ny = n3[3 * i + 1], nz = n3[3 * i + 2];
      const float dx = d3[3 * i], dy = d3[3 * i + 1], dz = d3[3 * i + 2];
      float gx = g3[3 * i], gy = g3[3 * i + 1], gz = g3[3 * i + 2];
      const bool zero = gx * gx + gy * gy + gz * gz == 0;
      gx = zero ? nx : gx;
      gy = zero ? ny : gy;
      gz = zero ? nz : gz;
      const float s =
          sign_plus(nx * gx + ny * gy + nz * gz) * sign_plus(-(dx * gx + dy * gy + dz * gz));
      o3[3 * i] = nx * s;
      o3[3 * i + 1] = ny * s;
      o3[3 * i + 2] = nz * s;
    }
    return;
  }
  for_each_point(ctx, [&](int i) {
    const V3f n = load3(a[1].at(i)), dir = load3(a[2].at(i));
    V3f ng = have_ng ? load3(ctx.Ng.at(i)) : n;
    if (ng.dot(ng) == 0) ng = n;  // no geometric normal known here: judge by N itself
    const float s = sign_plus(n.dot(ng)) * sign_plus(-dir.dot(ng));
    store3(a[0].at(i), n * s);
  });
}

void k_faceforward3(CallContext& ctx, const Value* a, int) {
  for_each_point(ctx, [&](int i) {
    const V3f n = load3(a[1].at(i)), dir = load3(a[2].at(i)), nref = load3(a[3].at(i));
    store3(a[0].at(i), n * sign_plus(-dir.dot(nref)));
  });
}

V3f reflect_of(const V3f& dir, const V3f& n) {
  return dir - 2 * dir.dot(n) * n;
}

V3f refract_of(const V3f& dir, const V3f& n, float eta) {
  const float in = dir.dot(n);
  const float k = 1 - eta * eta * (1 - in * in);
  if (k < 0) return V3f(0, 0, 0);
  return eta * dir - (eta * in + std::sqrt(k)) * n;
}

void k_reflect(CallContext& ctx, const Value* a, int) {
  for_each_point(
      ctx, [&](int i) { store3(a[0].at(i), reflect_of(load3(a[1].at(i)), load3(a[2].at(i)))); });
}

void k_refract(CallContext& ctx, const Value* a, int) {
  for_each_point(ctx, [&](int i) {
    store3(a[0].at(i), refract_of(load3(a[1].at(i)), load3(a[2].at(i)), a[3].at(i)[0]));
  });
}

// fresnel(I, N, eta, Kr, Kt [, R, T]): the unpolarised textbook form (REC of 2.2), on unit
// copies of I and N.
void k_fresnel(CallContext& ctx, const Value* a, int nargs) {
  const bool with_dirs = nargs >= 7;
  for_each_point(ctx, [&](int i) {
    const V3f dir = load3(a[0].at(i)), n = load3(a[1].at(i));
    const float eta = a[2].at(i)[0];
    const float c = -normalized(dir).dot(normalized(n));
    const float k = 1 - eta * eta * (1 - c * c);
    float kr = 1;
    if (k >= 0) {
      const float ct = std::sqrt(k);
      const float rs = (eta * c - ct) / (eta * c + ct);
      const float rp = (c - eta * ct) / (c + eta * ct);
      kr = 0.5f * (rs * rs + rp * rp);
    }
    a[3].at(i)[0] = kr;
    a[4].at(i)[0] = 1 - kr;
    if (with_dirs) {
      store3(a[5].at(i), reflect_of(dir, n));
      store3(a[6].at(i), refract_of(dir, n, eta));
    }
  });
}

}  // namespace

void register_geometric(Catalogue& c) {
  const Type F = Type::float_, V = Type::vector, N = Type::normal, P = Type::point;
  for (Type t : kPointLikes) {
    c.add(make("xcomp", F, {in(t)}, k_getcomp<0>));
    c.add(make("ycomp", F, {in(t)}, k_getcomp<1>));
    c.add(make("zcomp", F, {in(t)}, k_getcomp<2>));
    c.add(make("setxcomp", Type::void_, {out(t), in(F)}, k_setcomp_fixed<0>));
    c.add(make("setycomp", Type::void_, {out(t), in(F)}, k_setcomp_fixed<1>));
    c.add(make("setzcomp", Type::void_, {out(t), in(F)}, k_setcomp_fixed<2>));
    c.add(make("length", F, {in(t)}, k_length));
    c.add(make("normalize", t, {in(t)}, k_normalize));
  }
  for (Type t : kTriples) {
    c.add(make("comp", F, {in(t), in(F)}, k_comp));
    c.add(make("setcomp", Type::void_, {out(t), in(F), in(F)}, k_setcomp));
  }
  c.add(make("distance", F, {in(P), in(P)}, k_distance));
  c.add(make("ptlined", F, {in(P), in(P), in(P)}, k_ptlined));
  c.add(make("rotate", P, {in(P), in(F), in(P), in(P)}, k_rotate));
  for (Type t : {N, V}) {
    c.add(make("faceforward", t, {in(t), in(V)}, k_faceforward2));
    c.add(make("faceforward", t, {in(t), in(V), in(t)}, k_faceforward3));
  }
  c.add(make("reflect", V, {in(V), in(N)}, k_reflect));
  c.add(make("refract", V, {in(V), in(N), in(F)}, k_refract));
  c.add(make("fresnel", Type::void_, {in(V), in(N), in(F), out(F), out(F)}, k_fresnel));
  c.add(make("fresnel", Type::void_, {in(V), in(N), in(F), out(F), out(F), out(V), out(V)},
             k_fresnel));
}

}  // namespace shading::builtins
