#include "image/diff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using image::DiffOptions;
using image::DiffResult;
using image::Image;
using image::Verdict;

// 2x2 RGB, a = 0 everywhere, b differs in three values:
//   (1, 0) G = 0.5;  (0, 1) R = 0.25;  (0, 1) B = -0.25.
// Squared sum 0.375 over 12 values, absolute sum 1.0.
struct Pair {
  Image a{2, 2, 3};
  Image b{2, 2, 3};
  Pair() {
    b.at(1, 0, 1) = 0.5f;
    b.at(0, 1, 0) = 0.25f;
    b.at(0, 1, 2) = -0.25f;
  }
};

TEST(Diff, HandComputedMetrics) {
  Pair p;
  DiffResult r = image::diff(p.a, p.b);
  EXPECT_TRUE(r.error.empty());
  EXPECT_EQ(r.width, 2);
  EXPECT_EQ(r.height, 2);
  EXPECT_EQ(r.channels, 3);
  EXPECT_EQ(r.pixel_count, 4u);
  EXPECT_DOUBLE_EQ(r.rmse, std::sqrt(0.375 / 12.0));
  EXPECT_NEAR(r.rmse, 0.1767767, 1e-7);
  EXPECT_DOUBLE_EQ(r.psnr, 20.0 * std::log10(1.0 / std::sqrt(0.03125)));
  EXPECT_NEAR(r.psnr, 15.0515, 1e-4);
  EXPECT_DOUBLE_EQ(r.mean_abs, 1.0 / 12.0);
  ASSERT_EQ(r.channel_rmse.size(), 3u);
  EXPECT_DOUBLE_EQ(r.channel_rmse[0], 0.125);  // sqrt(0.0625 / 4)
  EXPECT_DOUBLE_EQ(r.channel_rmse[1], 0.25);   // sqrt(0.25 / 4)
  EXPECT_DOUBLE_EQ(r.channel_rmse[2], 0.125);
  EXPECT_DOUBLE_EQ(r.max_abs, 0.5);
  EXPECT_EQ(r.max_x, 1);
  EXPECT_EQ(r.max_y, 0);
  EXPECT_EQ(r.max_channel, 1);
  ASSERT_EQ(r.channel_names.size(), 3u);
  EXPECT_EQ(r.channel_names[1], "G");
  // Defaults (1e-6): two pixels differ, both over warn and fail.
  EXPECT_EQ(r.warn_count, 2u);
  EXPECT_EQ(r.fail_count, 2u);
  EXPECT_DOUBLE_EQ(r.warn_percent, 50.0);
  EXPECT_DOUBLE_EQ(r.fail_percent, 50.0);
  EXPECT_FALSE(r.hard_fail);
  EXPECT_EQ(r.verdict, Verdict::fail);
  EXPECT_FALSE(r.ok());
}

TEST(Diff, SymmetricInMetrics) {
  Pair p;
  DiffResult ab = image::diff(p.a, p.b);
  DiffResult ba = image::diff(p.b, p.a);
  EXPECT_DOUBLE_EQ(ab.rmse, ba.rmse);
  EXPECT_DOUBLE_EQ(ab.max_abs, ba.max_abs);
  EXPECT_EQ(ab.fail_count, ba.fail_count);
}

TEST(Diff, ThresholdsAreStrict) {
  Pair p;
  DiffOptions o;
  o.warn = 0.5;  // nothing is strictly over 0.5
  o.fail = 0.5;
  DiffResult r = image::diff(p.a, p.b, o);
  EXPECT_EQ(r.warn_count, 0u);
  EXPECT_EQ(r.fail_count, 0u);
  EXPECT_EQ(r.verdict, Verdict::match);
  EXPECT_TRUE(r.ok());
  // Metrics do not depend on thresholds.
  EXPECT_DOUBLE_EQ(r.max_abs, 0.5);
}

TEST(Diff, WarnWhenOnlyOverWarn) {
  Pair p;
  DiffOptions o;
  o.warn = 0.2;
  o.fail = 0.5;
  DiffResult r = image::diff(p.a, p.b, o);
  EXPECT_EQ(r.warn_count, 2u);
  EXPECT_EQ(r.fail_count, 0u);
  EXPECT_EQ(r.verdict, Verdict::warn);
  EXPECT_TRUE(r.ok());
}

TEST(Diff, WarnPercentAllowsSomeWarnings) {
  Pair p;
  DiffOptions o;
  o.warn = 0.2;
  o.fail = 0.5;
  o.warn_percent = 50.0;  // 2 of 4 pixels is not more than 50%
  EXPECT_EQ(image::diff(p.a, p.b, o).verdict, Verdict::match);
  o.warn_percent = 49.0;
  EXPECT_EQ(image::diff(p.a, p.b, o).verdict, Verdict::warn);
}

TEST(Diff, FailPercent) {
  Pair p;
  DiffOptions o;
  o.warn = 0.3;
  o.fail = 0.3;  // only the 0.5 pixel is over: 1 of 4 = 25%
  o.fail_percent = 25.0;
  DiffResult r = image::diff(p.a, p.b, o);
  EXPECT_EQ(r.fail_count, 1u);
  EXPECT_DOUBLE_EQ(r.fail_percent, 25.0);
  EXPECT_EQ(r.verdict, Verdict::warn);  // not over 25%, but the pixel is over warn
  o.fail_percent = 24.0;
  EXPECT_EQ(image::diff(p.a, p.b, o).verdict, Verdict::fail);
  o.fail_percent = 0.0;
  EXPECT_EQ(image::diff(p.a, p.b, o).verdict, Verdict::fail);
}

