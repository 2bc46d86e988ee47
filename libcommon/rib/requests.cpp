#include "rib/requests.h"

#include <algorithm>
#include <array>
#include <unordered_map>
#include <vector>

namespace rib {
namespace {

namespace scopes {
constexpr uint8_t all =
    kScopeTop | kScopeFrame | kScopeWorld | kScopeSolid | kScopeObject | kScopeMotion;
constexpr uint8_t any = all;
constexpr uint8_t option = kScopeTop | kScopeFrame;
constexpr uint8_t attribute = all;
constexpr uint8_t light = kScopeTop | kScopeFrame | kScopeWorld | kScopeSolid | kScopeMotion;
constexpr uint8_t xform = all;
constexpr uint8_t xform_nomotion = all & ~kScopeMotion;
constexpr uint8_t geometry = kScopeWorld | kScopeSolid | kScopeObject | kScopeMotion;
constexpr uint8_t geometry_nomotion = kScopeWorld | kScopeSolid | kScopeObject;
constexpr uint8_t top = kScopeTop;
constexpr uint8_t world_begin = kScopeTop | kScopeFrame;
constexpr uint8_t object_begin = kScopeTop | kScopeFrame | kScopeWorld | kScopeSolid;
constexpr uint8_t motion_begin = all & ~kScopeMotion;
constexpr uint8_t attribute_begin = all & ~kScopeMotion;
}  // namespace scopes

struct RawRow {
  std::string_view name;
  std::string_view signature;
  uint8_t scopes;
  RequestKind kind;
  BlockAction block;
  BlockKind block_kind;
};

constexpr RawRow kRows[] = {
#define RIB_REQUEST(name, sig, scope, kind, block, block_kind) \
  {#name, sig, scopes::scope, RequestKind::kind, BlockAction::block, BlockKind::block_kind},
#include "rib/requests.def"
#undef RIB_REQUEST
};
static_assert(std::size(kRows) == kRequestCount);

// The parsed table; built once, immutable afterwards.
struct Table {
  std::vector<std::vector<ArgSpec>> specs;
  std::vector<RequestInfo> infos;
  std::unordered_map<std::string_view, RequestId> by_name;

  Table() {
    specs.resize(kRequestCount);
    infos.reserve(kRequestCount);
    for (size_t r = 0; r < kRequestCount; ++r) {
      const RawRow& row = kRows[r];
      std::vector<ArgSpec>& out = specs[r];
      size_t required = SIZE_MAX;
      bool params = false;
      std::string_view sig = row.signature;
      for (size_t i = 0; i < sig.size(); ++i) {
        char c = sig[i];
        ArgSpec spec{ArgSpecKind::integer, 0};
        switch (c) {
          case '?':
            required = out.size();
            continue;
          case 'P':
            params = true;
            continue;
          case 'i':
            spec.kind = ArgSpecKind::integer;
            break;
          case 'f':
            spec.kind = ArgSpecKind::number;
            break;
          case 's':
            spec.kind = ArgSpecKind::string;
            break;
          case 'h':
            spec.kind = ArgSpecKind::handle;
            break;
          case 'I':
            spec.kind = ArgSpecKind::int_array;
            break;
          case 'F':
            spec.kind = ArgSpecKind::float_array;
            break;
          case 'S':
            spec.kind = ArgSpecKind::string_array;
            break;
          case 'G':
            spec.kind = ArgSpecKind::group;
            break;
          case 'C':
            spec.kind = ArgSpecKind::color;
            break;
          case 'B':
            spec.kind = ArgSpecKind::basis;
            break;
          case 'M':
            spec.kind = ArgSpecKind::motion_times;
            break;
          default:
            continue;
        }
        while (i + 1 < sig.size() && sig[i + 1] >= '0' && sig[i + 1] <= '9') {
          spec.count = static_cast<uint16_t>(spec.count * 10 + (sig[i + 1] - '0'));
          ++i;
        }
        out.push_back(spec);
      }
      infos.push_back({row.name,
                       row.signature,
                       {},
                       required == SIZE_MAX ? out.size() : required,
                       params,
                       row.scopes,
                       row.kind,
                       row.block,
                       row.block_kind});
      by_name.emplace(row.name, static_cast<RequestId>(r));
    }
    for (size_t r = 0; r < kRequestCount; ++r) infos[r].args = specs[r];
  }
};

const Table& table() {
  static const Table t;
  return t;
}

}  // namespace

std::string_view block_name(BlockKind kind) {
  switch (kind) {
    case BlockKind::none:
      return "none";
    case BlockKind::frame:
      return "frame";
    case BlockKind::world:
      return "world";
    case BlockKind::attribute:
      return "attribute";
    case BlockKind::transform:
      return "transform";
    case BlockKind::solid:
      return "solid";
    case BlockKind::object:
      return "object";
    case BlockKind::motion:
      return "motion";
    case BlockKind::archive:
      return "archive";
    case BlockKind::resource:
      return "resource";
    case BlockKind::conditional:
      return "conditional";
  }
  return "none";
}

const RequestInfo& request_info(RequestId id) {
  return table().infos.at(static_cast<size_t>(id));
}

RequestId find_request(std::string_view name) {
  const auto& t = table();
  auto it = t.by_name.find(name);
  return it == t.by_name.end() ? RequestId::unknown : it->second;
}

}  // namespace rib
