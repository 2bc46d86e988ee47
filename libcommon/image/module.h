// The image backend as a shared object loaded at run time: render does not link OpenImageIO
// (~260 shared libraries whose loading costs ~0.45 s before main()), it loads ribkit_image.so
// (image/oiio/ and OpenImageIO) with dlopen on a thread of its own as soon as it starts, and
// waits for it only at the first call that needs it (a display write, a map lookup,
// MakeTexture) — by then the load has usually overlapped parsing and rendering.
#pragma once

#include <atomic>
#include <future>
#include <string>
#include <vector>

#include "image/backend.h"

namespace image {

class ModuleBackend final : public Backend {
 public:
  // Starts loading the shared object at `path` (see module_path()) on a background thread.
  explicit ModuleBackend(std::string path);
  // Waits for the load if it is still running (the process must not exit in the middle of
  // dlopen), then, when the module loaded, stops the thread pools of its libraries (log4cplus,
  // OpenEXR, OpenImageIO: ribkit_image_shutdown), so that no pool thread is left running at
  // exit. The module is never unloaded: OpenImageIO's own state lives until exit.
  ~ModuleBackend() override;
  ModuleBackend(const ModuleBackend&) = delete;
  ModuleBackend& operator=(const ModuleBackend&) = delete;

  // Waits for the load; the module's backend. Throws ImageError("image: cannot load <path>:
  // <reason>") when the file is missing, is not a ribkit_image module, or was built from other
  // sources (kBackendAbi). Every member below calls it first.
  const Backend& loaded() const;

  Image read(const std::string& path) const override;
  void write(const std::string& path, const Image& img, const WriteOptions& options) const override;
  DepthMap read_depth(const std::string& path) const override;
  void write_depth(const std::string& path, const DepthMap& map) const override;
  MakeResult make_texture(const std::string& input, const std::string& output,
                          const MakeOptions& options) const override;
  MakeResult make_shadow(const std::string& input, const std::string& output,
                         const MakeOptions& options) const override;
  MakeResult make_shadow_from(const DepthMap& depth, const std::string& output,
                              const MakeOptions& options) const override;
  MakeResult make_latlong_environment(const std::string& input, const std::string& output,
                                      const MakeOptions& options) const override;
  MakeResult make_cube_environment(const std::array<std::string, 6>& faces,
                                   const std::string& output,
                                   const MakeOptions& options) const override;
  std::unique_ptr<MapLookup> open_maps(const MapSystemOptions& options) const override;

 private:
  struct Loaded {
    const Backend* backend = nullptr;
    void (*shutdown)(int) = nullptr;  // the module's ribkit_image_shutdown
    std::string error;                // why backend is nullptr
  };
  static Loaded load(const std::string& path);

  std::string path_;
  std::shared_future<Loaded> loaded_;
  mutable std::atomic<bool> used_{false};  // whether loaded() was called (the shutdown's `used`)
};

// The list of libraries loaded before the module at `module`: "<its directory>/<its name
// without .so>.preload", written by the build (cmake/module_preload.cmake), one absolute path a
// line, each library after those it needs; '#' starts a comment line. Loaded that way, each
// library's relocations look symbols up among its own dependencies, not among the ~260 the
// module brings in: ~210 → ~140 ms of CPU for OpenImageIO's. A missing list, a missing library
// or one that fails to load on its own leaves the rest to the module's dlopen.
std::string preload_list_path(const std::string& module);

// The libraries of the preload list at path `list` to load, in its order: its lines but for
// comments and empty ones, and but for those whose file name is also in a directory of
// `library_path` (LD_LIBRARY_PATH, ':'-separated; null or "" for none), which the dynamic
// loader would search first and might find another copy in. Empty when `list` is unreadable.
std::vector<std::string> preload_libraries(const std::string& list, const char* library_path);

// Where the build puts the module for the running program: "<directory of
// /proc/self/exe>/../lib/ribkit_image.so" ("" when /proc/self/exe cannot be read).
std::string module_path();

}  // namespace image
