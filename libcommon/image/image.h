// In-memory images and file I/O. Image is a plain float raster so that tools and tests can use
// it without pulling in OpenImageIO; read() and write() go through OpenImageIO, which picks the
// file format from the extension. They are defined in image/oiio/ (library common_image_io,
// linked by the programs that link OpenImageIO); render calls them through image::Backend
// (backend.h) instead.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace image {

// Thrown by read() and write() on any failure; the message names the file and carries
// OpenImageIO's error text. Also thrown for images whose fields are inconsistent.
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A float raster: `pixels` holds width * height * channels values, row-major, channels
// interleaved, top row first (pixel (x, y) channel c is pixels[(y * width + x) * channels + c]).
// `channel_names` has `channels` entries ("R", "G", "B", "A", ...) or is empty (then the
// default_channel_names() apply).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::string> channel_names;
  std::vector<float> pixels;

  Image() = default;
  // A zero-filled image of the given size with default_channel_names(channels).
  // Throws ImageError if a dimension is negative.
  Image(int width, int height, int channels);

  // Index into `pixels`. No bounds check (at() asserts in debug builds).
  size_t index(int x, int y, int c) const {
    return (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
               static_cast<size_t>(channels) +
           static_cast<size_t>(c);
  }
  float& at(int x, int y, int c);
  float at(int x, int y, int c) const;

  size_t pixel_count() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  bool empty() const { return pixel_count() == 0 || channels == 0; }

  // True when the dimensions are non-negative, pixels.size() == width * height * channels and
  // channel_names is empty or has `channels` entries.
  bool valid() const;

  // channel_names[c], or default_channel_names(channels)[c] when channel_names is empty
  // ("channel<c>" for c outside [0, channels)).
  std::string channel_name(int c) const;
};

// "Y" for 1 channel, "Y","A" for 2, "R","G","B" for 3, "R","G","B","A" for 4; further channels
// are named "channel4", "channel5", ... (the names OpenImageIO uses by default).
std::vector<std::string> default_channel_names(int channels);

// Pixel data type stored in the file.
enum class PixelType { uint8, uint16, half, float32 };
std::string_view pixel_type_name(PixelType t);

struct WriteOptions {
  // Formats that cannot store the requested type store the nearest one they support (for
  // example PNG stores uint16 when asked for half or float). Integer types clamp to [0, 1] and
  // round to the nearest step.
  PixelType type = PixelType::float32;
  // OpenImageIO "compression" attribute ("zip", "piz", "dwaa:45", "lzw", "jpeg:90", ...); empty
  // keeps the format's default.
  std::string compression;
};

// Reads the first subimage (the data window of its highest-resolution level) of any format
// OpenImageIO knows, converting every channel to float. Integer formats map to [0, 1]. Images
// with unassociated alpha in the file (PNG, for example) come back with associated
// (premultiplied) alpha, as OpenImageIO delivers them. Throws ImageError when the file is
// missing, unreadable, deep or a volume.
Image read(const std::string& path);

// Writes `img` to `path` in the format its extension names (.exr, .tif/.tiff, .png, .jpg, ...).
// Data goes to a temporary file next to `path` ("out.tmp<pid>-<n>.png") that is renamed onto
// `path` only once it is complete: on any failure nothing appears under `path` (an existing
// file stays untouched) and the temporary file is removed. Associated alpha is converted for
// formats that store it unassociated, mirroring read(). Throws ImageError when `img` is empty or
// not valid(), the format is unknown or cannot hold the image (e.g. 5 channels in PNG), or any
// I/O fails.
void write(const std::string& path, const Image& img, const WriteOptions& options = {});

}  // namespace image
