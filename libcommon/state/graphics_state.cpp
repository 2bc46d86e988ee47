#include "state/graphics_state.h"

#include <algorithm>

#include "math/transform.h"
#include "state/values.h"

namespace state {

namespace {

using base::ErrorCode;
using rib::BlockKind;
using rib::RequestId;

// Integer and string handles name the same light or object (rib.md 7.6).
std::string handle_key(const rib::Arg& a) {
  return a.kind == rib::ArgKind::integer ? std::to_string(a.i) : a.s;
}

std::string_view begin_name(BlockKind k) {
  switch (k) {
    case BlockKind::frame:
      return "FrameBegin";
    case BlockKind::world:
      return "WorldBegin";
    case BlockKind::attribute:
      return "AttributeBegin";
    case BlockKind::transform:
      return "TransformBegin";
    case BlockKind::solid:
      return "SolidBegin";
    case BlockKind::object:
      return "ObjectBegin";
    default:
      return "a block";
  }
}

bool is_standard_space(std::string_view n) {
  return n == "camera" || n == "current" || n == "world" || n == "object" || n == "shader" ||
         n == "screen" || n == "raster" || n == "NDC";
}

// Objects may instance objects; a cycle is only possible through redefinition, and this
// bounds it.
constexpr size_t kMaxInstanceDepth = 64;

}  // namespace

GraphicsState::GraphicsState(base::Diagnostics& diagnostics, const SearchPaths& defaults)
    : diag_(diagnostics), options_(defaults) {}

void GraphicsState::error(ErrorCode code, const rib::Call& call, std::string text) {
  std::string msg(call.name());
  msg += ": ";
  msg += text;
  diag_.error(code, call.loc, std::move(msg));
}

void GraphicsState::warning(ErrorCode code, const rib::Call& call, std::string text) {
  std::string msg(call.name());
  msg += ": ";
  msg += text;
  diag_.warning(code, call.loc, std::move(msg));
}

Effect GraphicsState::apply(const rib::Call& call) {
  // Anything but a primitive may change the attributes: the shared copy is remade on demand.
  if (call.info().kind != rib::RequestKind::geometry) shared_.reset();
  if (defining_) {
    switch (call.id) {
      case RequestId::ObjectEnd: {
        auto def = std::make_shared<const ObjectDefinition>(std::move(*defining_));
        defining_.reset();
        objects_[def->handle] = std::move(def);
        return Effect::none;
      }
      case RequestId::ObjectBegin:
        error(ErrorCode::nesting, call, "object definitions do not nest");
        return Effect::refused;
      case RequestId::LightSource:
      case RequestId::AreaLightSource:
        error(ErrorCode::illstate, call, "lights cannot be part of a retained object");
        return Effect::refused;
      default:
        if (call.info().kind == rib::RequestKind::option ||
            call.info().block_kind == BlockKind::frame ||
            call.info().block_kind == BlockKind::world) {
          error(ErrorCode::illstate, call, "not allowed inside ObjectBegin/ObjectEnd");
          return Effect::refused;
        }
        defining_->calls.push_back(call);
        return Effect::recorded;
    }
  }

  if (in_motion_) {
    if (call.id == RequestId::MotionEnd) {
      in_motion_ = false;
      return Effect::none;
    }
    if (motion_seen_++ > 0) {
      if (!motion_warned_) {
        warning(ErrorCode::unimplement, call,
                "motion blur is not supported; only the first sample of a motion block is used");
        motion_warned_ = true;
      }
      return Effect::none;
    }
  }

  switch (call.info().kind) {
    case rib::RequestKind::control:
      return control(call);
    case rib::RequestKind::option:
      if (in_world_) {
        error(ErrorCode::notoptions, call, "options cannot change inside WorldBegin/WorldEnd");
        return Effect::refused;
      }
      if (!apply_option(options_, call, diag_)) return Effect::passthrough;
      // Projection establishes camera space: what follows it builds world → camera afresh.
      if (call.id == RequestId::Projection) transform_.identity();
      return Effect::none;
    case rib::RequestKind::attribute:
      if (call.id == RequestId::LightSource || call.id == RequestId::AreaLightSource)
        return light(call);
      if (call.id == RequestId::Illuminate) return illuminate(call);
      return apply_attribute(attributes_, call, attribute_context(), diag_) ? Effect::none
                                                                            : Effect::passthrough;
    case rib::RequestKind::transform:
      return transform_request(call);
    case rib::RequestKind::geometry:
      if (!in_world_) {
        error(ErrorCode::notprims, call, "geometry is only allowed inside WorldBegin/WorldEnd");
        return Effect::refused;
      }
      if (call.id == RequestId::ObjectInstance) {
        if (!find_object(call.args[0])) {
          error(ErrorCode::badhandle, call, "unknown object \"" + handle_key(call.args[0]) + "\"");
          return Effect::refused;
        }
        return Effect::instance;
      }
      return Effect::geometry;
    case rib::RequestKind::texture:
      return Effect::passthrough;
  }
  return Effect::passthrough;
}

void GraphicsState::open_block(BlockKind kind, const rib::Call& call, bool saves_attributes) {
  blocks_.push_back(
      Saved{kind, call.loc, saves_attributes ? attributes_ : Attributes{}, saves_attributes});
  transform_.push();
  if (saves_attributes) coordsys_.push_scope();
}

bool GraphicsState::close_block(BlockKind kind, const rib::Call& call) {
  if (blocks_.size() <= block_floor_ || blocks_.back().kind != kind) {
    std::string text = "no open ";
    text += begin_name(kind);
    if (blocks_.size() > block_floor_) {
      text += " (the innermost open block is the ";
      text += begin_name(blocks_.back().kind);
      text += " at ";
      text += blocks_.back().loc.to_string();
      text += ")";
    }
    error(ErrorCode::nesting, call, std::move(text));
    return false;
  }
  Saved& s = blocks_.back();
  if (s.saves_attributes) {
    attributes_ = std::move(s.attributes);
    coordsys_.pop_scope();
  }
  transform_.pop();
  blocks_.pop_back();
  return true;
}

Effect GraphicsState::control(const rib::Call& call) {
  switch (call.id) {
    case RequestId::FrameBegin:
      if (in_frame_ || in_world_) {
        error(ErrorCode::nesting, call, "frames do not nest and cannot start inside a world");
        return Effect::refused;
      }
      frame_saves_.push_back(FrameSave{options_, coordsys_, light_handles_, objects_});
      open_block(BlockKind::frame, call, true);
      in_frame_ = true;
      frame_number_ = call.args.empty() ? 0 : integer(call.args[0]);
      return Effect::frame_begin;
    case RequestId::FrameEnd:
      if (!close_block(BlockKind::frame, call)) return Effect::refused;
      restore(frame_saves_.back());
      frame_saves_.pop_back();
      in_frame_ = false;
      return Effect::frame_end;
    case RequestId::WorldBegin: {
      if (in_world_) {
        error(ErrorCode::nesting, call, "worlds do not nest");
        return Effect::refused;
      }
      const Imath::M44f world_to_camera = transform_.current();
      frame_saves_.push_back(FrameSave{options_, coordsys_, light_handles_, objects_});
      open_block(BlockKind::world, call, true);
      camera_ = Camera{world_to_camera, camera_to_screen(options_), screen_to_raster(options_),
                       raster_to_ndc(options_)};
      transform_.set_base_to_current();
      in_world_ = true;
      return Effect::world_begin;
    }
    case RequestId::WorldEnd:
      if (!close_block(BlockKind::world, call)) return Effect::refused;
      // Lights and objects made in the world lose their handles; the lights' data stays.
      world_coordsys_ = coordsys_;
      restore(frame_saves_.back());
      frame_saves_.pop_back();
      in_world_ = false;
      return Effect::world_end;
    case RequestId::AttributeBegin:
      open_block(BlockKind::attribute, call, true);
      return Effect::none;
    case RequestId::AttributeEnd:
      return close_block(BlockKind::attribute, call) ? Effect::none : Effect::refused;
    case RequestId::TransformBegin:
      open_block(BlockKind::transform, call, false);
      return Effect::none;
    case RequestId::TransformEnd:
      return close_block(BlockKind::transform, call) ? Effect::none : Effect::refused;
    case RequestId::SolidBegin:
      if (!solid_warned_) {
        warning(ErrorCode::unimplement, call,
                "solid modelling is not supported; the surfaces of solids are rendered as they "
                "are (reported once)");
        solid_warned_ = true;
      }
      open_block(BlockKind::solid, call, true);
      return Effect::none;
    case RequestId::SolidEnd:
      return close_block(BlockKind::solid, call) ? Effect::none : Effect::refused;
    case RequestId::ObjectBegin:
      defining_ = ObjectDefinition{handle_key(call.args[0]), {}, call.loc};
      return Effect::none;
    case RequestId::ObjectEnd:
      error(ErrorCode::nesting, call, "no open ObjectBegin");
      return Effect::refused;
    case RequestId::MotionBegin:
      if (in_motion_) {
        error(ErrorCode::nesting, call, "motion blocks do not nest");
        return Effect::refused;
      }
      in_motion_ = true;
      motion_seen_ = 0;
      return Effect::none;
    case RequestId::MotionEnd:
      error(ErrorCode::nesting, call, "no open MotionBegin");
      return Effect::refused;
    default:
      return Effect::passthrough;
  }
}

Effect GraphicsState::light(const rib::Call& call) {
  const std::string key = handle_key(call.args[1]);
  const uint32_t index = uint32_t(lights_.size());
  lights_.push_back(Light{key, ShaderBinding{call.args[0].s, call.params, transform(), call.loc},
                          call.id == RequestId::AreaLightSource});
  light_handles_[key] = index;
  // New lights have the largest index, so the list stays sorted.
  attributes_.lights_on.push_back(index);
  if (call.id == RequestId::AreaLightSource) attributes_.area_light = index;
  return Effect::none;
}

Effect GraphicsState::illuminate(const rib::Call& call) {
  const std::string key = handle_key(call.args[0]);
  auto it = light_handles_.find(key);
  if (it == light_handles_.end()) {
    error(ErrorCode::badhandle, call, "unknown light \"" + key + "\"");
    return Effect::refused;
  }
  std::vector<uint32_t>& on = attributes_.lights_on;
  auto pos = std::lower_bound(on.begin(), on.end(), it->second);
  const bool present = pos != on.end() && *pos == it->second;
  if (integer(call.args[1]) != 0) {
    if (!present) on.insert(pos, it->second);
  } else if (present) {
    on.erase(pos);
  }
  return Effect::none;
}

Effect GraphicsState::transform_request(const rib::Call& call) {
  const auto& args = call.args;
  switch (call.id) {
    case RequestId::Identity:
      transform_.identity();
      break;
    case RequestId::Transform:
    case RequestId::ConcatTransform: {
      if (args[0].floats.size() != 16) {
        error(ErrorCode::consistency, call, "a matrix needs 16 numbers");
        return Effect::refused;
      }
      const Imath::M44f m =
          math::matrix_from_rib(std::span<const float, 16>(args[0].floats.data(), 16));
      if (call.id == RequestId::Transform)
        transform_.set(m);
      else
        transform_.concat(m);
      break;
    }
    case RequestId::Perspective: {
      auto m = math::perspective(number(args[0]));
      if (!m) {
        error(ErrorCode::range, call, "the field of view must lie in (0, 180) degrees");
        return Effect::refused;
      }
      transform_.concat(*m);
      break;
    }
    case RequestId::Translate:
      transform_.concat(math::translate(number(args[0]), number(args[1]), number(args[2])));
      break;
    case RequestId::Scale:
      transform_.concat(math::scale(number(args[0]), number(args[1]), number(args[2])));
      break;
    case RequestId::Rotate: {
      auto m = math::rotate(number(args[0]), number(args[1]), number(args[2]), number(args[3]));
      if (!m) {
        error(ErrorCode::range, call, "the rotation axis must not be zero");
        return Effect::refused;
      }
      transform_.concat(*m);
      break;
    }
    case RequestId::Skew: {
      const std::vector<float>& v = args[0].floats;
      std::optional<Imath::M44f> m;
      if (v.size() == 7) m = math::skew(v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]});
      if (!m) {
        error(ErrorCode::range, call,
              "needs two independent directions and an angle that does not turn the first onto "
              "or past the second");
        return Effect::refused;
      }
      transform_.concat(*m);
      break;
    }
    case RequestId::CoordinateSystem:
    case RequestId::ScopedCoordinateSystem: {
      const std::string& name = args[0].s;
      if (is_standard_space(name)) {
        warning(ErrorCode::badtoken, call, "\"" + name + "\" is a standard space; not redefined");
        return Effect::refused;
      }
      coordsys_.define(name, transform(), call.id == RequestId::ScopedCoordinateSystem);
      break;
    }
    case RequestId::CoordSysTransform: {
      auto m = space_to_camera(args[0].s);
      if (!m) {
        error(ErrorCode::badtoken, call, "unknown coordinate system \"" + args[0].s + "\"");
        return Effect::refused;
      }
      transform_.replace(*m);
      break;
    }
    default:
      return Effect::passthrough;
  }
  return Effect::none;
}

