// One parsed request: its id, where it was read, its positional arguments and parameter list.
// This is what every Handler receives.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "rib/declarations.h"
#include "rib/requests.h"

namespace rib {

enum class ArgKind : uint8_t { integer, real, string, int_array, float_array, string_array };

// A positional argument. Groups (G<n>, C) and bases given as 16 numbers arrive as float_array;
// handles keep their integer or string form.
struct Arg {
  ArgKind kind = ArgKind::integer;
  int32_t i = 0;
  float f = 0;
  std::string s;
  std::vector<int32_t> ints;
  std::vector<float> floats;
  std::vector<std::string> strings;

  static Arg integer(int32_t v) {
    Arg a;
    a.kind = ArgKind::integer;
    a.i = v;
    return a;
  }
  static Arg real(float v) {
    Arg a;
    a.kind = ArgKind::real;
    a.f = v;
    return a;
  }
  static Arg string(std::string v) {
    Arg a;
    a.kind = ArgKind::string;
    a.s = std::move(v);
    return a;
  }
  static Arg float_array(std::vector<float> v) {
    Arg a;
    a.kind = ArgKind::float_array;
    a.floats = std::move(v);
    return a;
  }
  static Arg int_array(std::vector<int32_t> v) {
    Arg a;
    a.kind = ArgKind::int_array;
    a.ints = std::move(v);
    return a;
  }
  static Arg string_array(std::vector<std::string> v) {
    Arg a;
    a.kind = ArgKind::string_array;
    a.strings = std::move(v);
    return a;
  }
  bool operator==(const Arg&) const = default;
};

// A "token" [values] pair. `token` is kept as written (an inline declaration stays inline, so a
// writer reproduces it); `decl` is what it resolved to. Exactly one of the value vectors is used,
// chosen by value_kind(decl.type).
struct Param {
  std::string token;
  Declaration decl;
  std::vector<float> floats;
  std::vector<int32_t> ints;
  std::vector<std::string> strings;

  size_t value_count() const;
  bool operator==(const Param& o) const {
    return token == o.token && floats == o.floats && ints == o.ints && strings == o.strings;
  }
};

using ParamList = std::vector<Param>;

struct Call {
  RequestId id = RequestId::unknown;
  base::SourceLoc loc;
  std::vector<Arg> args;
  ParamList params;

  const RequestInfo& info() const { return request_info(id); }
  std::string_view name() const { return request_name(id); }
  // The parameter named `name` (bare name, whatever its inline declaration), or nullptr.
  const Param* find(std::string_view name) const;

  // Same request, arguments and parameters (locations are not compared).
  bool operator==(const Call& o) const {
    return id == o.id && args == o.args && params == o.params;
  }
};

}  // namespace rib
