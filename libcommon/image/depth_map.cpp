#include "image/depth_map.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "image/files.h"

namespace image {

namespace fs = std::filesystem;
using detail::fail;

Matrix4 identity_matrix() {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

void write_zfile(const std::string& path, const DepthMap& map) {
  const Image& z = map.depth;
  if (z.channels != 1 || !z.valid() || z.empty())
    fail(path, "cannot write zfile", "a depth map needs exactly one channel and some pixels");
  if (z.width > 65535 || z.height > 65535)
    fail(path, "cannot write zfile", "a zfile holds at most 65535 x 65535 pixels");
  static_assert(sizeof(float) == 4, "zfiles hold IEEE single floats");
  const std::string temp = detail::temp_name(path);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    const uint32_t magic = detail::kZfileMagic;
    const uint16_t w = static_cast<uint16_t>(z.width), h = static_cast<uint16_t>(z.height);
    // The machines this runs on are little-endian, as the format is.
    out.write(reinterpret_cast<const char*>(&magic), 4);
    out.write(reinterpret_cast<const char*>(&w), 2);
    out.write(reinterpret_cast<const char*>(&h), 2);
    out.write(reinterpret_cast<const char*>(map.world_to_camera.data()), 64);
    out.write(reinterpret_cast<const char*>(map.world_to_screen.data()), 64);
    out.write(reinterpret_cast<const char*>(z.pixels.data()),
              static_cast<std::streamsize>(z.pixels.size() * sizeof(float)));
    out.flush();
    if (!out) {
      detail::remove_quietly(temp);
      fail(path, "cannot write zfile", "write failed");
    }
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    detail::remove_quietly(temp);
    fail(path, "cannot rename into place", ec.message());
  }
}

}  // namespace image