void GraphicsState::replay(const rib::Call& object_instance,
                           const std::function<void(const rib::Call&)>& geometry) {
  auto it = objects_.find(handle_key(object_instance.args[0]));
  if (it == objects_.end()) {
    error(ErrorCode::badhandle, object_instance,
          "unknown object \"" + handle_key(object_instance.args[0]) + "\"");
    return;
  }
  if (instance_depth_ >= kMaxInstanceDepth) {
    error(ErrorCode::nesting, object_instance, "objects instance each other too deeply");
    return;
  }
  // Hold the definition: a replayed request may not redefine it, but keep it alive anyway.
  std::shared_ptr<const ObjectDefinition> def = it->second;
  open_block(BlockKind::attribute, object_instance, true);
  const size_t saved_floor = block_floor_;
  block_floor_ = blocks_.size();
  ++instance_depth_;
  for (const rib::Call& c : def->calls) {
    const Effect e = apply(c);
    if (e == Effect::geometry) geometry(c);
    if (e == Effect::instance) replay(c, geometry);
  }
  --instance_depth_;
  // Blocks the object left open are closed with it.
  while (blocks_.size() > block_floor_) {
    Saved& s = blocks_.back();
    if (s.saves_attributes) {
      attributes_ = std::move(s.attributes);
      coordsys_.pop_scope();
    }
    transform_.pop();
    blocks_.pop_back();
  }
  in_motion_ = false;
  block_floor_ = saved_floor;
  close_block(BlockKind::attribute, object_instance);
  shared_.reset();
}

