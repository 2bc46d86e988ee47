#include "image/info.h"

#include <OpenImageIO/imageio.h>

#include <memory>
#include <sstream>

namespace image {
namespace {

std::string oiio_message(const std::string& object_error) {
  std::string global = OIIO::geterror();
  if (object_error.empty()) return global.empty() ? "unknown OpenImageIO error" : global;
  if (global.empty()) return object_error;
  return object_error + "; " + global;
}

}  // namespace

ImageInfo read_info(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw ImageError("image: " + path + ": cannot open: " + oiio_message(""));
  const OIIO::ImageSpec spec = in->spec();
  ImageInfo info;
  info.path = path;
  info.format_name = in->format_name();
  info.width = spec.width;
  info.height = spec.height;
  info.depth = spec.depth;
  info.x = spec.x;
  info.y = spec.y;
  info.full_width = spec.full_width;
  info.full_height = spec.full_height;
  info.full_x = spec.full_x;
  info.full_y = spec.full_y;
  info.channels = spec.nchannels;
  for (int c = 0; c < spec.nchannels; ++c) {
    info.channel_names.push_back(c < static_cast<int>(spec.channelnames.size())
                                     ? spec.channelnames[static_cast<size_t>(c)]
                                     : "channel" + std::to_string(c));
  }
  info.data_type = spec.format.c_str();
  if (!spec.channelformats.empty()) {
    bool mixed = false;
    for (const auto& t : spec.channelformats) mixed = mixed || t != spec.channelformats.front();
    if (mixed) {
      for (const auto& t : spec.channelformats) info.channel_types.emplace_back(t.c_str());
    }
  }
  info.alpha_channel = spec.alpha_channel;
  info.z_channel = spec.z_channel;
  info.deep = spec.deep;
  info.tile_width = spec.tile_width;
  info.tile_height = spec.tile_height;
  for (const auto& p : spec.extra_attribs) {
    info.metadata.emplace_back(p.name().string(), spec.metadata_val(p, true));
  }

  // Mip levels of the first subimage, then the number of subimages. seek_subimage() fails
  // (harmlessly) past the last one; its error text is cleared so that it never leaks.
  int levels = 1;
  while (in->seek_subimage(0, levels)) ++levels;
  info.miplevels = levels;
  int subimages = 1;
  while (in->seek_subimage(subimages, 0)) ++subimages;
  info.subimages = subimages;
  (void)in->geterror();
  (void)OIIO::geterror();
  in->close();
  return info;
}

std::string to_string(const ImageInfo& info) {
  std::ostringstream out;
  out << info.path << ": " << info.width << "x" << info.height;
  if (info.depth > 1) out << "x" << info.depth;
  out << ", " << info.channels << (info.channels == 1 ? " channel" : " channels") << " (";
  for (size_t c = 0; c < info.channel_names.size(); ++c) {
    out << (c ? ", " : "") << info.channel_names[c];
    if (c < info.channel_types.size()) out << " " << info.channel_types[c];
  }
  out << "), " << info.data_type << ", " << info.format_name << (info.deep ? ", deep" : "") << "\n";
  if (info.x != 0 || info.y != 0 || info.full_width != info.width ||
      info.full_height != info.height || info.full_x != info.x || info.full_y != info.y) {
    out << "  data window " << info.width << "x" << info.height << " at (" << info.x << ", "
        << info.y << "), display window " << info.full_width << "x" << info.full_height << " at ("
        << info.full_x << ", " << info.full_y << ")\n";
  }
  if (info.tile_width > 0) {
    out << "  tiles " << info.tile_width << "x" << info.tile_height;
  } else {
    out << "  scanlines";
  }
  out << ", " << info.miplevels << (info.miplevels == 1 ? " mip level" : " mip levels") << ", "
      << info.subimages << (info.subimages == 1 ? " subimage" : " subimages") << "\n";
  for (const auto& [key, value] : info.metadata) out << "  " << key << " = " << value << "\n";
  return out.str();
}

}  // namespace image
