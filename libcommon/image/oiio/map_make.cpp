// The bakes of map_make.h (make_texture, make_shadow, environments) through OpenImageIO.
#include "image/map_make.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <system_error>

#include "image/depth_map.h"
#include "image/oiio/util.h"

namespace image {

namespace fs = std::filesystem;
using detail::fail;
using detail::oiio_error;

namespace {

constexpr float kPi = 3.14159265358979323846f;

// RenderMan filter names to OpenImageIO's.
std::string oiio_filter(const std::string& name) {
  if (name == "b-spline") return "bspline";
  if (name == "lanczos") return "lanczos3";
  return name;
}

int power_of_two(int n, Resize mode) {
  int up = 1;
  while (up < n) up *= 2;
  int down = up > n ? up / 2 : up;
  switch (mode) {
    case Resize::none:
      return n;
    case Resize::up:
      return up;
    case Resize::down:
      return std::max(1, down);
    case Resize::round:
      return (n - down) < (up - n) ? std::max(1, down) : up;
  }
  return n;
}

bool up_to_date(const std::vector<std::string>& inputs, const std::string& output) {
  std::error_code ec;
  auto out_time = fs::last_write_time(output, ec);
  if (ec) return false;
  for (const std::string& in : inputs) {
    auto in_time = fs::last_write_time(in, ec);
    // make's rule: out of date only when an input is strictly newer (file times are coarse).
    if (ec || in_time > out_time) return false;
  }
  return true;
}

void require_input(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(path, "cannot read", "no such file");
}

MakeResult describe(const std::string& path) {
  MakeResult r;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return r;
  const OIIO::ImageSpec& spec = in->spec();
  r.width = spec.width;
  r.height = spec.height;
  r.channels = spec.nchannels;
  r.format = spec.get_string_attribute("textureformat");
  int levels = 0;
  while (in->seek_subimage(0, levels)) ++levels;
  r.levels = levels;
  return r;
}

OIIO::ImageSpec config_for(const MakeOptions& o, const std::string& output, OIIO::TypeDesc native) {
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = std::max(8, o.tile);
  config.tile_depth = 1;
  config.format = o.type ? detail::oiio_type(*o.type) : native;
  config.attribute("compression", o.compression);
  std::string wrap(wrap_name(o.swrap));
  wrap += ',';
  wrap += wrap_name(o.twrap);
  config.attribute("wrapmodes", wrap);
  config.attribute("maketx:filtername", oiio_filter(o.filter));
  config.attribute("maketx:fileformatname",
                   fs::path(output).extension() == ".exr" ? "openexr" : "tiff");
  config.attribute("maketx:compute_average", 1);
  return config;
}

// Runs OpenImageIO's texture maker on `src` into a temporary file, then renames it.
MakeResult bake(OIIO::ImageBufAlgo::MakeTextureMode mode, const OIIO::ImageBuf& src,
                const std::string& output, const OIIO::ImageSpec& config) {
  const std::string temp = detail::temp_name(output);
  std::ostringstream log;
  if (!OIIO::ImageBufAlgo::make_texture(mode, src, temp, config, &log)) {
    std::string err = oiio_error(log.str());
    detail::remove_quietly(temp);
    fail(output, "cannot make map", err);
  }
  std::error_code ec;
  fs::rename(temp, output, ec);
  if (ec) {
    detail::remove_quietly(temp);
    fail(output, "cannot rename into place", ec.message());
  }
  return describe(output);
}

OIIO::ImageBuf load(const std::string& path) {
  require_input(path);
  OIIO::ImageBuf buf(path);
  if (!buf.read(0, 0, /*force=*/true)) fail(path, "cannot read", oiio_error(buf.geterror()));
  return buf;
}

// Resizes to powers of two as `mode` asks (OpenImageIO only knows "up").
OIIO::ImageBuf resized(OIIO::ImageBuf src, const MakeOptions& o, const std::string& path) {
  const OIIO::ImageSpec& spec = src.spec();
  int w = power_of_two(spec.width, o.resize), h = power_of_two(spec.height, o.resize);
  if (w == spec.width && h == spec.height) return src;
  OIIO::ROI roi(0, w, 0, h, 0, 1, 0, spec.nchannels);
  OIIO::ImageBuf out = OIIO::ImageBufAlgo::resize(src, oiio_filter(o.filter), 0.0f, roi);
  if (out.has_error()) fail(path, "cannot resize", out.geterror());
  return out;
}

OIIO::ImageBuf wrap_image(const Image& img) {
  OIIO::ImageSpec spec(img.width, img.height, img.channels, OIIO::TypeDesc::FLOAT);
  for (int c = 0; c < img.channels; ++c) spec.channelnames[c] = img.channel_name(c);
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, img.pixels.data());
  return buf;
}

// With --newer (only_if_newer), the existing map's description when no input is newer than it.
std::optional<MakeResult> skip_if_up_to_date(const std::vector<std::string>& inputs,
                                             const std::string& output,
                                             const MakeOptions& options) {
  if (!options.only_if_newer || !up_to_date(inputs, output)) return std::nullopt;
  MakeResult r = describe(output);
  r.skipped = true;
  return r;
}

}  // namespace

