// Small editing filters of ribfilter (rib.md 8.5): each one is a ForwardingHandler that drops
// or passes events, so tests can drive it alone and tools chain them.
#pragma once

#include <bitset>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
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

// Frame numbers as "1,3,5-9": single numbers and inclusive ranges.
struct FrameList {
  std::vector<std::pair<int32_t, int32_t>> ranges;
  bool contains(int32_t frame) const;
};

// Parses "1,3,5-9" (blanks around items ignored). nullopt with *bad set to the first item that
// is not a number or a range a-b with a <= b.
std::optional<FrameList> parse_frame_list(std::string_view list, std::string* bad);

// Keeps only the selected frames: a FrameBegin whose number is not in the list is dropped with
// everything up to its FrameEnd (comments and hints too); everything outside frame blocks (options,
// declarations, objects defined before the first frame) passes, as miqser's --framelist does.
class FrameSelector final : public ForwardingHandler {
 public:
  FrameSelector(Handler& next, FrameList frames)
      : ForwardingHandler(next), frames_(std::move(frames)) {}
  void request(const Call& call) override;
  void comment(std::string_view text, const base::SourceLoc& loc) override {
    if (!dropping_) ForwardingHandler::comment(text, loc);
  }
  void hint(std::string_view text, const base::SourceLoc& loc) override {
    if (!dropping_) ForwardingHandler::hint(text, loc);
  }
  size_t frames_kept() const { return kept_; }
  size_t frames_dropped() const { return dropped_; }

 private:
  FrameList frames_;
  bool dropping_ = false;
  size_t kept_ = 0;
  size_t dropped_ = 0;
};

}  // namespace rib::filters
