#include "rib/call.h"

namespace rib {

size_t Param::value_count() const {
  switch (value_kind(decl.type)) {
    case ValueKind::number:
      return floats.size();
    case ValueKind::integer:
      return ints.size();
    case ValueKind::string:
      return strings.size();
  }
  return 0;
}

const Param* Call::find(std::string_view name) const {
  for (const Param& p : params)
    if (p.decl.name == name) return &p;
  return nullptr;
}

}  // namespace rib
