#include "reyes/framebuffer_display.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "image/framebuffer_protocol.h"

extern char** environ;

namespace reyes {

namespace {

// A viewer that reads nothing for this long is given up (render must never hang on a window).
constexpr int kSendTimeoutSeconds = 20;

std::string display_label(const DisplaySpec& spec) {
  std::string s = "Display '";
  s += spec.name;
  s += "'";
  return s;
}

}  // namespace

std::string default_viewer_path() {
  if (const char* v = std::getenv("RIBKIT_IMGVIEW"); v && *v) return v;
  std::string self(4096, '\0');
  const ssize_t n = readlink("/proc/self/exe", self.data(), self.size() - 1);
  if (n <= 0) return {};
  self.resize(static_cast<size_t>(n));
  const size_t slash = self.rfind('/');
  if (slash == std::string::npos) return {};
  std::string path = self.substr(0, slash + 1);
  path += "imgview";
  return access(path.c_str(), X_OK) == 0 ? path : std::string();
}

std::unique_ptr<LiveDisplay> LiveDisplay::open(const DisplaySpec& spec, const PixelRect& window,
                                               const std::vector<AovChannel>& aovs,
                                               const OutputSettings& preview,
                                               const std::string& viewer,
                                               base::Diagnostics& diagnostics, std::string* why) {
  auto fail = [&](std::string reason) {
    *why = display_label(spec);
    *why += ": ";
    *why += reason;
    return nullptr;
  };
  const char* x = std::getenv("DISPLAY");
  if (!x || !*x) {
    return fail("no window ($DISPLAY is not set); the image goes to its file only");
  }
  if (viewer.empty() || access(viewer.c_str(), X_OK) != 0) {
    std::string r = "no window (imgview not found";
    if (!viewer.empty()) {
      r += " at ";
      r += viewer;
    }
    r += "; set RIBKIT_IMGVIEW); the image goes to its file only";
    return fail(r);
  }
  if (window.empty()) return fail("no window for an empty image (the crop window selects nothing)");
  std::string error;
  const auto channels = display_channels(spec.mode, aovs, &error);
  if (!channels) return fail(error);

  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    return fail(std::string("no window (socketpair: ") + std::strerror(errno) + ")");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sv[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
  // Nothing else render holds open (a pipe it was given, say) lives on in the window.
  posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
#endif
  std::string arg0 = viewer, arg1 = "--framebuffer", arg2 = "-", arg3 = "--detach";
  char* argv[] = {arg0.data(), arg1.data(), arg2.data(), arg3.data(), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, viewer.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sv[1]);
  if (rc != 0) {
    ::close(sv[0]);
    std::string r = "no window (cannot start ";
    r += viewer;
    r += ": ";
    r += std::strerror(rc);
    r += ")";
    return fail(r);
  }
  timeval tv{kSendTimeoutSeconds, 0};
  setsockopt(sv[0], SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);

  std::unique_ptr<LiveDisplay> d(new LiveDisplay(spec, window, aovs, preview, diagnostics));
  d->fd_ = sv[0];
  d->pid_ = pid;
  image::fbp::Header h;
  h.width = static_cast<uint32_t>(window.width());
  h.height = static_cast<uint32_t>(window.height());
  h.x_origin = window.x0;
  h.y_origin = window.y0;
  for (const ChannelSource& c : *channels) h.channel_names.push_back(c.name);
  h.name = spec.name;
  d->write_all(image::fbp::encode_start() + image::fbp::encode_header(h));
  return d;
}

LiveDisplay::~LiveDisplay() {
  if (fd_ >= 0 && !ended_) write_all(image::fbp::encode_end(image::fbp::EndStatus::stopped));
  if (fd_ >= 0) ::close(fd_);
  // Reap the viewer if it has already gone; a running one keeps its window after render exits.
  if (pid_ > 0) waitpid(pid_, nullptr, WNOHANG);
}

bool LiveDisplay::write_all(const std::string& bytes) {
  size_t done = 0;
  while (fd_ >= 0 && done < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      disconnect(errno == EAGAIN || errno == EWOULDBLOCK
                     ? std::string("the window read nothing for ") +
                           std::to_string(kSendTimeoutSeconds) + " s"
                     : std::string(std::strerror(errno)));
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return fd_ >= 0;
}

void LiveDisplay::disconnect(const std::string& why) {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  std::string msg = display_label(spec_);
  msg += ": the framebuffer window is gone (";
  msg += why;
  msg += "); rendering goes on and the file is still written";
  diag_.warning(base::ErrorCode::system, spec_.loc, std::move(msg));
}

void LiveDisplay::send_rect(const FinishedImage& img, const OutputSettings& settings,
                            const PixelRect& rect) {
  std::string error;
  const auto di = display_image(img, spec_, settings, aovs_, &error);
  if (!di) {
    disconnect(error);
    return;
  }
  write_all(image::fbp::encode_pixels(
      static_cast<uint32_t>(rect.x0 - window_.x0), static_cast<uint32_t>(rect.y0 - window_.y0),
      static_cast<uint32_t>(rect.x1 - window_.x0), static_cast<uint32_t>(rect.y1 - window_.y0),
      di->pixels.channels, di->pixels.pixels.data()));
}

void LiveDisplay::send(const Framebuffer& fb, const PixelRect& rect) {
  const PixelRect r = rect.intersect(window_).intersect(fb.window);
  if (fd_ < 0 || r.empty()) return;
  send_rect(reyes::finish(fb, preview_, r), preview_, r);
}

void LiveDisplay::finish(const Framebuffer& fb, const OutputSettings& settings) {
  if (fd_ < 0) return;
  const PixelRect r = window_.intersect(fb.window);
  // In bands of rows, so that no message of a huge frame nears the protocol's length limit.
  const size_t row_bytes = static_cast<size_t>(r.width()) * 4 * 64;  // at most 64 channels
  const int band =
      static_cast<int>(std::max<size_t>(1, (size_t{64} << 20) / std::max<size_t>(row_bytes, 1)));
  for (int y = r.y0; y < r.y1 && fd_ >= 0; y += band) {
    const PixelRect part{r.x0, y, r.x1, std::min(r.y1, y + band)};
    send_rect(reyes::finish(fb, settings, part), settings, part);
  }
  if (write_all(image::fbp::encode_end(image::fbp::EndStatus::complete))) ended_ = true;
  ::shutdown(fd_, SHUT_WR);
}

LiveDisplays::LiveDisplays(const std::vector<DisplaySpec>& specs, const PixelRect& window,
                           const std::vector<AovChannel>& aovs, const OutputSettings& preview,
                           base::Diagnostics& diagnostics, const Warn& warn) {
  const std::string viewer = default_viewer_path();
  for (const DisplaySpec& spec : specs) {
    if (spec.type != "framebuffer") continue;
    std::string why;
    auto d = LiveDisplay::open(spec, window, aovs, preview, viewer, diagnostics, &why);
    if (d) {
      displays_.push_back(std::move(d));
    } else if (warn) {
      warn(spec, why);
    }
  }
}

BucketDone LiveDisplays::callback() {
  if (displays_.empty()) return {};
  return [this](const Framebuffer& fb, const PixelRect& rect) {
    for (auto& d : displays_) d->send(fb, rect);
  };
}

void LiveDisplays::finish(const Framebuffer& fb, const OutputSettings& settings) {
  for (auto& d : displays_) d->finish(fb, settings);
}

}  // namespace reyes
