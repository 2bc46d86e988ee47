// The window's picture: an image seen through a ViewState, as 0xRRGGBB window pixels, and the
// text the window shows about it (pixel readout, title). No X11 here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"
#include "view/view_state.h"

namespace view {

// Where the channels the view can show are in an image: by name (R G B A Z, case-insensitive,
// also "depth" for Z), otherwise one channel is grey, two are grey and alpha, three or more
// start with R G B. −1 when absent; a grey image has r = g = b.
struct ChannelMap {
  int r = -1;
  int g = -1;
  int b = -1;
  int a = -1;
  int z = -1;
};
ChannelMap channel_map(const image::Image& img);

// The finite range of channel `c` (values that are NaN, infinite or ≥ 1e30 in magnitude — the
// renderer's "no surface" depth is FLT_MAX — are left out). valid = false when no value is left.
struct ValueRange {
  float lo = 0;
  float hi = 0;
  bool valid = false;
};
ValueRange finite_range(const image::Image& img, int c);

// Window pixels outside the image.
constexpr uint32_t kBackground = 0x303030;
// Depth pixels without a finite depth.
constexpr uint32_t kNoDepth = 0x400000;

// win_w × win_h pixels, row-major, 0xRRGGBB: each window pixel shows the image pixel
// image_pixel_at() names (kBackground outside the image). Colour mode maps R G B through
// display_byte() (premultiplied colour as stored, that is over black); one channel mode shows that
// channel as grey through display_byte(); depth shows (z − lo) / (hi − lo) of `depth` as grey
// (black = nearest, white = farthest; all white when lo = hi), kNoDepth where the depth is not
// finite, with exposure and gamma not applied. Missing channels show as 0.
std::vector<uint32_t> compose(const image::Image& img, const ViewState& s, int win_w, int win_h,
                              const ValueRange& depth);

// "x=12 y=7  R=0.5 G=0.25 B=1 A=1" (values with 4 significant digits), or "x=-3 y=7 (outside)".
std::string pixel_readout(const image::Image& img, int x, int y);

}  // namespace view
