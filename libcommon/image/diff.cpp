#include "image/diff.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace image {
namespace {

std::string size_text(const Image& img) {
  return std::to_string(img.width) + "x" + std::to_string(img.height) + ", " +
         std::to_string(img.channels) + (img.channels == 1 ? " channel" : " channels");
}

// |a - b| with the non-finite rules of the header: matching NaNs and equal infinities are not a
// difference (a render that legitimately produces them must still match its golden image),
// anything else non-finite is as different as it gets.
double difference(float a, float b) {
  if (std::isfinite(a) && std::isfinite(b)) {
    return std::fabs(static_cast<double>(a) - static_cast<double>(b));
  }
  if (std::isnan(a) && std::isnan(b)) return 0.0;
  if (a == b) return 0.0;  // same infinity
  return std::numeric_limits<double>::infinity();
}

DiffResult error_result(const Image& a, std::string message, const DiffOptions& options) {
  DiffResult r;
  r.verdict = Verdict::error;
  r.error = std::move(message);
  r.width = a.width;
  r.height = a.height;
  r.channels = a.channels;
  r.options = options;
  return r;
}

}  // namespace

std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::match:
      return "match";
    case Verdict::warn:
      return "warn";
    case Verdict::fail:
      return "fail";
    case Verdict::error:
      return "error";
  }
  return "?";
}

DiffResult diff(const Image& a, const Image& b, const DiffOptions& options) {
  if (!a.valid())
    return error_result(a, "first image is inconsistent (" + size_text(a) + ")", options);
  if (!b.valid())
    return error_result(a, "second image is inconsistent (" + size_text(b) + ")", options);
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
    return error_result(a, "images differ in size: " + size_text(a) + " vs " + size_text(b),
                        options);
  }
  if (a.empty()) return error_result(a, "images are empty (" + size_text(a) + ")", options);

  DiffResult r;
  r.width = a.width;
  r.height = a.height;
  r.channels = a.channels;
  r.options = options;
  r.pixel_count = a.pixel_count();
  for (int c = 0; c < a.channels; ++c) r.channel_names.push_back(a.channel_name(c));

  const size_t nch = static_cast<size_t>(a.channels);
  std::vector<double> channel_sq(nch, 0.0);
  double sum_abs = 0.0;
  // Accumulate in double: a 4K float image has ~3e7 values, enough to lose float precision.
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const size_t base = a.index(x, y, 0);
      bool warned = false;
      bool failed = false;
      for (size_t c = 0; c < nch; ++c) {
        const double d = difference(a.pixels[base + c], b.pixels[base + c]);
        sum_abs += d;
        channel_sq[c] += d * d;
        if (d > r.max_abs) {
          r.max_abs = d;
          r.max_x = x;
          r.max_y = y;
          r.max_channel = static_cast<int>(c);
        }
        warned = warned || d > options.warn;
        failed = failed || d > options.fail;
      }
      r.warn_count += warned ? 1 : 0;
      r.fail_count += failed ? 1 : 0;
    }
  }

  const double n = static_cast<double>(r.pixel_count);
  double total_sq = 0.0;
  for (size_t c = 0; c < nch; ++c) {
    r.channel_rmse.push_back(std::sqrt(channel_sq[c] / n));
    total_sq += channel_sq[c];
  }
  const double values = n * static_cast<double>(nch);
  r.rmse = std::sqrt(total_sq / values);
  r.mean_abs = sum_abs / values;
  r.psnr = r.rmse > 0.0 ? 20.0 * std::log10(1.0 / r.rmse) : std::numeric_limits<double>::infinity();
  r.warn_percent = 100.0 * static_cast<double>(r.warn_count) / n;
  r.fail_percent = 100.0 * static_cast<double>(r.fail_count) / n;
  r.hard_fail = r.max_abs > options.hard_fail;

  // idiff's rule, counts compared with the allowed fraction of the pixel count.
  if (static_cast<double>(r.fail_count) > options.fail_percent / 100.0 * n || r.hard_fail) {
    r.verdict = Verdict::fail;
  } else if (static_cast<double>(r.warn_count) > options.warn_percent / 100.0 * n) {
    r.verdict = Verdict::warn;
  } else {
    r.verdict = Verdict::match;
  }
  return r;
}

std::string to_string(const DiffResult& r) {
  if (r.verdict == Verdict::error) return "error: " + r.error;
  std::ostringstream out;
  out << std::setprecision(6);
  out << verdict_name(r.verdict) << ": " << r.width << "x" << r.height << ", " << r.channels
      << (r.channels == 1 ? " channel" : " channels") << "\n";
  out << "  mean error " << r.mean_abs << ", RMS error " << r.rmse << ", PSNR ";
  if (std::isinf(r.psnr) && r.psnr > 0) {
    out << "inf";
  } else {
    out << r.psnr << " dB";
  }
  out << "\n";
  if (r.max_channel >= 0) {
    std::string name = static_cast<size_t>(r.max_channel) < r.channel_names.size()
                           ? r.channel_names[r.max_channel]
                           : std::to_string(r.max_channel);
    out << "  max error " << r.max_abs << " at (" << r.max_x << ", " << r.max_y << ") channel "
        << name << (r.hard_fail ? " (over hard fail " : "");
    if (r.hard_fail) out << r.options.hard_fail << ")";
    out << "\n";
  } else {
    out << "  max error 0\n";
  }
  out << "  " << r.warn_count << " pixels (" << r.warn_percent << "%) over warn " << r.options.warn
      << ", " << r.fail_count << " pixels (" << r.fail_percent << "%) over fail " << r.options.fail
      << "\n";
  out << "  RMS error per channel:";
  for (size_t c = 0; c < r.channel_rmse.size(); ++c) {
    out << " " << (c < r.channel_names.size() ? r.channel_names[c] : std::to_string(c)) << " "
        << r.channel_rmse[c];
  }
  out << "\n";
  return out.str();
}

}  // namespace image
