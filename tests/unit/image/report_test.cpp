#include "image/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "image/montage.h"

namespace {

using image::Image;

TEST(HeatMap, ScalesToTheLargestDifference) {
  Image a(4, 1, 2), b(4, 1, 2);
  b.at(1, 0, 0) = 0.1f;  // 1/4 of the max: red 0.75
  b.at(2, 0, 1) = 0.2f;  // 1/2: red 1, green 0.5
  b.at(3, 0, 0) = 0.4f;  // the max: white
  const Image h = image::heat_map(a, b);
  ASSERT_EQ(h.channels, 3);
  EXPECT_EQ(h.at(0, 0, 0), 0.0f);
  EXPECT_EQ(h.at(0, 0, 1), 0.0f);
  EXPECT_NEAR(h.at(1, 0, 0), 0.75f, 1e-6);
  EXPECT_EQ(h.at(1, 0, 1), 0.0f);
  EXPECT_EQ(h.at(2, 0, 0), 1.0f);
  EXPECT_NEAR(h.at(2, 0, 1), 0.5f, 1e-6);
  EXPECT_EQ(h.at(2, 0, 2), 0.0f);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(h.at(3, 0, c), 1.0f);
  EXPECT_NEAR(image::max_finite_difference(a, b), 0.4, 1e-7);
  // An explicit scale clamps.
  const Image h2 = image::heat_map(a, b, 0.1);
  EXPECT_EQ(h2.at(2, 0, 2), 1.0f);
}

TEST(HeatMap, IdenticalIsBlackAndInfiniteIsWhite) {
  Image a(3, 2, 3);
  const Image h = image::heat_map(a, a);
  for (float v : h.pixels) EXPECT_EQ(v, 0.0f);
  Image b = a;
  b.at(0, 0, 0) = INFINITY;
  b.at(1, 0, 0) = 0.5f;
  const Image h2 = image::heat_map(a, b);
  EXPECT_EQ(h2.at(0, 0, 2), 1.0f);
  EXPECT_EQ(h2.at(1, 0, 2), 1.0f);  // the largest finite difference
  EXPECT_THROW(image::heat_map(Image(2, 2, 3), Image(2, 3, 3)), image::ImageError);
}

TEST(Json, HasTheMetricsAndNullForInfinities) {
  Image a(2, 2, 1), b(2, 2, 1);
  b.at(1, 0, 0) = 0.5f;
  const auto r = image::diff(a, b);
  const std::string j = image::to_json(r, 0.75, "a \"x\".exr", "b.exr");
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(j.back(), '}');
  EXPECT_NE(j.find("\"verdict\":\"fail\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"a\":\"a \\\"x\\\".exr\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"rmse\":0.25"), std::string::npos) << j;
  EXPECT_NE(j.find("\"max_abs\":0.5,\"max_x\":1,\"max_y\":0,\"max_channel\":\"Y\""),
            std::string::npos)
      << j;
  EXPECT_NE(j.find("\"channel_rmse\":{\"Y\":0.25}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"ssim\":0.75"), std::string::npos) << j;
  EXPECT_NE(j.find("\"hard_fail\":null}"), std::string::npos) << j;  // infinite threshold
  const std::string same = image::to_json(image::diff(a, a), 1.0);
  EXPECT_NE(same.find("\"psnr\":null"), std::string::npos) << same;
  EXPECT_NE(same.find("\"max_channel\":null"), std::string::npos) << same;
  const std::string err = image::to_json(image::diff(a, Image(3, 2, 1)), NAN);
  EXPECT_EQ(err.rfind("{\"verdict\":\"error\",\"error\":\"images differ in size", 0), 0u) << err;
}

TEST(Json, StringsAreEscaped) {
  EXPECT_EQ(image::json_string("a\\b\n\x01"), "\"a\\\\b\\n\\u0001\"");
}

TEST(Report, AddsSsimToTheDiffText) {
  Image a(2, 2, 1);
  const auto r = image::diff(a, a);
  const std::string text = image::diff_report(r, 0.5);
  EXPECT_EQ(text.rfind(image::to_string(r), 0), 0u);
  EXPECT_NE(text.find("  SSIM 0.5\n"), std::string::npos) << text;
  EXPECT_EQ(image::diff_report(r, NAN), image::to_string(r));
}

TEST(Resize, BoxAndBilinearKeepTheMean) {
  Image img(4, 2, 1);
  for (int x = 0; x < 4; ++x) img.at(x, 0, 0) = img.at(x, 1, 0) = static_cast<float>(x);
  const Image half = image::resize(img, 2, 1);
  EXPECT_NEAR(half.at(0, 0, 0), 0.5f, 1e-6);
  EXPECT_NEAR(half.at(1, 0, 0), 2.5f, 1e-6);
  const Image twice = image::resize(img, 8, 4);
  EXPECT_NEAR(twice.at(0, 0, 0), 0.0f, 1e-6);
  EXPECT_NEAR(twice.at(7, 3, 0), 3.0f, 1e-6);
  EXPECT_NEAR(twice.at(2, 1, 0), 0.75f, 1e-6);
  EXPECT_THROW(image::resize(img, 0, 1), image::ImageError);
}

TEST(Montage, PlacesImagesAtACommonHeight) {
  Image grey(10, 10, 1), wide(20, 5, 3);
  for (auto& v : grey.pixels) v = 1.0f;
  image::MontageOptions o;
  o.height = 10;
  o.gap = 2;
  const auto m = image::montage({grey, wide}, {"dir/grey.exr", "wide.exr"}, o);
  // 2 + 10 + 2 + 40 + 2 wide; 10 rows of image plus gaps and, with a font, a label strip.
  EXPECT_EQ(m.image.width, 56);
  EXPECT_GE(m.image.height, 14);
  EXPECT_EQ(m.image.channels, 3);
  EXPECT_EQ(m.image.at(2, 2, 0), 1.0f);  // grey became white RGB
  EXPECT_EQ(m.image.at(2, 2, 2), 1.0f);
  EXPECT_EQ(m.image.at(14, 2, 0), 0.0f);  // the second image (black)
  EXPECT_EQ(m.image.at(0, 0, 0), o.background);
  EXPECT_EQ(m.note.empty(), m.image.height > 14);
  EXPECT_THROW(image::montage({grey}, {}, o), image::ImageError);
  EXPECT_THROW(image::montage({}, {}, o), image::ImageError);
}

}  // namespace
