// Hard inputs for the hider: huge and non-finite coordinates, degenerate and frame-sized
// micropolygons, empty crops. Nothing may crash, produce NaN or lose the rest of the frame.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "reyes/hider.h"
#include "reyes_test_util.h"

namespace {

using reyes::sample_layout::color;
using reyes::sample_layout::depth;
using reyes::sample_layout::opacity;
using reyes_test::exact_settings;
using reyes_test::rect_grid;
using reyes_test::render;

void expect_no_nan(const reyes::Framebuffer& fb) {
  for (float v : fb.data) ASSERT_FALSE(std::isnan(v));
}

TEST(Robustness, HugeCoordinatesNearTheEye) {
  // One vertex projected 1e30 pixels away (a vertex almost on the eye plane): its micropolygon
  // covers a huge triangle; the neighbours are unaffected and nothing overflows into NaN.
  auto g = rect_grid(0, 0, 8, 8, 5, {1, 1, 1}, 1, 4);
  g.p[3 * 12] = 1e30f;
  g.p[3 * 12 + 1] = -1e30f;
  auto s = exact_settings(8, 8);
  s.hider.xsamples = s.hider.ysamples = 3;
  s.hider.jitter = true;
  s.filter = {math::FilterType::gaussian, 2, 2};
  const auto fb = render(s, {g});
  expect_no_nan(fb);
  EXPECT_NEAR(fb.pixel(6, 6)[opacity], 1.0f, 1e-6f);
}

TEST(Robustness, InfiniteAndNanDepth) {
  auto g = rect_grid(0, 0, 4, 4, 5, {1, 1, 1});
  g.p[3 * 6 + 2] = INFINITY;
  g.p[3 * 7 + 2] = std::nanf("");
  const auto fb = render(exact_settings(4, 4), {g});
  expect_no_nan(fb);
  EXPECT_EQ(fb.pixel(3, 3)[depth], 5.0f);
}

TEST(Robustness, DegenerateGridsCoverNothing) {
  // All vertices on one line, and all on one point.
  auto line = rect_grid(0, 2, 8, 2, 5, {1, 1, 1});
  auto point = rect_grid(3, 3, 3, 3, 5, {1, 1, 1});
  const auto fb = render(exact_settings(8, 8), {line, point});
  for (float v : fb.data) {
    ASSERT_TRUE(v == 0.0f || v == FLT_MAX);
  }
}

TEST(Robustness, OneMicropolygonCoversTheFrame) {
  auto s = exact_settings(64, 48);
  s.hider.xsamples = s.hider.ysamples = 2;
  s.hider.jitter = true;
  s.filter = {math::FilterType::catmull_rom, 4, 4};
  s.threads = 2;
  const auto fb = render(s, {rect_grid(-1000, -1000, 1000, 1000, 5, {0.5f, 0.5f, 0.5f}, 1, 1)});
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) ASSERT_NEAR(fb.pixel(x, y)[color], 0.5f, 1e-5f);
  }
}

TEST(Robustness, FarFromTheOriginInRasterSpace) {
  // A crop far down a huge frame: raster coordinates around 1e5, where float spacing is 1/128.
  auto s = exact_settings(200000, 200000);
  s.crop = {0.5f, 0.50004f, 0.5f, 0.50004f};  // 8 × 8 pixels at (100000, 100000)
  const auto fb = render(s, {rect_grid(100002, 100002, 100006, 100006, 5, {1, 1, 1})});
  ASSERT_EQ(fb.window.width(), 8);
  EXPECT_EQ(fb.pixel(100003, 100003)[opacity], 1.0f);
  EXPECT_EQ(fb.pixel(100000, 100000)[opacity], 0.0f);
  EXPECT_EQ(fb.pixel(100006, 100006)[opacity], 0.0f);
}

TEST(Robustness, EmptyCropRendersNothing) {
  auto s = exact_settings(16, 16);
  s.crop = {0.5f, 0.5f, 0, 1};
  base::CollectingSink sink;
  base::Diagnostics d(sink);
  reyes::BucketRenderer r(s);
  r.add_grid(rect_grid(0, 0, 16, 16, 5, {1, 1, 1}), d, {});
  r.render();
  EXPECT_TRUE(r.framebuffer().window.empty());
  EXPECT_EQ(r.stats().buckets, 0u);
  const reyes::FinishedImage img = reyes::finish(r.framebuffer(), reyes::OutputSettings{});
  EXPECT_FALSE(reyes::write_display(img,
                                    reyes::DisplaySpec::from_request("never.tif", "file", "rgb"),
                                    reyes::OutputSettings{}, {}, {}, image::direct_backend(), d));
  EXPECT_EQ(sink.messages.size(), 1u);
}

TEST(Robustness, ManySamplesPerPixel) {
  // 16 × 16 samples, jittered: a constant plane stays exactly constant.
  auto s = exact_settings(8, 8);
  s.hider.xsamples = s.hider.ysamples = 16;
  s.hider.jitter = true;
  s.filter = {math::FilterType::gaussian, 2, 2};
  const auto fb = render(s, {rect_grid(-4, -4, 12, 12, 5, {0.25f, 0.25f, 0.25f}, 1, 8)});
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) ASSERT_NEAR(fb.pixel(x, y)[color], 0.25f, 1e-5f);
  }
}

}  // namespace
