#include "image/image.h"

#include <cassert>

namespace image {

Image::Image(int w, int h, int c) : width(w), height(h), channels(c) {
  if (w < 0 || h < 0 || c < 0) {
    throw ImageError("image: negative dimensions " + std::to_string(w) + "x" + std::to_string(h) +
                     "x" + std::to_string(c));
  }
  channel_names = default_channel_names(c);
  pixels.assign(pixel_count() * static_cast<size_t>(c), 0.0f);
}

float& Image::at(int x, int y, int c) {
  assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 && c < channels);
  return pixels[index(x, y, c)];
}

float Image::at(int x, int y, int c) const {
  assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 && c < channels);
  return pixels[index(x, y, c)];
}

bool Image::valid() const {
  if (width < 0 || height < 0 || channels < 0) return false;
  if (pixels.size() != pixel_count() * static_cast<size_t>(channels)) return false;
  return channel_names.empty() || channel_names.size() == static_cast<size_t>(channels);
}

std::string Image::channel_name(int c) const {
  if (c >= 0 && static_cast<size_t>(c) < channel_names.size()) return channel_names[c];
  if (c >= 0 && c < channels) return default_channel_names(channels)[c];
  return "channel" + std::to_string(c);
}

std::vector<std::string> default_channel_names(int channels) {
  std::vector<std::string> names;
  if (channels <= 0) return names;
  if (channels == 1) return {"Y"};
  if (channels == 2) return {"Y", "A"};
  static const char* const rgba[] = {"R", "G", "B", "A"};
  for (int c = 0; c < channels; ++c) {
    names.push_back(c < 4 ? rgba[c] : "channel" + std::to_string(c));
  }
  return names;
}

std::string_view pixel_type_name(PixelType t) {
  switch (t) {
    case PixelType::uint8:
      return "uint8";
    case PixelType::uint16:
      return "uint16";
    case PixelType::half:
      return "half";
    case PixelType::float32:
      return "float";
  }
  return "?";
}

}  // namespace image
