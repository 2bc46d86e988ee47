// The lighting loop of diffuse()/specular(): the specular power skipped where it is exactly 0.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "shading/front/compiler.h"
#include "shading/vm/grid_runner.h"
#include "shading/vm/instance.h"

namespace {

using namespace shading;

TEST(VmLighting, PowIsZeroBelowTheSpecularBound) {
  // The lobe exponents of roughness 1e-6 ... 1 in the three specular models, and others.
  for (float e : {8.0f / 0.1f, 8.0f / 0.25f, 8.0f / 1e-6f, 1.0f / 0.5f, 1.0f, 10.0f / 0.05f,
                  8.0f / 0.01f, 8.0f, 0.5f, 3.7f, 1000.0f}) {
    const float below = vm::specular_zero_below(e);
    // Below e of about 1.07 the bound 2^(-160/e) is under the smallest float: nothing skipped.
    if (e >= 2.0f) {
      ASSERT_GT(below, 0.0f) << e;
    }
    ASSERT_LT(below, 1.0f) << e;
    // Every base under the bound (a dense sample, its largest float and 0) gives +0 exactly.
    float x = std::nextafter(below, 0.0f);
    for (int k = 0; k < 20000 && x > 0.0f; ++k) {
      const float p = std::pow(x, e);
      ASSERT_EQ(p, 0.0f) << "pow(" << x << ", " << e << ")";
      ASSERT_FALSE(std::signbit(p));
      x = k < 1000 ? std::nextafter(x, 0.0f) : x * 0.9993f;
    }
    EXPECT_EQ(std::pow(0.0f, e), 0.0f);
  }
  // No bound where the exponent is not a positive finite number.
  EXPECT_EQ(vm::specular_zero_below(0.0f), 0.0f);
  EXPECT_EQ(vm::specular_zero_below(-2.0f), 0.0f);
  EXPECT_EQ(vm::specular_zero_below(std::numeric_limits<float>::infinity()), 0.0f);
  EXPECT_EQ(vm::specular_zero_below(std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

// Shader instances compiled from source, with the services and diagnostics they run with.
struct Shaders {
  base::CollectingSink sink;
  base::Diagnostics diag{sink};
  Services services;

  std::unique_ptr<vm::Instance> make(const char* source) {
    auto program = front::compile_string(source, "t.sl", {}, diag);
    EXPECT_TRUE(program);
    auto shader = std::make_shared<const vm::Shader>(program, diag);
    return vm::instantiate(shader, {}, Imath::M44f(), &services, diag, {});
  }
};

float dot3(const float* a, const float* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

TEST(VmLighting, SpecularEqualsThePowerFormulaBitForBit) {
  Shaders shaders;
  auto surface =
      shaders.make("surface s(float r = 0.1) { Ci = specular(N, vector(0, 0, -1), r); }");
  auto light = shaders.make("light a() { solar(vector(0, 0, 1), 0) { Cl = 1; } }");
  ASSERT_TRUE(surface && light);
  vm::ShaderSet set;
  set.surface = surface.get();
  set.lights.push_back(light.get());
  // N turns from facing the light to grazing it: the lobe base cos(t) runs from 1 to near 0,
  // through the bound under which the power is skipped.
  constexpr int kN = 64;
  auto g = vm::GridGlobals::harness_default(kN, 1);
  for (int i = 0; i < kN; ++i) {
    const float t = 1.5f * static_cast<float>(i) / (kN - 1);
    g.N[3 * i] = g.Ng[3 * i] = 1.3f * std::sin(t);  // not unit: specular() normalizes
    g.N[3 * i + 1] = g.Ng[3 * i + 1] = 0.0f;
    g.N[3 * i + 2] = g.Ng[3 * i + 2] = -1.3f * std::cos(t);
  }
  vm::GridRunner runner(set, kN, 1);
  vm::RunOptions o;
  o.services = &shaders.services;
  o.diagnostics = &shaders.diag;
  ASSERT_TRUE(runner.run(g, o));
  const float e = 8.0f / 0.1f;
  const float below = vm::specular_zero_below(e);
  int skipped = 0, lit = 0;
  for (int i = 0; i < kN; ++i) {
    // The loop's arithmetic, in its order, with the power always taken.
    const float* n = &g.N[3 * i];
    const float len = std::sqrt(dot3(n, n));
    const float k = 1.0f / len;
    const float nn[3] = {n[0] * k, n[1] * k, n[2] * k};
    const float ln[3] = {0.0f * -1.0f, 0.0f * -1.0f, 1.0f * -1.0f};
    const float vn[3] = {0, 0, -1};
    const float h[3] = {ln[0] + vn[0], ln[1] + vn[1], ln[2] + vn[2]};
    const float hl = std::sqrt(dot3(h, h));
    const float b = std::max(0.0f, dot3(nn, h) / hl);
    const float want = 0.0f + (1.0f * std::pow(b, e)) * 1.0f;
    EXPECT_EQ(runner.Ci()[3 * i], want) << i;
    if (b < below) ++skipped;
    if (want > 0.0f) ++lit;
  }
  EXPECT_GT(skipped, 5);  // the test reaches the skipped bases
  EXPECT_GT(lit, 5);
}

TEST(VmLighting, WholeGridSumsEqualThoseOfSomePoints) {
  // diffuse() and specular() with every point running (branch-free loops) and with half of
  // them (point by point) give the same floats; two lights, one reaching only part of the grid.
  Shaders shaders;
  auto surface = shaders.make(
      "surface s(float r = 0.2) { vector V = -normalize(I);"
      " color a = diffuse(N) + specular(N, V, r); color b = 0;"
      " if (u > 0.5) b = diffuse(N) + specular(N, V, r); Ci = a; Oi = b; }");
  auto near =
      shaders.make("light a() { solar(vector(0.3, -0.2, 1), 0) { Cl = color(1, 0.5, 0.25); } }");
  auto cone = shaders.make(
      "light c() { illuminate(point(0, 0, -1), vector(0, 0, 1), 0.6) { Cl = 3 / (L . L); } }");
  ASSERT_TRUE(surface && near && cone);
  vm::ShaderSet set;
  set.surface = surface.get();
  set.lights = {near.get(), cone.get()};
  constexpr int kW = 24, kH = 9;
  auto g = vm::GridGlobals::harness_default(kW, kH);
  for (int k = 0; k < kW * kH; ++k) {
    const float t = 3.0f * (g.u[k] - 0.5f), p = 2.0f * (g.v[k] - 0.5f);
    g.N[3 * k] = g.Ng[3 * k] = std::sin(t);
    g.N[3 * k + 1] = g.Ng[3 * k + 1] = p;
    g.N[3 * k + 2] = g.Ng[3 * k + 2] = -std::cos(t);
  }
  vm::GridRunner runner(set, kW, kH);
  vm::RunOptions o;
  o.services = &shaders.services;
  o.diagnostics = &shaders.diag;
  ASSERT_TRUE(runner.run(g, o));
  int compared = 0, lit = 0;
  for (int k = 0; k < kW * kH; ++k) {
    if (!(g.u[k] > 0.5f)) continue;
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(runner.Ci()[3 * k + c], runner.Oi()[3 * k + c]) << k << " " << c;
      if (runner.Ci()[3 * k + c] > 0.0f) ++lit;
    }
    ++compared;
  }
  EXPECT_GT(compared, 50);
  EXPECT_GT(lit, 50);
}

}  // namespace
