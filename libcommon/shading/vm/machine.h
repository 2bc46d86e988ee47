// The grid interpreter: runs an ir::Program over a grid of usize × vsize shading points, SIMD in
// the Reyes sense (shading.md 1.9, 6.7). Each instruction loops over every running point;
// uniform symbols hold one value, varying ones one per point; a mask stack implements the
// structured control flow of the IR (if/else, loops with break/continue levels, inlined
// functions, the lighting blocks). A block no point runs is skipped.
//
// A Shader is the decoded form of a Program (operand classes resolved and an executor chosen
// per instruction, once); a Machine is the storage of one Shader for one grid size and runs it.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.h"
#include "shading/builtins/catalogue.h"
#include "shading/ir/program.h"
#include "shading/services.h"

namespace shading::vm {

class Machine;
struct Step;

// The globals a machine (and the grid runner) reach by index instead of by name: first the
// per-point globals of a grid (GridGlobals, P … t), then the uniform ones and those the
// lighting code and the runner keep.
enum class Global : uint8_t {
  P,
  N,
  Ng,
  dPdu,
  dPdv,
  dPdtime,
  I,
  Cs,
  Os,
  u,
  v,
  du,
  dv,
  s,
  t,  // per point (kGlobalCount)
  E,
  time,
  dtime,
  ncomps,
  L,
  Cl,
  Ol,
  Ps,
  Ci,
  Oi
};
inline constexpr int kGlobalCount = 15;       // P … t
inline constexpr int kKnownGlobalCount = 25;  // every Global
// The RSL name of `g` ("dPdu", ...).
const char* global_name(Global g);
using StepFn = void (*)(Machine& m, const Step& s);

// One decoded instruction.
struct Step {
  ir::Op op = ir::Op::assign;
  StepFn fn = nullptr;             // executor of a non-control instruction
  std::vector<int> operands;       // slot indices (program symbol indices)
  int match = -1;                  // if: its else (or endif); else: endif; loop: endloop; ...
  int test = -1, step = -1;        // loop: its test and step instructions
  int immediate = 0;               // break/continue level
  int components = 0;              // floats per value handled by the executor
  int a_stride = 1, b_stride = 1;  // component strides (0 broadcasts a float operand)
  const builtins::Signature* builtin = nullptr;
  bool control = false;
  bool any_varying = false;  // an operand is varying
  int loc = -1;
  int index = 0;  // instruction index (random() call site)
};

// A Program decoded for execution. Immutable once built; shared by every Machine running it.
class Shader {
 public:
  // Decodes `program`; problems (malformed operands, unknown builtins) go to `diagnostics`
  // and make ok() false.
  Shader(std::shared_ptr<const ir::Program> program, base::Diagnostics& diagnostics);

  const ir::Program& program() const { return *program_; }
  std::shared_ptr<const ir::Program> program_ptr() const { return program_; }
  bool ok() const { return ok_; }
  const std::vector<Step>& init() const { return init_; }
  const std::vector<Step>& body() const { return body_; }
  // True when the body has illuminate or solar.
  bool directional() const { return directional_; }
  // True when the symbol named `name` is read by the code (globals: Symbol::read).
  bool reads(std::string_view name) const;
  // reads(global_name(g)), decided once.
  bool reads(Global g) const { return reads_[static_cast<int>(g)]; }
  // True when the code calls a builtin that reads the grid (derivatives: du, dv, Ng needed).
  bool uses_grid() const { return uses_grid_; }
  // True when the body has solar() without arguments (L = -N of the surface point).
  bool solar_faces_surface() const { return solar_faces_surface_; }
  // True when the body has illuminate (which reads Ps, named or not).
  bool has_illuminate() const { return has_illuminate_; }
  // The categories of a light (its `__category` default, split at commas) are instance data;
  // see Instance.

 private:
  bool decode(const std::vector<ir::Instruction>& in, std::vector<Step>& out,
              base::Diagnostics& diagnostics);

