#include "image/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace image {
namespace {

// The rules of diff(): matching NaNs and equal infinities are no difference, any other
// non-finite pair is an infinite one.
double difference(float a, float b) {
  if (std::isfinite(a) && std::isfinite(b)) {
    return std::fabs(static_cast<double>(a) - static_cast<double>(b));
  }
  if (std::isnan(a) && std::isnan(b)) return 0.0;
  if (a == b) return 0.0;
  return std::numeric_limits<double>::infinity();
}

void check_pair(const Image& a, const Image& b, const char* what) {
  if (!a.valid() || !b.valid() || a.empty() || b.empty() || a.width != b.width ||
      a.height != b.height || a.channels != b.channels) {
    std::string message = "image: ";
    message += what;
    message += ": images are empty, inconsistent or differ in size or channel count";
    throw ImageError(message);
  }
}

double pixel_difference(const Image& a, const Image& b, size_t pixel) {
  const size_t base = pixel * static_cast<size_t>(a.channels);
  double d = 0.0;
  for (size_t c = 0; c < static_cast<size_t>(a.channels); ++c) {
    d = std::max(d, difference(a.pixels[base + c], b.pixels[base + c]));
  }
  return d;
}

// Shortest text that reads back to the same double; null when not finite.
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace

double max_finite_difference(const Image& a, const Image& b) {
  check_pair(a, b, "heat map");
  double m = 0.0;
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    const double d = pixel_difference(a, b, i);
    if (std::isfinite(d)) m = std::max(m, d);
  }
  return m;
}

Image heat_map(const Image& a, const Image& b, double scale) {
  check_pair(a, b, "heat map");
  if (!(scale > 0.0) || !std::isfinite(scale)) scale = max_finite_difference(a, b);
  Image out(a.width, a.height, 3);
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    const double d = pixel_difference(a, b, i);
    double t = 0.0;
    if (!std::isfinite(d)) {
      t = 1.0;
    } else if (scale > 0.0) {
      t = std::clamp(d / scale, 0.0, 1.0);
    }
    float* p = &out.pixels[i * 3];
    p[0] = static_cast<float>(std::clamp(3.0 * t, 0.0, 1.0));
    p[1] = static_cast<float>(std::clamp(3.0 * t - 1.0, 0.0, 1.0));
    p[2] = static_cast<float>(std::clamp(3.0 * t - 2.0, 0.0, 1.0));
  }
  return out;
}

std::string diff_report(const DiffResult& result, double ssim) {
  std::string text = to_string(result);
  if (result.verdict != Verdict::error && !std::isnan(ssim)) {
    std::ostringstream line;
    line.precision(6);
    line << "  SSIM " << ssim << "\n";
    text += line.str();
  }
  return text;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", u);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  out += "\"";
  return out;
}

std::string to_json(const DiffResult& r, double ssim, const std::string& a_path,
                    const std::string& b_path) {
  std::string out = "{";
  auto field = [&](const std::string& key, const std::string& value) {
    if (out.size() > 1) out += ",";
    out += json_string(key);
    out += ":";
    out += value;
  };
  field("verdict", json_string(std::string(verdict_name(r.verdict))));
  if (!a_path.empty()) field("a", json_string(a_path));
  if (!b_path.empty()) field("b", json_string(b_path));
  if (r.verdict == Verdict::error) {
    field("error", json_string(r.error));
    return out + "}";
  }
  field("width", std::to_string(r.width));
  field("height", std::to_string(r.height));
  field("channels", std::to_string(r.channels));
  std::string names = "[";
  std::string per_channel = "{";
  for (size_t c = 0; c < r.channel_names.size(); ++c) {
    if (c > 0) names += ",";
    names += json_string(r.channel_names[c]);
    if (c < r.channel_rmse.size()) {
      if (c > 0) per_channel += ",";
      per_channel += json_string(r.channel_names[c]);
      per_channel += ":";
      per_channel += json_number(r.channel_rmse[c]);
    }
  }
  field("channel_names", names + "]");
  field("rmse", json_number(r.rmse));
  field("psnr", json_number(r.psnr));
  field("mean_abs", json_number(r.mean_abs));
  field("max_abs", json_number(r.max_abs));
  field("max_x", std::to_string(r.max_x));
  field("max_y", std::to_string(r.max_y));
  field("max_channel",
        r.max_channel >= 0 && static_cast<size_t>(r.max_channel) < r.channel_names.size()
            ? json_string(r.channel_names[static_cast<size_t>(r.max_channel)])
            : "null");
  field("channel_rmse", per_channel + "}");
  field("ssim", json_number(ssim));
  field("pixel_count", std::to_string(r.pixel_count));
  field("warn_count", std::to_string(r.warn_count));
  field("warn_percent", json_number(r.warn_percent));
  field("fail_count", std::to_string(r.fail_count));
  field("fail_percent", json_number(r.fail_percent));
  field("hard_fail", r.hard_fail ? "true" : "false");
  std::string thresholds = "{";
  for (const auto& [key, value] : {std::pair<const char*, double>{"warn", r.options.warn},
                                   {"fail", r.options.fail},
                                   {"warn_percent", r.options.warn_percent},
                                   {"fail_percent", r.options.fail_percent},
                                   {"hard_fail", r.options.hard_fail}}) {
    if (thresholds.size() > 1) thresholds += ",";
    thresholds += json_string(key);
    thresholds += ":";
    thresholds += json_number(value);
  }
  field("thresholds", thresholds + "}");
  return out + "}";
}

}  // namespace image
