#include "view/view_state.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace view {

std::string_view channel_mode_name(ChannelMode m) {
  switch (m) {
    case ChannelMode::color:
      return "RGB";
    case ChannelMode::red:
      return "R";
    case ChannelMode::green:
      return "G";
    case ChannelMode::blue:
      return "B";
    case ChannelMode::alpha:
      return "A";
    case ChannelMode::depth:
      return "Z";
  }
  return "?";
}

double ViewState::zoom() const {
  return std::ldexp(1.0, zoom_exponent);
}

ImagePixel image_pixel_at(const ViewState& s, int wx, int wy) {
  const double z = s.zoom();
  return {static_cast<int>(std::floor((wx + 0.5 - s.offset_x) / z)),
          static_cast<int>(std::floor((wy + 0.5 - s.offset_y) / z))};
}

ViewState fit_view(int image_w, int image_h, int win_w, int win_h) {
  ViewState s;
  s.zoom_exponent = 0;
  while (s.zoom_exponent > kMinZoomExponent &&
         (image_w * s.zoom() > win_w || image_h * s.zoom() > win_h)) {
    --s.zoom_exponent;
  }
  // Whole window pixels, so that at 1:1 each image pixel lands on exactly one window pixel.
  s.offset_x = std::floor((win_w - image_w * s.zoom()) / 2);
  s.offset_y = std::floor((win_h - image_h * s.zoom()) / 2);
  return s;
}

void zoom_about(ViewState& s, int steps, double px, double py) {
  const int e = std::clamp(s.zoom_exponent + steps, kMinZoomExponent, kMaxZoomExponent);
  const double ratio = std::ldexp(1.0, e - s.zoom_exponent);
  s.offset_x = std::floor(px - (px - s.offset_x) * ratio + 0.5);
  s.offset_y = std::floor(py - (py - s.offset_y) * ratio + 0.5);
  s.zoom_exponent = e;
}

uint8_t display_byte(float v, float exposure, float gamma) {
  if (std::isnan(v)) return 0;
  float x = exposure == 0 ? v : v * std::exp2(exposure);
  if (gamma != 1) x = x > 0 ? std::pow(x, 1 / gamma) : 0;
  x = std::clamp(x, 0.0f, 1.0f);
  return static_cast<uint8_t>(std::lround(x * 255));
}

Action action_for_key(std::string_view k) {
  static constexpr std::pair<std::string_view, Action> table[] = {
      {"plus", Action::zoom_in},
      {"equal", Action::zoom_in},
      {"KP_Add", Action::zoom_in},
      {"minus", Action::zoom_out},
      {"KP_Subtract", Action::zoom_out},
      {"1", Action::zoom_one},
      {"f", Action::zoom_fit},
      {"Left", Action::pan_left},
      {"Right", Action::pan_right},
      {"Up", Action::pan_up},
      {"Down", Action::pan_down},
      {"c", Action::show_color},
      {"r", Action::show_red},
      {"g", Action::show_green},
      {"b", Action::show_blue},
      {"a", Action::show_alpha},
      {"z", Action::show_depth},
      {"e", Action::exposure_up},
      {"E", Action::exposure_down},
      {"bracketright", Action::gamma_up},
      {"bracketleft", Action::gamma_down},
      {"0", Action::reset_tone},
      {"n", Action::next_image},
      {"space", Action::next_image},
      {"p", Action::previous_image},
      {"BackSpace", Action::previous_image},
      {"q", Action::quit},
      {"Escape", Action::quit},
  };
  for (const auto& [name, action] : table) {
    if (name == k) return action;
  }
  return Action::none;
}

void pan_by(ViewState& s, double dx, double dy) {
  s.offset_x += dx;
  s.offset_y += dy;
}

bool apply_action(ViewState& s, Action a, const ViewContext& ctx) {
  const ViewState before = s;
  const double step_x = std::max(1, ctx.window_width / 8);
  const double step_y = std::max(1, ctx.window_height / 8);
  switch (a) {
    case Action::zoom_in:
      zoom_about(s, 1, ctx.window_width / 2.0, ctx.window_height / 2.0);
      break;
    case Action::zoom_out:
      zoom_about(s, -1, ctx.window_width / 2.0, ctx.window_height / 2.0);
      break;
    case Action::zoom_one:
      zoom_about(s, -s.zoom_exponent, ctx.window_width / 2.0, ctx.window_height / 2.0);
      break;
    case Action::zoom_fit: {
      const ViewState f =
          fit_view(ctx.image_width, ctx.image_height, ctx.window_width, ctx.window_height);
      s.zoom_exponent = f.zoom_exponent;
      s.offset_x = f.offset_x;
      s.offset_y = f.offset_y;
      break;
    }
    case Action::pan_left:
      s.offset_x += step_x;
      break;
    case Action::pan_right:
      s.offset_x -= step_x;
      break;
    case Action::pan_up:
      s.offset_y += step_y;
      break;
    case Action::pan_down:
      s.offset_y -= step_y;
      break;
    case Action::show_color:
      s.channel = ChannelMode::color;
      break;
    case Action::show_red:
      s.channel = ChannelMode::red;
      break;
    case Action::show_green:
      s.channel = ChannelMode::green;
      break;
    case Action::show_blue:
      s.channel = ChannelMode::blue;
      break;
    case Action::show_alpha:
      if (ctx.has_alpha) s.channel = ChannelMode::alpha;
      break;
    case Action::show_depth:
      if (ctx.has_depth) s.channel = ChannelMode::depth;
      break;
    case Action::exposure_up:
      s.exposure += 0.5f;
      break;
    case Action::exposure_down:
      s.exposure -= 0.5f;
      break;
    case Action::gamma_up:
      s.gamma = std::round((s.gamma + 0.1f) * 10) / 10;
      break;
    case Action::gamma_down:
      s.gamma = std::max(0.1f, std::round((s.gamma - 0.1f) * 10) / 10);
      break;
    case Action::reset_tone:
      s.exposure = 0;
      s.gamma = 1;
      break;
    case Action::none:
    case Action::next_image:
    case Action::previous_image:
    case Action::quit:
      return false;
  }
  return s.zoom_exponent != before.zoom_exponent || s.offset_x != before.offset_x ||
         s.offset_y != before.offset_y || s.channel != before.channel ||
         s.exposure != before.exposure || s.gamma != before.gamma;
}

std::string zoom_label(int e) {
  std::string out;
  if (e >= 0) {
    out += std::to_string(1 << e);
    out += ":1";
  } else {
    out += "1:";
    out += std::to_string(1 << -e);
  }
  return out;
}

}  // namespace view
