// Image comparison: the one function behind every golden-image test and `imgview diff`. Metrics
// and the verdict follow OpenImageIO's idiff so that results can be checked against it.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.h"

namespace image {

struct DiffOptions {
  // A pixel is "over warn" / "over fail" when the absolute difference of any of its channels is
  // strictly greater than the threshold (defaults as idiff: -warn 1e-6, -fail 1e-6).
  double warn = 1e-6;
  double fail = 1e-6;
  // Percentages (0..100) of the pixels that may be over warn / over fail without raising the
  // verdict (idiff -warnpercent, -failpercent).
  double warn_percent = 0.0;
  double fail_percent = 0.0;
  // Any single channel difference above this fails, whatever fail_percent allows (idiff -hardfail).
  double hard_fail = std::numeric_limits<double>::infinity();
};

// `error` means the images could not be compared (see DiffResult::error); no metric is valid.
enum class Verdict { match, warn, fail, error };
std::string_view verdict_name(Verdict v);  // "match", "warn", "fail", "error"

struct DiffResult {
  Verdict verdict = Verdict::error;
  // Why the images could not be compared; empty unless verdict == Verdict::error.
  std::string error;

  // Size of the compared images (of `a` when verdict == error).
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::string> channel_names;  // a's names (defaults when a has none)

  // Root mean square of the differences per channel and over all channels and pixels.
  std::vector<double> channel_rmse;
  double rmse = 0.0;
  // 20 * log10(1 / rmse): peak value 1.0; +infinity when the images are identical.
  double psnr = std::numeric_limits<double>::infinity();
  double mean_abs = 0.0;  // mean absolute difference over all channels and pixels
  double max_abs = 0.0;   // largest absolute difference (the first in scan order) ...
  int max_x = -1;         // ... at this pixel (top row is y = 0) and channel; -1 when all equal
  int max_y = -1;
  int max_channel = -1;

  size_t pixel_count = 0;     // width * height
  size_t warn_count = 0;      // pixels with any channel over DiffOptions::warn
  size_t fail_count = 0;      // pixels with any channel over DiffOptions::fail
  double warn_percent = 0.0;  // 100 * warn_count / pixel_count
  double fail_percent = 0.0;
  bool hard_fail = false;  // some channel difference exceeded DiffOptions::hard_fail

  DiffOptions options;  // the thresholds the verdict was computed with

  bool ok() const { return verdict == Verdict::match || verdict == Verdict::warn; }
};

// Compares `a` (e.g. the rendered image) with `b` (e.g. the golden image) channel by channel.
// Never throws for bad input: images that differ in width, height or channel count, or that are
// empty or not valid(), give verdict == Verdict::error with a message in `error` naming both
// sizes. Channel names are not compared. A NaN against a NaN, and an infinity against the same
// infinity, count as equal; any other non-finite pair counts as an infinite difference (so the
// metrics become infinite and the pixel is over every finite threshold).
// The verdict follows idiff: fail when fail_count > fail_percent% of the pixels or max_abs >
// hard_fail; otherwise warn when warn_count > warn_percent% of the pixels; otherwise match.
DiffResult diff(const Image& a, const Image& b, const DiffOptions& options = {});

// A few readable lines: verdict and size, mean / RMS error and PSNR, the maximum difference and
// where it is, the pixel counts over the thresholds and the RMS error of each channel. For an
// error result: "error: " followed by the message.
std::string to_string(const DiffResult& result);

}  // namespace image
