#include "view/compose.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace {

using image::Image;
using view::ChannelMode;
using view::ViewState;

// 2 × 1 RGBA: pixel 0 = (1, 0.5, 0, 1), pixel 1 = (0, 0.2, 1, 0.5).
Image two_pixels() {
  Image img(2, 1, 4);
  const float v[] = {1, 0.5f, 0, 1, 0, 0.2f, 1, 0.5f};
  for (int i = 0; i < 8; ++i) img.pixels[static_cast<size_t>(i)] = v[i];
  return img;
}

TEST(Compose, ChannelMapByNameAndPosition) {
  Image rgba = two_pixels();
  view::ChannelMap m = view::channel_map(rgba);
  EXPECT_EQ(m.r, 0);
  EXPECT_EQ(m.b, 2);
  EXPECT_EQ(m.a, 3);
  EXPECT_EQ(m.z, -1);

  Image ya(1, 1, 2);  // default names Y, A
  m = view::channel_map(ya);
  EXPECT_EQ(m.r, 0);
  EXPECT_EQ(m.g, 0);
  EXPECT_EQ(m.a, 1);

  Image z(1, 1, 1);
  z.channel_names = {"Z"};
  m = view::channel_map(z);
  EXPECT_EQ(m.r, -1);
  EXPECT_EQ(m.z, 0);

  Image unnamed(1, 1, 3);
  unnamed.channel_names = {"u", "v", "w"};
  m = view::channel_map(unnamed);
  EXPECT_EQ(m.r, 0);
  EXPECT_EQ(m.g, 1);
  EXPECT_EQ(m.b, 2);
}

TEST(Compose, OneToOneColourAndBackground) {
  const Image img = two_pixels();
  ViewState s;
  s.offset_x = 1;  // the image starts at window column 1
  const auto px = view::compose(img, s, 4, 2, {});
  ASSERT_EQ(px.size(), 8u);
  EXPECT_EQ(px[0], view::kBackground);
  EXPECT_EQ(px[1], 0xff8000u);  // 1, 0.5 → 128, 0
  EXPECT_EQ(px[2], 0x0033ffu);  // 0, 0.2 → 51, 1
  EXPECT_EQ(px[3], view::kBackground);
  EXPECT_EQ(px[5], view::kBackground);  // row 1 is below the 1-pixel-high image
}

TEST(Compose, ZoomRepeatsPixels) {
  const Image img = two_pixels();
  ViewState s;
  s.zoom_exponent = 1;
  const auto px = view::compose(img, s, 4, 2, {});
  EXPECT_EQ(px[0], 0xff8000u);
  EXPECT_EQ(px[1], 0xff8000u);
  EXPECT_EQ(px[2], 0x0033ffu);
  EXPECT_EQ(px[3], 0x0033ffu);
  EXPECT_EQ(px[4], 0xff8000u);  // both window rows show image row 0
  EXPECT_EQ(px[7], 0x0033ffu);
}

TEST(Compose, SingleChannelsAsGreyWithExposure) {
  const Image img = two_pixels();
  ViewState s;
  s.channel = ChannelMode::green;
  auto px = view::compose(img, s, 2, 1, {});
  EXPECT_EQ(px[0], 0x808080u);
  EXPECT_EQ(px[1], 0x333333u);
  s.channel = ChannelMode::alpha;
  s.exposure = -1;  // alpha 1 → 0.5 → 128, alpha 0.5 → 0.25 → 64
  px = view::compose(img, s, 2, 1, {});
  EXPECT_EQ(px[0], 0x808080u);
  EXPECT_EQ(px[1], 0x404040u);
}

TEST(Compose, DepthNormalisedToItsFiniteRange) {
  Image img(4, 1, 1);
  img.channel_names = {"Z"};
  img.pixels = {2, 4, FLT_MAX, 3};  // FLT_MAX: no surface
  const view::ValueRange r = view::finite_range(img, 0);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.lo, 2);
  EXPECT_EQ(r.hi, 4);
  ViewState s;
  s.channel = ChannelMode::depth;
  s.exposure = 3;  // not applied to depth
  const auto px = view::compose(img, s, 4, 1, r);
  EXPECT_EQ(px[0], 0x000000u);
  EXPECT_EQ(px[1], 0xffffffu);
  EXPECT_EQ(px[2], view::kNoDepth);
  EXPECT_EQ(px[3], 0x808080u);  // (3 − 2) / 2 = 0.5

  Image nan_only(1, 1, 1);
  nan_only.pixels = {NAN};
  EXPECT_FALSE(view::finite_range(nan_only, 0).valid);
}

TEST(Compose, Readout) {
  const Image img = two_pixels();
  EXPECT_EQ(view::pixel_readout(img, 1, 0), "x=1 y=0  R=0 G=0.2 B=1 A=0.5");
  EXPECT_EQ(view::pixel_readout(img, 2, 0), "x=2 y=0 (outside)");
  EXPECT_EQ(view::pixel_readout(img, 0, -1), "x=0 y=-1 (outside)");
}

}  // namespace
