// The receiving end of a RIB stream: one virtual per request (generated from requests.def), plus
// comments and structure hints as events. Every request virtual defaults to request(), so a
// writer or a filter overrides request() alone, and a scene builder overrides what it needs.
#pragma once

#include <string_view>

#include "base/diagnostics.h"
#include "rib/call.h"

namespace rib {

class Handler {
 public:
  virtual ~Handler() = default;

#define RIB_REQUEST(name, ...)          \
  virtual void name(const Call& call) { \
    request(call);                      \
  }
#include "rib/requests.def"
#undef RIB_REQUEST

  // Every request not overridden individually.
  virtual void request(const Call&) {}
  // "# text" (text excludes the '#').
  virtual void comment(std::string_view /*text*/, const base::SourceLoc&) {}
  // "##text" structure hint (text excludes the "##"), e.g. "RenderMan RIB-Structure 1.1".
  virtual void hint(std::string_view /*text*/, const base::SourceLoc&) {}
};

// Calls the virtual of `call.id` on `handler`.
void dispatch(Handler& handler, const Call& call);

// Forwards everything to another handler; filters derive from it and override what they change.
class ForwardingHandler : public Handler {
 public:
  explicit ForwardingHandler(Handler& next) : next_(&next) {}
  void request(const Call& call) override { dispatch(*next_, call); }
  void comment(std::string_view text, const base::SourceLoc& loc) override {
    next_->comment(text, loc);
  }
  void hint(std::string_view text, const base::SourceLoc& loc) override { next_->hint(text, loc); }

 protected:
  Handler& next() { return *next_; }

 private:
  Handler* next_;
};

}  // namespace rib
