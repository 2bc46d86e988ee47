#include "state/options.h"

#include <cmath>

#include "math/transform.h"
#include "state/values.h"

namespace state {

namespace {

using base::ErrorCode;
using rib::RequestId;

void bad(base::Diagnostics& diag, const rib::Call& call, ErrorCode code, std::string text) {
  std::string msg(call.name());
  msg += ": ";
  msg += text;
  diag.error(code, call.loc, std::move(msg));
}

void warn(base::Diagnostics& diag, const rib::Call& call, ErrorCode code, std::string text) {
  std::string msg(call.name());
  msg += ": ";
  msg += text;
  diag.warning(code, call.loc, std::move(msg));
}

void apply_searchpath(Options& o, const rib::Call& call) {
  struct Slot {
    std::string_view name;
    std::string SearchPaths::*member;
  };
  static const Slot kSlots[] = {
      {"shader", &SearchPaths::shader},         {"archive", &SearchPaths::archive},
      {"texture", &SearchPaths::texture},       {"display", &SearchPaths::display},
      {"procedural", &SearchPaths::procedural}, {"resource", &SearchPaths::resource},
  };
  for (const rib::Param& p : call.params) {
    for (const Slot& slot : kSlots) {
      if (p.decl.name != slot.name || p.strings.empty()) continue;
      std::string& current = o.searchpath.*slot.member;
      current = expand_search_path(p.strings[0], current, o.default_searchpath.*slot.member);
      // option("searchpath:shader") answers the expanded path.
      rib::Param expanded = p;
      expanded.strings = {current};
      set_named(o.named, "searchpath:" + p.decl.name, expanded);
    }
  }
}

void apply_limits(Options& o, const rib::Call& call, base::Diagnostics& diag) {
  for (const rib::Param& p : call.params) {
    const std::vector<float> v = numbers(p);
    const std::string& n = p.decl.name;
    if (n == "bucketsize") {
      if (v.size() != 2 || !(v[0] >= 1) || !(v[1] >= 1)) {
        bad(diag, call, ErrorCode::range, "\"bucketsize\" needs two sizes of at least 1");
        continue;
      }
      o.limits.bucket_x = int(v[0]);
      o.limits.bucket_y = int(v[1]);
    } else if (n == "gridsize" || n == "eyesplits" || n == "texturememory") {
      if (v.size() != 1 || !(v[0] >= (n == "texturememory" ? 0 : 1))) {
        bad(diag, call, ErrorCode::range, "\"" + n + "\" needs one positive value");
        continue;
      }
      int& slot = n == "gridsize"    ? o.limits.gridsize
                  : n == "eyesplits" ? o.limits.eyesplits
                                     : o.limits.texturememory_kb;
      slot = int(v[0]);
    } else if (n == "zthreshold") {
      if (v.size() != 3) continue;
      o.limits.zthreshold = {v[0], v[1], v[2]};
    }
  }
}

bool apply_format(Options& o, const rib::Call& call, base::Diagnostics& diag) {
  // PRMan keeps the current value for an argument that is not positive (rib.md 4.2).
  const int x = integer(call.args[0]), y = integer(call.args[1]);
  const float a = number(call.args[2]);
  if (x > 0) o.xres = x;
  if (y > 0) o.yres = y;
  if (a > 0) o.pixel_aspect = a;
  if (x <= 0 || y <= 0 || !(a > 0))
    warn(diag, call, ErrorCode::range,
         "a resolution or aspect that is not positive keeps its value");
  return true;
}

bool apply_projection(Options& o, const rib::Call& call, base::Diagnostics& diag) {
  const std::string& name = call.args[0].s;
  if (name == "orthographic") {
    o.projection = ProjectionKind::orthographic;
  } else if (name == "perspective") {
    float fov = 90;
    if (const rib::Param* p = call.find("fov")) {
      const std::vector<float> v = numbers(*p);
      if (v.size() != 1 || !(v[0] > 0 && v[0] < 180)) {
        bad(diag, call, ErrorCode::range, "\"fov\" must be one angle in (0, 180) degrees");
        return true;
      }
      fov = v[0];
    }
    o.projection = ProjectionKind::perspective;
    o.fov = fov;
  } else {
    bad(diag, call, ErrorCode::badtoken,
        "unknown projection \"" + name + "\" (expected \"perspective\" or \"orthographic\")");
    return true;
  }
  o.projection_params = call.params;
  return true;
}

bool apply_quantize(Options& o, const rib::Call& call, base::Diagnostics& diag) {
  const std::string& type = call.args[0].s;
  Quantizer q{number(call.args[1]), number(call.args[2]), number(call.args[3]),
              number(call.args[4])};
  if (q.one < 0 || q.min > q.max || q.dither < 0) {
    bad(diag, call, ErrorCode::range, "needs one >= 0, min <= max and dither >= 0");
    return true;
  }
  if (type == "rgba") {
    o.color_quantizer = q;
  } else if (type == "z") {
    o.depth_quantizer = q;
  } else {
    for (auto& [name, value] : o.channel_quantizers) {
      if (name == type) {
        value = q;
        return true;
      }
    }
    o.channel_quantizers.emplace_back(type, q);
  }
  return true;
}

bool apply_display(Options& o, const rib::Call& call) {
  Display d;
  d.name = call.args[0].s;
  d.type = call.args[1].s;
  d.mode = call.args[2].s;
  d.params = call.params;
  d.loc = call.loc;
  const bool add = !d.name.empty() && d.name.front() == '+';
  if (add) d.name.erase(0, 1);
  // A plain name replaces every display of the frame, the default one included; a "+" name
  // adds to the list (shading.md 5.7).
  if (!add) o.displays.clear();
  o.displays.push_back(std::move(d));
  return true;
}

bool apply_hider(Options& o, const rib::Call& call, base::Diagnostics& diag) {
  const std::string& type = call.args[0].s;
  if (type != "hidden" && type != "stochastic" && type != "null" && type != "paint") {
    warn(diag, call, ErrorCode::unimplement,
         "hider \"" + type + "\" is not supported; using \"hidden\"");
    return true;
  }
  o.hider = type == "stochastic" ? "hidden" : type;
  o.hider_params = call.params;
  if (const rib::Param* p = call.find("jitter")) {
    const std::vector<float> v = numbers(*p);
    if (!v.empty()) o.jitter = v[0] != 0;
  }
  if (const rib::Param* p = call.find("depthfilter")) {
    if (!p->strings.empty()) {
      const std::string& f = p->strings[0];
      if (f == "min" || f == "max" || f == "average") {
        o.depth_filter = f;
      } else if (f == "midpoint") {
        // The hider keeps only the nearest opaque surface of a sample, not the second one.
        o.depth_filter = "min";
        warn(diag, call, ErrorCode::unimplement,
             "depth filter \"midpoint\" is not supported; using \"min\"");
      } else {
        bad(diag, call, ErrorCode::badtoken, "unknown depth filter \"" + f + "\"");
      }
    }
  }
  return true;
}

bool apply_color_samples(Options& o, const rib::Call& call, base::Diagnostics& diag) {
  const std::vector<float>& n_rgb = call.args[0].floats;
  const std::vector<float>& rgb_n = call.args[1].floats;
  if (n_rgb.empty() || n_rgb.size() % 3 != 0 || rgb_n.size() != n_rgb.size()) {
    bad(diag, call, ErrorCode::consistency,
        "the two matrices need 3·N numbers each (N colour components)");
    return true;
  }
  o.ncolor = int(n_rgb.size() / 3);
  o.n_to_rgb = n_rgb;
  if (o.ncolor == 3) {
    bool identity = true;
    for (int i = 0; i < 9; ++i) identity = identity && n_rgb[size_t(i)] == (i % 4 == 0 ? 1.f : 0.f);
    if (identity) o.n_to_rgb.clear();
  }
  return true;
}

void apply_option_request(Options& o, const rib::Call& call, base::Diagnostics& diag) {
  const std::string& category = call.args[0].s;
  for (const rib::Param& p : call.params) set_named(o.named, category + ":" + p.decl.name, p);
  if (category == "searchpath") {
    apply_searchpath(o, call);
  } else if (category == "limits") {
    apply_limits(o, call, diag);
  } else if (category == "shading") {
    if (const rib::Param* p = call.find("specularmodel")) {
      if (!p->strings.empty()) {
        const std::string& m = p->strings[0];
        if (m == "prman" || m == "ri" || m == "aqsis" || m == "pixie")
          o.specular_model = m;
        else
          bad(diag, call, ErrorCode::badtoken, "unknown \"specularmodel\" \"" + m + "\"");
      }
    }
  }
}

}  // namespace

std::string find_in_search_path(std::string_view name, std::string_view search_path,
                                const std::vector<std::string>& extensions) {
  std::vector<std::string> dirs = rib::filters::split_search_path(search_path);
  if (dirs.empty()) dirs.emplace_back(".");
  return rib::filters::find_in_dirs(name, dirs, extensions);
}

Display default_display() {
  Display d;
  d.name = "ri.pic";
  d.type = "file";
  d.mode = "rgba";
  d.is_default = true;
  return d;
}

Options::Options() {
  displays.push_back(default_display());
}

Options::Options(const SearchPaths& defaults) : searchpath(defaults), default_searchpath(defaults) {
  displays.push_back(default_display());
}

std::optional<DisplayTarget> resolve_display(const Display& d, const Options& o,
                                             std::string* error) {
  DisplayTarget t;
  std::string ext;
  if (size_t dot = d.name.rfind('.');
      dot != std::string::npos && d.name.find('/', dot) == std::string::npos) {
    for (char c : d.name.substr(dot + 1)) ext += char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  }
  auto by_extension = [&ext] {
    if (ext == "exr") return ImageFormat::openexr;
    if (ext == "png") return ImageFormat::png;
    return ImageFormat::tiff;
  };
  if (d.type == "file" || d.type == "framebuffer") {
    t.format = by_extension();
    t.framebuffer = d.type == "framebuffer";
  } else if (d.type == "tiff") {
    t.format = ImageFormat::tiff;
  } else if (d.type == "openexr" || d.type == "exr") {
    t.format = ImageFormat::openexr;
  } else if (d.type == "png") {
    t.format = ImageFormat::png;
  } else if (d.type == "zfile") {
    t.format = ImageFormat::zfile;
  } else if (d.type == "shadow" || d.type == "shadowmap") {
    t.format = ImageFormat::shadow;
  } else {
    if (error) *error = "unknown display type \"" + d.type + "\"";
    return std::nullopt;
  }
  const std::string& mode = d.mode;
  if (mode == "rgb" || mode == "rgba" || mode == "rgbz" || mode == "rgbaz" || mode == "a" ||
      mode == "z" || mode == "az") {
    t.rgb = mode.starts_with("rgb");
    t.alpha = mode.find('a') != std::string::npos;
    t.z = mode.find('z') != std::string::npos;
  } else {
    size_t start = 0;
    while (start <= mode.size()) {
      size_t comma = mode.find(',', start);
      if (comma == std::string::npos) comma = mode.size();
      std::string_view item = std::string_view(mode).substr(start, comma - start);
      while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
      while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
      // "color aov_diffuse": the name is the last word.
      if (size_t space = item.rfind(' '); space != std::string_view::npos)
        item = item.substr(space + 1);
      if (item == "Ci" || item == "rgb")
        t.rgb = true;
      else if (item == "a" || item == "Oi")
        t.alpha = true;
      else if (item == "z")
        t.z = true;
      else if (!item.empty())
        t.aovs.emplace_back(item);
      start = comma + 1;
    }
  }
  if (!t.rgb && !t.alpha && !t.z && t.aovs.empty()) {
    if (error) *error = "empty display mode";
    return std::nullopt;
  }
  // Depth-only outputs use the depth quantizer; a display's own "quantize"/"dither" win.
  const bool depth_only = t.z && !t.rgb && !t.alpha && t.aovs.empty();
  t.quantizer = depth_only || t.format == ImageFormat::zfile || t.format == ImageFormat::shadow
                    ? o.depth_quantizer
                    : o.color_quantizer;
  for (const rib::Param& p : d.params) {
    const std::vector<float> v = numbers(p);
    if (p.decl.name == "quantize" && v.size() == 4) {
      t.quantizer.zero = v[0];
      t.quantizer.one = v[1];
      t.quantizer.min = v[2];
      t.quantizer.max = v[3];
    } else if (p.decl.name == "dither" && v.size() == 1) {
      t.quantizer.dither = v[0];
    }
  }
  return t;
}

bool known_pixel_filter(std::string_view name) {
  static constexpr std::string_view kNames[] = {"box",    "triangle", "catmull-rom",     "gaussian",
                                                "sinc",   "mitchell", "blackman-harris", "disk",
                                                "bessel", "lanczos"};
  // "separable-catmull-rom" and the like: the product of 1-D kernels of a known filter.
  constexpr std::string_view kSeparable = "separable-";
  if (name.starts_with(kSeparable)) name.remove_prefix(kSeparable.size());
  for (std::string_view n : kNames)
    if (n == name) return true;
  return false;
}

bool apply_option(Options& o, const rib::Call& call, base::Diagnostics& diag) {
  switch (call.id) {
    case RequestId::Format:
      return apply_format(o, call, diag);
    case RequestId::FrameAspectRatio: {
      const float a = number(call.args[0]);
      if (!(a > 0))
        bad(diag, call, ErrorCode::range, "the aspect ratio must be positive");
      else
        o.frame_aspect = a;
      return true;
    }
    case RequestId::ScreenWindow: {
      const std::vector<float>& w = call.args[0].floats;
      if (w.size() != 4 || w[0] == w[1] || w[2] == w[3])
        bad(diag, call, ErrorCode::range, "left/right and bottom/top must differ");
      else
        o.screen_window = std::array<float, 4>{w[0], w[1], w[2], w[3]};
      return true;
    }
    case RequestId::CropWindow: {
      const std::vector<float>& w = call.args[0].floats;
      if (w.size() != 4 || !(w[0] >= 0 && w[0] < w[1] && w[1] <= 1) ||
          !(w[2] >= 0 && w[2] < w[3] && w[3] <= 1))
        bad(diag, call, ErrorCode::range, "needs 0 <= xmin < xmax <= 1 and 0 <= ymin < ymax <= 1");
      else
        o.crop = {w[0], w[1], w[2], w[3]};
      return true;
    }
    case RequestId::Projection:
      return apply_projection(o, call, diag);
    case RequestId::Clipping: {
      const float n = number(call.args[0]), f = number(call.args[1]);
      if (!(n > 0) || !(f > n))
        bad(diag, call, ErrorCode::range, "needs 0 < near < far");
      else {
        o.near_clip = n;
        o.far_clip = f;
      }
      return true;
    }
    case RequestId::ClippingPlane: {
      std::array<float, 6> plane{};
      for (size_t i = 0; i < 6; ++i) plane[i] = number(call.args[i]);
      o.clipping_planes.push_back(plane);
      return true;
    }
    case RequestId::DepthOfField:
      if (call.args.size() == 3) {
        o.fstop = number(call.args[0]);
        o.focal_length = number(call.args[1]);
        o.focal_distance = number(call.args[2]);
      } else {
        o.fstop = 1e38f;
      }
      return true;
    case RequestId::Shutter:
      o.shutter_open = number(call.args[0]);
      o.shutter_close = number(call.args[1]);
      return true;
    case RequestId::PixelVariance:
      o.pixel_variance = number(call.args[0]);
      return true;
    case RequestId::PixelSamples: {
      float xs = number(call.args[0]), ys = number(call.args[1]);
      if (!(xs >= 1) || !(ys >= 1)) {
        warn(diag, call, ErrorCode::range, "fewer than 1 sample is taken as 1");
        xs = xs >= 1 ? xs : 1;
        ys = ys >= 1 ? ys : 1;
      }
      o.xsamples = xs;
      o.ysamples = ys;
      return true;
    }
    case RequestId::PixelFilter: {
      const std::string& name = call.args[0].s;
      const float xw = number(call.args[1]), yw = number(call.args[2]);
      if (!known_pixel_filter(name)) {
        bad(diag, call, ErrorCode::badtoken, "unknown filter \"" + name + "\"");
      } else if (!(xw > 0) || !(yw > 0)) {
        bad(diag, call, ErrorCode::range, "filter widths must be positive");
      } else {
        o.filter = name;
        o.filter_xwidth = xw;
        o.filter_ywidth = yw;
      }
      return true;
    }
    case RequestId::Exposure: {
      const float gain = number(call.args[0]), gamma = number(call.args[1]);
      if (!(gamma > 0))
        bad(diag, call, ErrorCode::range, "gamma must be positive");
      else {
        o.gain = gain;
        o.gamma = gamma;
      }
      return true;
    }
    case RequestId::Imager: {
      const std::string& name = call.args[0].s;
      if (name.empty() || name == "null") {
        o.imager.reset();
      } else {
        o.imager = ShaderBinding{name, call.params, Imath::M44f(), call.loc};
      }
      return true;
    }
    case RequestId::Quantize:
      return apply_quantize(o, call, diag);
    case RequestId::Display:
      return apply_display(o, call);
    case RequestId::DisplayChannel:
      o.display_channels.emplace_back(call.args[0].s, call.params);
      return true;
    case RequestId::Hider:
      return apply_hider(o, call, diag);
    case RequestId::ColorSamples:
      return apply_color_samples(o, call, diag);
    case RequestId::RelativeDetail:
      o.relative_detail = number(call.args[0]);
      return true;
    case RequestId::Option:
      apply_option_request(o, call, diag);
      return true;
    case RequestId::Camera:
      warn(diag, call, ErrorCode::unimplement, "named cameras are not supported; ignored");
      return true;
    default:
      return false;
  }
}

float frame_aspect_ratio(const Options& o) {
  if (o.frame_aspect) return *o.frame_aspect;
  return float(o.xres) * o.pixel_aspect / float(o.yres);
}

std::array<float, 4> screen_window(const Options& o) {
  if (o.screen_window) return *o.screen_window;
  const float a = frame_aspect_ratio(o);
  if (a >= 1) return {-a, a, -1, 1};
  return {-1, 1, -1 / a, 1 / a};
}

Imath::M44f camera_to_screen(const Options& o) {
  if (o.projection == ProjectionKind::perspective) {
    if (auto m = math::perspective_projection(o.fov, o.near_clip, o.far_clip)) return *m;
  }
  return math::orthographic_projection();
}

Imath::M44f screen_to_raster(const Options& o) {
  const std::array<float, 4> w = screen_window(o);
  // xr = xres·(sx − l)/(r − l), yr = yres·(t − sy)/(t − b).
  const float sx = float(o.xres) / (w[1] - w[0]);
  const float sy = float(o.yres) / (w[3] - w[2]);
  Imath::M44f m;
  m[0][0] = sx;
  m[1][1] = -sy;
  m[3][0] = -w[0] * sx;
  m[3][1] = w[3] * sy;
  return m;
}

Imath::M44f raster_to_ndc(const Options& o) {
  return math::scale(1.0f / float(o.xres), 1.0f / float(o.yres), 1);
}

Imath::M44f camera_to_raster(const Options& o) {
  return camera_to_screen(o) * screen_to_raster(o);
}

PixelRect crop_pixels(const Options& o) {
  // In float, as the window was given: 15 × 0.2f is exactly 3 there, one more in double.
  auto edge = [](float f, int res) {
    const int v = int(std::ceil(float(res) * f));
    return v < 0 ? 0 : (v > res ? res : v);
  };
  return {edge(o.crop[0], o.xres), edge(o.crop[1], o.xres), edge(o.crop[2], o.yres),
          edge(o.crop[3], o.yres)};
}

}  // namespace state
