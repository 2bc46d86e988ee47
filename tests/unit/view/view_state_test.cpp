#include "view/view_state.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using view::Action;
using view::ChannelMode;
using view::ViewContext;
using view::ViewState;

TEST(ViewState, PixelUnderTheCursorAtOneToOne) {
  ViewState s;
  s.offset_x = 10;
  s.offset_y = 20;
  // Window pixel 10 has its centre at 10.5, 0.5 into image pixel 0.
  EXPECT_EQ(view::image_pixel_at(s, 10, 20).x, 0);
  EXPECT_EQ(view::image_pixel_at(s, 10, 20).y, 0);
  EXPECT_EQ(view::image_pixel_at(s, 9, 20).x, -1);
  EXPECT_EQ(view::image_pixel_at(s, 15, 27).x, 5);
  EXPECT_EQ(view::image_pixel_at(s, 15, 27).y, 7);
}

TEST(ViewState, PixelUnderTheCursorZoomedInAndOut) {
  ViewState s;
  s.zoom_exponent = 2;  // 4 window pixels per image pixel
  s.offset_x = 0;
  s.offset_y = 0;
  // Window pixels 0..3 show image pixel 0, 4..7 pixel 1.
  EXPECT_EQ(view::image_pixel_at(s, 3, 0).x, 0);
  EXPECT_EQ(view::image_pixel_at(s, 4, 0).x, 1);
  EXPECT_EQ(view::image_pixel_at(s, 7, 7).y, 1);
  s.zoom_exponent = -1;  // every window pixel covers 2 image pixels: (wx + 0.5) * 2
  EXPECT_EQ(view::image_pixel_at(s, 0, 0).x, 1);
  EXPECT_EQ(view::image_pixel_at(s, 3, 0).x, 7);
}

TEST(ViewState, FitCentresAndShrinksByPowersOfTwo) {
  // 100 × 50 in 200 × 100: fits at 1:1, centred at (50, 25).
  ViewState s = view::fit_view(100, 50, 200, 100);
  EXPECT_EQ(s.zoom_exponent, 0);
  EXPECT_EQ(s.offset_x, 50);
  EXPECT_EQ(s.offset_y, 25);
  // 1000 × 300 in 300 × 300: 1000/4 = 250 fits, 1000/2 = 500 does not.
  s = view::fit_view(1000, 300, 300, 300);
  EXPECT_EQ(s.zoom_exponent, -2);
  EXPECT_EQ(s.offset_x, std::floor((300 - 250) / 2.0));
  EXPECT_EQ(s.offset_y, std::floor((300 - 75) / 2.0));
  EXPECT_EQ(s.channel, ChannelMode::color);
}

TEST(ViewState, ZoomKeepsThePointUnderTheCursor) {
  ViewState s;
  s.offset_x = 10;
  s.offset_y = 10;
  // The image point under (50, 30) is (40, 20); at 2:1 it must still be there: offset 50 − 80.
  view::zoom_about(s, 1, 50, 30);
  EXPECT_EQ(s.zoom_exponent, 1);
  EXPECT_EQ(s.offset_x, -30);
  EXPECT_EQ(s.offset_y, -10);
  view::zoom_about(s, -1, 50, 30);
  EXPECT_EQ(s.offset_x, 10);
  EXPECT_EQ(s.offset_y, 10);
  view::zoom_about(s, 100, 0, 0);
  EXPECT_EQ(s.zoom_exponent, view::kMaxZoomExponent);
  view::zoom_about(s, -100, 0, 0);
  EXPECT_EQ(s.zoom_exponent, view::kMinZoomExponent);
}

TEST(ViewState, DisplayByteExposureAndGamma) {
  EXPECT_EQ(view::display_byte(0, 0, 1), 0);
  EXPECT_EQ(view::display_byte(1, 0, 1), 255);
  EXPECT_EQ(view::display_byte(0.5f, 0, 1), 128);  // 127.5 rounds up
  EXPECT_EQ(view::display_byte(0.2f, 0, 1), 51);
  EXPECT_EQ(view::display_byte(0.25f, 1, 1), 128);  // 0.25 · 2 = 0.5
  EXPECT_EQ(view::display_byte(0.5f, -1, 1), 64);   // 0.25 · 255 = 63.75
  EXPECT_EQ(view::display_byte(0.25f, 0, 2), 128);  // √0.25 = 0.5
  EXPECT_EQ(view::display_byte(-0.5f, 0, 2), 0);
  EXPECT_EQ(view::display_byte(7, 0, 1), 255);
  EXPECT_EQ(view::display_byte(NAN, 0, 1), 0);
  EXPECT_EQ(view::display_byte(INFINITY, 0, 1), 255);
}

