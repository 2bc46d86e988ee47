// Displays (shading.md 5.7): which channels of the finished image a `Display` request wants,
// quantized its way, written as an image file through image::write or as a "zfile".
#pragma once

#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "image/backend.h"
#include "image/image.h"
#include "reyes/hider.h"
#include "reyes/output.h"
#include "rib/call.h"

namespace reyes {

// One `Display name type mode` request. A leading "+" on the name (add a display) is the scene
// side's business and is stripped by from_request().
struct DisplaySpec {
  std::string name;
  std::string type = "file";
  std::string mode = "rgba";
  // The display's own quantizer (Display "quantize" [zero one min max], "dither" amp): it
  // replaces the frame's colour quantizer for colour, opacity and alpha, and the depth quantizer
  // when every channel of the display is depth (mode "z"). AOVs keep their own.
  std::optional<Quantizer> quantize;
  std::string compression;  // Display "compression" (image::WriteOptions); empty: the default
  base::SourceLoc loc;

  static DisplaySpec from_request(std::string name, std::string type, std::string mode);
};

// Reads a Display request's parameter list into `spec` (shading.md 5.5, 5.7): "quantize"
// [zero one min max] and "dither" [amplitude] (integer or float values) set spec.quantize,
// starting from the quantizer they replace (settings.depth for mode "z", settings.color
// otherwise), so a lone "dither" keeps the frame's range and a lone "quantize" its dither;
// "compression" (tiff: none, lzw, zip, packbits; exr: none, rle, zip, piz, ...; "deflate" is zip)
// is handed to image::write.
// Returns one message per parameter it does not use: unknown names, and "quantize" without
// 4 values, "dither" without 1, max < min, or non-finite values (those leave spec.quantize as
// the other parameters make it). zfile and shadow displays store float depth: a quantize or
// dither there is reported too.
std::vector<std::string> apply_display_params(DisplaySpec& spec, const rib::ParamList& params,
                                              const OutputSettings& settings);

// Where a file channel's values come from.
struct ChannelSource {
  enum class Kind : uint8_t { color, opacity, alpha, depth, aov };
  Kind kind = Kind::color;
  int component = 0;  // within colour/opacity, or the float index within the AOV
  int aov = -1;       // index into the render's AOV list
  std::string name;   // the file channel name
};

// The channels a mode names: "rgb", "rgba", "rgbz", "rgbaz", "a", "z", "az", "Ci", "Oi", the
// name of an AOV (optionally typed: "color aov_diffuse"), or a comma list of those
// ("Ci,a,z"). Channel names are R G B A Z; a lone 3- or 4-float AOV is R G B (A), otherwise
// AOV channels are "<name>" (1 float) or "<name>.R" … ("<name>.0" … beyond 4 floats). nullopt
// (and `error` set) for an unknown name.
std::optional<std::vector<ChannelSource>> display_channels(const std::string& mode,
                                                           const std::vector<AovChannel>& aovs,
                                                           std::string* error);

// The camera matrices a zfile carries (row-major, RenderMan's row-vector convention).
struct DisplayMatrices {
  std::array<float, 16> world_to_camera{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::array<float, 16> world_to_screen{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

// The image a display stores: its channels quantized (colour, opacity and alpha by the
// display's own quantizer or settings.color, depth by settings.depth or, when every channel is
// depth, the display's own; AOVs by their aov_quantizers entry or unquantized) and the file's pixel
// type. When the channels need different types the file is float32 and integer codes are stored as
// code / (2^bits − 1).
struct DisplayImage {
  image::Image pixels;
  image::WriteOptions options;
};
std::optional<DisplayImage> display_image(const FinishedImage& img, const DisplaySpec& spec,
                                          const OutputSettings& settings,
                                          const std::vector<AovChannel>& aovs, std::string* error);

// Writes one display: types "file", "tiff", "framebuffer" (the file only; the window is
// imgview's), "openexr"/"exr", "png" go through images.write (image::Backend). The format is the
// one the name's extension names (tif, tiff, exr, png, jpg, ...); a name without a known image
// extension (the default "ri.pic") gets the type's format: TIFF for file, tiff and framebuffer,
// OpenEXR for openexr/exr, PNG for png. "zfile" writes the raw depth file of image::write_zfile
// (magic, width, height, world-to-camera, world-to-screen, depths; shading.md 4.5), which
// MakeShadow and txmake --shadow read. "shadow" (alias "shadowmap") writes the finished shadow map
// directly: the file image::make_shadow (txmake --shadow) makes from that zfile. Both take the
// depth channel whatever the mode (another mode than "z" is warned about). Failures are
// reported at spec.loc and return false.
bool write_display(const FinishedImage& img, const DisplaySpec& spec,
                   const OutputSettings& settings, const std::vector<AovChannel>& aovs,
                   const DisplayMatrices& matrices, const image::Backend& images,
                   base::Diagnostics& diagnostics);

// Finishes `fb` once and writes every display; returns how many were written. Failures are
// reported per display and do not stop the others. The frame is finished in strips of rows
// (finish(fb, settings, rect)) straight into every display's image, so no whole finished copy of
// the frame is kept besides the display images; when the displays repeat channels so much that
// their images together outweigh that copy plus the largest of them, the frame is finished
// whole and the displays are made one at a time. The files are the same either way.
size_t write_displays(const Framebuffer& fb, const std::vector<DisplaySpec>& displays,
                      const OutputSettings& settings, const std::vector<AovChannel>& aovs,
                      const DisplayMatrices& matrices, const image::Backend& images,
                      base::Diagnostics& diagnostics);

// The displays of one frame made bucket by bucket while it renders: add() finishes and
// quantizes a filtered bucket's pixels into every display image (on the worker that filtered
// it), so that after the last bucket only the files remain to be encoded and written. The
// files are byte for byte those of write_displays(): every output pixel depends on its own
// framebuffer pixel, its position and the settings alone (the dither is a function of (x, y)
// and the seed; the imager is per pixel).
//
// It streams only when that changes nothing else: a non-empty window, displays that
// write_displays() would start without a message (known types and modes, zfile and shadow
// displays of mode "z"), and images that together hold no more than write_displays() keeps at
// once. Otherwise streaming() is false, add() does nothing and write() is write_displays().
// Use: DisplayStream s(window, displays, settings, aovs); during the render
// s.add(fb, bucket) for every bucket (concurrently for distinct buckets); then
// s.write(fb, matrices, images, diagnostics).
class DisplayStream {
 public:
  DisplayStream(const PixelRect& window, std::vector<DisplaySpec> displays, OutputSettings settings,
                std::vector<AovChannel> aovs);
  ~DisplayStream();
  DisplayStream(const DisplayStream&) = delete;
  DisplayStream& operator=(const DisplayStream&) = delete;

  bool streaming() const { return streaming_; }
  // Finishes the pixels of `rect` (inside the window and fb.window: fb is the frame's
  // framebuffer or one holding just those pixels, BucketRenderer::keep_framebuffer) into every
  // display image. The images are allocated by the first call. Safe to call concurrently for
  // disjoint rectangles; each pixel of the window must be added once before write().
  void add(const Framebuffer& fb, const PixelRect& rect);
  // Writes every display in order, reporting failures at their Display request; returns how
  // many were written. When streaming, fb is not read again (the added pixels are used).
  size_t write(const Framebuffer& fb, const DisplayMatrices& matrices, const image::Backend& images,
               base::Diagnostics& diagnostics);

 private:
  struct Pending;
  std::vector<DisplaySpec> displays_;
  OutputSettings settings_;
  std::vector<AovChannel> aovs_;
  PixelRect window_;
  bool streaming_ = false;
  std::once_flag started_;
  std::unique_ptr<Pending> pending_;  // set by the first add()
};

}  // namespace reyes
