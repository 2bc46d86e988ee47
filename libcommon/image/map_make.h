// Baking maps (shading.md 4.3, 4.6): plain textures, shadow maps and environment maps as tiled
// TIFF files that image::MapSystem (map_lookup.h) and OpenImageIO's TextureSystem read. Shared
// by txmake and the RIB requests MakeTexture, MakeShadow, MakeLatLongEnvironment and
// MakeCubeFaceEnvironment. The make_* functions are defined in image/oiio/ (common_image_io; render
// calls them through image::Backend), the coordinate helpers here for every program.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "image/depth_map.h"
#include "image/image.h"

namespace image {

// Wrap modes (4.1). "nonperiodic" and "nowrap" (Pixie's names) mean black.
enum class Wrap { black, periodic, clamp, mirror };
std::optional<Wrap> parse_wrap(std::string_view name);
std::string_view wrap_name(Wrap w);

// Resizing to powers of two before MIP-mapping: keep the size (none), grow (up), shrink
// (down) or take the nearer power (round) in each direction.
enum class Resize { none, up, down, round };
std::optional<Resize> parse_resize(std::string_view name);

struct MakeOptions {
  Wrap swrap = Wrap::black;
  Wrap twrap = Wrap::black;
  // The MIP-map resampling filter: box, triangle, gaussian, catmull-rom, sinc, b-spline,
  // mitchell, blackman-harris, lanczos3, disk (RenderMan and OpenImageIO names).
  std::string filter = "box";
  float swidth = 1, twidth = 1;  // RenderMan filter widths (see map_make.cpp for their use)
  Resize resize = Resize::none;
  std::optional<PixelType> type;    // default: the input's type (float for shadow maps)
  std::string compression = "zip";  // none, zip, lzw, packbits
  int tile = 64;
  float fov = 90;  // cube faces: the field of view they were rendered with, in degrees
  // Skip the bake when the output exists and is newer than every input.
  bool only_if_newer = false;
};

struct MakeResult {
  bool skipped = false;  // only_if_newer and up to date
  int width = 0, height = 0, channels = 0, levels = 0;
  std::string format;  // the file's textureformat: "Plain Texture", "Shadow", ...
};

// Throws ImageError naming the file on any failure (missing input, unreadable, bad options).
// The output is written under a temporary name and renamed when complete.
MakeResult make_texture(const std::string& input, const std::string& output,
                        const MakeOptions& options);
// `input` is a depth image: a one-channel float image whose "worldtocamera" and
// "worldtoscreen" attributes hold the light's view (as render's "zfile"/"shadowmap"
// displays write them), or a PRMan-style raw zfile. The map keeps both matrices.
MakeResult make_shadow(const std::string& input, const std::string& output,
                       const MakeOptions& options);
// The same map from depths in memory (what a "shadow"/"shadowmap" display writes): the file is
// identical to make_shadow of a depth file holding `depth`. options.only_if_newer is ignored.
MakeResult make_shadow(const DepthMap& depth, const std::string& output,
                       const MakeOptions& options);
// A lat-long picture in RenderMan's layout (+z up: the top row looks along +z; s = 0.5 at +x).
MakeResult make_latlong_environment(const std::string& input, const std::string& output,
                                    const MakeOptions& options);
// Six face renders px nx py ny pz nz (orientations of 4.4, options.fov), resampled into one
// lat-long environment map (OpenImageIO's environment() reads lat-long maps only).
MakeResult make_cube_environment(const std::array<std::string, 6>& faces, const std::string& output,
                                 const MakeOptions& options);

// The cube face (0..5 = px nx py ny pz nz) and face coordinates that direction R falls on
// (4.4: the largest |component|, ties x before y before z; k = 1/tan(fov/2)).
struct CubeFaceCoord {
  int face = 0;
  float s = 0, t = 0;
};
CubeFaceCoord cube_face_coord(float rx, float ry, float rz, float fov_degrees = 90);
// RenderMan lat-long coordinates of direction R (4.4): s = 0.5 + atan2(y, x)/2π,
// t = acos(z/|R|)/π.
void latlong_coord(float rx, float ry, float rz, float* s, float* t);

}  // namespace image
