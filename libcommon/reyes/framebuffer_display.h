// `Display "name" "framebuffer" mode`: besides the file (reyes/display.h), render streams each
// finished bucket to an imgview window, like PRMan's `it`. render starts `imgview --framebuffer -
// --detach` with one end of a local socket pair as its stdin and writes the framebuffer protocol
// (image/framebuffer_protocol.h, docs/framebuffer-protocol.md) into the other end.
//
// Use, per frame: LiveDisplays live(specs, renderer.window(), aovs, preview, diagnostics, warn);
// renderer.render(live.callback()); write_displays(...); live.finish(renderer.framebuffer(), os).
// Nothing here ever fails a render: without $DISPLAY or imgview the display is only the file
// (said once through `warn`), and a window that goes away is reported and forgotten.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "reyes/display.h"
#include "reyes/framebuffer.h"
#include "reyes/output.h"

namespace reyes {

// The viewer render starts: $RIBKIT_IMGVIEW when set, else "imgview" in the directory of the
// running program (/proc/self/exe), else "" (none found).
std::string default_viewer_path();

// One framebuffer display's window.
class LiveDisplay {
 public:
  // Starts `viewer --framebuffer - --detach` (stdout to /dev/null, stderr shared until the
  // window shows) and sends the header:
  // an image of window's size with the channels spec.mode names. nullptr, with `why` set, when
  // $DISPLAY is unset or empty, the viewer is missing, the mode is unknown or the process cannot
  // be started.
  static std::unique_ptr<LiveDisplay> open(const DisplaySpec& spec, const PixelRect& window,
                                           const std::vector<AovChannel>& aovs,
                                           const OutputSettings& preview, const std::string& viewer,
                                           base::Diagnostics& diagnostics, std::string* why);
  // Sends the end message (status "stopped" when finish() was not called) and closes the socket;
  // the viewer keeps its window until the user quits it.
  ~LiveDisplay();
  LiveDisplay(const LiveDisplay&) = delete;
  LiveDisplay& operator=(const LiveDisplay&) = delete;

  // The pixels of `rect` (inside fb.window), finished and quantized with the preview settings
  // exactly as display_image() does for the file (the imager, which is applied only at the
  // end, aside).
  void send(const Framebuffer& fb, const PixelRect& rect);
  // The whole frame with the final settings — the pixels the file holds — then the end message.
  void finish(const Framebuffer& fb, const OutputSettings& settings);

  bool connected() const { return fd_ >= 0; }
  int viewer_pid() const { return pid_; }

 private:
  LiveDisplay(const DisplaySpec& spec, const PixelRect& window, const std::vector<AovChannel>& aovs,
              const OutputSettings& preview, base::Diagnostics& diagnostics)
      : spec_(spec), window_(window), aovs_(aovs), preview_(preview), diag_(diagnostics) {}
  void send_rect(const FinishedImage& img, const OutputSettings& settings, const PixelRect& rect);
  bool write_all(const std::string& bytes);
  void disconnect(const std::string& why);

  DisplaySpec spec_;
  PixelRect window_;
  std::vector<AovChannel> aovs_;
  OutputSettings preview_;
  base::Diagnostics& diag_;
  int fd_ = -1;
  int pid_ = -1;
  bool ended_ = false;
};

// The windows of every framebuffer display of one frame.
class LiveDisplays {
 public:
  // Opens a LiveDisplay for each spec of type "framebuffer"; a display that gets no window is
  // passed to `warn` with the reason (the caller says it once per run).
  using Warn = std::function<void(const DisplaySpec&, const std::string&)>;
  LiveDisplays(const std::vector<DisplaySpec>& specs, const PixelRect& window,
               const std::vector<AovChannel>& aovs, const OutputSettings& preview,
               base::Diagnostics& diagnostics, const Warn& warn);

  bool empty() const { return displays_.empty(); }
  // The BucketRenderer callback sending each finished bucket to every window (an empty
  // function when there is none, so the renderer skips the calls).
  BucketDone callback();
  // Every window gets the final frame and the end message.
  void finish(const Framebuffer& fb, const OutputSettings& settings);

 private:
  std::vector<std::unique_ptr<LiveDisplay>> displays_;
};

}  // namespace reyes
