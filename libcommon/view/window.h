// The image window (Xlib): imgview's viewer for $DISPLAY. Only this file and window.cpp use X11,
// and only imgview links the common_view library they are in.
//
// Keys (view/view_state.h action_for_key): + - zoom, 1 1:1, f fit, arrows pan, c r g b a z
// channels, e E exposure, ] [ gamma, 0 neutral tone, n space / p BackSpace next / previous
// image, q Escape quit. The mouse wheel zooms about the cursor, dragging with any button pans.
// The title shows the file, its size, zoom, channel, exposure, gamma and the value of the pixel
// under the cursor (view/compose.h pixel_readout).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/diagnostics.h"

namespace view {

struct ViewerOptions {
  // The images, read (image::read) when first shown; one that cannot be read shows its error
  // in the title and is reported to the diagnostics.
  std::vector<std::string> files;
  // Instead of files: read a framebuffer stream (image/framebuffer_protocol.h) from this file
  // descriptor and show the image as its pixels arrive. The window stays open after the stream
  // ends (or breaks: reported, and shown in the title) until the user quits.
  int stream_fd = -1;
  std::string display;  // the X display; empty: $DISPLAY
  // Called once, when the window first shows its picture.
  std::function<void()> on_shown;
};

// Opens the window and runs until the user quits (a quit key, or the window manager closes the
// window). Returns false, with an error reported, when the display cannot be opened or has no
// TrueColor visual; true otherwise.
bool run_viewer(const ViewerOptions& options, base::Diagnostics& diagnostics);

}  // namespace view
