#include "reyes/render_services.h"

#include <vector>

#include "state/query.h"

namespace reyes {

namespace {

void convert(const state::QueryValue& in, shading::QueryValue& out) {
  using T = state::QueryValue::Type;
  switch (in.type) {
    case T::float_:
      out.type = shading::Type::float_;
      break;
    case T::color:
      out.type = shading::Type::color;
      break;
    case T::point:
      out.type = shading::Type::point;
      break;
    case T::vector:
      out.type = shading::Type::vector;
      break;
    case T::normal:
      out.type = shading::Type::normal;
      break;
    case T::matrix:
      out.type = shading::Type::matrix;
      break;
    case T::string:
      out.type = shading::Type::string;
      break;
  }
  out.array_length = in.array_length;
  out.floats = in.floats;
  out.strings = in.strings;
}

image::LookupOptions lookup_options(const shading::MapOptions& o) {
  image::LookupOptions l;
  l.blur = o.blur;
  l.sblur = o.sblur;
  l.tblur = o.tblur;
  l.width = o.width;
  l.swidth = o.swidth;
  l.twidth = o.twidth;
  l.filter = o.filter;
  l.fill = o.fill;
  l.samples = o.samples;
  l.bias = o.bias;
  return l;
}

Imath::M44f to_imath(const image::Matrix4& m) {
  Imath::M44f r;
  for (int i = 0; i < 16; ++i) r[i / 4][i % 4] = m[i];
  return r;
}

void matrix_value(const Imath::M44f& m, shading::QueryValue& out) {
  out.type = shading::Type::matrix;
  out.array_length = 0;
  out.floats.assign(16, 0);
  for (int i = 0; i < 16; ++i) out.floats[i] = m[i / 4][i % 4];
}

}  // namespace

RenderServices::RenderServices(const ShadingScene& scene, const state::Attributes& attributes,
                               const Imath::M44f& object_to_camera,
                               const std::optional<Imath::M44f>& shader_to_camera)
    : scene_(scene), attributes_(attributes) {
  spaces_.object_to_camera = object_to_camera;
  spaces_.shader_to_camera = shader_to_camera;
  spaces_.world_to_camera = scene.world_to_camera;
  spaces_.options = scene.options;
  spaces_.named = scene.named;
}

bool RenderServices::current_to(std::string_view space, Imath::M44f& m) const {
  auto found = state::camera_to_space(space, spaces_);
  if (!found) {
    m.makeIdentity();
    return false;
  }
  m = *found;
  return true;
}

bool RenderServices::attribute(std::string_view name, shading::QueryValue& out) const {
  auto v =
      state::query_attribute(name, attributes_, spaces_.object_to_camera, spaces_.world_to_camera);
  if (!v) return false;
  convert(*v, out);
  return true;
}

bool RenderServices::option(std::string_view name, shading::QueryValue& out) const {
  if (!scene_.options) return false;
  auto v = state::query_option(name, *scene_.options);
  if (!v) return false;
  convert(*v, out);
  return true;
}

bool RenderServices::rendererinfo(std::string_view name, shading::QueryValue& out) const {
  if (name == "renderer") {
    out.type = shading::Type::string;
    out.array_length = 0;
    out.strings = {"ribkit"};
    return true;
  }
  if (name == "version") {
    out.type = shading::Type::float_;
    out.array_length = 4;
    out.floats = {0, 1, 0, 0};
    return true;
  }
  if (name == "versionstring") {
    out.type = shading::Type::string;
    out.array_length = 0;
    out.strings = {"0.1.0"};
    return true;
  }
  return false;
}

bool RenderServices::textureinfo(std::string_view file, std::string_view name,
                                 shading::QueryValue& out) const {
  if (!scene_.maps) return false;
  auto info = scene_.maps->info(std::string(file));
  if (name == "exists") {
    out.type = shading::Type::float_;
    out.array_length = 0;
    out.floats = {info ? 1.0f : 0.0f};
    return true;
  }
  if (!info) return false;
  out.strings.clear();
  if (name == "resolution") {
    out.type = shading::Type::float_;
    out.array_length = 2;
    out.floats = {static_cast<float>(info->width), static_cast<float>(info->height)};
  } else if (name == "channels") {
    out.type = shading::Type::float_;
    out.array_length = 0;
    out.floats = {static_cast<float>(info->channels)};
  } else if (name == "type") {
    out.type = shading::Type::string;
    out.array_length = 0;
    out.floats.clear();
    out.strings = {info->type};
  } else if ((name == "viewingmatrix" || name == "projectionmatrix") && info->has_matrices) {
    // current (camera) → world → the map's camera or screen.
    Imath::M44f camera_to_world = spaces_.world_to_camera.inverse();
    matrix_value(camera_to_world * to_imath(name == "viewingmatrix" ? info->world_to_camera
                                                                    : info->world_to_screen),
                 out);
  } else {
    return false;
  }
  return true;
}

bool RenderServices::texture(std::string_view name, int first_channel, int nchannels,
                             const shading::MapOptions& opt, int count, const float* s,
                             const float* t, float* out) const {
  if (!scene_.maps) return Services::texture(name, first_channel, nchannels, opt, count, s, t, out);
  return scene_.maps->texture(std::string(name), first_channel, nchannels, lookup_options(opt),
                              count, s, t, out);
}

bool RenderServices::environment(std::string_view name, int first_channel, int nchannels,
                                 const shading::MapOptions& opt, int count, const float* dir,
                                 float* out) const {
  if (!scene_.maps)
    return Services::environment(name, first_channel, nchannels, opt, count, dir, out);
  // The direction is used as given: shaders pick its frame (shinymetal passes world space).
  return scene_.maps->environment(std::string(name), first_channel, nchannels, lookup_options(opt),
                                  count, dir, out);
}

bool RenderServices::shadow(std::string_view name, int first_channel,
                            const shading::MapOptions& opt, int count, const float* p,
                            float* out) const {
  if (!scene_.maps) return Services::shadow(name, first_channel, opt, count, p, out);
  image::LookupOptions lo = lookup_options(opt);
  // No "bias" in the call: Option "shadow" "bias" [b], else 0 (shading.md 4.5).
  if (!opt.bias_given && scene_.options) {
    const rib::Param* b = state::find_named(scene_.options->named, "shadow:bias");
    if (b && !b->floats.empty()) lo.bias = b->floats[0];
  }
  Imath::M44f camera_to_world = spaces_.world_to_camera.inverse();
  std::vector<float> world(static_cast<size_t>(count) * 12);
  for (size_t k = 0; k < world.size(); k += 3) {
    Imath::V3f q(p[k], p[k + 1], p[k + 2]), w;
    camera_to_world.multVecMatrix(q, w);
    world[k] = w.x;
    world[k + 1] = w.y;
    world[k + 2] = w.z;
  }
  return scene_.maps->shadow(std::string(name), lo, count, world.data(), out);
}

void RenderServices::print(std::string_view text) {
  if (scene_.print) scene_.print(text);
}

}  // namespace reyes