std::shared_ptr<const Attributes> GraphicsState::shared_attributes() const {
  if (!shared_) shared_ = std::make_shared<const Attributes>(attributes_);
  return shared_;
}

void GraphicsState::restore(FrameSave& saved) {
  options_ = std::move(saved.options);
  coordsys_ = std::move(saved.coordsys);
  light_handles_ = std::move(saved.light_handles);
  objects_ = std::move(saved.objects);
}

std::vector<rib::Call> GraphicsState::closing_calls(const base::SourceLoc& at) const {
  std::vector<rib::Call> out;
  auto add = [&](RequestId id) {
    rib::Call c;
    c.id = id;
    c.loc = at;
    out.push_back(std::move(c));
  };
  if (in_motion_) add(RequestId::MotionEnd);
  if (defining_) add(RequestId::ObjectEnd);
  for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it) {
    switch (it->kind) {
      case BlockKind::attribute:
        add(RequestId::AttributeEnd);
        break;
      case BlockKind::transform:
        add(RequestId::TransformEnd);
        break;
      case BlockKind::solid:
        add(RequestId::SolidEnd);
        break;
      case BlockKind::world:
        add(RequestId::WorldEnd);
        break;
      case BlockKind::frame:
        add(RequestId::FrameEnd);
        break;
      default:
        break;
    }
  }
  return out;
}

