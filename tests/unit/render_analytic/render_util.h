// Renders RIB text through the whole pipeline (reyes::render_stream) into a fresh directory and
// reads the displays back with image::read, for tests that compare pixels with values computed
// independently of the renderer.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "image/image.h"
#include "reyes/render_stream.h"

namespace render_test {

struct Rendered {
  std::filesystem::path dir;  // where the RIB and its displays live
  // Removes `dir` when the last copy goes (unless RIBKIT_KEEP_TEST_OUTPUT is set).
  std::shared_ptr<void> cleanup;
  std::vector<reyes::FrameStats> frames;
  std::vector<base::Diagnostic> messages;
  size_t errors = 0;

  std::string path(const std::string& name) const { return (dir / name).string(); }
  image::Image read(const std::string& name) const { return image::read(path(name)); }
  std::string text() const {
    std::string all;
    for (const auto& m : messages) {
      all += base::format(m);
      all += '\n';
    }
    return all;
  }
};

// A new empty directory under the system temporary directory, unique per call and process.
inline std::filesystem::path fresh_dir(const std::string& stem) {
  static std::atomic<int> counter{0};
  std::ostringstream name;
  name << "ribkit_" << stem << "_" << ::getpid() << "_" << counter++;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name.str();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `rib` to <dir>/scene.rib and renders it with `threads` threads. Display names in the
// RIB are relative and resolved against the directory: the text may say `Display "a.exr" ...`
// only after `%DIR%/` (replaced by the directory) — relative names would land in the cwd.
inline Rendered render_rib(const std::string& stem, std::string rib, int threads = 2) {
  Rendered r;
  r.dir = fresh_dir(stem);
  if (!std::getenv("RIBKIT_KEEP_TEST_OUTPUT")) {
    const std::filesystem::path dir = r.dir;
    r.cleanup = std::shared_ptr<void>(nullptr, [dir](void*) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    });
  }
  for (size_t at = rib.find("%DIR%"); at != std::string::npos; at = rib.find("%DIR%", at))
    rib.replace(at, 5, r.dir.string());
  const std::string scene = (r.dir / "scene.rib").string();
  {
    std::ofstream out(scene);
    out << rib;
  }
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  reyes::RenderOverrides o;
  o.threads = threads;
  r.frames = reyes::render_stream({scene}, o, image::direct_backend(), diag);
  r.messages = sink.messages;
  r.errors = diag.error_count();
  return r;
}

// The exact-test preamble of shading.md §7 (R0) at W × H: box 1 1 filter, n × n samples at the
// sub-cell centres (no jitter), float output, orthographic, ScreenWindow -1 1 -1 1 for a square
// frame. `display` is the display line(s).
inline std::string preamble(int w, int h, int n, const std::string& display) {
  std::ostringstream s;
  s << "Format " << w << " " << h << " 1\n";
  s << "PixelSamples " << n << " " << n << "\n";
  s << "PixelFilter \"box\" 1 1\n";
  s << "Hider \"hidden\" \"jitter\" [0]\n";
  s << "Quantize \"rgba\" 0 0 0 0\n";
  s << display << "\n";
  return s.str();
}

inline bool all_finite(const image::Image& img) {
  for (float v : img.pixels)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace render_test
