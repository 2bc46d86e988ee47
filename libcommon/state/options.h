// Options (rib.md 4.2, 4.3, 7.2, 7.7; shading.md 5.x, 6.1): the per-frame settings of camera,
// sampling and output, with RenderMan's defaults when a request is absent, how each request
// changes them, and the camera matrices they imply.
#pragma once

#include <Imath/ImathMatrix.h>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.h"
#include "rib/call.h"
#include "rib/filters/search_path.h"
#include "state/shader_binding.h"

namespace state {

enum class ProjectionKind : uint8_t { orthographic, perspective };

// Quantize one min max dither (shading.md 5.5): one = 0 means float output, unquantized.
// q = round(zero + v·(one − zero) + dither·ξ), clamped to [min, max]; `zero` is only set by a
// Display's "quantize" [zero one min max] (0 for Quantize).
struct Quantizer {
  float one = 255, min = 0, max = 255, dither = 0.5f, zero = 0;
  bool operator==(const Quantizer&) const = default;
};

struct Display {
  std::string name;  // without the "+" that added it
  std::string type;  // as given: "file", "tiff", "framebuffer", "zfile", "shadow", "openexr"...
  std::string mode;  // "rgba", "rgb", "z", "a", "rgbaz", an AOV name...
  rib::ParamList params;
  base::SourceLoc loc;
  bool is_default = false;  // the implicit display of a frame with no Display request
};

struct Options;

// How a Display is written (shading.md 5.7). "file" and "framebuffer" pick the format from the
// name's extension (tif/tiff, exr, png; TIFF otherwise); "framebuffer" writes the file too and
// leaves showing it to imgview.
enum class ImageFormat : uint8_t { tiff, openexr, png, zfile, shadow };
struct DisplayTarget {
  ImageFormat format = ImageFormat::tiff;
  bool framebuffer = false;
  // The mode: standard channels, or output variables (AOVs) by name, a type word dropped
  // ("color aov_diffuse" → "aov_diffuse"; "Ci,a,z" lists split at commas).
  bool rgb = false, alpha = false, z = false;
  std::vector<std::string> aovs;
  Quantizer quantizer;  // the frame's colour or depth quantizer, or the display's own
};
// nullopt with *error set for an unknown display type or an empty mode.
std::optional<DisplayTarget> resolve_display(const Display& d, const Options& o,
                                             std::string* error);

// Option "limits" (shading.md 6.1).
struct Limits {
  int bucket_x = 16, bucket_y = 16;
  int gridsize = 256;
  int eyesplits = 10;
  int texturememory_kb = 8192;
  std::array<float, 3> zthreshold{1, 1, 1};
};

// Option "searchpath": colon-separated directory lists. The defaults (what `@` stands for) are
// the tool's; an Option replaces a path with `&` standing for its previous value.
struct SearchPaths {
  std::string shader = ".", archive = ".", texture = ".", display = ".", procedural = ".",
              resource = ".";
};

// Expands one searchpath value: each colon-separated entry "&" becomes `previous`, "@" becomes
// `default_path` (each of those may itself hold several entries); empty entries are dropped.
// "a:&:@" with previous "p1:p2" and default "d" gives "a:p1:p2:d". (One implementation for
// every reader of RIB: rib/filters/search_path.h.)
using rib::filters::expand_search_path;

// The file `name` stands for along a colon-separated search path: an absolute name as it is,
// a relative one in each directory of the path in order ("." or an empty path: the working
// directory). When `name` has no extension, each of `extensions` (".sl", ".slx", ...) is tried
// after the bare name in each directory. "" when nothing exists (rib::filters::find_in_dirs).
std::string find_in_search_path(std::string_view name, std::string_view search_path,
                                const std::vector<std::string>& extensions = {});

struct Options {
  // Camera (rib.md 4.2).
  int xres = 640, yres = 480;
  float pixel_aspect = 1;
  std::optional<float> frame_aspect;                  // FrameAspectRatio, when given
  std::optional<std::array<float, 4>> screen_window;  // ScreenWindow l r b t, when given
  std::array<float, 4> crop{0, 1, 0, 1};              // xmin xmax ymin ymax (NDC)
  ProjectionKind projection = ProjectionKind::orthographic;
  float fov = 90;
  rib::ParamList projection_params;
  float near_clip = 1e-10f, far_clip = 1e38f;
  std::vector<std::array<float, 6>> clipping_planes;  // point, normal (camera space)
  float fstop = 1e38f, focal_length = 0, focal_distance = 0;
  float shutter_open = 0, shutter_close = 0;