Camera GraphicsState::camera() const {
  if (in_world_) return camera_;
  return Camera{transform_.current(), camera_to_screen(options_), screen_to_raster(options_),
                raster_to_ndc(options_)};
}

std::vector<const Light*> GraphicsState::active_lights() const {
  std::vector<const Light*> out;
  for (uint32_t i : attributes_.lights_on)
    if (i < lights_.size()) out.push_back(&lights_[i]);
  return out;
}

std::optional<Imath::M44f> GraphicsState::space_to_camera(
    std::string_view name, const std::optional<Imath::M44f>& shader) const {
  if (name == "world" && !in_world_) return std::nullopt;
  SpaceContext ctx;
  ctx.object_to_camera = transform();
  ctx.shader_to_camera = shader;
  ctx.world_to_camera = camera_.world_to_camera;
  ctx.options = &options_;
  ctx.named = &coordsys_;
  return state::space_to_camera(name, ctx);
}

AttributeContext GraphicsState::attribute_context() const {
  AttributeContext ctx;
  ctx.object_to_camera = transform();
  ctx.space_is_left_handed = transform_.left_handed();
  ctx.ncolor = options_.ncolor;
  ctx.n_to_rgb = &options_.n_to_rgb;
  ctx.space_to_camera = [this](std::string_view name) { return space_to_camera(name); };
  return ctx;
}

std::optional<QueryValue> GraphicsState::attribute(std::string_view name) const {
  return query_attribute(name, attributes_, transform(), camera_.world_to_camera);
}

std::optional<QueryValue> GraphicsState::option(std::string_view name) const {
  return query_option(name, options_);
}

const ObjectDefinition* GraphicsState::find_object(const rib::Arg& handle) const {
  auto it = objects_.find(handle_key(handle));
  return it == objects_.end() ? nullptr : it->second.get();
}

}  // namespace state
