// The built-in functions of the Shading Language (shading.md section 2): one table of every
// overload with its signature, which the compiler type-checks calls against, and the kernel the
// interpreter runs for it over a grid.
#pragma once

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.h"
#include "shading/services.h"
#include "shading/types.h"

namespace shading::builtins {

// A view of one operand's storage during a call. Varying values hold one value per grid point
// (point i at f + i*stride, `stride` = type.floats()); uniform values one (stride 0), so at(i)
// works for both. Strings likewise: s[i] for varying, s[0] for uniform.
struct Value {
  float* f = nullptr;
  std::string* s = nullptr;
  int stride = 0;
  TypeSpec type;

  float* at(int i) const { return f + static_cast<ptrdiff_t>(i) * stride; }
  std::string& str(int i) const { return s[type.is_varying() ? i : 0]; }
  // Element k of a string array at point i: s[(varying ? i : 0) * length + k].
  std::string& str(int i, int k) const {
    return s[(type.is_varying() ? i : 0) * std::max(1, type.array_length) + k];
  }
};

// The one-time warnings already given (keys such as "texture:wood.tx"). The interpreter keeps
// one per renderer or harness run and points CallContext::warnings at it, so "no map" and
// similar messages appear once per run, not once per grid. Safe to share between threads.
class WarnOnce {
 public:
  // True the first time `key` is seen (and remembers it).
  bool first(std::string_view key);

 private:
  std::mutex mutex_;
  std::vector<std::string> seen_;  // sorted
};

class ShaderHooks;

enum class SpecularModel : uint8_t { prman, ri, pixie };  // exponent 8/r, 1/r, 10/r (2.5)

// Everything a kernel may need besides its operands. The interpreter fills it for each call.
// `mask` is the running state of the grid (the interpreter may pass null for uniform calls); a
// kernel computing a uniform result (count 1 on a grid of several points) computes it
// regardless of the mask, and writes varying output arguments only at running points.
struct CallContext {
  int npoints = 1;                   // points in the grid (usize × vsize)
  int count = 1;                     // points this call computes: npoints if varying, else 1
  const uint8_t* mask = nullptr;     // running state of each point (1 = active); null = all
  int usize = 1, vsize = 1;          // grid vertex counts; point (i, j) is index j*usize + i
  bool centered_derivatives = true;  // 6.2 schemes: centred (default) or one-sided
  bool flip_normals = false;         // calculatenormal: orientation differs from the transform's
  Value du, dv;                      // the globals du, dv (may be uniform)
  Value Ng;                          // the geometric normal (faceforward), unset in imagers
  Services* services = nullptr;
  ShaderHooks* hooks = nullptr;
  base::Diagnostics* diagnostics = nullptr;
  const base::SourceLoc* loc = nullptr;  // the call in the shader source, for messages
  uint64_t random_seed = 0;              // random(): deterministic per grid and call site
  uint32_t call_site = 0;                // index of the calling instruction
  SpecularModel specular_model = SpecularModel::prman;
  // One-time warnings; null: such warnings are given on every call.
  WarnOnce* warnings = nullptr;
  // How often this instruction has already run on this grid (loops): random() mixes it in so
  // each iteration draws new numbers.
  uint32_t call_count = 0;

  bool active(int i) const { return mask == nullptr || mask[i] != 0; }
};

// Calls back into the interpreter for what needs the light list or other shaders of the
// primitive (the lighting functions, message passing). Results go to active points only.
class ShaderHooks {
 public:
  virtual ~ShaderHooks() = default;
  virtual void ambient(CallContext& ctx, const Value& result) = 0;
  virtual void diffuse(CallContext& ctx, const Value& result, const Value& N) = 0;
  virtual void specular(CallContext& ctx, const Value& result, const Value& N, const Value& V,
                        const Value& roughness) = 0;
  virtual void phong(CallContext& ctx, const Value& result, const Value& N, const Value& V,
                     const Value& size) = 0;
  // surface(), displacement(), lightsource(), atmosphere(), incident(), opposite():
  // `function` is that name. result (float) = 1 and `out` written when found with a matching
  // type, else 0 and `out` unchanged.
  virtual void message(CallContext& ctx, std::string_view function, const Value& result,
                       const Value& name, const Value& out) = 0;
  // shadername() / shadername(type).
  virtual std::string shader_name(std::string_view type) = 0;
};

// One argument of a signature.
struct ArgSpec {
  Type type = Type::float_;
  int array_length = 0;  // 0 = scalar, -1 = an array of any length, n = exactly n
  bool output = false;   // written by the function (setcomp, fresnel's Kr, message passing)
  bool uniform = false;  // must be uniform (periods of pnoise, texture names are fine varying)
};

enum class ResultClass : uint8_t {
  from_args,  // varying when any argument is varying (the usual rule)
  uniform,    // always uniform (option, attribute, rendererinfo, textureinfo, shadername)
  varying,    // always varying (random, and anything reading the grid such as Du)
};

using Kernel = void (*)(CallContext& ctx, const Value* args, int nargs);

// What the arguments after the fixed ones may be when Signature::varargs is set.
enum class VarargKind : uint8_t {
  any,           // values of any type (printf, format)
  same_as_last,  // more operands of the last fixed argument's type (min, max, spline knots,
                 // concat strings); a float promotes as usual
  param_pairs,   // "name", value pairs (texture "blur" 0.1, filterstep "width" 2, trace ...)
};

struct Signature {
  std::string name;
  Type result = Type::void_;  // void_: no result operand
  std::vector<ArgSpec> args;
  // Further arguments of any type may follow (printf/format/concat values, min/max extra
  // operands of the last argument's type, texture "name", value pairs).
  bool varargs = false;
  VarargKind vararg_kind = VarargKind::any;
  ResultClass result_class = ResultClass::from_args;
  // Reads neighbouring grid points (Du, Dv, Deriv, area, calculatenormal, filterstep, texture
  // footprints): the interpreter runs it on every point, not only the active ones.
  bool reads_grid = false;
  Kernel kernel = nullptr;  // args[0] is the result when result != void_
};

class Catalogue {
 public:
  // Adds an overload; returns its index.
  int add(Signature s);
  // Indices of every overload named `name` (empty when none).
  std::span<const int> overloads(std::string_view name) const;
  const Signature& at(int index) const { return entries_[index]; }
  int size() const { return static_cast<int>(entries_.size()); }

 private:
  std::vector<Signature> entries_;
  std::vector<std::pair<std::string, std::vector<int>>> by_name_;  // sorted by name
};

// Every built-in of the language (immutable, built on first use). Conventions of the table:
// - Component-wise functions have one overload per Type among float, color, point, vector,
//   normal, so an exact match always exists; mixed float/triple calls (clamp(c, 0, 1)) rely on
//   the caller's float promotion. Kernels broadcast a 1-float operand when one reaches them.
// - Functions polymorphic in their result only (noise, random, texture, spline ...) have one
//   overload per result type with identical arguments; the caller picks by cast/target.
// - The lowerings of the shared brief: transform/vtransform/ntransform/ctransform with explicit
//   spaces, `__space_matrix(string space, matrix m)` = (current → space) · m (RI: "prepends" the
//   current-to-space matrix; matrix "sp" 1 is current → sp), the texture family
//   with the channel as second argument.
// Every Signature has a kernel.
const Catalogue& standard_catalogue();

}  // namespace shading::builtins
