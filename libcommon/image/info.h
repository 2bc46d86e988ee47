// What a file holds, without reading its pixels: the header of an image as OpenImageIO's
// ImageInput sees it, for `imgview info` (defined in image/oiio/: common_image_io).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "image/image.h"

namespace image {

struct ImageInfo {
  std::string path;
  std::string format_name;  // OpenImageIO's format name: "openexr", "png", "tiff", ...
  // Of the first subimage, highest-resolution level.
  int width = 0;  // data window
  int height = 0;
  int depth = 1;
  int x = 0;  // data window origin
  int y = 0;
  int full_width = 0;  // display window
  int full_height = 0;
  int full_x = 0;
  int full_y = 0;
  int channels = 0;
  std::vector<std::string> channel_names;
  std::string data_type;                   // "uint8", "uint16", "half", "float", ...
  std::vector<std::string> channel_types;  // per channel, when they differ; else empty
  int alpha_channel = -1;
  int z_channel = -1;
  bool deep = false;
  int tile_width = 0;  // 0 when the file is scanline-based
  int tile_height = 0;
  int subimages = 1;
  int miplevels = 1;  // of the first subimage
  // The remaining attributes (compression, software, colour space, ...), "name" = "value" with
  // OpenImageIO's human-readable value text, in the order the file gives them.
  std::vector<std::pair<std::string, std::string>> metadata;
};

// Opens `path` with OpenImageIO and reads its header. Throws ImageError (naming the file and
// carrying OpenImageIO's message) when the file is missing or not an image OpenImageIO reads.
ImageInfo read_info(const std::string& path);

// A few readable lines: "path: 640x480, 4 channels (R, G, B, A), half, openexr", the windows
// when they differ, tiles and mip levels, subimages, then "  key = value" for the metadata.
std::string to_string(const ImageInfo& info);

}  // namespace image
