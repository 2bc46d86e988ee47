// Shading one grid (shading.md 1.2, 6.6): the displacement, surface and atmosphere instances of
// a primitive run in order over the grid's globals, with the light instances run lazily on the
// same grid by the surface's lighting calls and cached per illuminance position.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "shading/vm/instance.h"
#include "shading/vm/machine.h"

namespace shading::vm {

// The globals of a grid of usize × vsize points (point (i, j) at j*usize + i). Per-point arrays
// hold 3 floats per point for triples, 1 for floats; an empty array is zero. E, time and dtime
// are uniform.
struct GridGlobals {
  int usize = 1, vsize = 1;
  std::vector<float> P, N, Ng, dPdu, dPdv, dPdtime, I, Cs, Os;
  std::vector<float> u, v, du, dv, s, t;
  float E[3] = {0, 0, 0};
  float time = 0, dtime = 0;
  std::vector<PrimVar> primvars;  // bound to varying parameters of the same name

  int npoints() const { return usize * vsize; }
  // The shader harness's grid (vm/harness.h): u = i/(W-1), v = j/(H-1), P = (u, v, 1),
  // dPdu = (1,0,0), dPdv = (0,1,0), N = Ng = (0,0,-1), E = 0, I = P, s = u, t = v,
  // Cs = Os = 1, du = 1/(W-1) (1 when W = 1), likewise dv.
  static GridGlobals harness_default(int usize, int vsize);
};

// The per-point globals of GridGlobals, which a grid's shaders may or may not read, are the
// first kGlobalCount of Global (machine.h).

// What the runs of one GridRunner left out because no shader needed it (render --stats).
struct RunStats {
  uint64_t grids = 0;   // runs
  uint64_t points = 0;  // shading points over those runs
  // Per-point globals no shader of the grid reads (GridRunner::needs is false), one per global
  // and point: no machine is given them, and the renderer need not compute them.
  uint64_t globals_skipped = 0;
  // After a displacement: dPdu, dPdv and I values (one per global and point) not recomputed
  // because no later shader (surface, atmosphere, lights) reads them.
  uint64_t geometry_skipped = 0;
};

// The shaders of one primitive. Null entries do not run.
struct ShaderSet {
  const Instance* displacement = nullptr;
  const Instance* surface = nullptr;
  const Instance* atmosphere = nullptr;
  std::vector<const Instance*> lights;  // the primitive's active lights, in order
};

class GridRunner final : public Environment {
 public:
  // With a `cache`, the machines are taken from it and given back when the runner is
  // destroyed (the cache must outlive the runner); results are the same either way.
  GridRunner(const ShaderSet& shaders, int usize, int vsize, MachineCache* cache = nullptr);
  ~GridRunner() override;

  // Names of the globals the shaders read (P, N, s, ...): what the renderer must compute.
  std::vector<std::string> globals_read() const;
  // True when some shader of the set is given `g` when it runs: it names it, or it is read
  // implicitly (the lighting functions read P and N of a surface or volume; derivatives and
  // faceforward read du, dv and Ng). When false, run() never reads that array of GridGlobals,
  // so the renderer may leave it empty.
  bool needs(Global g) const { return needed_[static_cast<int>(g)]; }
  // Counts over every run() of this runner.
  const RunStats& stats() const { return stats_; }

  // Runs the grid. `options.environment` is ignored (the runner is the environment). Returns
  // false when a shader reported a run-time error. `globals` must stay alive until the next
  // run (evaluate_light reads them).
  bool run(const GridGlobals& globals, const RunOptions& options);

  // Results of the last run: 3 floats per point.
  const std::vector<float>& Ci() const { return ci_; }
  const std::vector<float>& Oi() const { return oi_; }
  const std::vector<float>& P() const {
    fetch_pn();
    return p_;
  }
  const std::vector<float>& N() const {
    fetch_pn();
    return n_;
  }
  // The machines (for output parameters, AOVs): nullptr when that shader is not set.
  Machine* displacement_machine() { return displacement_.get(); }
  Machine* surface_machine() { return surface_.get(); }
  Machine* atmosphere_machine() { return atmosphere_.get(); }
  // The machine of light k of ShaderSet::lights (nullptr until it ran).
  Machine* light_machine(int k);
  // Runs light k of ShaderSet::lights at the P of the last run (unless that is cached), as a
  // harness testing a light shader does. nullptr for a bad index.
  const LightSample* evaluate_light(int k);

  // Environment
  int light_count() override { return static_cast<int>(directional_.size()); }
  const LightSample* light(int index, const builtins::Value& position) override;
  std::string_view light_category(int index) override;
  float light_diffuse_weight(int index) override;
  float light_specular_weight(int index) override;
  bool ambient(const builtins::Value& position, const uint8_t* mask, float* out) override;
  Machine* shader(std::string_view type) override;

 private:
  struct Light;
  const LightSample* evaluate(Light& light, const builtins::Value& position);
  void load_globals(Machine& m, const GridGlobals& g);
  void recompute_geometry(GridGlobals& g);

  ShaderSet set_;
  int usize_, vsize_;
  MachineCache* cache_ = nullptr;
  bool needed_[kGlobalCount] = {};
  bool needed_after_displacement_[kGlobalCount] = {};  // by surface, atmosphere and lights
  RunStats stats_;
  std::unique_ptr<Machine> displacement_, surface_, atmosphere_;
  std::vector<std::unique_ptr<Light>> lights_;
  std::vector<int> directional_, ambient_;  // indices into lights_
  Machine* caller_ = nullptr;               // the machine whose lighting calls run the lights
  GridGlobals last_;  // the displaced copy of the globals (when there is a displacement)
  const GridGlobals* cur_ = nullptr;  // globals of the current (or last) run
  RunOptions opt_;
  void fetch_pn() const;
  std::vector<float> ci_, oi_;
  mutable std::vector<float> p_, n_;
  mutable bool have_pn_ = false;
  Machine* result_machine_ = nullptr;
};

}  // namespace shading::vm
