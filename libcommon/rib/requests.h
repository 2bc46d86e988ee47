// The request table (requests.def) as C++: ids, names, parsed signatures, scopes and blocks.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace rib {

enum class RequestId : uint16_t {
#define RIB_REQUEST(name, ...) name,
#include "rib/requests.def"
#undef RIB_REQUEST
  count,
  unknown = count,
};

inline constexpr size_t kRequestCount = static_cast<size_t>(RequestId::count);

// Scopes of rib.md 7.1, as bits.
enum Scope : uint8_t {
  kScopeTop = 1,
  kScopeFrame = 2,
  kScopeWorld = 4,  // also any Attribute/Transform block inside a world
  kScopeSolid = 8,
  kScopeObject = 16,
  kScopeMotion = 32,
};

enum class RequestKind : uint8_t { control, option, attribute, transform, geometry, texture };
enum class BlockAction : uint8_t { none, open, close, middle };
enum class BlockKind : uint8_t {
  none,
  frame,
  world,
  attribute,
  transform,
  solid,
  object,
  motion,
  archive,
  resource,
  conditional,
};
std::string_view block_name(BlockKind kind);  // "frame", "world", "attribute", ...

// One positional argument of a signature.
enum class ArgSpecKind : uint8_t {
  integer,       // i
  number,        // f
  string,        // s
  handle,        // h
  int_array,     // I
  float_array,   // F
  string_array,  // S
  group,         // G<n>: n numbers, bare or bracketed
  color,         // C: ColorSamples numbers, bare or bracketed
  basis,         // B
  motion_times,  // M
};

struct ArgSpec {
  ArgSpecKind kind;
  uint16_t count = 0;  // required length for arrays and groups; 0 = any
};

struct RequestInfo {
  std::string_view name;
  std::string_view signature;
  std::span<const ArgSpec> args;
  size_t required_args;  // args before '?'
  bool has_params;       // signature ends with P
  uint8_t scopes;
  RequestKind kind;
  BlockAction block;
  BlockKind block_kind;
};

const RequestInfo& request_info(RequestId id);
inline std::string_view request_name(RequestId id) {
  return request_info(id).name;
}

// Exact, case-sensitive lookup (rib.md 2.2); RequestId::unknown when the name is not a request.
RequestId find_request(std::string_view name);

}  // namespace rib
