// render: the ribkit renderer. Renders RIB scenes (reyes::render_stream) and offers the shader
// modes --check-shader, --dump-ir and the --testshade harness.
#include <sys/ioctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "app/cli.h"
#include "base/diagnostics.h"
#include "base/worker_threads.h"
#include "image/module.h"
#include "reyes/progress.h"
#include "reyes/render_stream.h"
#include "shading/front/compiler.h"
#include "shading/ir/text.h"
#include "shading/vm/harness.h"

namespace {

// "640x480" -> (640, 480).
bool parse_size(const std::string& text, int& w, int& h) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) return false;
  try {
    size_t used = 0;
    w = std::stoi(text.substr(0, x), &used);
    if (used != x) return false;
    h = std::stoi(text.substr(x + 1), &used);
    if (used != text.size() - x - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return w >= 1 && h >= 1 && w <= 65536 && h <= 65536;
}

// --stats takes the file to write: "--stats scene.rib" would replace the scene with JSON.
bool looks_like_input(const std::string& path) {
  for (const char* ext : {".rib", ".rib.gz", ".ribz", ".sl"}) {
    const std::string e = ext;
    if (path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0)
      return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "render - the ribkit Reyes renderer.\n"
      "  render [options] [scene.rib ...]      render every frame (no file or \"-\": stdin)\n"
      "  render --check-shader [-I DIR]... FILE.sl...   compile and report (exit 0 when every\n"
      "                                                 file compiles, 1 otherwise)\n"
      "  render --dump-ir [-I DIR]... FILE.sl           print the compiled text IR\n"
      "  render --testshade FILE.sl [-I DIR]... [--grid WxH] [--rib 'RIB text']\n"
      "         [--out NAME=FILE]...                    run one shader over a W x H grid:\n"
      "    vertex (i,j): u = i/(W-1), v = j/(H-1), du = 1/(W-1), dv = 1/(H-1) (0 and 1 for a\n"
      "    single column/row), P = (u,v,1), dPdu = (1,0,0), dPdv = (0,1,0), N = Ng = (0,0,-1),\n"
      "    E = 0, I = P, s = u, t = v, Cs = Os = 1; current = camera = world space.\n"
      "    --rib holds set-up requests: LightSource name handle params (adds a light),\n"
      "    Surface/Displacement/Atmosphere/Imager/LightSource \"<tested shader>\" params\n"
      "    (its parameters), Color, Opacity, Attribute, Option (\"shading\" \"string\n"
      "    specularmodel\" [\"prman\"|\"ri\"|\"pixie\"]), Declare, ShadingRate, Sides, Matte,\n"
      "    Orientation, Clipping, Format, CoordinateSystem, transforms, Attribute/\n"
      "    TransformBegin/End. printf output goes to stdout, in point order; errors to\n"
      "    stderr; exit 1 on compile or run errors. --out writes a variable (Ci, Oi, P, N, a\n"
      "    global or a parameter; for a light also L, Cl) as a W x H image.\n"
      "Shaders are found along Option \"searchpath\" \"shader\" (for a scene) or the -I\n"
      "directories, then the built-in standard shaders. Exit status: 0 ok, 1 errors in the\n"
      "scene or shaders (what could be rendered is written), 2 usage.",
      "render"};
  bool check = false, dump = false, progress = false;
  std::string testshade, grid = "1x1", rib, resolution, stats_file, output;
  std::vector<std::string> includes, outs, files;
  std::vector<float> crop;
  int threads = 0, samples = 0;
  cli.add_flag("--check-shader", check, "compile each FILE.sl and report errors");
  cli.add_flag("--dump-ir", dump, "print the text IR of FILE.sl");
  cli.add_option("--testshade", testshade, "run FILE.sl in the shader harness");
  cli.add_option("-I", includes,
                 "include and shader directory (repeatable); for a scene the \"@\" of the "
                 "shader search path")
      ->allow_extra_args(false);
  cli.add_option("--grid", grid, "harness grid size WxH (default 1x1)");
  cli.add_option("--rib", rib, "harness set-up as RIB text");
  cli.add_option("--out", outs, "harness output NAME=FILE (repeatable)")->allow_extra_args(false);
  cli.add_option("--threads", threads,
                 "worker threads for dicing, shading and hiding (default: every core)")
      ->check(CLI::Range(1, 256));
  cli.add_option("--crop", crop, "x0 x1 y0 y1: override CropWindow (NDC, for tiling)")
      ->expected(4)
      ->allow_extra_args(false);
  cli.add_option("--resolution", resolution, "WxH: override Format");
  cli.add_option("--samples", samples, "N: override PixelSamples with N N")
      ->check(CLI::Range(1, 64));
  cli.add_option("--stats", stats_file, "write statistics (times, counts, peak memory) as JSON");
  cli.add_option("-o", output, "write the (single) display to this file instead");
  cli.add_flag("--progress", progress,
               "show a progress bar (buckets done, elapsed, estimate) on stderr when it is a "
               "terminal");
  cli.add_option("files", files, "shader sources, or RIB scenes");

  return app::run(cli, argc, argv, [&]() -> int {
    base::StreamSink sink(std::cerr);
    base::Diagnostics diag(sink);
    shading::front::CompileOptions copt;
    copt.include_dirs = includes;
    if ((check ? 1 : 0) + (dump ? 1 : 0) + (testshade.empty() ? 0 : 1) > 1) {
      std::cerr << "render: --check-shader, --dump-ir and --testshade exclude each other\n";
      return app::kUsage;
    }
    if (check || dump) {
      if (files.empty() || (dump && files.size() != 1)) {
        std::cerr << "render: "
                  << (check ? "--check-shader needs FILE.sl..." : "--dump-ir needs one FILE.sl")
                  << "\n";
        return app::kUsage;
      }
      bool all = true;
      for (const std::string& f : files) {
        auto program = shading::front::compile_file(f, copt, diag);
        if (!program) all = false;
        if (program && dump) std::cout << shading::ir::to_text(*program);
      }
      return all && !diag.has_errors() ? app::kOk : app::kDataError;
    }
    // The render's helper threads start before the load below: while dlopen runs, creating a
    // thread waits for it (base/worker_threads.h).
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    base::WorkerThreads workers((threads > 0 ? threads : cores) - 1);
    // OpenImageIO and its ~260 libraries load on a thread of their own from here on, while the
    // scene is parsed and rendered; the first image write, map lookup or MakeTexture waits for
    // them (image/module.h). --help and the shader-only modes above never load them.
    const image::ModuleBackend images(image::module_path());
    if (!testshade.empty()) {
      shading::vm::HarnessSetup setup;
      if (!parse_size(grid, setup.width, setup.height) || setup.width > 4096 ||
          setup.height > 4096) {
        std::cerr << "render: --grid " << grid << ": expected WxH, e.g. 4x4\n";
        return app::kUsage;
      }
      setup.rib = rib;
      setup.images = &images;
      for (const std::string& o : outs) {
        const size_t eq = o.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == o.size()) {
          std::cerr << "render: --out " << o << ": expected NAME=FILE\n";
          return app::kUsage;
        }
        setup.outputs.emplace_back(o.substr(0, eq), o.substr(eq + 1));
      }
      auto program = shading::front::compile_file(testshade, copt, diag);
      if (!program) return app::kDataError;
      shading::front::ShaderLibrary library(copt);
      std::vector<std::string> path = includes;
      path.push_back(std::filesystem::path(testshade).parent_path().string());
      library.set_search_path(path);
      auto loader = [&](const std::string& name, base::Diagnostics& d) {
        return library.find(name, d);
      };
      std::string printed;
      const bool ok = shading::vm::run_harness(program, setup, loader, diag, printed);
      std::cout << printed << std::flush;
      return ok ? app::kOk : app::kDataError;
    }

    if (!stats_file.empty() && looks_like_input(stats_file)) {
      std::cerr << "render: --stats " << stats_file
                << ": that looks like an input; --stats names the JSON file to write\n";
      return app::kUsage;
    }
    reyes::RenderOverrides o;
    o.threads = threads;
    o.workers = &workers;
    if (!crop.empty()) o.crop = std::array<float, 4>{crop[0], crop[1], crop[2], crop[3]};
    if (!resolution.empty()) {
      int w = 0, h = 0;
      if (!parse_size(resolution, w, h)) {
        std::cerr << "render: --resolution " << resolution << ": expected WxH\n";
        return app::kUsage;
      }
      o.resolution = std::pair(w, h);
    }
    if (samples > 0) o.samples = samples;
    o.output = output;
    if (!includes.empty()) {
      o.defaults.shader.clear();
      for (const std::string& d : includes)
        o.defaults.shader += (o.defaults.shader.empty() ? "" : ":") + d;
    }
    o.print = [](std::string_view text) { std::cout << text << std::flush; };
    // Only a terminal gets the bar: a redirected stderr keeps just the messages.
    if (progress && isatty(STDERR_FILENO)) {
      o.progress = [](const reyes::ProgressState& s) {
        winsize ws{};
        const int width = ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0
                              ? static_cast<int>(ws.ws_col) - 1
                              : 79;
        std::cerr << "\r" << reyes::progress_line(s, width) << "\x1b[K" << (s.final ? "\n" : "")
                  << std::flush;
      };
    }
    if (files.empty()) files.push_back("-");
    const auto start = std::chrono::steady_clock::now();
    auto frames = reyes::render_stream(files, o, images, diag);
    if (!stats_file.empty()) {
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::ofstream out(stats_file);
      out << reyes::stats_json(frames, seconds, static_cast<size_t>(usage.ru_maxrss) * 1024);
      if (!out.flush()) {
        std::cerr << "render: --stats " << stats_file << ": cannot write\n";
        return app::kDataError;
      }
    }
    return diag.has_errors() ? app::kDataError : app::kOk;
  });
}
