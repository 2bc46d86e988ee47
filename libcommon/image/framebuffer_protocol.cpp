#include "image/framebuffer_protocol.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace image::fbp {

namespace {

constexpr char kMagic[8] = {'R', 'I', 'B', 'K', 'I', 'T', 'F', 'B'};
constexpr uint32_t kHeader = 1;
constexpr uint32_t kPixels = 2;
constexpr uint32_t kEnd = 3;
// The largest payload a version 1 message can need: a full 65536² frame is refused by this
// bound long before, so a hostile length cannot make the decoder buffer gigabytes.
constexpr uint64_t kMaxPayload = uint64_t{1} << 30;

void put_u32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

uint32_t get_u32(const char* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= uint32_t{static_cast<unsigned char>(p[i])} << (8 * i);
  return v;
}

void put_string(std::string& out, const std::string& s) {
  put_u32(out, static_cast<uint32_t>(s.size()));
  out += s;
}

std::string message(uint32_t type, const std::string& payload) {
  std::string out;
  out.reserve(8 + payload.size());
  put_u32(out, type);
  put_u32(out, static_cast<uint32_t>(payload.size()));
  out += payload;
  return out;
}

// Reads from a payload, remembering whether it ran past the end.
struct Reader {
  const char* p;
  size_t left;
  bool bad = false;

  uint32_t u32() {
    if (left < 4) {
      bad = true;
      return 0;
    }
    const uint32_t v = get_u32(p);
    p += 4;
    left -= 4;
    return v;
  }
  std::string str(uint32_t max) {
    const uint32_t n = u32();
    if (bad || n > max || n > left) {
      bad = true;
      return {};
    }
    std::string s(p, n);
    p += n;
    left -= n;
    return s;
  }
};

}  // namespace

std::string encode_start() {
  std::string out(kMagic, sizeof kMagic);
  put_u32(out, kVersion);
  return out;
}

std::string encode_header(const Header& h) {
  std::string payload;
  put_u32(payload, h.width);
  put_u32(payload, h.height);
  put_u32(payload, static_cast<uint32_t>(h.x_origin));
  put_u32(payload, static_cast<uint32_t>(h.y_origin));
  put_u32(payload, static_cast<uint32_t>(h.channel_names.size()));
  for (const std::string& n : h.channel_names) put_string(payload, n);
  put_string(payload, h.name);
  return message(kHeader, payload);
}

std::string encode_pixels(uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1, int channels,
                          const float* values) {
  const size_t count = static_cast<size_t>(x1 - x0) * (y1 - y0) * static_cast<size_t>(channels);
  std::string payload;
  payload.reserve(16 + 4 * count);
  put_u32(payload, x0);
  put_u32(payload, y0);
  put_u32(payload, x1);
  put_u32(payload, y1);
  for (size_t i = 0; i < count; ++i) put_u32(payload, std::bit_cast<uint32_t>(values[i]));
  return message(kPixels, payload);
}

std::string encode_end(EndStatus status) {
  std::string payload;
  put_u32(payload, static_cast<uint32_t>(status));
  return message(kEnd, payload);
}

void Decoder::feed(const void* data, size_t size) {
  if (failed()) return;
  // Drop what has been consumed before growing the buffer.
  if (pos_ > 0 && pos_ * 2 >= buffer_.size()) {
    buffer_.erase(0, pos_);
    pos_ = 0;
  }
  buffer_.append(static_cast<const char*>(data), size);
}

std::optional<Message> Decoder::fail(std::string why) {
  error_ = "framebuffer stream, byte ";
  error_ += std::to_string(consumed_);
  error_ += ": ";
  error_ += why;
  return std::nullopt;
}

