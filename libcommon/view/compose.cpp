#include "view/compose.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace view {

namespace {

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

bool finite_value(float v) {
  return std::isfinite(v) && std::fabs(v) < 1e30f;
}

uint32_t grey(uint8_t v) {
  return (uint32_t{v} << 16) | (uint32_t{v} << 8) | v;
}

}  // namespace

ChannelMap channel_map(const image::Image& img) {
  ChannelMap m;
  for (int c = 0; c < img.channels; ++c) {
    const std::string n = upper(img.channel_name(c));
    if (n == "R" || n == "RED") m.r = m.r < 0 ? c : m.r;
    if (n == "G" || n == "GREEN") m.g = m.g < 0 ? c : m.g;
    if (n == "B" || n == "BLUE") m.b = m.b < 0 ? c : m.b;
    if (n == "A" || n == "ALPHA") m.a = m.a < 0 ? c : m.a;
    if (n == "Z" || n == "DEPTH") m.z = m.z < 0 ? c : m.z;
  }
  if (m.r >= 0 || m.g >= 0 || m.b >= 0) return m;
  // No colour names: a grey channel ("Y", or the first channel that is neither A nor Z), or the
  // first three channels as R G B.
  int y = -1;
  for (int c = 0; c < img.channels && y < 0; ++c) {
    if (upper(img.channel_name(c)) == "Y") y = c;
  }
  if (y < 0 && img.channels >= 3) {
    m.r = 0;
    m.g = 1;
    m.b = 2;
    return m;
  }
  for (int c = 0; c < img.channels && y < 0; ++c) {
    if (c != m.a && c != m.z) y = c;
  }
  m.r = m.g = m.b = y;
  return m;
}

ValueRange finite_range(const image::Image& img, int c) {
  ValueRange r;
  if (c < 0 || c >= img.channels) return r;
  for (size_t i = 0; i < img.pixel_count(); ++i) {
    const float v = img.pixels[i * static_cast<size_t>(img.channels) + static_cast<size_t>(c)];
    if (!finite_value(v)) continue;
    if (!r.valid) {
      r.lo = r.hi = v;
      r.valid = true;
    } else {
      r.lo = std::min(r.lo, v);
      r.hi = std::max(r.hi, v);
    }
  }
  return r;
}

std::vector<uint32_t> compose(const image::Image& img, const ViewState& s, int win_w, int win_h,
                              const ValueRange& depth) {
  std::vector<uint32_t> out(
      static_cast<size_t>(std::max(0, win_w)) * static_cast<size_t>(std::max(0, win_h)),
      kBackground);
  if (img.empty() || !img.valid()) return out;
  const ChannelMap m = channel_map(img);
  // The image column of each window column, computed once per frame.
  std::vector<int> column(static_cast<size_t>(std::max(0, win_w)));
  for (int wx = 0; wx < win_w; ++wx) column[static_cast<size_t>(wx)] = image_pixel_at(s, wx, 0).x;
  auto value = [&](const float* p, int c) { return c >= 0 ? p[c] : 0.0f; };
  const int single = s.channel == ChannelMode::red     ? m.r
                     : s.channel == ChannelMode::green ? m.g
                     : s.channel == ChannelMode::blue  ? m.b
                     : s.channel == ChannelMode::alpha ? m.a
                                                       : -1;
  const float span = depth.hi - depth.lo;
  for (int wy = 0; wy < win_h; ++wy) {
    const int y = image_pixel_at(s, 0, wy).y;
    if (y < 0 || y >= img.height) continue;
    uint32_t* row = out.data() + static_cast<size_t>(wy) * static_cast<size_t>(win_w);
    for (int wx = 0; wx < win_w; ++wx) {
      const int x = column[static_cast<size_t>(wx)];
      if (x < 0 || x >= img.width) continue;
      const float* p = img.pixels.data() + img.index(x, y, 0);
      uint32_t rgb = 0;
      switch (s.channel) {
        case ChannelMode::color:
          rgb = (uint32_t{display_byte(value(p, m.r), s.exposure, s.gamma)} << 16) |
                (uint32_t{display_byte(value(p, m.g), s.exposure, s.gamma)} << 8) |
                display_byte(value(p, m.b), s.exposure, s.gamma);
          break;
        case ChannelMode::red:
        case ChannelMode::green:
        case ChannelMode::blue:
        case ChannelMode::alpha:
          rgb = grey(display_byte(value(p, single), s.exposure, s.gamma));
          break;
        case ChannelMode::depth: {
          const float z = value(p, m.z);
          if (m.z < 0 || !depth.valid || !finite_value(z)) {
            rgb = kNoDepth;
          } else {
            rgb = grey(display_byte(span > 0 ? (z - depth.lo) / span : 1.0f, 0, 1));
          }
          break;
        }
      }
      row[wx] = rgb;
    }
  }
  return out;
}

std::string pixel_readout(const image::Image& img, int x, int y) {
  std::string out = "x=";
  out += std::to_string(x);
  out += " y=";
  out += std::to_string(y);
  if (x < 0 || y < 0 || x >= img.width || y >= img.height || img.empty()) {
    out += " (outside)";
    return out;
  }
  out += ' ';
  for (int c = 0; c < img.channels; ++c) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", static_cast<double>(img.at(x, y, c)));
    out += ' ';
    out += img.channel_name(c);
    out += '=';
    out += buf;
  }
  return out;
}

}  // namespace view
