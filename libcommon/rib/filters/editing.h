// Small editing filters of ribfilter (rib.md 8.5): each one is a ForwardingHandler that drops
// or passes events, so tests can drive it alone and tools chain them.
#pragma once

#include <bitset>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rib/handler.h"
#include "rib/requests.h"

namespace rib::filters {

// Parses "Sphere,Surface" (commas, surrounding blanks ignored) into request ids. nullopt with
// *bad set to the first name that is not a request (names are case-sensitive).
std::optional<std::vector<RequestId>> parse_request_list(std::string_view list, std::string* bad);

// Drops every call of the given requests; everything else passes.
class RequestRemover final : public ForwardingHandler {
 public:
  RequestRemover(Handler& next, const std::vector<RequestId>& remove);
  void request(const Call& call) override;
  size_t removed() const { return removed_; }

 private:
  std::bitset<kRequestCount> remove_;
  size_t removed_ = 0;
};

// Drops comments (when `strip_comments`) and structure hints (when `strip_hints`).
class CommentStripper final : public ForwardingHandler {
 public:
  explicit CommentStripper(Handler& next, bool strip_comments = true, bool strip_hints = false)
      : ForwardingHandler(next), strip_comments_(strip_comments), strip_hints_(strip_hints) {}
  void comment(std::string_view text, const base::SourceLoc& loc) override {
    if (!strip_comments_) ForwardingHandler::comment(text, loc);
  }
  void hint(std::string_view text, const base::SourceLoc& loc) override {
    if (!strip_hints_) ForwardingHandler::hint(text, loc);
  }

 private:
  bool strip_comments_;
  bool strip_hints_;
};

}  // namespace rib::filters
