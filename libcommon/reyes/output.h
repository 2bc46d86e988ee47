// The stages after the pixel filter (shading.md 5.1): exposure on colour, the imager hook, and
// the quantizers that turn values into the codes a display stores.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "reyes/framebuffer.h"

namespace reyes {

// `Quantize` / Display "quantize" [zero one min max] "dither" amplitude (shading.md 5.5):
// code = clamp(round(zero + v·(one − zero) + dither·ξ), min, max) with round(x) = floor(x + 0.5)
// and ξ ∈ [−1, 1) per pixel. one = 0 means no quantization (the float passes unchanged).
struct Quantizer {
  float zero = 0;
  float one = 255;
  float min = 0;
  float max = 255;
  float dither = 0.5f;

  bool is_float() const { return one == 0; }
  float code(float v, float xi) const;
  // The file type the codes need: float32 for is_float(); uint8 when 0 ≤ min and max ≤ 255;
  // uint16 when max ≤ 65535; float32 (the codes themselves) otherwise.
  image::PixelType pixel_type() const;
  // What image::write must receive so that the file holds `code` exactly: code / 255 for uint8,
  // code / 65535 for uint16, otherwise the value itself.
  float stored(float code) const;
  // stored()'s divisor: 255, 65535, or 0 when it returns the code itself.
  float stored_divisor() const;
};

// floor(y), exactly; NaN stays NaN. One instruction where SSE4.1 has it; otherwise without the
// library call (no rounding instruction on baseline x86-64): the integer conversion truncates,
// exactly, towards zero.
inline double quantize_floor(double y) {
#if defined(__SSE4_1__)
  return std::floor(y);
#else
  if (y > -9e15 && y < 9e15) {
    const double q = static_cast<double>(static_cast<int64_t>(y));
    return q > y ? q - 1 : q;
  }
  return std::floor(y);  // huge or NaN (which fails both tests above)
#endif
}

// Inline: the displays call these once per channel of every pixel.
inline float Quantizer::code(float v, float xi) const {
  if (is_float()) return v;
  const double x = static_cast<double>(zero) + static_cast<double>(v) * (one - zero) +
                   static_cast<double>(dither) * xi;
  double q = quantize_floor(x + 0.5);
  if (!(q >= min)) q = min;  // NaN goes to min
  if (q > max) q = max;
  return static_cast<float>(q);
}

inline image::PixelType Quantizer::pixel_type() const {
  if (is_float()) return image::PixelType::float32;
  if (min >= 0 && max <= 255) return image::PixelType::uint8;
  if (min >= 0 && max <= 65535) return image::PixelType::uint16;
  return image::PixelType::float32;
}

inline float Quantizer::stored_divisor() const {
  switch (pixel_type()) {
    case image::PixelType::uint8:
      return 255.0f;
    case image::PixelType::uint16:
      return 65535.0f;
    default:
      return 0.0f;
  }
}

inline float Quantizer::stored(float code) const {
  const float divisor = stored_divisor();
  return divisor != 0 ? code / divisor : code;
}

// RenderMan's defaults: colour "rgba" 255 0 255 0.5; depth "z" 0 0 0 0 (float).
Quantizer default_color_quantizer();
Quantizer default_depth_quantizer();

// One pixel as the imager sees it: raster pixel (x, y), premultiplied colour, opacity, alpha.
struct ImagerPixel {
  int x = 0;
  int y = 0;
  float ci[3] = {0, 0, 0};
  float oi[3] = {0, 0, 0};
  float alpha = 0;
};
// Called once per output pixel after exposure; may change ci, oi and alpha. Must depend on the
// pixel alone: displays call it bucket by bucket, from several threads at once, in no fixed
// order (DisplayStream).
using Imager = std::function<void(ImagerPixel&)>;

// The standard "background" imager: Ci += (1 − alpha)·background, Oi = 1, alpha = 1.
Imager background_imager(const std::array<float, 3>& background);

struct OutputSettings {
  float gain = 1;  // Exposure
  float gamma = 1;
  Imager imager;  // empty: no imager (the fast path)
  Quantizer color = default_color_quantizer();
  Quantizer depth = default_depth_quantizer();
  // Quantize requests naming an output variable; AOVs without one stay float.
  std::vector<std::pair<std::string, Quantizer>> aov_quantizers;
  uint64_t seed = 0;  // for the dither
};

// Channel layout of a FinishedImage.
namespace finished_layout {
constexpr int color = 0;    // 3
constexpr int opacity = 3;  // 3
constexpr int alpha = 6;
constexpr int depth = 7;
constexpr int aovs = 8;
}  // namespace finished_layout

// The pixels after exposure and imager, still float: what every display quantizes its way.
struct FinishedImage {
  PixelRect window;
  int channels = 0;
  std::vector<float> data;
  const float* pixel(int x, int y) const {
    return data.data() + (static_cast<size_t>(y - window.y0) * static_cast<size_t>(window.width()) +
                          static_cast<size_t>(x - window.x0)) *
                             static_cast<size_t>(channels);
  }
};

// Exposure `c ← (c·gain)^(1/gamma)` on a colour value (negative values become 0 when gamma ≠ 1;
// gain = gamma = 1 is an exact pass-through).
float expose(float c, float gain, float gamma);

// Alpha = mean of the filtered opacity, then exposure on colour, then the imager.
FinishedImage finish(const Framebuffer& fb, const OutputSettings& settings);
// The same for the pixels of `rect` inside fb.window only (a finished bucket, for displays that
// stream); pixels come out exactly as the whole-frame finish() gives them.
FinishedImage finish(const Framebuffer& fb, const OutputSettings& settings, const PixelRect& rect);

// The per-pixel dither value ξ ∈ [−1, 1), shared by every channel of the pixel.
float dither_value(int x, int y, uint64_t seed);

}  // namespace reyes
