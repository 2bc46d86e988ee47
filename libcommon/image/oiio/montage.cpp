#include "image/montage.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace image {
namespace {

// Source coordinates covered by destination sample i when `src` samples become `dst` samples:
// [lo, hi) in source pixel units.
struct Span {
  double lo, hi;
};
Span span(int i, int src, int dst) {
  const double s = static_cast<double>(src) / static_cast<double>(dst);
  return {i * s, (i + 1) * s};
}

// Weights along one axis: for each destination sample, (source index, weight) pairs summing to 1.
std::vector<std::vector<std::pair<int, double>>> axis_weights(int src, int dst) {
  std::vector<std::vector<std::pair<int, double>>> w(static_cast<size_t>(dst));
  for (int i = 0; i < dst; ++i) {
    auto& taps = w[static_cast<size_t>(i)];
    if (dst <= src) {  // box filter over the covered source pixels
      const Span sp = span(i, src, dst);
      const int first = static_cast<int>(std::floor(sp.lo));
      const int last = std::min(src - 1, static_cast<int>(std::ceil(sp.hi)) - 1);
      for (int k = first; k <= last; ++k) {
        const double cover = std::min(sp.hi, k + 1.0) - std::max(sp.lo, static_cast<double>(k));
        if (cover > 0.0) taps.emplace_back(k, cover / (sp.hi - sp.lo));
      }
    } else {  // bilinear between the two nearest source centres
      const double centre = (i + 0.5) * static_cast<double>(src) / dst - 0.5;
      const double c = std::clamp(centre, 0.0, static_cast<double>(src - 1));
      const int k0 = static_cast<int>(std::floor(c));
      const int k1 = std::min(src - 1, k0 + 1);
      const double f = c - k0;
      taps.emplace_back(k0, 1.0 - f);
      if (k1 != k0) taps.emplace_back(k1, f);
    }
  }
  return w;
}

Image to_rgb(const Image& img) {
  Image out(img.width, img.height, 3);
  for (size_t i = 0; i < img.pixel_count(); ++i) {
    const float* p = &img.pixels[i * static_cast<size_t>(img.channels)];
    for (int c = 0; c < 3; ++c)
      out.pixels[i * 3 + static_cast<size_t>(c)] = p[img.channels >= 3 ? c : 0];
  }
  return out;
}

// The file name, shortened with "..." until the font draws it within `width` pixels.
std::string fit_label(const std::string& label, int width, int size, const std::string& font) {
  std::string name = std::filesystem::path(label).filename().string();
  if (name.empty()) name = label;
  std::string text = name;
  while (!text.empty()) {
    const OIIO::ROI r = OIIO::ImageBufAlgo::text_size(text, size, font);
    if (r.defined() && r.width() <= width) return text;
    name.pop_back();
    text = name.empty() ? std::string() : name + "...";
  }
  return text;
}

// The first font render_text can use: OpenImageIO's default, then common Debian fonts.
bool find_font(int size, std::string& font) {
  for (const char* candidate :
       {"", "DejaVuSans", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
        "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf"}) {
    if (OIIO::ImageBufAlgo::text_size("Ag", size, candidate).defined()) {
      font = candidate;
      (void)OIIO::geterror();
      return true;
    }
  }
  (void)OIIO::geterror();
  return false;
}

}  // namespace

Image resize(const Image& img, int width, int height) {
  if (img.empty() || !img.valid() || width < 1 || height < 1) {
    throw ImageError("image: resize: empty or inconsistent image, or target size below 1");
  }
  const auto wx = axis_weights(img.width, width);
  const auto wy = axis_weights(img.height, height);
  const size_t nch = static_cast<size_t>(img.channels);
  // Horizontal pass into a width x img.height buffer, then vertical.
  std::vector<double> row(static_cast<size_t>(width) * static_cast<size_t>(img.height) * nch);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < width; ++x) {
      double* dst =
          &row[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
               nch];
      for (const auto& [k, w] : wx[static_cast<size_t>(x)]) {
        for (size_t c = 0; c < nch; ++c) dst[c] += w * img.pixels[img.index(k, y, 0) + c];
      }
    }
  }
  Image out(width, height, img.channels);
  out.channel_names = img.channel_names;
  for (int y = 0; y < height; ++y) {
    for (const auto& [k, w] : wy[static_cast<size_t>(y)]) {
      for (int x = 0; x < width; ++x) {
        const double* src =
            &row[(static_cast<size_t>(k) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
                 nch];
        for (size_t c = 0; c < nch; ++c) {
          out.pixels[out.index(x, y, 0) + c] += static_cast<float>(w * src[c]);
        }
      }
    }
  }
  return out;
}

MontageResult montage(const std::vector<Image>& images, const std::vector<std::string>& labels,
                      const MontageOptions& options) {
  if (images.empty()) throw ImageError("image: montage: no images");
  if (labels.size() != images.size()) {
    throw ImageError("image: montage: " + std::to_string(labels.size()) + " labels for " +
                     std::to_string(images.size()) + " images");
  }
  const int height = std::max(1, options.height);
  const int gap = std::max(0, options.gap);
  std::vector<Image> cells;
  for (const auto& img : images) {
    if (img.empty() || !img.valid())
      throw ImageError("image: montage: empty or inconsistent image");
    const double aspect = static_cast<double>(img.width) / img.height;
    const int w = std::max(1, static_cast<int>(std::lround(aspect * height)));
    cells.push_back(resize(to_rgb(img), w, height));
  }

  MontageResult result;
  std::string font;
  const bool labelled = find_font(options.font_size, font);
  if (!labelled) result.note = "no font found for OpenImageIO's render_text; labels skipped";
  const int strip = labelled ? options.font_size + options.font_size / 2 + gap : 0;

  int width = gap;
  for (const auto& c : cells) width += c.width + gap;
  Image& sheet = result.image;
  sheet = Image(width, gap + height + strip + gap, 3);
  std::fill(sheet.pixels.begin(), sheet.pixels.end(), options.background);
  int left = gap;
  std::vector<int> lefts;
  for (const auto& c : cells) {
    lefts.push_back(left);
    for (int y = 0; y < c.height; ++y) {
      std::copy_n(&c.pixels[c.index(0, y, 0)], static_cast<size_t>(c.width) * 3,
                  &sheet.pixels[sheet.index(left, gap + y, 0)]);
    }
    left += c.width + gap;
  }
  if (labelled) {
    OIIO::ImageSpec spec(sheet.width, sheet.height, 3, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec, sheet.pixels.data());  // wraps the sheet's pixels
    const float white[3] = {1.0f, 1.0f, 1.0f};
    for (size_t i = 0; i < cells.size(); ++i) {
      const std::string text = fit_label(labels[i], cells[i].width, options.font_size, font);
      if (text.empty()) continue;
      OIIO::ImageBufAlgo::render_text(
          buf, lefts[i] + cells[i].width / 2, gap + height + gap / 2 + options.font_size, text,
          options.font_size, font, white, OIIO::ImageBufAlgo::TextAlignX::Center);
    }
    (void)OIIO::geterror();
  }
  return result;
}

}  // namespace image
