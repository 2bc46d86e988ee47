#include "view/window.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "image/framebuffer_protocol.h"
#include "image/image.h"
#include "view/compose.h"
#include "view/view_state.h"

// Xlib last: its macros (None, Bool, Status, ...) must not meet the headers above.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace view {

namespace {

constexpr int kMinWindow = 64;

// One image the window can show.
struct Slot {
  std::string label;
  std::string path;  // empty for the framebuffer stream
  bool loaded = false;
  std::string error;
  image::Image img;
  ChannelMap channels;
  ValueRange depth;
  bool depth_stale = true;
  bool has_view = false;
  ViewState state;
};

struct ChannelShift {
  int shift = 0;  // where the top bit of the 8-bit value goes
  unsigned long mask = 0;
};

ChannelShift shift_for(unsigned long mask) {
  ChannelShift s;
  s.mask = mask;
  int top = 63;
  while (top > 0 && !(mask & (1ul << top))) --top;
  s.shift = top - 7;  // may be negative for channels of fewer than 8 bits
  return s;
}

std::string format_float(const char* fmt, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

class Viewer {
 public:
  Viewer(const ViewerOptions& options, base::Diagnostics& diagnostics)
      : options_(options), diag_(diagnostics) {}
  ~Viewer() { close(); }
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  bool run();

 private:
  bool open_display();
  bool read_stream_header();
  void create_window(int image_w, int image_h);
  void close();
  void error(std::string message) {
    diag_.error(base::ErrorCode::system, base::SourceLoc{"imgview", 0, 0, 0, false, nullptr},
                std::move(message));
  }
  void warning(std::string message) {
    diag_.warning(base::ErrorCode::system, base::SourceLoc{"imgview", 0, 0, 0, false, nullptr},
                  std::move(message));
  }

  Slot& slot() { return slots_[current_]; }
  void ensure_loaded(Slot& s);
  void ensure_view(Slot& s);
  ViewContext context(const Slot& s) const;
  void handle(XEvent& ev);
  void on_key(XKeyEvent& ev);
  void show_image(int step);
  void resize_image_buffer();
  void compose_picture();
  void put_picture();
  void update_title();
  void read_stream();
  void apply(image::fbp::Message& m);
  void end_stream(std::string status);

  const ViewerOptions& options_;
  base::Diagnostics& diag_;
  Display* dpy_ = nullptr;
  Visual* visual_ = nullptr;
  int depth_ = 0;
  ::Window win_ = 0;
  GC gc_ = nullptr;
  Atom wm_delete_ = 0;
  XImage* ximage_ = nullptr;
  ChannelShift red_, green_, blue_;
  int win_w_ = 0;
  int win_h_ = 0;

  std::vector<Slot> slots_;
  size_t current_ = 0;
  bool mapped_ = false;
  bool shown_ = false;
  bool quit_ = false;
  bool recompose_ = true;
  bool title_stale_ = true;
  std::string last_title_;
  int mouse_x_ = -1;
  int mouse_y_ = -1;
  bool dragging_ = false;
  int drag_x_ = 0;
  int drag_y_ = 0;
  std::string note_;  // a transient remark for the title ("no alpha channel")

  // The framebuffer stream.
  int fd_ = -1;
  image::fbp::Decoder decoder_;
  std::vector<char> buffer_;  // read buffer
  std::string stream_status_;
  uint64_t stream_pixels_ = 0;
};

bool Viewer::open_display() {
  const char* name = options_.display.empty() ? nullptr : options_.display.c_str();
  dpy_ = XOpenDisplay(name);
  if (!dpy_) {
    std::string why = "cannot open the X display '";
    why += name ? name : (std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "");
    why += "'";
    error(std::move(why));
    return false;
  }
  const int screen = DefaultScreen(dpy_);
  XVisualInfo want;
  want.screen = screen;
  want.c_class = TrueColor;
  int count = 0;
  XVisualInfo* found = XGetVisualInfo(dpy_, VisualScreenMask | VisualClassMask, &want, &count);
  if (!found || count == 0) {
    if (found) XFree(found);
    error("the X display has no TrueColor visual");
    return false;
  }
  // The default visual when it is TrueColor (no colormap to make), else the deepest one.
  int pick = 0;
  for (int i = 0; i < count; ++i) {
    if (found[i].visual == DefaultVisual(dpy_, screen)) {
      pick = i;
      break;
    }
    if (found[i].depth > found[pick].depth) pick = i;
  }
  visual_ = found[pick].visual;
  depth_ = found[pick].depth;
  red_ = shift_for(found[pick].red_mask);
  green_ = shift_for(found[pick].green_mask);
  blue_ = shift_for(found[pick].blue_mask);
  XFree(found);
  return true;
}

void Viewer::create_window(int image_w, int image_h) {
  const int screen = DefaultScreen(dpy_);
  const int max_w = std::max(kMinWindow, DisplayWidth(dpy_, screen) * 9 / 10);
  const int max_h = std::max(kMinWindow, DisplayHeight(dpy_, screen) * 9 / 10);
  win_w_ = std::clamp(image_w > 0 ? image_w : 512, kMinWindow, max_w);
  win_h_ = std::clamp(image_h > 0 ? image_h : 384, kMinWindow, max_h);
  XSetWindowAttributes attrs;
  attrs.colormap = XCreateColormap(dpy_, RootWindow(dpy_, screen), visual_, AllocNone);
  attrs.background_pixel = 0;
  attrs.border_pixel = 0;
  attrs.event_mask = ExposureMask | KeyPressMask | ButtonPressMask | ButtonReleaseMask |
                     PointerMotionMask | StructureNotifyMask;
  win_ = XCreateWindow(dpy_, RootWindow(dpy_, screen), 0, 0, static_cast<unsigned>(win_w_),
                       static_cast<unsigned>(win_h_), 0, depth_, InputOutput, visual_,
                       CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &attrs);
  XClassHint hint;
  std::string res_name = "imgview", res_class = "Imgview";
  hint.res_name = res_name.data();
  hint.res_class = res_class.data();
  XSetClassHint(dpy_, win_, &hint);
  wm_delete_ = XInternAtom(dpy_, "WM_DELETE_WINDOW", False);
  XSetWMProtocols(dpy_, win_, &wm_delete_, 1);
  gc_ = XCreateGC(dpy_, win_, 0, nullptr);
  resize_image_buffer();
  XMapWindow(dpy_, win_);
}

void Viewer::close() {
  if (ximage_) {
    XDestroyImage(ximage_);  // frees the pixel buffer (malloc'd) too
    ximage_ = nullptr;
  }
  if (dpy_) {
    if (gc_) XFreeGC(dpy_, gc_);
    if (win_) XDestroyWindow(dpy_, win_);
    XCloseDisplay(dpy_);
    dpy_ = nullptr;
  }
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void Viewer::resize_image_buffer() {
  if (ximage_) XDestroyImage(ximage_);
  const size_t bytes = static_cast<size_t>(win_w_) * static_cast<size_t>(win_h_) * 4;
  char* data = static_cast<char*>(std::malloc(std::max<size_t>(bytes, 4)));
  ximage_ = XCreateImage(dpy_, visual_, static_cast<unsigned>(depth_), ZPixmap, 0, data,
                         static_cast<unsigned>(win_w_), static_cast<unsigned>(win_h_), 32, 0);
  // Filled at once: an Expose may come before the next turn of the event loop.
  compose_picture();
}

void Viewer::ensure_loaded(Slot& s) {
  if (s.loaded || s.path.empty()) return;
  s.loaded = true;
  try {
    s.img = image::read(s.path);
  } catch (const image::ImageError& e) {
    s.error = e.what();
    error(s.error);
  }
  s.channels = channel_map(s.img);
}

ViewContext Viewer::context(const Slot& s) const {
  ViewContext c;
  c.window_width = win_w_;
  c.window_height = win_h_;
  c.image_width = s.img.width;
  c.image_height = s.img.height;
  c.has_alpha = s.channels.a >= 0;
  c.has_depth = s.channels.z >= 0;
  return c;
}

void Viewer::ensure_view(Slot& s) {
  if (s.has_view) return;
  s.has_view = true;
  s.state = fit_view(s.img.width, s.img.height, win_w_, win_h_);
  // A depth-only or alpha-only image starts on the channel it has.
  if (s.channels.r < 0 && s.channels.z >= 0) s.state.channel = ChannelMode::depth;
  if (s.channels.r < 0 && s.channels.z < 0 && s.channels.a >= 0)
    s.state.channel = ChannelMode::alpha;
}

void Viewer::compose_picture() {
  Slot& s = slot();
  ensure_view(s);
  if (s.state.channel == ChannelMode::depth && s.depth_stale) {
    s.depth = finite_range(s.img, s.channels.z);
    s.depth_stale = false;
  }
  const std::vector<uint32_t> px = compose(s.img, s.state, win_w_, win_h_, s.depth);
  const bool direct =
      ximage_->bits_per_pixel == 32 && red_.mask == 0xff0000 && green_.mask == 0xff00 &&
      blue_.mask == 0xff &&
      ximage_->byte_order == (std::endian::native == std::endian::little ? LSBFirst : MSBFirst);
  for (int y = 0; y < win_h_; ++y) {
    const uint32_t* src = px.data() + static_cast<size_t>(y) * static_cast<size_t>(win_w_);
    if (direct) {
      std::memcpy(ximage_->data + static_cast<size_t>(y) * ximage_->bytes_per_line, src,
                  static_cast<size_t>(win_w_) * 4);
      continue;
    }
    for (int x = 0; x < win_w_; ++x) {
      auto place = [](unsigned long v8, const ChannelShift& c) {
        const unsigned long v = c.shift >= 0 ? v8 << c.shift : v8 >> -c.shift;
        return v & c.mask;
      };
      const uint32_t p = src[x];
      XPutPixel(
          ximage_, x, y,
          place((p >> 16) & 0xff, red_) | place((p >> 8) & 0xff, green_) | place(p & 0xff, blue_));
    }
  }
  recompose_ = false;
}

void Viewer::put_picture() {
  if (!mapped_) return;
  XPutImage(dpy_, win_, gc_, ximage_, 0, 0, 0, 0, static_cast<unsigned>(win_w_),
            static_cast<unsigned>(win_h_));
}

void Viewer::update_title() {
  Slot& s = slot();
  std::string t = "imgview: ";
  t += s.label;
  if (slots_.size() > 1) {
    t += " [";
    t += std::to_string(current_ + 1);
    t += "/";
    t += std::to_string(slots_.size());
    t += "]";
  }
  if (!s.error.empty()) {
    t += " - ";
    t += s.error;
  } else {
    t += "  ";
    t += std::to_string(s.img.width);
    t += "x";
    t += std::to_string(s.img.height);
    t += "  ";
    t += zoom_label(s.state.zoom_exponent);
    t += "  ";
    t += channel_mode_name(s.state.channel);
    t += "  exposure ";
    t += format_float("%+.1f", static_cast<double>(s.state.exposure));
    t += " gamma ";
    t += format_float("%.1f", static_cast<double>(s.state.gamma));
  }
  if (!stream_status_.empty() && s.path.empty()) {
    t += "  (";
    t += stream_status_;
    t += ")";
  }
  if (!note_.empty()) {
    t += "  [";
    t += note_;
    t += "]";
  }
  if (mouse_x_ >= 0 && s.error.empty()) {
    const ImagePixel ip = image_pixel_at(s.state, mouse_x_, mouse_y_);
    t += "  |  ";
    t += pixel_readout(s.img, ip.x, ip.y);
  }
  title_stale_ = false;
  if (t == last_title_) return;
  last_title_ = t;
  XStoreName(dpy_, win_, t.c_str());
}

void Viewer::show_image(int step) {
  if (slots_.size() < 2) return;
  const auto n = static_cast<long>(slots_.size());
  current_ = static_cast<size_t>(((static_cast<long>(current_) + step) % n + n) % n);
  ensure_loaded(slot());
  ensure_view(slot());
  recompose_ = true;
  title_stale_ = true;
}

void Viewer::on_key(XKeyEvent& ev) {
  char buf[16];
  KeySym sym = 0;
  XLookupString(&ev, buf, sizeof buf, &sym, nullptr);
  const char* name = XKeysymToString(sym);
  const Action a = action_for_key(name ? name : "");
  note_.clear();
  title_stale_ = true;
  switch (a) {
    case Action::quit:
      quit_ = true;
      return;
    case Action::next_image:
      show_image(1);
      return;
    case Action::previous_image:
      show_image(-1);
      return;
    default:
      break;
  }
  Slot& s = slot();
  const ViewContext ctx = context(s);
  if (a == Action::show_alpha && !ctx.has_alpha) note_ = "no alpha channel";
  if (a == Action::show_depth && !ctx.has_depth) note_ = "no Z channel";
  if (apply_action(s.state, a, ctx)) recompose_ = true;
}

void Viewer::handle(XEvent& ev) {
  switch (ev.type) {
    case Expose:
      mapped_ = true;
      if (ev.xexpose.count == 0) put_picture();
      break;
    case MapNotify:
      mapped_ = true;
      put_picture();
      if (options_.on_shown && !shown_) {
        shown_ = true;
        XFlush(dpy_);
        options_.on_shown();
      }
      break;
    case ConfigureNotify:
      if (ev.xconfigure.width != win_w_ || ev.xconfigure.height != win_h_) {
        win_w_ = std::max(1, ev.xconfigure.width);
        win_h_ = std::max(1, ev.xconfigure.height);
        resize_image_buffer();
        put_picture();
      }
      break;
    case KeyPress:
      on_key(ev.xkey);
      break;
    case ButtonPress: {
      Slot& s = slot();
      if (ev.xbutton.button == Button4 || ev.xbutton.button == Button5) {
        zoom_about(s.state, ev.xbutton.button == Button4 ? 1 : -1, ev.xbutton.x, ev.xbutton.y);
        recompose_ = true;
        title_stale_ = true;
      } else {
        dragging_ = true;
        drag_x_ = ev.xbutton.x;
        drag_y_ = ev.xbutton.y;
      }
      break;
    }
    case ButtonRelease:
      if (ev.xbutton.button != Button4 && ev.xbutton.button != Button5) dragging_ = false;
      break;
    case MotionNotify:
      if (dragging_) {
        pan_by(slot().state, ev.xmotion.x - drag_x_, ev.xmotion.y - drag_y_);
        drag_x_ = ev.xmotion.x;
        drag_y_ = ev.xmotion.y;
        recompose_ = true;
      }
      mouse_x_ = ev.xmotion.x;
      mouse_y_ = ev.xmotion.y;
      title_stale_ = true;
      break;
    case ClientMessage:
      if (static_cast<Atom>(ev.xclient.data.l[0]) == wm_delete_) quit_ = true;
      break;
    default:
      break;
  }
}

void Viewer::end_stream(std::string status) {
  stream_status_ = std::move(status);
  title_stale_ = true;
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void Viewer::apply(image::fbp::Message& m) {
  if (auto* px = std::get_if<image::fbp::Pixels>(&m)) {
    Slot& s = slots_.front();
    const int n = s.img.channels;
    const uint32_t w = px->x1 - px->x0;
    for (uint32_t y = px->y0; y < px->y1; ++y) {
      std::memcpy(
          s.img.pixels.data() + s.img.index(static_cast<int>(px->x0), static_cast<int>(y), 0),
          px->values.data() + static_cast<size_t>(y - px->y0) * w * static_cast<size_t>(n),
          static_cast<size_t>(w) * static_cast<size_t>(n) * sizeof(float));
    }
    s.depth_stale = true;
    stream_pixels_ += static_cast<uint64_t>(w) * (px->y1 - px->y0);
    const uint64_t total = s.img.pixel_count();
    stream_status_ = "rendering ";
    stream_status_ += std::to_string(std::min<uint64_t>(100, stream_pixels_ * 100 / total));
    stream_status_ += "%";
    if (current_ == 0) recompose_ = true;
    title_stale_ = true;
  } else if (auto* e = std::get_if<image::fbp::End>(&m)) {
    end_stream(e->status == image::fbp::EndStatus::complete ? "done" : "render stopped");
  }
}

void Viewer::read_stream() {
  // Up to 8 MiB per turn, so that window events are not starved by a fast renderer.
  buffer_.resize(1 << 20);
  for (int turn = 0; turn < 8 && fd_ >= 0; ++turn) {
    const ssize_t got = ::read(fd_, buffer_.data(), buffer_.size());
    if (got < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) return;
      std::string why = "framebuffer stream: ";
      why += std::strerror(errno);
      error(why);
      end_stream(why);
      return;
    }
    if (got == 0) {
      if (!decoder_.ended()) {
        warning("framebuffer stream ended before its end message (the render stopped)");
        end_stream("render stopped");
      } else {
        end_stream(stream_status_);
      }
      return;
    }
    decoder_.feed(buffer_.data(), static_cast<size_t>(got));
    while (auto m = decoder_.next()) apply(*m);
    if (decoder_.failed()) {
      error(decoder_.error());
      end_stream(decoder_.error());
      return;
    }
  }
}

bool Viewer::read_stream_header() {
  std::vector<char> buf(1 << 16);
  while (!decoder_.has_header()) {
    const ssize_t got = ::read(fd_, buf.data(), buf.size());
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      error(got == 0 ? "framebuffer stream ended before its header"
                     : std::string("framebuffer stream: ") + std::strerror(errno));
      return false;
    }
    decoder_.feed(buf.data(), static_cast<size_t>(got));
    if (auto m = decoder_.next()) {
      const auto& h = std::get<image::fbp::Header>(*m);
      Slot s;
      s.label = h.name.empty() ? "framebuffer" : h.name;
      s.loaded = true;
      s.img = image::Image(static_cast<int>(h.width), static_cast<int>(h.height),
                           static_cast<int>(h.channel_names.size()));
      s.img.channel_names = h.channel_names;
      s.channels = channel_map(s.img);
      slots_.push_back(std::move(s));
    }
    if (decoder_.failed()) {
      error(decoder_.error());
      return false;
    }
  }
  stream_status_ = "rendering 0%";
  // What followed the header in the same read.
  while (auto m = decoder_.next()) apply(*m);
  return true;
}

bool Viewer::run() {
  if (!open_display()) return false;
  if (options_.stream_fd >= 0) {
    fd_ = options_.stream_fd;
    if (!read_stream_header()) return false;
    if (decoder_.failed()) {
      error(decoder_.error());
      end_stream(decoder_.error());
    }
    if (fd_ >= 0) fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
  } else {
    for (const std::string& f : options_.files) {
      Slot s;
      s.label = f;
      s.path = f;
      slots_.push_back(std::move(s));
    }
    if (slots_.empty()) {
      error("no image to show");
      return false;
    }
    ensure_loaded(slots_.front());
  }
  create_window(slot().img.width, slot().img.height);
  const int xfd = ConnectionNumber(dpy_);
  while (!quit_) {
    while (!quit_ && XPending(dpy_) > 0) {
      XEvent ev;
      XNextEvent(dpy_, &ev);
      handle(ev);
    }
    if (quit_) break;
    if (recompose_) {
      compose_picture();
      put_picture();
    }
    // The title comes once the window shows its picture (tests wait for the title).
    if (title_stale_ && mapped_) update_title();
    // XPending flushes; events Xlib read while writing (XPutImage can) sit in its queue and
    // would never wake poll() below.
    if (XPending(dpy_) > 0) continue;
    pollfd fds[2] = {{xfd, POLLIN, 0}, {fd_, POLLIN, 0}};
    const int n = fd_ >= 0 ? 2 : 1;
    if (poll(fds, static_cast<nfds_t>(n), -1) < 0 && errno != EINTR) {
      error(std::string("poll: ") + std::strerror(errno));
      break;
    }
    if (n == 2 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) read_stream();
  }
  return true;
}

}  // namespace

bool run_viewer(const ViewerOptions& options, base::Diagnostics& diagnostics) {
  Viewer v(options, diagnostics);
  return v.run();
}

}  // namespace view
