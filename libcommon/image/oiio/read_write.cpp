// image::read and image::write (image.h) through OpenImageIO.
#include "image/image.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/thread.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

#include "image/oiio/util.h"

namespace image {
namespace {
namespace fs = std::filesystem;
using detail::fail;
using detail::oiio_error;
using detail::oiio_type;
using detail::remove_quietly;
using detail::temp_name;

// What OpenImageIO makes of a float written to an 8-bit file: x · 255 rounded half away from
// zero, clamped to [0, 255], NaN 0 (tests/unit/image pins it against OpenImageIO's own
// conversion). Written out so that it vectorises: OpenImageIO converts one value at a time,
// ~25 ms for an 1800 × 1200 RGB image, all of it on the render's serial tail.
void to_uint8(const float* in, uint8_t* out, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    float v = in[i] * 255.0f;
    v = v > 0.0f ? v : 0.0f;  // NaN too
    v = v < 255.0f ? v : 255.0f;
    const int whole = static_cast<int>(v);
    out[i] = static_cast<uint8_t>(whole + (v - static_cast<float>(whole) >= 0.5f ? 1 : 0));
  }
}
}  // namespace

Image read(const std::string& path) {
  OIIO::geterror();  // drop stale text left by earlier calls on this thread
  auto in = OIIO::ImageInput::open(path);
  if (!in) fail(path, "cannot open", oiio_error(""));

  const OIIO::ImageSpec& spec = in->spec();
  if (spec.deep) fail(path, "cannot read", "deep images are not supported");
  if (spec.depth > 1) fail(path, "cannot read", "volume images are not supported");
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    fail(path, "cannot read", "image has no pixels");
  }

  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  img.channel_names = default_channel_names(spec.nchannels);
  for (int c = 0; c < spec.nchannels && static_cast<size_t>(c) < spec.channelnames.size(); ++c) {
    if (!spec.channelnames[c].empty()) img.channel_names[c] = spec.channelnames[c];
  }
  img.pixels.resize(img.pixel_count() * static_cast<size_t>(img.channels));
  // OIIO's scanline order is top row first, matching Image.
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data())) {
    fail(path, "cannot read", oiio_error(in->geterror()));
  }
  if (!in->close()) fail(path, "cannot read", oiio_error(in->geterror()));
  return img;
}

void write(const std::string& path, const Image& img, const WriteOptions& options) {
  if (!img.valid()) {
    fail(path, "cannot write",
         "inconsistent image (" + std::to_string(img.width) + "x" + std::to_string(img.height) +
             "x" + std::to_string(img.channels) + ", " + std::to_string(img.pixels.size()) +
             " values, " + std::to_string(img.channel_names.size()) + " channel names)");
  }
  if (img.empty()) fail(path, "cannot write", "image is empty");

  OIIO::geterror();
  // The plugin is chosen from the final name; the temporary name keeps the extension anyway so
  // that a left-over file (after a crash) is still recognisable.
  auto out = OIIO::ImageOutput::create(path);
  if (!out) fail(path, "cannot write", oiio_error(""));

  OIIO::ImageSpec spec(img.width, img.height, img.channels, oiio_type(options.type));
  std::vector<std::string> names =
      img.channel_names.empty() ? default_channel_names(img.channels) : img.channel_names;
  spec.channelnames = names;
  spec.alpha_channel = -1;
  for (int c = 0; c < img.channels; ++c) {
    if (names[c] == "A" || names[c] == "a" || names[c] == "alpha") spec.alpha_channel = c;
  }
  if (!options.compression.empty()) spec.attribute("compression", options.compression);

  const std::string temp = temp_name(path);
  if (!out->open(temp, spec)) {
    std::string err = oiio_error(out->geterror());
    out.reset();
    remove_quietly(temp);
    fail(path, "cannot write", err);
  }
  bool ok = false;
  if (out->spec().format == OIIO::TypeDesc::UINT8 && std::strcmp(out->format_name(), "tiff") == 0) {
    // TIFF stores associated alpha as it is, so the bytes are all OpenImageIO would make. A
    // band of rows at a time: the 8-bit copy stays small beside the float image.
    // OpenImageIO compresses a band's strips in parallel only when its default pool has more
    // than one thread besides the caller, and it sizes that pool to the cores minus one: on 2
    // cores the compression would run alone, at the end of the render.
    if (OIIO::thread_pool* pool = OIIO::default_thread_pool(); pool->size() < 2) pool->resize(2);
    const size_t row = static_cast<size_t>(img.width) * static_cast<size_t>(img.channels);
    constexpr int kBand = 64;
    std::vector<uint8_t> bytes(row * static_cast<size_t>(std::min(kBand, img.height)));
    ok = true;
    for (int y = 0; ok && y < img.height; y += kBand) {
      const int y1 = std::min(img.height, y + kBand);
      to_uint8(img.pixels.data() + static_cast<size_t>(y) * row, bytes.data(),
               static_cast<size_t>(y1 - y) * row);
      ok = out->write_scanlines(y, y1, 0, OIIO::TypeDesc::UINT8, bytes.data());
    }
  } else {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data());
  }
  // close() flushes the file; its failure (disk full) also means an incomplete image.
  ok = out->close() && ok;
  if (!ok) {
    std::string err = oiio_error(out->geterror());
    out.reset();
    remove_quietly(temp);
    fail(path, "cannot write", err);
  }
  out.reset();

  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    remove_quietly(temp);
    fail(path, "cannot rename into place", ec.message());
  }
}

}  // namespace image
