// imgview: compare images (diff), show what files hold (info), make contact sheets (--montage),
// and show images: in a window (libcommon/view) when $DISPLAY is set, else in the terminal.
#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "image/diff.h"
#include "image/image.h"
#include "image/info.h"
#include "image/montage.h"
#include "image/report.h"
#include "image/ssim.h"
#include "image/terminal_preview.h"
#include "view/window.h"

namespace {

// Writes `img` as 8-bit; a failure is a file error (exit 2), reported here.
bool write_8bit(const std::string& path, const image::Image& img) {
  try {
    image::write(path, img, {image::PixelType::uint8, {}});
    return true;
  } catch (const image::ImageError& e) {
    std::cerr << "imgview: " << e.what() << "\n";
    return false;
  }
}

struct DiffArgs {
  std::string a, b, out;
  image::DiffOptions options;
  bool json = false;
};

int run_diff(const DiffArgs& args) {
  image::Image a, b;
  try {
    a = image::read(args.a);
    b = image::read(args.b);
  } catch (const image::ImageError& e) {
    if (args.json) {
      image::DiffResult r;
      r.error = e.what();
      std::cout << image::to_json(r, NAN, args.a, args.b) << "\n";
    }
    std::cerr << "imgview: " << e.what() << "\n";
    return app::kUsage;
  }
  const image::DiffResult result = image::diff(a, b, args.options);
  if (result.verdict == image::Verdict::error) {
    if (args.json) std::cout << image::to_json(result, NAN, args.a, args.b) << "\n";
    std::cerr << "imgview: " << args.a << " vs " << args.b << ": " << result.error << "\n";
    return app::kUsage;
  }
  const double similarity = image::ssim(a, b);
  if (args.json) {
    std::cout << image::to_json(result, similarity, args.a, args.b) << "\n";
  } else {
    std::cout << "Comparing " << args.a << " and " << args.b << "\n"
              << image::diff_report(result, similarity);
  }
  if (!args.out.empty()) {
    if (!write_8bit(args.out, image::heat_map(a, b))) return app::kUsage;
    if (!args.json)
      std::cout << "  heat map " << args.out << " (white = " << image::max_finite_difference(a, b)
                << ")\n";
  }
  return result.ok() ? app::kOk : app::kDataError;
}

int run_info(const std::vector<std::string>& files) {
  int status = app::kOk;
  for (const auto& file : files) {
    try {
      std::cout << image::to_string(image::read_info(file));
    } catch (const image::ImageError& e) {
      std::cerr << "imgview: " << e.what() << "\n";
      status = app::kUsage;
    }
  }
  return status;
}

int run_montage(const std::string& out, const std::vector<std::string>& files, int height) {
  std::vector<image::Image> images;
  try {
    for (const auto& file : files) images.push_back(image::read(file));
  } catch (const image::ImageError& e) {
    std::cerr << "imgview: " << e.what() << "\n";
    return app::kUsage;
  }
  image::MontageOptions options;
  options.height = height;
  const image::MontageResult sheet = image::montage(images, files, options);
  if (!sheet.note.empty()) std::cerr << "imgview: note: " << sheet.note << "\n";
  return write_8bit(out, sheet.image) ? app::kOk : app::kUsage;
}

// Each file's info, then its picture as coloured half-blocks sized to the terminal.
int run_preview(const std::vector<std::string>& files, int columns) {
  int rows = 24;
  winsize ws{};
  if (isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) {
    if (columns <= 0) columns = ws.ws_col;
    rows = ws.ws_row;
  } else {
    if (const char* c = std::getenv("COLUMNS"); c && columns <= 0) columns = std::atoi(c);
    if (const char* l = std::getenv("LINES")) rows = std::atoi(l);
  }
  if (columns <= 0) columns = 80;
  int status = app::kOk;
  for (const auto& file : files) {
    try {
      image::ImageInfo info = image::read_info(file);
      image::Image img = image::read(file);
      std::cout << file << ": " << img.width << "x" << img.height << ", " << img.channels
                << " channel" << (img.channels == 1 ? "" : "s") << ", " << info.data_type << " "
                << info.format_name << "\n";
      image::PreviewOptions o;
      o.columns = columns;
      o.rows = std::max(4, rows - 3);
      std::cout << image::terminal_preview(img, o);
    } catch (const image::ImageError& e) {
      std::cerr << "imgview: " << e.what() << "\n";
      status = app::kUsage;
    }
  }
  return status;
}

// True when the images are shown in a window; false (with the reason on stderr unless there is
// simply no $DISPLAY) when the terminal preview must do.
bool have_display() {
#ifdef RIBKIT_HAVE_X11
  const char* d = std::getenv("DISPLAY");
  return d && *d;
#else
  return false;
#endif
}

// Points stdout and stderr at /dev/null: a window started by render must not hold render's
// output pipes open (`render scene.rib 2>&1 | tee log` ends when render does).
void detach_output() {
  std::cout.flush();
  std::cerr.flush();
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  dup2(null, STDOUT_FILENO);
  dup2(null, STDERR_FILENO);
  ::close(null);
}

int run_window(const std::vector<std::string>& files, int stream_fd, bool detach, bool* no_window) {
  base::StreamSink sink(std::cerr);
  base::Diagnostics diag(sink);
  view::ViewerOptions o;
  o.files = files;
  o.stream_fd = stream_fd;
  if (detach) o.on_shown = detach_output;
#ifdef RIBKIT_HAVE_X11
  if (view::run_viewer(o, diag)) return diag.has_errors() ? app::kDataError : app::kOk;
#else
  (void)diag;
#endif
  *no_window = true;
  return app::kUsage;
}

// imgview --framebuffer SOURCE: the window of a render's framebuffer display.
int run_framebuffer(const std::string& source, bool detach) {
  int fd = STDIN_FILENO;
  if (source != "-") {
    fd = ::open(source.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      std::cerr << "imgview: cannot open " << source << "\n";
      return app::kUsage;
    }
  }
  if (!have_display()) {
    std::cerr << "imgview: --framebuffer needs an X display ($DISPLAY is not set"
#ifndef RIBKIT_HAVE_X11
                 " and this imgview was built without X11"
#endif
                 ")\n";
    return app::kUsage;
  }
  bool no_window = false;
  return run_window({}, fd, detach, &no_window);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "imgview - compare images, show what image files hold, make contact sheets.\n"
      "  imgview diff A B [options]    metrics, verdict and exit status like OpenImageIO's idiff\n"
      "  imgview info FILE...          size, channels, data type, tiles, mip levels, metadata\n"
      "  imgview --montage OUT FILE... a labelled contact sheet of the images side by side\n"
      "  imgview FILE...               with $DISPLAY set: a window (zoom +/-/wheel/1/f, pan\n"
      "                                arrows/drag, channels r g b a z c, exposure e/E, gamma\n"
      "                                ]/[, 0 resets, n/p next/previous, q quits); otherwise\n"
      "                                each file's size and type and a preview in the terminal\n"
      "                                (24-bit colour half-blocks scaled to its width)\n"
      "Exit status: 0 ok (diff: match or warn), 1 the images differ (diff: fail),\n"
      "2 usage or file error (missing file, different size or channel count).",
      "imgview"};
  cli.require_subcommand(0, 1);

