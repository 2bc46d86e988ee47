#include "image/module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>
#include <vector>

namespace image {

namespace {

// Loads, in order, the libraries preload_libraries() keeps; one that fails to load is skipped:
// the module's own dlopen loads whatever is left, as it would anyway. The handles are not kept:
// the module holds the libraries from then on, and it is never unloaded.
void preload(const std::string& list) {
  for (const std::string& lib : preload_libraries(list, std::getenv("LD_LIBRARY_PATH")))
    if (!dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL)) dlerror();  // clears the error
}

}  // namespace

std::string preload_list_path(const std::string& module) {
  return std::filesystem::path(module).replace_extension(".preload").string();
}

std::vector<std::string> preload_libraries(const std::string& list, const char* library_path) {
  // The directories the dynamic loader searches first (an empty entry is the current one).
  std::vector<std::filesystem::path> dirs;
  if (library_path && *library_path) {
    std::string dir;
    for (const char* c = library_path;; ++c) {
      if (*c == ':' || *c == ';' || *c == '\0') {
        dirs.emplace_back(dir.empty() ? "." : dir);
        dir.clear();
        if (*c == '\0') break;
      } else {
        dir += *c;
      }
    }
  }
  std::vector<std::string> libs;
  std::ifstream in(list);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    // The loader would find this name in a library path directory first, maybe another copy:
    // left to the module's dlopen.
    const std::filesystem::path name = std::filesystem::path(line).filename();
    bool shadowed = false;
    for (const auto& dir : dirs) {
      std::error_code ec;
      if (std::filesystem::exists(dir / name, ec)) {
        shadowed = true;
        break;
      }
    }
    if (!shadowed) libs.push_back(line);
  }
  return libs;
}

ModuleBackend::ModuleBackend(std::string path)
    : path_(std::move(path)), loaded_(std::async(std::launch::async, load, path_).share()) {}

ModuleBackend::~ModuleBackend() {
  // The future of std::async joins its thread when the last copy goes; waiting here makes that
  // explicit.
  if (!loaded_.valid()) return;
  loaded_.wait();
  // The pools' threads end here, while the program is still in main, not during exit.
  const Loaded& l = loaded_.get();
  if (l.backend && l.shutdown) l.shutdown(used_.load() ? 1 : 0);
}

ModuleBackend::Loaded ModuleBackend::load(const std::string& path) {
  Loaded result;
  if (path.empty()) {
    result.error = "the module's path is unknown (/proc/self/exe unreadable)";
    return result;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    result.error = "no such file (render needs it beside its binary: build/lib/ribkit_image.so)";
    return result;
  }
  preload(preload_list_path(path));
  // RTLD_LOCAL: OpenImageIO's symbols serve this module only. RTLD_NOW: a broken installation
  // shows here, not at the first call. RTLD_LAZY would save little: 174 of the 259 libraries
  // are linked BIND_NOW and ignore it (168 k relocations against 154 k, ~20 of ~230 ms CPU).
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    result.error = why ? why : "dlopen failed";
    return result;
  }
  using Entry = const Backend* (*)(int);
  auto entry = reinterpret_cast<Entry>(dlsym(handle, "ribkit_image_backend"));
  if (!entry) {
    result.error = "not a ribkit_image module (no ribkit_image_backend)";
    return result;
  }
  using Shutdown = void (*)(int);
  auto shutdown = reinterpret_cast<Shutdown>(dlsym(handle, "ribkit_image_shutdown"));
  result.backend = entry(kBackendAbi);
  // A module without the shutdown entry predates kBackendAbi 2 and refuses it above anyway.
  if (!result.backend || !shutdown) {
    result.backend = nullptr;
    result.error = "built from other ribkit sources (another kBackendAbi)";
    return result;
  }
  result.shutdown = shutdown;
  return result;
}

const Backend& ModuleBackend::loaded() const {
  const Loaded& l = loaded_.get();
  used_.store(true);
  if (!l.backend) throw ImageError("image: cannot load " + path_ + ": " + l.error);
  return *l.backend;
}

Image ModuleBackend::read(const std::string& path) const {
  return loaded().read(path);
}

void ModuleBackend::write(const std::string& path, const Image& img,
                          const WriteOptions& options) const {
  loaded().write(path, img, options);
}

DepthMap ModuleBackend::read_depth(const std::string& path) const {
  return loaded().read_depth(path);
}

void ModuleBackend::write_depth(const std::string& path, const DepthMap& map) const {
  loaded().write_depth(path, map);
}

MakeResult ModuleBackend::make_texture(const std::string& input, const std::string& output,
                                       const MakeOptions& options) const {
  return loaded().make_texture(input, output, options);
}

MakeResult ModuleBackend::make_shadow(const std::string& input, const std::string& output,
                                      const MakeOptions& options) const {
  return loaded().make_shadow(input, output, options);
}

MakeResult ModuleBackend::make_shadow_from(const DepthMap& depth, const std::string& output,
                                           const MakeOptions& options) const {
  return loaded().make_shadow_from(depth, output, options);
}

MakeResult ModuleBackend::make_latlong_environment(const std::string& input,
                                                   const std::string& output,
                                                   const MakeOptions& options) const {
  return loaded().make_latlong_environment(input, output, options);
}

MakeResult ModuleBackend::make_cube_environment(const std::array<std::string, 6>& faces,
                                                const std::string& output,
                                                const MakeOptions& options) const {
  return loaded().make_cube_environment(faces, output, options);
}

std::unique_ptr<MapLookup> ModuleBackend::open_maps(const MapSystemOptions& options) const {
  return loaded().open_maps(options);
}

std::string module_path() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return (exe.parent_path().parent_path() / "lib" / "ribkit_image.so").string();
}

}  // namespace image
