// Block nesting and request scopes (rib.md 7.1): which requests are legal where, and whether
// every ...End closes the innermost open block of its kind. Table-driven from requests.def.
#pragma once

#include <string>
#include <unordered_set>
#include <vector>

#include "base/diagnostics.h"
#include "rib/handler.h"

namespace state {

// The scope the next request would be in.
enum class Scope : uint8_t { unknown, top, frame, world, solid, object, motion };

// Tracks the open blocks of a stream.
class ScopeStack {
 public:
  // In fragment mode (an archive, or RIB that starts inside a world) the outer scope is unknown
  // and everything is allowed there; blocks opened in the stream are still checked.
  explicit ScopeStack(bool fragment) : fragment_(fragment) {}

  Scope current() const;
  size_t depth() const { return blocks_.size(); }
  bool empty() const { return blocks_.empty(); }
  rib::BlockKind innermost() const {
    return blocks_.empty() ? rib::BlockKind::none : blocks_.back().kind;
  }
  const base::SourceLoc& innermost_location() const { return blocks_.back().loc; }

  void push(rib::BlockKind kind, const base::SourceLoc& loc);
  // A fragment whose outer level holds an option (or a frame) is a scene header after all: its
  // outer level is then known to be the top level.
  void outer_is_top() { fragment_ = false; }
  bool fragment() const { return fragment_; }
  void pop() { blocks_.pop_back(); }

 private:
  struct Block {
    rib::BlockKind kind;
    base::SourceLoc loc;
    Scope scope;  // the scope inside this block, fixed when it opens: checks stay O(1)
  };
  bool fragment_;
  std::vector<Block> blocks_;
};

// A filter that reports nesting and scope errors and drops the offending request (a stray or
// crossed ...End, an option inside a world, geometry outside one), passing everything else on.
// Outside fragment mode (or once a fragment shows itself to be a scene header) it also checks
// that Illuminate and ObjectInstance name a light or object defined earlier (RIE_BADHANDLE); a
// fragment's handles may come from the file that reads it.
class ScopeValidator final : public rib::ForwardingHandler {
 public:
  ScopeValidator(rib::Handler& next, base::Diagnostics& diagnostics, bool fragment)
      : ForwardingHandler(next), diag_(diagnostics), stack_(fragment) {}

  void request(const rib::Call& call) override;
  // Call at the end of the stream: warns about blocks left open.
  void finish(const base::SourceLoc& end);

  const ScopeStack& stack() const { return stack_; }

 private:
  bool check_handle(const rib::Call& call);

  base::Diagnostics& diag_;
  ScopeStack stack_;
  std::unordered_set<std::string> lights_;
  std::unordered_set<std::string> objects_;
};

}  // namespace state
