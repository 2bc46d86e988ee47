// What the image window shows and how: zoom, pan, channel, exposure and gamma, and the keys that
// change them. Plain data and functions (no X11), so that every mapping is unit-tested; the
// window (view/window.h) only turns events into actions and draws what compose() returns.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace view {

// What the window shows: the colour channels, one channel as grey, or depth as grey normalised
// to the image's finite depth range.
enum class ChannelMode : uint8_t { color, red, green, blue, alpha, depth };
std::string_view channel_mode_name(ChannelMode m);  // "RGB", "R", "G", "B", "A", "Z"

constexpr int kMinZoomExponent = -6;  // 1:64
constexpr int kMaxZoomExponent = 6;   // 64:1

// The view of one image in a window. Window pixel (wx, wy) shows the image pixel
// floor((wx + 0.5 − offset_x) / zoom), floor((wy + 0.5 − offset_y) / zoom) with
// zoom = 2^zoom_exponent window pixels per image pixel: offset is where the image's top-left
// corner lies in window coordinates.
struct ViewState {
  int zoom_exponent = 0;
  double offset_x = 0;
  double offset_y = 0;
  ChannelMode channel = ChannelMode::color;
  float exposure = 0;  // stops: values are multiplied by 2^exposure
  float gamma = 1;     // then raised to 1/gamma

  double zoom() const;
};

struct ImagePixel {
  int x = 0;
  int y = 0;
};
// The image pixel window pixel (wx, wy) shows (it may lie outside the image).
ImagePixel image_pixel_at(const ViewState& s, int wx, int wy);

// The largest zoom 2^e (kMinZoomExponent ≤ e ≤ 0) at which an image_w × image_h image fits a
// win_w × win_h window, centred, in colour with neutral exposure and gamma.
ViewState fit_view(int image_w, int image_h, int win_w, int win_h);

// Changes the zoom exponent by `steps` (clamped to its range) keeping the image point under
// window point (px, py) where it is.
void zoom_about(ViewState& s, int steps, double px, double py);

// The 8-bit display value of a channel value: v · 2^exposure, then v^(1/gamma) (negative values
// become 0 when gamma ≠ 1), clamped to [0, 1], times 255 rounded to nearest. NaN gives 0.
uint8_t display_byte(float v, float exposure, float gamma);

enum class Action : uint8_t {
  none,
  zoom_in,
  zoom_out,
  zoom_one,  // 1:1
  zoom_fit,
  pan_left,  // show more of the image's left side
  pan_right,
  pan_up,
  pan_down,
  show_color,
  show_red,
  show_green,
  show_blue,
  show_alpha,
  show_depth,
  exposure_up,
  exposure_down,
  gamma_up,
  gamma_down,
  reset_tone,
  next_image,
  previous_image,
  quit,
};

// The action of a key, by its X keysym name (XKeysymToString: "plus", "KP_Add", "Left", "r",
// "E", "space", "BackSpace", "Escape", ...): + = KP_Add zoom in, - KP_Subtract zoom out, 1 1:1,
// f fit; arrows pan; c r g b a z channels; e E exposure up/down half a stop; ] [ gamma up/down
// 0.1; 0 neutral exposure and gamma; n space next image, p BackSpace previous; q Escape quit.
Action action_for_key(std::string_view keysym_name);

// What an image offers the view (so actions can refuse what it lacks).
struct ViewContext {
  int window_width = 0;
  int window_height = 0;
  int image_width = 0;
  int image_height = 0;
  bool has_alpha = false;
  bool has_depth = false;
};

// Applies a view action (zoom about the window centre, pan by an eighth of the window, channel,
// exposure, gamma ≥ 0.1). Returns false when the action changes nothing (also for the image and
// quit actions, which belong to the caller, and for alpha/depth on images without them).
bool apply_action(ViewState& s, Action a, const ViewContext& ctx);

// Moves the image by (dx, dy) window pixels (a mouse drag).
void pan_by(ViewState& s, double dx, double dy);

// "1:1", "4:1", "1:8".
std::string zoom_label(int zoom_exponent);

}  // namespace view
