// The framebuffer display protocol (docs/framebuffer-protocol.md): how render streams the
// pixels of a `Display "name" "framebuffer" mode` to an imgview window as buckets finish.
// Encoding and a incremental decoder, shared by the sender (reyes/framebuffer_display.h) and
// the viewer (view/window.h); no I/O here.
//
// A stream is the 8 bytes "RIBKITFB", a u32 version (1), then messages: u32 type, u32 payload
// length, payload. Every integer is little-endian, every float an IEEE-754 binary32 in
// little-endian byte order. Types: 1 header (once, first), 2 pixels (any number), 3 end (once,
// last).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace image::fbp {

constexpr uint32_t kVersion = 1;
constexpr uint32_t kMaxSide = 65536;
constexpr uint32_t kMaxChannels = 64;
constexpr uint32_t kMaxNameBytes = 4096;

// The image the stream fills: width × height pixels of the named channels; (x_origin, y_origin)
// is the raster position of its pixel (0, 0) (the crop window's corner).
struct Header {
  uint32_t width = 0;
  uint32_t height = 0;
  int32_t x_origin = 0;
  int32_t y_origin = 0;
  std::vector<std::string> channel_names;
  std::string name;  // the display's name (the file it is also written to)
};

// Pixels x0 ≤ x < x1, y0 ≤ y < y1 of the image (not raster coordinates), row-major, channels
// interleaved: (x1 − x0)·(y1 − y0)·channels values.
struct Pixels {
  uint32_t x0 = 0;
  uint32_t y0 = 0;
  uint32_t x1 = 0;
  uint32_t y1 = 0;
  std::vector<float> values;
};

enum class EndStatus : uint32_t { complete = 0, stopped = 1 };
struct End {
  EndStatus status = EndStatus::complete;
};

using Message = std::variant<Header, Pixels, End>;

// The 12 bytes every stream starts with.
std::string encode_start();
// One message each. encode_pixels reads (x1 − x0)·(y1 − y0)·channels floats from `values`.
std::string encode_header(const Header& h);
std::string encode_pixels(uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1, int channels,
                          const float* values);
std::string encode_end(EndStatus status);

// Reads a stream in pieces of any size. next() returns each complete message in order; a
// violation (bad magic or version, unknown type, a header out of range or not first, pixels
// outside the image or of the wrong length, anything after the end) stops the decoder for good:
// failed() becomes true and error() says what and at which byte offset.
class Decoder {
 public:
  void feed(const void* data, size_t size);
  std::optional<Message> next();

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  bool has_header() const { return header_.has_value(); }
  const Header& header() const { return *header_; }
  bool ended() const { return ended_; }
  // Bytes consumed by the messages returned so far (including the start).
  uint64_t offset() const { return consumed_; }

 private:
  std::optional<Message> fail(std::string why);

  std::string buffer_;
  size_t pos_ = 0;
  uint64_t consumed_ = 0;
  bool started_ = false;
  bool ended_ = false;
  std::optional<Header> header_;
  std::string error_;
};

}  // namespace image::fbp