TEST(ViewState, KeysToActions) {
  EXPECT_EQ(view::action_for_key("plus"), Action::zoom_in);
  EXPECT_EQ(view::action_for_key("KP_Add"), Action::zoom_in);
  EXPECT_EQ(view::action_for_key("minus"), Action::zoom_out);
  EXPECT_EQ(view::action_for_key("Left"), Action::pan_left);
  EXPECT_EQ(view::action_for_key("Down"), Action::pan_down);
  EXPECT_EQ(view::action_for_key("r"), Action::show_red);
  EXPECT_EQ(view::action_for_key("g"), Action::show_green);
  EXPECT_EQ(view::action_for_key("b"), Action::show_blue);
  EXPECT_EQ(view::action_for_key("a"), Action::show_alpha);
  EXPECT_EQ(view::action_for_key("z"), Action::show_depth);
  EXPECT_EQ(view::action_for_key("c"), Action::show_color);
  EXPECT_EQ(view::action_for_key("e"), Action::exposure_up);
  EXPECT_EQ(view::action_for_key("E"), Action::exposure_down);
  EXPECT_EQ(view::action_for_key("bracketright"), Action::gamma_up);
  EXPECT_EQ(view::action_for_key("bracketleft"), Action::gamma_down);
  EXPECT_EQ(view::action_for_key("space"), Action::next_image);
  EXPECT_EQ(view::action_for_key("n"), Action::next_image);
  EXPECT_EQ(view::action_for_key("BackSpace"), Action::previous_image);
  EXPECT_EQ(view::action_for_key("p"), Action::previous_image);
  EXPECT_EQ(view::action_for_key("q"), Action::quit);
  EXPECT_EQ(view::action_for_key("Escape"), Action::quit);
  EXPECT_EQ(view::action_for_key("x"), Action::none);
  EXPECT_EQ(view::action_for_key(""), Action::none);
}

TEST(ViewState, ActionsChangeTheView) {
  ViewContext ctx;
  ctx.window_width = 160;
  ctx.window_height = 80;
  ctx.image_width = 160;
  ctx.image_height = 80;
  ViewState s;
  // Zoom in about the centre (80, 40): offset 80 − 80·2 = −80, 40 − 40·2 = −40.
  EXPECT_TRUE(view::apply_action(s, Action::zoom_in, ctx));
  EXPECT_EQ(s.zoom_exponent, 1);
  EXPECT_EQ(s.offset_x, -80);
  EXPECT_EQ(s.offset_y, -40);
  // Panning left shows more of the left: the image moves right by 160 / 8 = 20.
  EXPECT_TRUE(view::apply_action(s, Action::pan_left, ctx));
  EXPECT_EQ(s.offset_x, -60);
  EXPECT_TRUE(view::apply_action(s, Action::pan_down, ctx));
  EXPECT_EQ(s.offset_y, -50);
  EXPECT_TRUE(view::apply_action(s, Action::zoom_fit, ctx));
  EXPECT_EQ(s.zoom_exponent, 0);
  EXPECT_EQ(s.offset_x, 0);
  EXPECT_EQ(s.offset_y, 0);
  EXPECT_FALSE(view::apply_action(s, Action::zoom_fit, ctx));

  EXPECT_TRUE(view::apply_action(s, Action::show_red, ctx));
  EXPECT_EQ(s.channel, ChannelMode::red);
  EXPECT_FALSE(view::apply_action(s, Action::show_alpha, ctx));  // no alpha in ctx
  ctx.has_alpha = true;
  EXPECT_TRUE(view::apply_action(s, Action::show_alpha, ctx));
  EXPECT_EQ(s.channel, ChannelMode::alpha);
  EXPECT_TRUE(view::apply_action(s, Action::show_color, ctx));

  EXPECT_TRUE(view::apply_action(s, Action::exposure_up, ctx));
  EXPECT_TRUE(view::apply_action(s, Action::exposure_up, ctx));
  EXPECT_EQ(s.exposure, 1.0f);
  EXPECT_TRUE(view::apply_action(s, Action::gamma_up, ctx));
  EXPECT_FLOAT_EQ(s.gamma, 1.1f);
  for (int i = 0; i < 20; ++i) view::apply_action(s, Action::gamma_down, ctx);
  EXPECT_FLOAT_EQ(s.gamma, 0.1f);
  EXPECT_TRUE(view::apply_action(s, Action::reset_tone, ctx));
  EXPECT_EQ(s.exposure, 0.0f);
  EXPECT_EQ(s.gamma, 1.0f);
  EXPECT_FALSE(view::apply_action(s, Action::quit, ctx));
  EXPECT_FALSE(view::apply_action(s, Action::next_image, ctx));
}

TEST(ViewState, ZoomLabels) {
  EXPECT_EQ(view::zoom_label(0), "1:1");
  EXPECT_EQ(view::zoom_label(2), "4:1");
  EXPECT_EQ(view::zoom_label(-3), "1:8");
}

}  // namespace
