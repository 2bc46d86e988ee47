#include "rib/filters/editing.h"

#include <charconv>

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

bool FrameList::contains(int32_t frame) const {
  for (const auto& [first, last] : ranges)
    if (frame >= first && frame <= last) return true;
  return false;
}

std::optional<FrameList> parse_frame_list(std::string_view list, std::string* bad) {
  FrameList frames;
  auto number = [](std::string_view text, int32_t* out) {
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
    return ec == std::errc() && end == text.data() + text.size() && !text.empty();
  };
  size_t start = 0;
  while (start <= list.size()) {
    size_t comma = list.find(',', start);
    if (comma == std::string_view::npos) comma = list.size();
    std::string_view item = list.substr(start, comma - start);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    start = comma + 1;
    if (item.empty()) continue;
    // A '-' after the first character separates a range; a leading one is a sign.
    size_t dash = item.find('-', 1);
    int32_t first = 0, last = 0;
    bool ok = dash == std::string_view::npos
                  ? number(item, &first) && ((last = first), true)
                  : number(item.substr(0, dash), &first) && number(item.substr(dash + 1), &last);
    if (!ok || first > last) {
      if (bad) *bad = std::string(item);
      return std::nullopt;
    }
    frames.ranges.emplace_back(first, last);
  }
  if (frames.ranges.empty()) {
    if (bad) *bad = std::string(list);
    return std::nullopt;
  }
  return frames;
}

void FrameSelector::request(const Call& call) {
  if (dropping_) {
    if (call.id == RequestId::FrameEnd) dropping_ = false;
    return;
  }
  if (call.id == RequestId::FrameBegin) {
    int32_t frame = call.args.empty() ? 0 : call.args[0].i;
    if (!frames_.contains(frame)) {
      dropping_ = true;
      ++dropped_;
      return;
    }
    ++kept_;
  }
  ForwardingHandler::request(call);
}

}  // namespace rib::filters
