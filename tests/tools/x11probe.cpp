// x11probe: looks at and pokes another program's X11 window, for tests/tools/imgview_x11.sh.
//   x11probe find TEXT [SECONDS]   wait for a mapped top-level window whose name contains TEXT;
//                                  print its id
//   x11probe title WIN             print the window's name
//   x11probe size WIN              print "WIDTH HEIGHT"
//   x11probe pixel WIN X Y         print the pixel's "R G B" (0-255) as the X server holds it
//   x11probe shot WIN FILE.ppm     write the window's pixels as a binary PPM
//   x11probe key WIN KEYSYM        send a key press and release (XSendEvent), e.g. plus, q, E
//   x11probe button WIN N X Y      send a button press and release at (X, Y) (4/5: wheel)
//   x11probe motion WIN X Y        send a pointer motion to (X, Y)
//   x11probe drag WIN X0 Y0 X1 Y1  press button 1 at (X0, Y0), move to (X1, Y1), release there
// Exit 0 on success, 1 when the window is not found or a request fails, 2 on usage errors.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace {

int usage() {
  std::fprintf(stderr, "usage: x11probe find|title|size|pixel|shot|key|button|motion ...\n");
  return 2;
}

bool x_failed = false;
// Windows may vanish while `find` walks the tree: their errors are not failures.
int ignore_error(Display*, XErrorEvent*) {
  return 0;
}

int on_error(Display*, XErrorEvent* e) {
  char text[256];
  XGetErrorText(e->display, e->error_code, text, sizeof text);
  std::fprintf(stderr, "x11probe: X error: %s\n", text);
  x_failed = true;
  return 0;
}

std::string window_name(Display* dpy, Window w) {
  char* name = nullptr;
  std::string out;
  if (XFetchName(dpy, w, &name) && name) {
    out = name;
    XFree(name);
  }
  return out;
}

Window find_window(Display* dpy, const char* text) {
  Window root = DefaultRootWindow(dpy), parent = 0, *children = nullptr;
  unsigned n = 0;
  Window found = 0;
  if (!XQueryTree(dpy, root, &root, &parent, &children, &n)) return 0;
  for (unsigned i = 0; i < n && !found; ++i) {
    XWindowAttributes a;
    if (!XGetWindowAttributes(dpy, children[i], &a) || a.map_state != IsViewable) continue;
    if (window_name(dpy, children[i]).find(text) != std::string::npos) found = children[i];
  }
  if (children) XFree(children);
  return found;
}

// The window's pixels as 8-bit R G B, from a TrueColor image.
struct Shot {
  int width = 0;
  int height = 0;
  XImage* img = nullptr;
};

int channel_value(unsigned long pixel, unsigned long mask) {
  if (!mask) return 0;
  int shift = 0;
  while (!(mask & 1)) {
    mask >>= 1;
    ++shift;
  }
  const unsigned long v = (pixel >> shift) & mask;
  return static_cast<int>(v * 255 / mask);
}

Shot grab(Display* dpy, Window w) {
  Shot s;
  XWindowAttributes a;
  if (!XGetWindowAttributes(dpy, w, &a)) return s;
  s.width = a.width;
  s.height = a.height;
  s.img = XGetImage(dpy, w, 0, 0, static_cast<unsigned>(a.width), static_cast<unsigned>(a.height),
                    AllPlanes, ZPixmap);
  return s;
}

void rgb_at(const Shot& s, int x, int y, int rgb[3]) {
  const unsigned long p = XGetPixel(s.img, x, y);
  rgb[0] = channel_value(p, s.img->red_mask);
  rgb[1] = channel_value(p, s.img->green_mask);
  rgb[2] = channel_value(p, s.img->blue_mask);
}

void send_key(Display* dpy, Window w, const char* name) {
  const KeySym sym = XStringToKeysym(name);
  if (sym == NoSymbol) {
    std::fprintf(stderr, "x11probe: unknown keysym %s\n", name);
    x_failed = true;
    return;
  }
  const KeyCode code = XKeysymToKeycode(dpy, sym);
  // Shift when the keysym is the shifted symbol of its key (E, plus on a US layout).
  unsigned state = 0;
  int per = 0;
  KeySym* syms = XGetKeyboardMapping(dpy, code, 1, &per);
  if (syms) {
    if (per > 1 && syms[0] != sym && syms[1] == sym) state = ShiftMask;
    XFree(syms);
  }
  XKeyEvent e{};
  e.display = dpy;
  e.window = w;
  e.root = DefaultRootWindow(dpy);
  e.subwindow = 0;
  e.time = CurrentTime;
  e.x = e.y = e.x_root = e.y_root = 1;
  e.same_screen = True;
  e.keycode = code;
  e.state = state;
  e.type = KeyPress;
  XSendEvent(dpy, w, True, KeyPressMask, reinterpret_cast<XEvent*>(&e));
  e.type = KeyRelease;
  XSendEvent(dpy, w, True, KeyReleaseMask, reinterpret_cast<XEvent*>(&e));
}

