#include "image/ssim.h"

#include <array>
#include <cmath>

namespace image {
namespace {

constexpr int kRadius = 5;  // 11 taps
constexpr double kSigma = 1.5;
constexpr double kC1 = 0.01 * 0.01;
constexpr double kC2 = 0.03 * 0.03;

std::array<double, 2 * kRadius + 1> gaussian_taps() {
  std::array<double, 2 * kRadius + 1> taps{};
  for (int i = -kRadius; i <= kRadius; ++i) {
    taps[static_cast<size_t>(i + kRadius)] =
        std::exp(-static_cast<double>(i * i) / (2.0 * kSigma * kSigma));
  }
  return taps;
}

// The five local statistics SSIM needs, as planes of width * height values.
constexpr int kPlanes = 5;  // a, b, a*a, b*b, a*b

// One pass of the separable window along x (horizontal) or y: out = normalised weighted sum of
// in over the taps that fall inside the image.
void blur(const std::vector<double>& in, std::vector<double>& out, int width, int height,
          bool horizontal) {
  static const auto taps = gaussian_taps();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0.0;
      double weight = 0.0;
      for (int k = -kRadius; k <= kRadius; ++k) {
        const int sx = horizontal ? x + k : x;
        const int sy = horizontal ? y : y + k;
        if (sx < 0 || sx >= width || sy < 0 || sy >= height) continue;
        const double w = taps[static_cast<size_t>(k + kRadius)];
        sum +=
            w * in[static_cast<size_t>(sy) * static_cast<size_t>(width) + static_cast<size_t>(sx)];
        weight += w;
      }
      out[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] =
          sum / weight;
    }
  }
}

}  // namespace

Image luminance(const Image& img) {
  if (!img.valid() || img.channels <= 0) {
    throw ImageError("image: luminance of an inconsistent or channel-less image");
  }
  Image y(img.width, img.height, 1);
  for (size_t i = 0; i < img.pixel_count(); ++i) {
    const float* p = &img.pixels[i * static_cast<size_t>(img.channels)];
    y.pixels[i] = img.channels >= 3 ? 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2] : p[0];
  }
  return y;
}

double ssim(const Image& a, const Image& b) {
  if (!a.valid() || !b.valid() || a.empty() || b.empty()) {
    throw ImageError("image: ssim: empty or inconsistent image");
  }
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
    throw ImageError("image: ssim: images differ in size or channel count");
  }
  const Image la = luminance(a);
  const Image lb = luminance(b);
  const size_t n = la.pixel_count();
  std::vector<std::vector<double>> planes(kPlanes, std::vector<double>(n));
  for (size_t i = 0; i < n; ++i) {
    const double va = la.pixels[i];
    const double vb = lb.pixels[i];
    planes[0][i] = va;
    planes[1][i] = vb;
    planes[2][i] = va * va;
    planes[3][i] = vb * vb;
    planes[4][i] = va * vb;
  }
  std::vector<double> tmp(n);
  for (auto& plane : planes) {
    blur(plane, tmp, a.width, a.height, true);
    blur(tmp, plane, a.width, a.height, false);
  }
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double mu_a = planes[0][i];
    const double mu_b = planes[1][i];
    const double var_a = planes[2][i] - mu_a * mu_a;
    const double var_b = planes[3][i] - mu_b * mu_b;
    const double cov = planes[4][i] - mu_a * mu_b;
    sum += ((2.0 * mu_a * mu_b + kC1) * (2.0 * cov + kC2)) /
           ((mu_a * mu_a + mu_b * mu_b + kC1) * (var_a + var_b + kC2));
  }
  return sum / static_cast<double>(n);
}

}  // namespace image
