#include "reyes/output.h"

#include <cmath>

#include "reyes/sampling.h"

namespace reyes {

Quantizer default_color_quantizer() {
  return Quantizer{0, 255, 0, 255, 0.5f};
}
Quantizer default_depth_quantizer() {
  return Quantizer{0, 0, 0, 0, 0};
}

Imager background_imager(const std::array<float, 3>& background) {
  return [background](ImagerPixel& p) {
    for (int c = 0; c < 3; ++c) {
      p.ci[c] += (1 - p.alpha) * background[static_cast<size_t>(c)];
      p.oi[c] = 1;
    }
    p.alpha = 1;
  };
}

float expose(float c, float gain, float gamma) {
  if (gain == 1 && gamma == 1) return c;
  float v = c * gain;
  if (gamma != 1) {
    if (!(v > 0)) return 0;
    v = std::pow(v, 1 / gamma);
  }
  return v;
}

float dither_value(int x, int y, uint64_t seed) {
  return signed_unit(x, y, seed, 0xd1);
}

FinishedImage finish(const Framebuffer& fb, const OutputSettings& settings) {
  return finish(fb, settings, fb.window);
}

FinishedImage finish(const Framebuffer& fb, const OutputSettings& settings, const PixelRect& rect) {
  FinishedImage out;
  out.window = rect.intersect(fb.window);
  if (out.window.empty()) out.window = PixelRect{};
  const int aov_floats = fb.channels - sample_layout::aovs;
  out.channels = finished_layout::aovs + aov_floats;
  out.data.resize(static_cast<size_t>(out.window.width()) *
                  static_cast<size_t>(out.window.height()) * static_cast<size_t>(out.channels));
  const bool pass = settings.gain == 1 && settings.gamma == 1;
  if (!settings.imager && aov_floats == 0) {
    // The common case, a plain loop over whole rows: colour (exposed), opacity, alpha, depth.
    static_assert(sample_layout::color == 0 && sample_layout::opacity == 3 &&
                  sample_layout::depth == 6 && finished_layout::alpha == 6 &&
                  finished_layout::depth == 7);
    const size_t width = static_cast<size_t>(out.window.width());
    for (int y = out.window.y0; y < out.window.y1; ++y) {
      const float* in = fb.pixel(out.window.x0, y);
      float* o = out.data.data() + static_cast<size_t>(y - out.window.y0) * width * 8;
      for (size_t x = 0; x < width; ++x, in += 8, o += 8) {
        for (int c = 0; c < 3; ++c)
          o[c] = pass ? in[c] : expose(in[c], settings.gain, settings.gamma);
        o[3] = in[3];
        o[4] = in[4];
        o[5] = in[5];
        o[6] = (in[3] + in[4] + in[5]) / 3;
        o[7] = in[6];
      }
    }
    return out;
  }
  size_t at = 0;
  for (int y = out.window.y0; y < out.window.y1; ++y) {
    for (int x = out.window.x0; x < out.window.x1; ++x) {
      const float* in = fb.pixel(x, y);
      float* o = out.data.data() + at;
      at += static_cast<size_t>(out.channels);
      ImagerPixel p;
      p.x = x;
      p.y = y;
      for (int c = 0; c < 3; ++c) {
        p.ci[c] = pass ? in[sample_layout::color + c]
                       : expose(in[sample_layout::color + c], settings.gain, settings.gamma);
        p.oi[c] = in[sample_layout::opacity + c];
      }
      p.alpha = (p.oi[0] + p.oi[1] + p.oi[2]) / 3;
      if (settings.imager) settings.imager(p);
      for (int c = 0; c < 3; ++c) {
        o[finished_layout::color + c] = p.ci[c];
        o[finished_layout::opacity + c] = p.oi[c];
      }
      o[finished_layout::alpha] = p.alpha;
      o[finished_layout::depth] = in[sample_layout::depth];
      for (int c = 0; c < aov_floats; ++c) {
        o[finished_layout::aovs + c] = in[sample_layout::aovs + c];
      }
    }
  }
  return out;
}

}  // namespace reyes