  std::shared_ptr<const ir::Program> program_;
  std::vector<Step> init_, body_;
  bool ok_ = true;
  bool directional_ = false;
  bool uses_grid_ = false;
  bool solar_faces_surface_ = false;
  bool has_illuminate_ = false;
  bool reads_[kKnownGlobalCount] = {};
};

// One evaluated light on a grid, as illuminance sees it.
struct LightSample {
  const float* L = nullptr;      // 3 floats per point: from the light toward the surface point
  const float* Ln = nullptr;     // 3 per point: normalize(-L), the unit direction to the light
  const float* Cl = nullptr;     // 3 per point
  const float* Ol = nullptr;     // 3 per point
  const uint8_t* lit = nullptr;  // per point: inside the light's illuminate/solar cone
  Machine* machine = nullptr;    // the light's machine (lightsource() reads its parameters)
};

// What a running machine reaches outside itself: the grid's lights and the other shaders of
// the primitive. The grid runner implements it; a machine without one has no lights.
class Environment {
 public:
  virtual ~Environment() = default;
  // Non-ambient lights of the primitive (the illuminance candidates), in order.
  virtual int light_count() = 0;
  // The light `index` evaluated at `position` (a point Value over the grid), run lazily and
  // cached per position. nullptr when it could not run.
  virtual const LightSample* light(int index, const builtins::Value& position) = 0;
  // The categories of light `index` (its `__category` parameter).
  virtual std::string_view light_category(int index) = 0;
  // Weights (1 - __nondiffuse), (1 - __nonspecular) of light `index`.
  virtual float light_diffuse_weight(int index) = 0;
  virtual float light_specular_weight(int index) = 0;
  // The sum of the Cl of the ambient lights at `position` into `out` (3 floats per point,
  // written for the active points of `mask`, null = all). False when there are none (out
  // untouched).
  virtual bool ambient(const builtins::Value& position, const uint8_t* mask, float* out) = 0;
  // The machine of the shader of `type` ("surface", "displacement", "atmosphere",
  // "lightsource") bound to the primitive, or nullptr.
  virtual Machine* shader(std::string_view type) = 0;
};

// The specular lobe base below which std::pow(base, exponent) is exactly +0 (its result would
// underflow by ten binades or more), so specular() need not call it there; 0 when `exponent` is
// not a positive finite number (no base is skipped).
float specular_zero_below(float exponent);

// Grid-wide inputs of a run besides the globals.
struct RunOptions {
  Services* services = nullptr;
  base::Diagnostics* diagnostics = nullptr;
  Environment* environment = nullptr;
  uint64_t random_seed = 0;
  builtins::SpecularModel specular_model = builtins::SpecularModel::prman;
  bool centered_derivatives = true;
  bool flip_normals = false;
  // One-time warnings ("no map" and the like): the renderer or harness keeps one per run.
  builtins::WarnOnce* warnings = nullptr;
};

class Machine final : public builtins::ShaderHooks {
 public:
  Machine(std::shared_ptr<const Shader> shader, int usize, int vsize);
  ~Machine() override;
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  const Shader& shader() const { return *shader_; }
  const ir::Program& program() const { return shader_->program(); }
  int usize() const { return usize_; }
  int vsize() const { return vsize_; }
  int npoints() const { return npoints_; }

  // Storage of symbol `index` (program symbol order).
  builtins::Value value(int index);
  // Storage of the global `name`: the program's symbol, or hidden storage the machine keeps
  // for the globals every shader of its kind has (P, N, Ng, I, E, du, dv, L, Cl, Ol, Ps, Ci,
  // Oi). Value{} (null) when neither exists.
  builtins::Value global(std::string_view name);
  // global(global_name(g)) without the name search.
  builtins::Value global(Global g) {
    const int k = known_[static_cast<int>(g)];
    return k < 0 ? builtins::Value{} : value(k);
  }
  // Storage of the symbol `name` (any kind), or Value{}.
  builtins::Value named(std::string_view name);
  // Promises that the caller writes every float of global `g` after each reset() (or resize())
  // and before the next run(), as GridRunner does with the globals it loads: reset() and
  // resize() then leave that storage as it is instead of zeroing it. Nothing for a global the
  // machine does not hold.
  void written_by_caller(Global g);

  // Resets symbols to their initial state: constants, zeroed variables, Ci = 0, Oi = 1,
  // Cl = 0, Ol = 1 (but for the globals written_by_caller() names).
  void reset();
  // Makes the storage usize × vsize points and resets it as a new Machine of that size: what an
  // earlier grid left never shows through (the temporaries of a shader without derivatives,
  // written before they are read, and the globals written_by_caller() names are not zeroed).
  // Keeps the allocation when it is large enough.
  void resize(int usize, int vsize);
  // Runs the parameter-default code (Program::init) for parameter `param` (index in params).
  void run_param_init(int param, const RunOptions& options);
  // Runs the body over all points. Returns false when a run-time error was reported.
  bool run(const RunOptions& options);

  // Light shaders: points the illuminate/solar statements reached in the last run (all points
  // for ambient lights).
  const std::vector<uint8_t>& lit() const { return lit_; }
  // Inside an illuminance body: the machine of the light being iterated, else nullptr.
  Machine* current_light() const { return current_light_; }