  // Sampling and output (rib.md 4.3).
  float pixel_variance = 0;
  float xsamples = 2, ysamples = 2;
  std::string filter = "gaussian";
  float filter_xwidth = 2, filter_ywidth = 2;
  float gain = 1, gamma = 1;
  std::optional<ShaderBinding> imager;
  Quantizer color_quantizer{255, 0, 255, 0.5f};
  Quantizer depth_quantizer{0, 0, 0, 0};
  std::vector<std::pair<std::string, Quantizer>> channel_quantizers;  // Quantize "<aov>" ...
  std::vector<Display> displays;  // never empty: the default "ri.pic" until a Display
  std::vector<std::pair<std::string, rib::ParamList>> display_channels;  // DisplayChannel
  std::string hider = "hidden";
  rib::ParamList hider_params;
  bool jitter = true;                // Hider "hidden" "jitter"
  std::string depth_filter = "min";  // Hider "hidden" "depthfilter"
  int ncolor = 3;                    // ColorSamples: components of every colour
  std::vector<float> n_to_rgb;       // ncolor×3, row per component (empty = identity)
  float relative_detail = 1;

  Limits limits;
  SearchPaths searchpath;
  SearchPaths default_searchpath;        // what `@` means
  std::string specular_model = "prman";  // Option "shading" "specularmodel"
  // Every Option parameter as "category:name" (user options are "user:name"), the ones
  // interpreted above included, for option() queries and later stages.
  NamedParams named;

  Options();  // with the default display
  explicit Options(const SearchPaths& defaults);
};

// The default display of a frame that names none (rib.md 4.3, issue 4): "ri.pic", TIFF, rgba.
Display default_display();

// Applies one request of kind `option` in requests.def (Format ... Option, Camera). Bad values
// are reported at call.loc and leave the option unchanged. Returns false for any other
// request. Projection does not touch the transform here; the graphics state resets it.
bool apply_option(Options& options, const rib::Call& call, base::Diagnostics& diag);

// Derived camera values.
float frame_aspect_ratio(const Options& o);  // given, else xres·pixel_aspect/yres
// Given, else (−a, a, −1, 1) for a ≥ 1 and (−1, 1, −1/a, 1/a) otherwise (rib.md 7.4).
std::array<float, 4> screen_window(const Options& o);
// Camera → screen by the projection (math/transform.h for the screen z convention).
Imath::M44f camera_to_screen(const Options& o);
// Screen → raster: the screen window onto [0, xres] × [0, yres], y down; z unchanged.
Imath::M44f screen_to_raster(const Options& o);
// Raster → NDC: x / xres, y / yres; z unchanged.
Imath::M44f raster_to_ndc(const Options& o);
Imath::M44f camera_to_raster(const Options& o);

// The pixels the crop window selects, half-open: [x0, x1) × [y0, y1), from
// ceil(xres·xmin) to ceil(xres·xmax) (rib.md 7.4), clamped to the image.
struct PixelRect {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool operator==(const PixelRect&) const = default;
};
PixelRect crop_pixels(const Options& o);

// True when `name` is one of the pixel filters of shading.md 5.2 (box, triangle, catmull-rom,
// gaussian, sinc, mitchell, blackman-harris, disk, bessel, lanczos), or "separable-" and one of
// them.
bool known_pixel_filter(std::string_view name);

}  // namespace state