std::optional<Message> Decoder::next() {
  if (failed()) return std::nullopt;
  const size_t avail = buffer_.size() - pos_;
  const char* p = buffer_.data() + pos_;
  if (!started_) {
    if (avail < 12) {
      if (std::memcmp(p, kMagic, std::min(avail, sizeof kMagic)) != 0)
        return fail("not a ribkit framebuffer stream (no \"RIBKITFB\" at the start)");
      return std::nullopt;
    }
    if (std::memcmp(p, kMagic, sizeof kMagic) != 0)
      return fail("not a ribkit framebuffer stream (no \"RIBKITFB\" at the start)");
    const uint32_t version = get_u32(p + 8);
    if (version != kVersion) {
      return fail("protocol version " + std::to_string(version) + " (this viewer reads " +
                  std::to_string(kVersion) + ")");
    }
    started_ = true;
    pos_ += 12;
    consumed_ += 12;
    return next();
  }
  if (avail < 8) return std::nullopt;
  const uint32_t type = get_u32(p);
  const uint32_t length = get_u32(p + 4);
  if (type < kHeader || type > kEnd) return fail("unknown message type " + std::to_string(type));
  if (ended_) return fail("a message after the end message");
  if (length > kMaxPayload) return fail("message length " + std::to_string(length) + " too large");
  if (type != kHeader && !header_) return fail("the first message must be the header");
  // Only pixels messages can be large, and their length is checked against their rectangle.
  constexpr uint32_t kMaxHeader = 20 + kMaxChannels * (4 + 256) + 4 + kMaxNameBytes;
  if (type == kHeader && length > kMaxHeader)
    return fail("header message of " + std::to_string(length) + " bytes (at most " +
                std::to_string(kMaxHeader) + ")");
  if (type == kEnd && length != 4) return fail("malformed end message");
  if (type == kHeader && header_) return fail("a second header (one image per stream)");
  if (type == kPixels) {
    // Check the claimed length before waiting for (and buffering) that many bytes.
    if (length < 16) return fail("pixels message shorter than its rectangle");
    if (avail >= 24) {
      const uint64_t w = uint64_t{get_u32(p + 16)} - get_u32(p + 8);
      const uint64_t h = uint64_t{get_u32(p + 20)} - get_u32(p + 12);
      const uint64_t expect = 16 + 4 * w * h * header_->channel_names.size();
      if (get_u32(p + 16) <= get_u32(p + 8) || get_u32(p + 20) <= get_u32(p + 12) ||
          get_u32(p + 16) > header_->width || get_u32(p + 20) > header_->height)
        return fail("pixels rectangle empty or outside the image");
      if (length != expect) {
        return fail("pixels message of " + std::to_string(length) + " bytes, its rectangle needs " +
                    std::to_string(expect));
      }
    }
  }
  if (avail < 8 + uint64_t{length}) return std::nullopt;
  Reader r{p + 8, length};
  std::optional<Message> out;
  if (type == kHeader) {
    Header h;
    h.width = r.u32();
    h.height = r.u32();
    h.x_origin = static_cast<int32_t>(r.u32());
    h.y_origin = static_cast<int32_t>(r.u32());
    const uint32_t n = r.u32();
    if (!r.bad && (h.width == 0 || h.height == 0 || h.width > kMaxSide || h.height > kMaxSide))
      return fail("image size " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                  " out of range (1 to 65536)");
    if (!r.bad && (n == 0 || n > kMaxChannels))
      return fail(std::to_string(n) + " channels (1 to 64 allowed)");
    for (uint32_t c = 0; c < n && !r.bad; ++c) h.channel_names.push_back(r.str(256));
    h.name = r.str(kMaxNameBytes);
    if (r.bad || r.left != 0) return fail("malformed header message");
    header_ = h;
    out = std::move(h);
  } else if (type == kPixels) {
    Pixels px;
    px.x0 = r.u32();
    px.y0 = r.u32();
    px.x1 = r.u32();
    px.y1 = r.u32();
    px.values.resize(r.left / 4);
    for (float& v : px.values) v = std::bit_cast<float>(r.u32());
    out = std::move(px);
  } else {
    const uint32_t status = r.u32();
    if (r.bad || r.left != 0 || status > 1) return fail("malformed end message");
    ended_ = true;
    out = End{static_cast<EndStatus>(status)};
  }
  pos_ += 8 + length;
  consumed_ += 8 + length;
  return out;
}

}  // namespace image::fbp
