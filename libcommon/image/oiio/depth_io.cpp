// image::write_depth and image::read_depth (depth_map.h) through OpenImageIO.
#include "image/depth_map.h"

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "image/oiio/util.h"

namespace image {

namespace fs = std::filesystem;
using detail::fail;
using detail::oiio_error;

namespace {

std::string format_for(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  return ext == ".exr" ? "openexr" : "tiff";
}

bool read_raw_zfile(const std::string& path, DepthMap* map) {
  std::ifstream in(path, std::ios::binary);
  uint32_t magic = 0;
  if (!in.read(reinterpret_cast<char*>(&magic), 4) || magic != detail::kZfileMagic) return false;
  uint16_t w = 0, h = 0;
  in.read(reinterpret_cast<char*>(&w), 2);
  in.read(reinterpret_cast<char*>(&h), 2);
  in.read(reinterpret_cast<char*>(map->world_to_camera.data()), 64);
  in.read(reinterpret_cast<char*>(map->world_to_screen.data()), 64);
  if (!in) fail(path, "cannot read zfile", "truncated header");
  map->depth = Image(w, h, 1);
  map->depth.channel_names = {"Z"};
  in.read(reinterpret_cast<char*>(map->depth.pixels.data()),
          static_cast<std::streamsize>(map->depth.pixels.size() * sizeof(float)));
  if (!in) fail(path, "cannot read zfile", "truncated depth data");
  return true;
}

void get_matrix(const OIIO::ImageSpec& spec, const char* name, Matrix4* m) {
  const OIIO::ParamValue* p = spec.find_attribute(name, OIIO::TypeMatrix);
  if (p) std::memcpy(m->data(), p->data(), 64);
}

}  // namespace

void write_depth(const std::string& path, const DepthMap& map) {
  const Image& z = map.depth;
  if (z.channels != 1 || !z.valid() || z.empty())
    fail(path, "cannot write depth", "a depth map needs exactly one channel and some pixels");
  auto out = OIIO::ImageOutput::create(format_for(path));
  if (!out) fail(path, "cannot write", oiio_error(""));
  OIIO::ImageSpec spec(z.width, z.height, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Z"};
  spec.z_channel = 0;
  spec.attribute("worldtocamera", OIIO::TypeMatrix, map.world_to_camera.data());
  spec.attribute("worldtoscreen", OIIO::TypeMatrix, map.world_to_screen.data());
  spec.attribute("compression", "zip");
  const std::string temp = detail::temp_name(path);
  if (!out->open(temp, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, z.pixels.data()) ||
      !out->close()) {
    std::string err = oiio_error(out->geterror());
    detail::remove_quietly(temp);
    fail(path, "cannot write", err);
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    detail::remove_quietly(temp);
    fail(path, "cannot rename into place", ec.message());
  }
}

DepthMap read_depth(const std::string& path) {
  DepthMap map;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(path, "cannot read depth", "no such file");
  if (read_raw_zfile(path, &map)) return map;
  auto in = OIIO::ImageInput::open(path);
  if (!in) fail(path, "cannot read depth", oiio_error(""));
  const OIIO::ImageSpec& spec = in->spec();
  get_matrix(spec, "worldtocamera", &map.world_to_camera);
  get_matrix(spec, "worldtoscreen", &map.world_to_screen);
  // One channel, or the Z channel of a multi-channel image (an rgbz display).
  int channel = spec.z_channel >= 0 ? spec.z_channel : 0;
  if (spec.nchannels > 1 && spec.z_channel < 0)
    fail(path, "cannot read depth", "no Z channel among " + std::to_string(spec.nchannels));
  map.depth = Image(spec.width, spec.height, 1);
  map.depth.channel_names = {"Z"};
  if (!in->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::FLOAT, map.depth.pixels.data()))
    fail(path, "cannot read depth", oiio_error(in->geterror()));
  return map;
}

}  // namespace image