void send_button(Display* dpy, Window w, unsigned button, int x, int y, bool press = true,
                 bool release = true) {
  XButtonEvent e{};
  e.display = dpy;
  e.window = w;
  e.root = DefaultRootWindow(dpy);
  e.time = CurrentTime;
  e.x = e.x_root = x;
  e.y = e.y_root = y;
  e.same_screen = True;
  e.button = button;
  if (press) {
    e.type = ButtonPress;
    XSendEvent(dpy, w, True, ButtonPressMask, reinterpret_cast<XEvent*>(&e));
  }
  if (release) {
    e.type = ButtonRelease;
    XSendEvent(dpy, w, True, ButtonReleaseMask, reinterpret_cast<XEvent*>(&e));
  }
}

void send_motion(Display* dpy, Window w, int x, int y) {
  XMotionEvent e{};
  e.type = MotionNotify;
  e.display = dpy;
  e.window = w;
  e.root = DefaultRootWindow(dpy);
  e.time = CurrentTime;
  e.x = e.x_root = x;
  e.y = e.y_root = y;
  e.same_screen = True;
  XSendEvent(dpy, w, True, PointerMotionMask, reinterpret_cast<XEvent*>(&e));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string cmd = argv[1];
  Display* dpy = XOpenDisplay(nullptr);
  if (!dpy) {
    std::fprintf(stderr, "x11probe: cannot open the display\n");
    return 1;
  }
  XSetErrorHandler(on_error);
  int status = 0;
  if (cmd == "find") {
    XSetErrorHandler(ignore_error);
    const double seconds = argc > 3 ? std::atof(argv[3]) : 10;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    Window w = 0;
    while (!(w = find_window(dpy, argv[2])) && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (w) {
      std::printf("%lu\n", static_cast<unsigned long>(w));
    } else {
      std::fprintf(stderr, "x11probe: no window named *%s*\n", argv[2]);
      status = 1;
    }
    XCloseDisplay(dpy);
    return status;
  }
  const Window w = std::strtoul(argv[2], nullptr, 0);
  if (cmd == "title") {
    std::printf("%s\n", window_name(dpy, w).c_str());
  } else if (cmd == "size") {
    XWindowAttributes a;
    if (XGetWindowAttributes(dpy, w, &a)) std::printf("%d %d\n", a.width, a.height);
  } else if (cmd == "pixel" && argc == 5) {
    const Shot s = grab(dpy, w);
    const int x = std::atoi(argv[3]), y = std::atoi(argv[4]);
    if (!s.img || x < 0 || y < 0 || x >= s.width || y >= s.height) {
      std::fprintf(stderr, "x11probe: cannot read pixel %d %d\n", x, y);
      status = 1;
    } else {
      int rgb[3];
      rgb_at(s, x, y, rgb);
      std::printf("%d %d %d\n", rgb[0], rgb[1], rgb[2]);
    }
    if (s.img) XDestroyImage(s.img);
  } else if (cmd == "shot" && argc == 4) {
    const Shot s = grab(dpy, w);
    FILE* f = s.img ? std::fopen(argv[3], "wb") : nullptr;
    if (!f) {
      std::fprintf(stderr, "x11probe: cannot take or write the screenshot\n");
      status = 1;
    } else {
      std::fprintf(f, "P6\n%d %d\n255\n", s.width, s.height);
      for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
          int rgb[3];
          rgb_at(s, x, y, rgb);
          for (int c = 0; c < 3; ++c) std::fputc(rgb[c], f);
        }
      }
      std::fclose(f);
    }
    if (s.img) XDestroyImage(s.img);
  } else if (cmd == "key" && argc == 4) {
    send_key(dpy, w, argv[3]);
  } else if (cmd == "button" && argc == 6) {
    send_button(dpy, w, static_cast<unsigned>(std::atoi(argv[3])), std::atoi(argv[4]),
                std::atoi(argv[5]));
  } else if (cmd == "motion" && argc == 5) {
    send_motion(dpy, w, std::atoi(argv[3]), std::atoi(argv[4]));
  } else if (cmd == "drag" && argc == 7) {
    const int x0 = std::atoi(argv[3]), y0 = std::atoi(argv[4]);
    const int x1 = std::atoi(argv[5]), y1 = std::atoi(argv[6]);
    send_button(dpy, w, 1, x0, y0, true, false);
    send_motion(dpy, w, x1, y1);
    send_button(dpy, w, 1, x1, y1, false, true);
  } else {
    XCloseDisplay(dpy);
    return usage();
  }
  XSync(dpy, False);
  if (x_failed) status = 1;
  XCloseDisplay(dpy);
  return status;
}
