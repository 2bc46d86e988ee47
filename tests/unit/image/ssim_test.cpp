#include "image/ssim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace {

using image::Image;

Image constant(int width, int height, int channels, float value) {
  Image img(width, height, channels);
  for (auto& v : img.pixels) v = value;
  return img;
}

Image gradient(int width, int height) {
  Image img(width, height, 1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      img.at(x, y, 0) = static_cast<float>(x + y) / static_cast<float>(width + height - 2);
    }
  }
  return img;
}

// Deterministic uniform noise in [-amplitude, amplitude] (a small LCG, no <random> dependence).
Image add_noise(Image img, float amplitude) {
  uint32_t state = 12345u;
  for (auto& v : img.pixels) {
    state = state * 1664525u + 1013904223u;
    const float u = static_cast<float>(state >> 8) / static_cast<float>(1u << 24);  // [0, 1)
    v += amplitude * (2.0f * u - 1.0f);
  }
  return img;
}

TEST(Ssim, IdenticalImagesGiveOne) {
  const Image g = gradient(40, 30);
  EXPECT_DOUBLE_EQ(image::ssim(g, g), 1.0);
  const Image c = constant(7, 5, 3, 0.25f);  // smaller than the 11x11 window
  EXPECT_NEAR(image::ssim(c, c), 1.0, 1e-12);
  const Image n = add_noise(gradient(33, 17), 0.2f);
  EXPECT_NEAR(image::ssim(n, n), 1.0, 1e-12);
}

TEST(Ssim, ConstantOffsetGivesTheLuminanceTerm) {
  // Flat images: no variance, so SSIM is exactly the luminance term (2ab + C1) / (a^2 + b^2 + C1).
  const Image a = constant(20, 20, 1, 0.5f);
  const Image b = constant(20, 20, 1, 0.6f);
  const double va = 0.5f, vb = 0.6f, c1 = 1e-4;
  const double expected = (2 * va * vb + c1) / (va * va + vb * vb + c1);
  EXPECT_NEAR(image::ssim(a, b), expected, 1e-9);
  EXPECT_NEAR(expected, 0.98361, 1e-5);
}

TEST(Ssim, NoiseOnAFlatImageGivesTheContrastTerm) {
  // a flat, b = a + uniform noise of variance 0.2^2 / 3: SSIM ~ C2 / (var + C2) = 0.0633.
  const Image a = constant(64, 64, 1, 0.5f);
  const Image b = add_noise(a, 0.2f);
  const double s = image::ssim(a, b);
  EXPECT_GT(s, 0.04);
  EXPECT_LT(s, 0.09);
  // Weaker noise, higher similarity.
  EXPECT_GT(image::ssim(a, add_noise(a, 0.05f)), s);
}

TEST(Ssim, IsSymmetric) {
  const Image a = gradient(25, 19);
  const Image b = add_noise(a, 0.1f);
  EXPECT_EQ(image::ssim(a, b), image::ssim(b, a));
  const Image c = constant(25, 19, 1, 0.3f);
  EXPECT_EQ(image::ssim(a, c), image::ssim(c, a));
}

TEST(Ssim, AntiCorrelatedStructureIsNegative) {
  const Image a = add_noise(constant(32, 32, 1, 0.5f), 0.3f);
  Image b = a;
  for (auto& v : b.pixels) v = 1.0f - v;  // same mean, inverted structure
  EXPECT_LT(image::ssim(a, b), -0.5);
}

TEST(Ssim, UsesRec709LumaForColour) {
  // Two colours with the same luma are the same luminance image.
  Image a(8, 8, 3), b(8, 8, 3);
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    a.pixels[i * 3 + 1] = 0.5f;                             // luma 0.3576
    b.pixels[i * 3 + 0] = 0.5f * 0.7152f / 0.2126f * 0.5f;  // R part
    b.pixels[i * 3 + 1] = 0.25f;                            // G part
    b.pixels[i * 3 + 2] = 0.0f;
  }
  const Image la = image::luminance(a);
  const Image lb = image::luminance(b);
  EXPECT_NEAR(la.pixels[0], 0.3576f, 1e-6);
  EXPECT_NEAR(lb.pixels[0], 0.3576f, 1e-6);
  EXPECT_NEAR(image::ssim(a, b), 1.0, 1e-6);
  // Alpha is ignored.
  Image ya(4, 4, 2), yb(4, 4, 2);
  yb.pixels[1] = 1.0f;
  EXPECT_DOUBLE_EQ(image::ssim(ya, yb), 1.0);
}

TEST(Ssim, MismatchedOrEmptyImagesThrow) {
  EXPECT_THROW(image::ssim(Image(4, 4, 3), Image(4, 5, 3)), image::ImageError);
  EXPECT_THROW(image::ssim(Image(4, 4, 3), Image(4, 4, 1)), image::ImageError);
  EXPECT_THROW(image::ssim(Image(), Image()), image::ImageError);
  Image bad(4, 4, 1);
  bad.pixels.pop_back();
  EXPECT_THROW(image::ssim(bad, bad), image::ImageError);
}

TEST(Ssim, NonFiniteValuesGiveNan) {
  Image a(4, 4, 1), b(4, 4, 1);
  a.pixels[5] = std::nanf("");
  EXPECT_TRUE(std::isnan(image::ssim(a, b)));
}

}  // namespace
