#include "rib/handler.h"

namespace rib {

void dispatch(Handler& handler, const Call& call) {
  switch (call.id) {
#define RIB_REQUEST(name, ...) \
  case RequestId::name:        \
    handler.name(call);        \
    return;
#include "rib/requests.def"
#undef RIB_REQUEST
    case RequestId::unknown:
      return;
  }
}

}  // namespace rib
