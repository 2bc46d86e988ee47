#include "rib/filters/editing.h"

namespace rib::filters {

std::optional<std::vector<RequestId>> parse_request_list(std::string_view list, std::string* bad) {
  std::vector<RequestId> ids;
  size_t start = 0;
  while (start <= list.size()) {
    size_t comma = list.find(',', start);
    if (comma == std::string_view::npos) comma = list.size();
    std::string_view name = list.substr(start, comma - start);
    while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.remove_prefix(1);
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
    if (!name.empty()) {
      RequestId id = find_request(name);
      if (id == RequestId::unknown) {
        if (bad) *bad = std::string(name);
        return std::nullopt;
      }
      ids.push_back(id);
    }
    start = comma + 1;
  }
  return ids;
}

RequestRemover::RequestRemover(Handler& next, const std::vector<RequestId>& remove)
    : ForwardingHandler(next) {
  for (RequestId id : remove)
    if (id != RequestId::unknown) remove_.set(static_cast<size_t>(id));
}

void RequestRemover::request(const Call& call) {
  if (call.id != RequestId::unknown && remove_.test(static_cast<size_t>(call.id))) {
    ++removed_;
    return;
  }
  ForwardingHandler::request(call);
}

}  // namespace rib::filters