MakeResult make_texture(const std::string& input, const std::string& output,
                        const MakeOptions& options) {
  require_input(input);
  if (auto skipped = skip_if_up_to_date({input}, output, options)) return *skipped;
  OIIO::ImageBuf src = resized(load(input), options, input);
  return bake(OIIO::ImageBufAlgo::MakeTxTexture, src, output,
              config_for(options, output, src.spec().format));
}

MakeResult make_shadow(const std::string& input, const std::string& output,
                       const MakeOptions& options) {
  require_input(input);
  if (auto skipped = skip_if_up_to_date({input}, output, options)) return *skipped;
  return make_shadow(read_depth(input), output, options);
}

MakeResult make_shadow(const DepthMap& depth, const std::string& output,
                       const MakeOptions& options) {
  if (depth.depth.channels != 1 || !depth.depth.valid() || depth.depth.empty())
    fail(output, "cannot make shadow map", "the depth image needs one channel and some pixels");
  OIIO::ImageBuf src = wrap_image(depth.depth);
  MakeOptions o = options;
  o.type = PixelType::float32;  // depths are never quantized
  OIIO::ImageSpec config = config_for(o, output, OIIO::TypeDesc::FLOAT);
  config.attribute("worldtocamera", OIIO::TypeMatrix, depth.world_to_camera.data());
  config.attribute("worldtoscreen", OIIO::TypeMatrix, depth.world_to_screen.data());
  return bake(OIIO::ImageBufAlgo::MakeTxShadow, src, output, config);
}

MakeResult make_latlong_environment(const std::string& input, const std::string& output,
                                    const MakeOptions& options) {
  require_input(input);
  if (auto skipped = skip_if_up_to_date({input}, output, options)) return *skipped;
  MakeOptions o = options;
  o.swrap = Wrap::periodic;  // longitude wraps around; latitude stops at the poles
  o.twrap = Wrap::clamp;
  OIIO::ImageBuf src = resized(load(input), o, input);
  return bake(OIIO::ImageBufAlgo::MakeTxEnvLatl, src, output,
              config_for(o, output, src.spec().format));
}

MakeResult make_cube_environment(const std::array<std::string, 6>& faces, const std::string& output,
                                 const MakeOptions& options) {
  for (const std::string& f : faces) require_input(f);
  if (auto skipped =
          skip_if_up_to_date(std::vector<std::string>(faces.begin(), faces.end()), output, options))
    return *skipped;
  std::array<Image, 6> face;
  for (int i = 0; i < 6; ++i) {
    face[i] = read(faces[i]);
    if (face[i].width != face[0].width || face[i].height != face[0].height ||
        face[i].channels != face[0].channels)
      fail(faces[i], "cannot make cube map",
           "every face must have the size and channels of " + faces[0]);
  }
  const Image& f0 = face[0];
  // A 90° face spans a quarter of the longitudes: 4 faces around, 2 from pole to pole.
  int width = 4 * f0.width, height = 2 * f0.width;
  Image latlong(width, height, f0.channels);
  latlong.channel_names = f0.channel_names;
  for (int y = 0; y < height; ++y) {
    float theta = (static_cast<float>(y) + 0.5f) / static_cast<float>(height) * kPi;
    for (int x = 0; x < width; ++x) {
      float phi = ((static_cast<float>(x) + 0.5f) / static_cast<float>(width) - 0.5f) * 2 * kPi;
      float rx = std::sin(theta) * std::cos(phi), ry = std::sin(theta) * std::sin(phi);
      float rz = std::cos(theta);
      CubeFaceCoord c = cube_face_coord(rx, ry, rz, options.fov);
      const Image& img = face[c.face];
      // Bilinear between texel centres, clamped at the face edges.
      float fx = std::clamp(c.s * static_cast<float>(img.width) - 0.5f, 0.0f,
                            static_cast<float>(img.width - 1));
      float fy = std::clamp(c.t * static_cast<float>(img.height) - 0.5f, 0.0f,
                            static_cast<float>(img.height - 1));
      int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
      int x1 = std::min(x0 + 1, img.width - 1), y1 = std::min(y0 + 1, img.height - 1);
      float wx = fx - static_cast<float>(x0), wy = fy - static_cast<float>(y0);
      for (int ch = 0; ch < img.channels; ++ch) {
        float top = img.at(x0, y0, ch) * (1 - wx) + img.at(x1, y0, ch) * wx;
        float bottom = img.at(x0, y1, ch) * (1 - wx) + img.at(x1, y1, ch) * wx;
        latlong.at(x, y, ch) = top * (1 - wy) + bottom * wy;
      }
    }
  }
  MakeOptions o = options;
  o.swrap = Wrap::periodic;
  o.twrap = Wrap::clamp;
  OIIO::ImageBuf src = wrap_image(latlong);
  OIIO::ImageSpec config = config_for(o, output, OIIO::TypeDesc::FLOAT);
  return bake(OIIO::ImageBufAlgo::MakeTxEnvLatl, src, output, config);
}

}  // namespace image