TEST(Diff, HardFailOverridesFailPercent) {
  Pair p;
  DiffOptions o;
  o.fail_percent = 100.0;
  o.warn_percent = 100.0;
  EXPECT_EQ(image::diff(p.a, p.b, o).verdict, Verdict::match);
  o.hard_fail = 0.4;
  DiffResult r = image::diff(p.a, p.b, o);
  EXPECT_TRUE(r.hard_fail);
  EXPECT_EQ(r.verdict, Verdict::fail);
  o.hard_fail = 0.5;  // strict as well
  EXPECT_EQ(image::diff(p.a, p.b, o).verdict, Verdict::match);
}

TEST(Diff, IdenticalImages) {
  Image a(3, 2, 4);
  for (size_t i = 0; i < a.pixels.size(); ++i) a.pixels[i] = static_cast<float>(i) * 0.1f;
  DiffResult r = image::diff(a, a);
  EXPECT_EQ(r.verdict, Verdict::match);
  EXPECT_EQ(r.rmse, 0.0);
  EXPECT_EQ(r.mean_abs, 0.0);
  EXPECT_EQ(r.max_abs, 0.0);
  EXPECT_EQ(r.max_x, -1);
  EXPECT_EQ(r.max_channel, -1);
  EXPECT_TRUE(std::isinf(r.psnr) && r.psnr > 0);
  EXPECT_EQ(r.warn_count, 0u);
  EXPECT_EQ(r.fail_count, 0u);
  std::string s = image::to_string(r);
  EXPECT_NE(s.find("match"), std::string::npos) << s;
  EXPECT_NE(s.find("PSNR inf"), std::string::npos) << s;
}

TEST(Diff, MaxIsFirstInScanOrder) {
  Image a(3, 3, 1);
  Image b(3, 3, 1);
  b.at(2, 1, 0) = 0.75f;
  b.at(0, 2, 0) = 0.75f;
  DiffResult r = image::diff(a, b);
  EXPECT_EQ(r.max_x, 2);
  EXPECT_EQ(r.max_y, 1);
  EXPECT_EQ(r.max_channel, 0);
}

TEST(Diff, SizeMismatchIsAnError) {
  Image a(2, 2, 3);
  Image b(3, 2, 3);
  DiffResult r = image::diff(a, b);
  EXPECT_EQ(r.verdict, Verdict::error);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("2x2"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("3x2"), std::string::npos) << r.error;
  EXPECT_EQ(image::to_string(r), "error: " + r.error);

  Image c(2, 3, 3);
  EXPECT_EQ(image::diff(a, c).verdict, Verdict::error);
}

TEST(Diff, ChannelMismatchIsAnError) {
  Image a(2, 2, 3);
  Image b(2, 2, 4);
  DiffResult r = image::diff(a, b);
  EXPECT_EQ(r.verdict, Verdict::error);
  EXPECT_NE(r.error.find("3 channels"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("4 channels"), std::string::npos) << r.error;
}

TEST(Diff, InvalidAndEmptyImagesAreErrors) {
  Image a(2, 2, 3);
  Image broken = a;
  broken.pixels.pop_back();
  EXPECT_EQ(image::diff(a, broken).verdict, Verdict::error);
  EXPECT_EQ(image::diff(broken, a).verdict, Verdict::error);
  Image empty;
  DiffResult r = image::diff(empty, empty);
  EXPECT_EQ(r.verdict, Verdict::error);
  EXPECT_FALSE(r.error.empty());
}

TEST(Diff, NonFiniteValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Image a(2, 1, 1);
  Image b(2, 1, 1);
  a.at(0, 0, 0) = nan;
  b.at(0, 0, 0) = nan;
  a.at(1, 0, 0) = inf;
  b.at(1, 0, 0) = inf;
  EXPECT_EQ(image::diff(a, b).verdict, Verdict::match);

  b.at(1, 0, 0) = -inf;
  DiffResult r = image::diff(a, b);
  EXPECT_EQ(r.verdict, Verdict::fail);
  EXPECT_TRUE(std::isinf(r.max_abs));
  EXPECT_EQ(r.max_x, 1);
  EXPECT_EQ(r.fail_count, 1u);

  b.at(1, 0, 0) = inf;
  b.at(0, 0, 0) = 0.0f;  // NaN vs number
  r = image::diff(a, b);
  EXPECT_EQ(r.verdict, Verdict::fail);
  EXPECT_EQ(r.max_x, 0);
}

TEST(Diff, ToStringSummary) {
  Pair p;
  std::string s = image::to_string(image::diff(p.a, p.b));
  EXPECT_EQ(s.rfind("fail: 2x2, 3 channels", 0), 0u) << s;
  EXPECT_NE(s.find("max error 0.5 at (1, 0) channel G"), std::string::npos) << s;
  EXPECT_NE(s.find("2 pixels (50%) over warn"), std::string::npos) << s;
  EXPECT_NE(s.find("PSNR 15.05"), std::string::npos) << s;
  EXPECT_NE(s.find("R 0.125 G 0.25 B 0.125"), std::string::npos) << s;
}

TEST(Diff, VerdictNames) {
  EXPECT_EQ(image::verdict_name(Verdict::match), "match");
  EXPECT_EQ(image::verdict_name(Verdict::warn), "warn");
  EXPECT_EQ(image::verdict_name(Verdict::fail), "fail");
  EXPECT_EQ(image::verdict_name(Verdict::error), "error");
}

}  // namespace