  // builtins::ShaderHooks
  void ambient(builtins::CallContext& ctx, const builtins::Value& result) override;
  void diffuse(builtins::CallContext& ctx, const builtins::Value& result,
               const builtins::Value& N) override;
  void specular(builtins::CallContext& ctx, const builtins::Value& result, const builtins::Value& N,
                const builtins::Value& V, const builtins::Value& roughness) override;
  void phong(builtins::CallContext& ctx, const builtins::Value& result, const builtins::Value& N,
             const builtins::Value& V, const builtins::Value& size) override;
  void message(builtins::CallContext& ctx, std::string_view function, const builtins::Value& result,
               const builtins::Value& name, const builtins::Value& out) override;
  std::string shader_name(std::string_view type) override;

  // --- used by the executors (ops.cpp) ---
  struct Slot {
    float* f = nullptr;
    std::string* s = nullptr;
    int stride = 0;   // floats per point when varying, 0 when uniform
    int sstride = 0;  // strings per point when varying, 0 when uniform
    TypeSpec type;
  };
  const Slot& slot(int index) const { return slots_[index]; }
  bool all_active() const { return all_; }
  const uint8_t* mask() const { return all_ ? nullptr : cur_.data(); }
  int active_count() const { return nactive_; }
  // Calls body(i) for every running point of a varying destination, or once (i = 0) for a
  // uniform one.
  template <class Body>
  void for_points(bool varying, Body&& body) const {
    if (!varying) {
      body(0);
    } else if (all_) {
      for (int i = 0; i < npoints_; ++i) body(i);
    } else {
      const uint8_t* m = cur_.data();
      for (int i = 0; i < npoints_; ++i) {
        if (m[i]) body(i);
      }
    }
  }
  void call_builtin(const Step& s, int pc);
  void report(const Step& s, base::Severity severity, std::string message);
  const RunOptions& options() const { return opt_; }

 private:
  struct Frame;
  void layout(int usize, int vsize);
  void set_initial();  // reset(): zeroes the cleared_ slots, sets constants, Oi, Ol and lit_
  void execute(const std::vector<Step>& code);
  void set_mask(const std::vector<uint8_t>& m);
  void recount();
  std::vector<uint8_t>& pool(int depth, int which);
  void leave(int levels, bool is_continue);
  void leave_function();
  bool next_light(Frame& f);
  void do_illuminate(const Step& s, bool solar);
  int add_hidden(std::string_view name, Type type, Detail detail);
  builtins::CallContext context(bool varying, int pc, const Step* s);
  void light_loop(builtins::CallContext& ctx, const builtins::Value& result,
                  const builtins::Value& N, int kind, const builtins::Value& V,
                  const builtins::Value& param);

  std::shared_ptr<const Shader> shader_;
  int usize_ = 1, vsize_ = 1, npoints_ = 1;
  std::vector<float> floats_;
  std::vector<std::string> strings_;
  std::vector<Slot> slots_;                           // program symbols, then hidden globals
  std::vector<std::pair<std::string, int>> globals_;  // global name -> slot
  int known_[kKnownGlobalCount];                      // Global -> slot, -1 when absent
  std::vector<TypeSpec> types_;                       // of every slot
  std::vector<int> per_point_;                        // floats (strings) per point of every slot
  std::vector<uint8_t> cleared_;                      // reset() zeroes the slot
  std::vector<int> constants_;                        // the slots of the program's constants
  // Everything is as layout() left it (zeroed, constants set): reset() has nothing to do.
  // Cleared by running and by handing out storage (value(), global(), named()).
  bool clean_ = false;
  std::vector<uint8_t> cur_;
  bool all_ = true;
  int nactive_ = 0;
  std::vector<Frame> frames_;
  std::deque<std::vector<uint8_t>> pool_;  // deque: references stay valid as it grows
  std::vector<uint8_t> lit_;
  RunOptions opt_;
  Machine* current_light_ = nullptr;
  bool failed_ = false;
  std::vector<builtins::Value> scratch_args_;
  std::vector<float> scratch_f_;
  std::vector<std::string> scratch_s_;
  std::vector<const Step*> reported_;  // steps that already gave a run-time message
};

// Machines kept between grids so that a grid's shaders reuse the storage of earlier ones
// instead of allocating their own (GridRunner takes and gives back). Used by one thread at a
// time; a renderer keeps one per worker in use. A machine taken out is in the state of a new
// one, so which machine a grid gets never changes its results.
class MachineCache {
 public:
  // A machine for `shader` of usize × vsize points: a kept one resized (Machine::resize), or a
  // new one.
  std::unique_ptr<Machine> take(const std::shared_ptr<const Shader>& shader, int usize, int vsize);
  // Keeps `m` for a later take (the oldest is dropped beyond a few dozen).
  void give(std::unique_ptr<Machine> m);
  size_t size() const { return kept_.size(); }

 private:
  std::vector<std::unique_ptr<Machine>> kept_;
};

}  // namespace shading::vm
