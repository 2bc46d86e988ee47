// File helpers shared by the image/ sources, with and without OpenImageIO (internal to image/).
#pragma once

#include <cstdint>
#include <string>

namespace image::detail {

// The first word of a raw zfile (depth_map.h).
constexpr uint32_t kZfileMagic = 0x2f0867ab;

// Throws ImageError("image: <path>: <what>: <detail>").
[[noreturn]] void fail(const std::string& path, const std::string& what, const std::string& detail);

// "dir/out.png" -> "dir/out.tmp<pid>-<n>.png": same directory (rename stays atomic), same
// extension (OpenImageIO picks the same format from it).
std::string temp_name(const std::string& path);

void remove_quietly(const std::string& path);

}  // namespace image::detail
