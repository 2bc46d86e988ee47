#include "state/scopes.h"

#include <string>

namespace state {
namespace {

uint8_t scope_bit(Scope s) {
  switch (s) {
    case Scope::unknown:
      return 0xff;
    case Scope::top:
      return rib::kScopeTop;
    case Scope::frame:
      return rib::kScopeFrame;
    case Scope::world:
      return rib::kScopeWorld;
    case Scope::solid:
      return rib::kScopeSolid;
    case Scope::object:
      return rib::kScopeObject;
    case Scope::motion:
      return rib::kScopeMotion;
  }
  return 0xff;
}

std::string_view scope_name(Scope s) {
  switch (s) {
    case Scope::unknown:
      return "unknown";
    case Scope::top:
      return "outside any frame or world";
    case Scope::frame:
      return "inside a frame, before WorldBegin";
    case Scope::world:
      return "inside WorldBegin/WorldEnd";
    case Scope::solid:
      return "inside SolidBegin/SolidEnd";
    case Scope::object:
      return "inside ObjectBegin/ObjectEnd";
    case Scope::motion:
      return "inside MotionBegin/MotionEnd";
  }
  return "";
}

std::string_view begin_name(rib::BlockKind k) {
  switch (k) {
    case rib::BlockKind::frame:
      return "FrameBegin";
    case rib::BlockKind::world:
      return "WorldBegin";
    case rib::BlockKind::attribute:
      return "AttributeBegin";
    case rib::BlockKind::transform:
      return "TransformBegin";
    case rib::BlockKind::solid:
      return "SolidBegin";
    case rib::BlockKind::object:
      return "ObjectBegin";
    case rib::BlockKind::motion:
      return "MotionBegin";
    case rib::BlockKind::archive:
      return "ArchiveBegin";
    case rib::BlockKind::resource:
      return "ResourceBegin";
    case rib::BlockKind::conditional:
      return "IfBegin";
    case rib::BlockKind::none:
      return "";
  }
  return "";
}

// Integer and string handles name the same light or object (rib.md 7.6: Aqsis, RiCPP2).
std::string handle_key(const rib::Arg& a) {
  return a.kind == rib::ArgKind::integer ? std::to_string(a.i) : a.s;
}

}  // namespace

bool ScopeValidator::check_handle(const rib::Call& call) {
  switch (call.id) {
    case rib::RequestId::LightSource:
    case rib::RequestId::AreaLightSource:
      lights_.insert(handle_key(call.args[1]));
      return true;
    case rib::RequestId::ObjectBegin:
      objects_.insert(handle_key(call.args[0]));
      return true;
    case rib::RequestId::Illuminate:
    case rib::RequestId::ObjectInstance: {
      if (stack_.fragment()) return true;
      bool light = call.id == rib::RequestId::Illuminate;
      const std::string key = handle_key(call.args[0]);
      if ((light ? lights_ : objects_).count(key)) return true;
      diag_.error(base::ErrorCode::badhandle, call.loc,
                  std::string(call.name()) + ": no " + (light ? "light" : "object") +
                      " with handle " + key + "; ignored");
      return false;
    }
    default:
      return true;
  }
}

Scope ScopeStack::current() const {
  if (!blocks_.empty()) return blocks_.back().scope;
  return fragment_ ? Scope::unknown : Scope::top;
}

void ScopeStack::push(rib::BlockKind kind, const base::SourceLoc& loc) {
  Scope inside = current();
  switch (kind) {
    case rib::BlockKind::motion:
      inside = Scope::motion;
      break;
    case rib::BlockKind::object:
      inside = Scope::object;
      break;
    case rib::BlockKind::solid:
      inside = Scope::solid;
      break;
    case rib::BlockKind::world:
      inside = Scope::world;
      break;
    case rib::BlockKind::frame:
      inside = Scope::frame;
      break;
    // An inline archive records requests for later: its contents are checked where it is
    // read, so anything goes inside it.
    case rib::BlockKind::archive:
      inside = Scope::unknown;
      break;
    default:
      break;  // attribute, transform, resource and conditional blocks keep the scope
  }
  blocks_.push_back({kind, loc, inside});
}

void ScopeValidator::request(const rib::Call& call) {
  const rib::RequestInfo& info = call.info();
  if (info.block == rib::BlockAction::close) {
    if (stack_.innermost() != info.block_kind) {
      std::string message = std::string(info.name) + ": ";
      if (stack_.empty()) {
        message += "no matching " + std::string(begin_name(info.block_kind));
      } else {
        message += "crosses the " + std::string(begin_name(stack_.innermost())) +
                   " block opened at " + stack_.innermost_location().to_string();
      }
      diag_.error(base::ErrorCode::nesting, call.loc, message + "; ignored");
      return;
    }
    stack_.pop();
    ForwardingHandler::request(call);
    return;
  }
  if (info.block == rib::BlockAction::middle) {
    if (stack_.innermost() != rib::BlockKind::conditional) {
      diag_.error(base::ErrorCode::nesting, call.loc,
                  std::string(info.name) + ": not inside IfBegin/IfEnd; ignored");
      return;
    }
    ForwardingHandler::request(call);
    return;
  }
  Scope scope = stack_.current();
  if (scope == Scope::unknown && stack_.empty() &&
      (info.kind == rib::RequestKind::option || call.id == rib::RequestId::FrameBegin ||
       call.id == rib::RequestId::WorldBegin)) {
    stack_.outer_is_top();
    scope = Scope::top;
  }
  if (!(info.scopes & scope_bit(scope))) {
    base::ErrorCode code = base::ErrorCode::illstate;
    std::string why;
    switch (info.kind) {
      case rib::RequestKind::option:
      case rib::RequestKind::texture:
        code = base::ErrorCode::notoptions;
        why = "options must be set before WorldBegin";
        break;
      case rib::RequestKind::geometry:
        code = base::ErrorCode::notprims;
        why = "geometry is only valid inside WorldBegin/WorldEnd";
        break;
      case rib::RequestKind::attribute:
      case rib::RequestKind::transform:
        code = base::ErrorCode::notattribs;
        break;
      case rib::RequestKind::control:
        if (info.block == rib::BlockAction::open) code = base::ErrorCode::nesting;
        break;
    }
    std::string message = std::string(info.name) + ": not valid " + std::string(scope_name(scope));
    if (!why.empty()) message += " (" + why + ")";
    diag_.error(code, call.loc, message + "; ignored");
    return;
  }
  if (!check_handle(call)) return;
  if (info.block == rib::BlockAction::open) stack_.push(info.block_kind, call.loc);
  ForwardingHandler::request(call);
}

void ScopeValidator::finish(const base::SourceLoc& end) {
  if (stack_.empty()) return;
  diag_.warning(base::ErrorCode::nesting, end,
                "end of input with " + std::to_string(stack_.depth()) +
                    " open block(s); the innermost, " +
                    std::string(begin_name(stack_.innermost())) + ", was opened at " +
                    stack_.innermost_location().to_string());
}

}  // namespace state
