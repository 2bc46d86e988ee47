// normalize() and faceforward() over a whole grid (every point running, varying operands: a
// branch-free loop) give the same floats as point by point (a mask, all ones).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "builtin_test_util.h"

namespace shading::builtins::test {
namespace {

constexpr Type N = Type::normal, V = Type::vector;

// Vectors of every kind: ordinary, tiny (Imath's other length path), denormal, zero, huge,
// infinite, NaN.
std::vector<float> awkward_vectors(int& count) {
  const float tiny = std::numeric_limits<float>::min();
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> v = {3,      4, 0, 0,     0,  0,  1e-20f, 2e-20f, -3e-20f, tiny,  tiny,   0,
                          1e-40f, 0, 0, -0.0f, 0,  0,  1e30f,  1e30f,  1e30f,   inf,   0,      0,
                          nan,    1, 2, -1,    -2, -3, 0.1f,   0.2f,   0.3f,    1e19f, -1e19f, 5};
  for (int k = 0; k < 40; ++k) {  // and a sweep of ordinary ones
    v.push_back(std::sin(0.37f * k));
    v.push_back(std::cos(1.3f * k) * 7.0f);
    v.push_back(0.01f * static_cast<float>(k) - 0.2f);
  }
  count = static_cast<int>(v.size()) / 3;
  return v;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

TEST(WholeGrid, NormalizeMatchesPointByPoint) {
  int n = 0;
  Operand v = vary(V, awkward_vectors(n));
  Operand flat = result(V, n), masked = result(V, n);
  CallContext ctx;
  ctx.npoints = ctx.count = n;
  run(find("normalize", V, {V}), ctx, {&flat, &v});
  std::vector<uint8_t> ones(n, 1);
  ctx.mask = ones.data();
  run(find("normalize", V, {V}), ctx, {&masked, &v});
  EXPECT_TRUE(same_bits(flat.f, masked.f));
  EXPECT_EQ(flat.f[0], 0.6f);
  EXPECT_EQ(flat.f[3 * 1], 0.0f);      // zero stays zero
  EXPECT_GT(flat.f[3 * 2 + 1], 0.5f);  // a tiny vector still normalizes
}

TEST(WholeGrid, FaceforwardMatchesPointByPointWithAndWithoutNg) {
  int n = 0;
  Operand nv = vary(N, awkward_vectors(n));
  std::vector<float> dirs = awkward_vectors(n);
  std::reverse(dirs.begin(), dirs.end());
  Operand iv = vary(V, dirs);
  std::vector<float> ngs = awkward_vectors(n);
  std::rotate(ngs.begin(), ngs.begin() + 9, ngs.end());
  Operand ng = vary(N, ngs);
  for (bool with_ng : {false, true}) {
    Operand flat = result(N, n), masked = result(N, n);
    CallContext ctx;
    ctx.npoints = ctx.count = n;
    if (with_ng) ctx.Ng = ng.view();
    run(find("faceforward", N, {N, V}), ctx, {&flat, &nv, &iv});
    std::vector<uint8_t> ones(n, 1);
    ctx.mask = ones.data();
    run(find("faceforward", N, {N, V}), ctx, {&masked, &nv, &iv});
    EXPECT_TRUE(same_bits(flat.f, masked.f)) << with_ng;
  }
  // The result may be the first operand (N = faceforward(N, I)).
  Operand in_place = nv, expect = result(N, n);
  CallContext ctx;
  ctx.npoints = ctx.count = n;
  run(find("faceforward", N, {N, V}), ctx, {&expect, &nv, &iv});
  std::vector<Value> args = {in_place.view(), in_place.view(), iv.view()};
  find("faceforward", N, {N, V})->kernel(ctx, args.data(), 3);
  EXPECT_TRUE(same_bits(in_place.f, expect.f));
}

}  // namespace
}  // namespace shading::builtins::test
