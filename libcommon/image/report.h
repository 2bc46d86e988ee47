// What `imgview diff` shows besides image::diff's numbers: a heat map of the differences, the
// text report with SSIM and the metrics as JSON. Needs no OpenImageIO.
#pragma once

#include <string>

#include "image/diff.h"
#include "image/image.h"

namespace image {

// An RGB image (names R, G, B) of the per-pixel maximum absolute difference over the channels,
// with the non-finite rules of diff(): 0 is black, then red, yellow and white at `scale` and
// above (t = d / scale: red rises over [0, 1/3], green over [1/3, 2/3], blue over [2/3, 1]).
// `scale` <= 0 (or not finite) means "the largest finite difference in the images", so that
// the map always spans the full ramp; identical images give a black map. Infinite differences
// are white. Throws ImageError when the images differ in size or channel count, or are empty or
// not valid().
Image heat_map(const Image& a, const Image& b, double scale = 0.0);

// The largest finite per-pixel difference heat_map() would scale to (0 for identical images).
double max_finite_difference(const Image& a, const Image& b);

// to_string(result) followed by "  SSIM <value>" (omitted when `ssim` is NaN).
std::string diff_report(const DiffResult& result, double ssim);

// The result as one JSON object on one line: verdict, width, height, channels, channel names,
// rmse, psnr, mean_abs, max_abs with max_x/max_y/max_channel (the name), per-channel rmse as an
// object keyed by name, pixel_count, warn_count/percent, fail_count/percent, hard_fail, the
// thresholds, ssim and "a"/"b" when given (paths are JSON-escaped). Non-finite numbers (PSNR of
// identical images, infinite differences, SSIM not computed) are written as null. For an error
// result: {"verdict":"error","error":"..."}.
std::string to_json(const DiffResult& result, double ssim, const std::string& a_path = {},
                    const std::string& b_path = {});

// `s` as a JSON string literal, quotes included.
std::string json_string(const std::string& s);

}  // namespace image
