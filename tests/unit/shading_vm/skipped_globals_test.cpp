// What the grid runner leaves out because no shader reads it (GridRunner::needs, RunStats):
// globals no shader is given, and dPdu/dPdv/I not recomputed after displacement. The results
// must equal those of the full computation, checked against hand-derived values.
#include <gtest/gtest.h>

#include "shading/front/compiler.h"
#include "shading/vm/grid_runner.h"
#include "shading/vm/instance.h"

namespace {

using namespace shading;
using vm::Global;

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

TEST(VmSkippedGlobals, NeedsOnlyWhatTheSurfaceReadsPlusWhatLightingReads) {
  Compiled c;
  vm::ShaderSet set;
  set.surface = c.make("surface s() { Ci = color(s, t, 0); }");
  ASSERT_TRUE(set.surface);
  vm::GridRunner runner(set, 4, 3);
  // Named: s, t. Implicit for a surface: P, N (lighting), Ng, du, dv (derivatives).
  for (Global g : {Global::s, Global::t, Global::P, Global::N, Global::Ng, Global::du, Global::dv})
    EXPECT_TRUE(runner.needs(g)) << vm::global_name(g);
  for (Global g : {Global::dPdu, Global::dPdv, Global::dPdtime, Global::I, Global::Cs, Global::Os,
                   Global::u, Global::v})
    EXPECT_FALSE(runner.needs(g)) << vm::global_name(g);
}

TEST(VmSkippedGlobals, CountsSkippedGlobalsPerPointAndRun) {
  Compiled c;
  vm::ShaderSet set;
  set.surface = c.make("surface s() { Ci = color(s, t, 0); }");
  ASSERT_TRUE(set.surface);
  vm::GridRunner runner(set, 4, 3);
  const auto g = vm::GridGlobals::harness_default(4, 3);
  ASSERT_TRUE(runner.run(g, c.options()));
  ASSERT_TRUE(runner.run(g, c.options()));
  // 15 per-point globals, 7 needed (see above): 8 skipped × 12 points × 2 runs.
  EXPECT_EQ(runner.stats().grids, 2u);
  EXPECT_EQ(runner.stats().points, 24u);
  EXPECT_EQ(runner.stats().globals_skipped, 8u * 12u * 2u);
  EXPECT_EQ(runner.stats().geometry_skipped, 0u) << "no displacement";
  // The harness grid has s = u = i/3 and t = v = j/2.
  EXPECT_NEAR(runner.Ci()[3 * 5], 1.0f / 3.0f, 1e-6f);  // point (1, 1)
  EXPECT_NEAR(runner.Ci()[3 * 5 + 1], 0.5f, 1e-6f);
}

TEST(VmSkippedGlobals, ALightReadingAGlobalMakesItNeeded) {
  Compiled c;
  vm::ShaderSet set;
  set.surface = c.make("surface s() { Ci = 0; illuminance(P) { Ci += Cl; } }");
  set.lights.push_back(c.make("light l() { solar() { Cl = color(s, 0, 0); } }"));
  ASSERT_TRUE(set.surface && set.lights[0]);
  vm::GridRunner runner(set, 2, 2);
  EXPECT_TRUE(runner.needs(Global::s));
  EXPECT_FALSE(runner.needs(Global::t));
  // The light runs on the surface's grid and sees its s (harness: s = u = 0, 1 across).
  ASSERT_TRUE(runner.run(vm::GridGlobals::harness_default(2, 2), c.options()));
  EXPECT_NEAR(runner.Ci()[0], 0.0f, 1e-6f);
  EXPECT_NEAR(runner.Ci()[3], 1.0f, 1e-6f);
}

TEST(VmSkippedGlobals, DisplacementRecomputesOnlyWhatTheSurfaceReads) {
  Compiled c;
  vm::ShaderSet set;
  set.displacement = c.make("displacement d() { P = P + vector(0, 0, u); N = N; }");
  set.surface = c.make("surface s() { Ci = color(Ng); }");
  ASSERT_TRUE(set.displacement && set.surface);
  vm::GridRunner runner(set, 3, 3);
  const auto g = vm::GridGlobals::harness_default(3, 3);
  ASSERT_TRUE(runner.run(g, c.options()));
  // dPdu, dPdv and I are not stored for the surface: 3 globals × 9 points.
  EXPECT_EQ(runner.stats().geometry_skipped, 27u);
  // Ng is still computed: P = (u, v, 1 + u), dPdu = (1, 0, 1), dPdv = (0, 1, 0),
  // dPdu ^ dPdv = (-1, 0, 1), flipped to agree with the old Ng = (0, 0, -1).
  for (int k = 0; k < 9; ++k) {
    EXPECT_NEAR(runner.Ci()[3 * k], 1.0f, 1e-5f);
    EXPECT_NEAR(runner.Ci()[3 * k + 1], 0.0f, 1e-5f);
    EXPECT_NEAR(runner.Ci()[3 * k + 2], -1.0f, 1e-5f);
  }
}

TEST(VmSkippedGlobals, DisplacementStillRecomputesWhatTheSurfaceReads) {
  Compiled c;
  vm::ShaderSet set;
  set.displacement = c.make("displacement d() { P = P + vector(0, 0, u); N = N; }");
  set.surface = c.make("surface s() { Ci = color(dPdu); Oi = color(I); }");
  ASSERT_TRUE(set.displacement && set.surface);
  vm::GridRunner runner(set, 3, 3);
  const auto g = vm::GridGlobals::harness_default(3, 3);
  ASSERT_TRUE(runner.run(g, c.options()));
  EXPECT_EQ(runner.stats().geometry_skipped, 9u) << "only dPdv is unread";
  for (int k = 0; k < 9; ++k) {
    EXPECT_NEAR(runner.Ci()[3 * k], 1.0f, 1e-5f);  // dPdu = (1, 0, 1)
    EXPECT_NEAR(runner.Ci()[3 * k + 2], 1.0f, 1e-5f);
    // I = P - E with E = 0: the displaced P = (u, v, 1 + u).
    EXPECT_NEAR(runner.Oi()[3 * k], g.u[k], 1e-6f);
    EXPECT_NEAR(runner.Oi()[3 * k + 1], g.v[k], 1e-6f);
    EXPECT_NEAR(runner.Oi()[3 * k + 2], 1.0f + g.u[k], 1e-6f);
  }
}

}  // namespace
