// Machines reused between grids (MachineCache, Machine::resize): a reused machine must be in
// the state of a new one in everything a program can read before writing it (its compiler
// temporaries, written first at the points that read them, keep what an earlier grid left when
// no derivative reads neighbours), and must compute the same bits, so that which machine a grid
// gets (thread timing, in the renderer) never changes what it computes. The reference is a new
// Machine, and hand-computed results.
#include <gtest/gtest.h>

#include <cstring>

#include "shading/front/compiler.h"
#include "shading/vm/grid_runner.h"
#include "shading/vm/instance.h"

namespace {

using namespace shading;

struct Compiled {
  base::CollectingSink sink;
  base::Diagnostics diag{sink};
  Services services;
  std::vector<std::unique_ptr<vm::Instance>> instances;

  const vm::Instance* make(const std::string& source) {
    auto program = front::compile_string(source, "t.sl", {}, diag);
    if (!program) {
      std::string all;
      for (const auto& m : sink.messages) all += base::format(m) + "\n";
      ADD_FAILURE() << all;
      return nullptr;
    }
    auto shader = std::make_shared<const vm::Shader>(program, diag);
    instances.push_back(vm::instantiate(shader, {}, Imath::M44f(), &services, diag, {}));
    return instances.back().get();
  }
  vm::RunOptions options() {
    vm::RunOptions o;
    o.services = &services;
    o.diagnostics = &diag;
    return o;
  }
};

// x is written only where u > 0.5: elsewhere it must read as a new machine's zero, whatever an
// earlier grid left in the storage.
const char* kConditional =
    "surface s(float k = 2) { float x; if (u > 0.5) x = k; Ci = color(x, s, t); Oi = 0.5; }";

// Every symbol's storage of `a` equals that of `b` bit for bit (both usize × vsize), but for
// the temporaries of a shader without derivatives, and so do the hidden globals it can read.
void expect_same_storage(vm::Machine& a, vm::Machine& b) {
  ASSERT_EQ(a.npoints(), b.npoints());
  const int n = a.npoints();
  for (size_t k = 0; k < a.program().symbols.size(); ++k) {
    if (a.program().symbols[k].kind == ir::SymbolKind::temp && !a.shader().uses_grid()) continue;
    const builtins::Value va = a.value(static_cast<int>(k));
    const builtins::Value vb = b.value(static_cast<int>(k));
    const int copies = va.type.is_varying() ? n : 1;
    if (va.type.type == Type::string) {
      const int len = std::max(1, va.type.array_length);
      for (int i = 0; i < copies * len; ++i) EXPECT_EQ(va.s[i], vb.s[i]) << k;
    } else {
      const size_t bytes = sizeof(float) * static_cast<size_t>(copies * va.type.floats());
      EXPECT_EQ(std::memcmp(va.f, vb.f, bytes), 0) << a.program().symbols[k].name;
    }
  }
  // The hidden globals a surface reads (lighting reads P, derivatives du); its hidden L, Cl
  // and Ol are only ever written (by illuminance loops) and are not reset.
  for (const char* g : {"Ci", "Oi", "P", "du"}) {
    const builtins::Value va = a.global(g);
    const builtins::Value vb = b.global(g);
    ASSERT_EQ(va.f == nullptr, vb.f == nullptr);
    if (va.f == nullptr) continue;
    const int copies = va.type.is_varying() ? n : 1;
    const size_t bytes = sizeof(float) * static_cast<size_t>(copies * va.type.floats());
    EXPECT_EQ(std::memcmp(va.f, vb.f, bytes), 0) << g;
  }
}

TEST(VmMachineCache, TakenMachineIsLikeANewOne) {
  Compiled c;
  const vm::Instance* inst = c.make(kConditional);
  ASSERT_TRUE(inst);
  vm::MachineCache cache;
  std::unique_ptr<vm::Machine> m = cache.take(inst->shader, 8, 8);
  const vm::Machine* first = m.get();
  // Dirty it: every point runs with u > 0.5 (x = 2 everywhere).
  vm::bind_parameters(*inst, *m, {});
  builtins::Value u = m->global(vm::Global::u);
  if (u.f != nullptr) std::fill_n(u.f, 64, 0.75f);
  ASSERT_TRUE(m->run(c.options()));
  cache.give(std::move(m));
  EXPECT_EQ(cache.size(), 1u);
  for (auto [w, h] : {std::pair{3, 2}, std::pair{8, 8}, std::pair{16, 9}}) {
    std::unique_ptr<vm::Machine> again = cache.take(inst->shader, w, h);
    EXPECT_EQ(again.get(), first) << "the kept machine is reused";
    EXPECT_EQ(again->npoints(), w * h);
    vm::Machine fresh(inst->shader, w, h);
    expect_same_storage(*again, fresh);
    // The same inputs give the same bits (u > 0.5 at every other point), which dirties it again
    // before it goes back.
    for (vm::Machine* machine : {again.get(), &fresh}) {
      vm::bind_parameters(*inst, *machine, {});
      builtins::Value mu = machine->global(vm::Global::u);
      for (int i = 0; mu.f != nullptr && i < w * h; ++i) mu.f[i] = i % 2 ? 0.75f : 0.25f;
      ASSERT_TRUE(machine->run(c.options()));
    }
    expect_same_storage(*again, fresh);
    cache.give(std::move(again));
  }
}

TEST(VmMachineCache, OtherShadersGetTheirOwnMachines) {
  Compiled c;
  const vm::Instance* a = c.make(kConditional);
  const vm::Instance* b = c.make("surface b() { Ci = 1; }");
  ASSERT_TRUE(a && b);
  vm::MachineCache cache;
  cache.give(cache.take(a->shader, 2, 2));
  std::unique_ptr<vm::Machine> mb = cache.take(b->shader, 2, 2);
  EXPECT_EQ(&mb->shader(), b->shader.get());
  EXPECT_EQ(cache.size(), 1u) << "a's machine stays kept";
  // Never more than a few dozen kept.
  for (int k = 0; k < 100; ++k) cache.give(std::make_unique<vm::Machine>(b->shader, 2, 2));
  EXPECT_LE(cache.size(), 32u);
}

TEST(VmMachineCache, RunnerResultsDoNotDependOnEarlierGrids) {
  Compiled c;
  vm::ShaderSet set;
  set.surface = c.make(
      "surface s(float k = 2) { float x; if (u > 0.5) x = k; Ci = color(x, s, t); Oi = 0.5;"
      " illuminance(P) { Ci += Cl; } }");
  set.lights.push_back(c.make("light l() { solar() { Cl = color(s, 0, 0); } }"));
  ASSERT_TRUE(set.surface && set.lights[0]);
  vm::MachineCache cache;
  // A large grid first (all of its points have x = 2 where u > 0.5), then a small one, then
  // the large one again: each must give the hand-computed colours.
  for (auto [w, h] : {std::pair{6, 5}, std::pair{2, 3}, std::pair{6, 5}}) {
    vm::GridRunner runner(set, w, h, &cache);
    const auto g = vm::GridGlobals::harness_default(w, h);
    ASSERT_TRUE(runner.run(g, c.options()));
    for (int k = 0; k < w * h; ++k) {
      // Harness grid: s = u = i/(w-1), t = v = j/(h-1); x = 2 where u > 0.5, else 0; the
      // light adds Cl = (s, 0, 0).
      const float x = g.u[k] > 0.5f ? 2.0f : 0.0f;
      EXPECT_EQ(runner.Ci()[3 * k], x + g.u[k]) << w << "x" << h << " point " << k;
      EXPECT_EQ(runner.Ci()[3 * k + 1], g.u[k]);
      EXPECT_EQ(runner.Ci()[3 * k + 2], g.v[k]);
      EXPECT_EQ(runner.Oi()[3 * k], 0.5f);
    }
    EXPECT_NE(runner.light_machine(0), nullptr) << "the light ran";
  }
  EXPECT_EQ(cache.size(), 2u) << "the runner gave its surface and light machines back";
}

// The runner writes the globals it loads in full, so a machine does not zero them between
// grids (Machine::written_by_caller): a global an earlier grid had and this one lacks (an empty
// array) must still read as zero, in the surface and in its light.
TEST(VmMachineCache, GlobalsAGridLacksReadAsZero) {
  Compiled c;
  vm::ShaderSet set;
  set.surface = c.make("surface s() { Ci = color(s, t, 0) + Cs; illuminance(P) { Ci += Cl; } }");
  set.lights.push_back(c.make("light l() { solar() { Cl = color(0, 0, t); } }"));
  ASSERT_TRUE(set.surface && set.lights[0]);
  vm::MachineCache cache;
  for (bool lacking : {false, true, false}) {
    vm::GridRunner runner(set, 4, 3, &cache);
    auto g = vm::GridGlobals::harness_default(4, 3);
    if (lacking) {
      g.s.clear();
      g.t.clear();
      g.Cs.clear();
    }
    ASSERT_TRUE(runner.run(g, c.options()));
    for (int k = 0; k < 12; ++k) {
      const float s = lacking ? 0.0f : g.u[static_cast<size_t>(k)];
      const float t = lacking ? 0.0f : g.v[static_cast<size_t>(k)];
      const float cs = lacking ? 0.0f : 1.0f;
      EXPECT_EQ(runner.Ci()[3 * k], s + cs) << lacking << " point " << k;
      EXPECT_EQ(runner.Ci()[3 * k + 1], t + cs) << lacking << " point " << k;
      EXPECT_EQ(runner.Ci()[3 * k + 2], cs + t) << lacking << " point " << k;
    }
  }
  EXPECT_EQ(cache.size(), 2u);
}

}  // namespace
