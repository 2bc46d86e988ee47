// Depth images with the view that made them: what a "zfile"/"shadowmap" display writes and what
// MakeShadow reads (shading.md 4.5). write_depth and read_depth use OpenImageIO: defined in
// image/oiio/ (common_image_io; render calls them through image::Backend); write_zfile is plain.
#pragma once

#include <array>
#include <string>

#include "image/image.h"

namespace image {

using Matrix4 = std::array<float, 16>;  // row-major, row vectors (p' = p·M)
Matrix4 identity_matrix();

struct DepthMap {
  Image depth;  // one channel: camera-space z of the nearest opaque surface (FLT_MAX: empty)
  Matrix4 world_to_camera = identity_matrix();  // Nl
  Matrix4 world_to_screen = identity_matrix();  // NP (screen x, y in [-1, 1] after the divide)
};

// Writes a one-channel float image with "worldtocamera" and "worldtoscreen" attributes, in the
// format of the extension: TIFF (.tif, .tiff, .z, .zfile, .shd and anything OpenImageIO does
// not know) or OpenEXR (.exr). Temporary name, then rename.
void write_depth(const std::string& path, const DepthMap& map);

// Writes the raw zfile layout read_depth accepts (shading.md 4.5): uint32 magic 0x2f0867ab,
// uint16 width, uint16 height, Nl[16] (world to camera), NP[16] (world to screen), then
// width·height float32 depths, little-endian. Temporary name, then rename. Throws ImageError
// (also for images wider or taller than 65535).
void write_zfile(const std::string& path, const DepthMap& map);

// Reads what write_depth wrote, any one-channel float image OpenImageIO reads (matrices default
// to the identity when absent), or a raw zfile: uint32 magic 0x2f0867ab, uint16 width, uint16
// height, Nl[16], NP[16] floats, then width·height floats, little-endian. Throws ImageError.
DepthMap read_depth(const std::string& path);

}  // namespace image