  DiffArgs d;
  auto* diff = cli.add_subcommand("diff", "compare two images (any format OpenImageIO reads)");
  diff->add_option("a", d.a, "first image (e.g. the render)")->required();
  diff->add_option("b", d.b, "second image (e.g. the golden image)")->required();
  diff->add_option("--fail", d.options.fail,
                   "a pixel fails when any channel differs by more than this (default 1e-6)");
  diff->add_option("--warn", d.options.warn,
                   "a pixel warns when any channel differs by more than this (default 1e-6)");
  diff->add_option("--fail-percent", d.options.fail_percent,
                   "percentage of pixels allowed over --fail (default 0)")
      ->check(CLI::Range(0.0, 100.0));
  diff->add_option("--warn-percent", d.options.warn_percent,
                   "percentage of pixels allowed over --warn (default 0)")
      ->check(CLI::Range(0.0, 100.0));
  diff->add_option("--hard-fail", d.options.hard_fail,
                   "fail if any single difference exceeds this, whatever --fail-percent allows");
  diff->add_option("--out,-o", d.out,
                   "write a heat map of the per-pixel maximum difference over the channels: "
                   "black (0), red, yellow, white (the largest difference in the images)");
  diff->add_flag("--json", d.json, "print the metrics as one JSON object");

  std::vector<std::string> info_files;
  auto* info = cli.add_subcommand("info", "describe image files without reading their pixels");
  info->add_option("files", info_files, "image files")->required();

  std::string montage_out;
  std::vector<std::string> montage_files;
  int montage_height = 256;
  cli.add_option("--montage", montage_out,
                 "write a contact sheet of FILE... to this file: the images side by side, scaled "
                 "to a common height, the file name under each (when a font is available)");
  cli.add_option("--montage-height", montage_height, "image height in the contact sheet")
      ->check(CLI::Range(8, 8192));
  int columns = 0;
  cli.add_option("--columns", columns, "preview width in characters (default: the terminal's)")
      ->check(CLI::Range(1, 1000));
  bool terminal = false;
  cli.add_flag("--terminal", terminal, "preview in the terminal even when $DISPLAY is set");
  std::string framebuffer;
  cli.add_option("--framebuffer", framebuffer,
                 "show a framebuffer stream (render's Display \"framebuffer\"; - for stdin)");
  bool detach = false;
  cli.add_flag("--detach", detach,
               "with --framebuffer: once the window shows, write nothing more to stdout or "
               "stderr (render passes it, so that its output pipes close when it ends)");
  cli.add_option("files", montage_files, "images to preview, or for --montage");

  return app::run(cli, argc, argv, [&] {
    if (*diff) return run_diff(d);
    if (*info) return run_info(info_files);
    if (!montage_out.empty()) {
      if (montage_files.empty()) {
        std::cerr << "imgview: --montage needs at least one image\n";
        return int{app::kUsage};
      }
      return run_montage(montage_out, montage_files, montage_height);
    }
    if (!framebuffer.empty()) return run_framebuffer(framebuffer, detach);
    if (!montage_files.empty()) {
      if (!terminal && have_display()) {
        bool no_window = false;
        const int status = run_window(montage_files, -1, false, &no_window);
        if (!no_window) return status;
        std::cerr << "imgview: no window; showing the images in the terminal\n";
      }
      return run_preview(montage_files, columns);
    }
    std::cerr << "imgview: nothing to do; use diff, info, --montage or name images to preview\n"
                 "Run with --help for more information.\n";
    return int{app::kUsage};
  });
}
