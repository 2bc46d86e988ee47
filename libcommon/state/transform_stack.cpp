#include "state/transform_stack.h"

#include <algorithm>

#include "math/transform.h"

namespace state {

namespace {

Imath::M44d to_double(const Imath::M44f& m) {
  Imath::M44d d;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) d[i][j] = m[i][j];
  return d;
}

Imath::M44f to_float(const Imath::M44d& m) {
  Imath::M44f f;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) f[i][j] = static_cast<float>(m[i][j]);
  return f;
}

}  // namespace

void TransformStack::changed() {
  top_.current_f = to_float(top_.current);
  // Handedness is a property of the whole object → camera map, so it is recomputed from the
  // matrix rather than toggled per request: Transform and CoordSysTransform replace it.
  top_.left_handed = !math::flips_handedness(top_.current_f);
}

void TransformStack::set_base(const Imath::M44f& base) {
  top_.current = top_.base = to_double(base);
  top_.base_f = base;
  changed();
}

void TransformStack::set_base_to_current() {
  top_.base = top_.current;
  top_.base_f = top_.current_f;
}

void TransformStack::identity() {
  top_.current = top_.base;
  changed();
}

void TransformStack::set(const Imath::M44f& m) {
  top_.current = to_double(m) * top_.base;
  changed();
}

void TransformStack::concat(const Imath::M44f& m) {
  top_.current = to_double(m) * top_.current;
  changed();
}

void TransformStack::replace(const Imath::M44f& to_camera) {
  top_.current = to_double(to_camera);
  changed();
}

bool TransformStack::pop() {
  if (saved_.empty()) return false;
  top_ = saved_.back();
  saved_.pop_back();
  return true;
}

void CoordinateSystems::define(std::string name, const Imath::M44f& to_camera, bool scoped) {
  if (!scoped) {
    // A global name replaces its earlier global definition; scoped ones made inside the
    // current block still shadow it until their AttributeEnd.
    std::erase_if(entries_, [&](const Entry& e) { return !e.scoped && e.name == name; });
  }
  entries_.push_back(Entry{std::move(name), to_camera, scoped, depth_});
}

std::optional<Imath::M44f> CoordinateSystems::find(std::string_view name) const {
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
    if (it->name == name) return it->to_camera;
  return std::nullopt;
}

void CoordinateSystems::pop_scope() {
  std::erase_if(entries_, [&](const Entry& e) { return e.scoped && e.depth >= depth_; });
  if (depth_ > 0) --depth_;
}

std::optional<Imath::M44f> space_to_camera(std::string_view name, const SpaceContext& ctx) {
  if (name == "camera" || name == "current") return Imath::M44f();
  if (name == "world") return ctx.world_to_camera;
  if (name == "object") return ctx.object_to_camera;
  if (name == "shader") return ctx.shader_to_camera ? *ctx.shader_to_camera : ctx.object_to_camera;
  if (name == "screen" || name == "raster" || name == "NDC") {
    if (!ctx.options) return std::nullopt;
    Imath::M44f to = camera_to_screen(*ctx.options);
    if (name != "screen") to = to * screen_to_raster(*ctx.options);
    if (name == "NDC") to = to * raster_to_ndc(*ctx.options);
    return math::inverse(to);
  }
  if (ctx.named) return ctx.named->find(name);
  return std::nullopt;
}

std::optional<Imath::M44f> camera_to_space(std::string_view name, const SpaceContext& ctx) {
  if (ctx.options && (name == "screen" || name == "raster" || name == "NDC")) {
    // Built directly, not by inverting the inverse: exact for the projective matrices.
    Imath::M44f to = camera_to_screen(*ctx.options);
    if (name != "screen") to = to * screen_to_raster(*ctx.options);
    if (name == "NDC") to = to * raster_to_ndc(*ctx.options);
    return to;
  }
  auto m = space_to_camera(name, ctx);
  if (!m) return std::nullopt;
  return math::inverse(*m);
}

}  // namespace state
