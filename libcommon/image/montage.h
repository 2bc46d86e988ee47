// A contact sheet: images side by side at a common height, each labelled with its name, for
// reports and issues (`imgview --montage`; defined in image/oiio/: common_image_io).
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace image {

struct MontageOptions {
  int height = 256;    // every image is scaled (box filter / bilinear) to this many rows
  int gap = 4;         // pixels between and around the images
  int font_size = 14;  // label height in pixels
  float background = 0.15f;
};

struct MontageResult {
  Image image;  // RGB
  // Why the labels are missing (no usable font for OpenImageIO's render_text); empty when drawn.
  std::string note;
};

// `images[i]` scaled to options.height, in a row, `labels[i]` (a path: its file name is drawn)
// under each, shortened with "..." to fit the image's width. Grey (1 channel, or Y+A) images
// become grey RGB, 3 or more channels use the first three. Labels are drawn with OpenImageIO's
// ImageBufAlgo::render_text; when no font is found the sheet has no label strip and `note` says
// so. Throws ImageError when `images` is empty, an image is empty or not valid(), or the label
// count differs from the image count.
MontageResult montage(const std::vector<Image>& images, const std::vector<std::string>& labels,
                      const MontageOptions& options = {});

// `img` resampled to width x height (box filter when shrinking, bilinear when enlarging, per
// axis). Throws ImageError when `img` is empty or not valid() or a target size is < 1.
Image resize(const Image& img, int width, int height);

}  // namespace image
