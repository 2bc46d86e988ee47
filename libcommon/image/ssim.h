// Structural similarity (SSIM, Wang, Bovik, Sheikh and Simoncelli 2004): a perceptual companion
// to the per-value metrics of image::diff. Needs no OpenImageIO.
#pragma once

#include "image/image.h"

namespace image {

// The luminance SSIM works on: channel 0 for one or two channels (Y, Y+A), Rec. 709 luma
// 0.2126 R + 0.7152 G + 0.0722 B of channels 0..2 for three or more (alpha and the rest are
// ignored). A width x height single-channel image named "Y". Throws ImageError when `img` is not
// valid() or has no channels.
Image luminance(const Image& img);

// Mean SSIM over the luminance of `a` and `b`, for data in [0, 1]: a Gaussian window of 11x11
// taps with sigma 1.5 at every pixel, C1 = (0.01)^2 and C2 = (0.03)^2. Near the borders the
// window is cut to the image and its weights renormalised, so that images smaller than the
// window still have a value. 1 for identical images, lower the more structure differs (it can go
// below 0 for anti-correlated images); symmetric in a and b. Non-finite values propagate (the
// result is NaN). Throws ImageError when the images differ in size or channel count, or are
// empty or not valid().
double ssim(const Image& a, const Image& b);

}  // namespace image
