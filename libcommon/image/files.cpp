#include "image/files.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

#include "image/image.h"

namespace image::detail {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what,
                       const std::string& detail) {
  throw ImageError("image: " + path + ": " + what + ": " + detail);
}

// Same directory so that rename() stays on one file system and is atomic, same extension so that
// OIIO would pick the same format from it. The counter keeps concurrent writes of one process
// apart, the pid those of several processes.
std::string temp_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  fs::path p(path);
  std::string name = p.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                     std::to_string(counter.fetch_add(1)) + p.extension().string();
  return (p.parent_path() / name).string();
}

void remove_quietly(const std::string& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

}  // namespace image::detail
