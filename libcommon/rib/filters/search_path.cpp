#include "rib/filters/search_path.h"

#include <filesystem>
#include <system_error>
#include <utility>

namespace rib::filters {

namespace fs = std::filesystem;

std::vector<std::string> split_search_path(std::string_view path) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= path.size()) {
    size_t colon = path.find(':', start);
    if (colon == std::string_view::npos) colon = path.size();
    if (colon > start) out.emplace_back(path.substr(start, colon - start));
    start = colon + 1;
  }
  return out;
}

std::string expand_search_path(std::string_view value, std::string_view previous,
                               std::string_view default_path) {
  std::string updated;
  for (const std::string& entry : split_search_path(value)) {
    std::string_view piece = entry == "&" ? previous : (entry == "@" ? default_path : entry);
    if (piece.empty()) continue;
    if (!updated.empty()) updated += ':';
    updated += piece;
  }
  return updated;
}

std::string find_in_dirs(std::string_view name, const std::vector<std::string>& dirs,
                         const std::vector<std::string>& extensions) {
  if (name.empty()) return {};
  auto is_file = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  const fs::path base(name);
  std::vector<fs::path> candidates{base};
  if (!base.has_extension())
    for (const std::string& ext : extensions) candidates.emplace_back(std::string(name) + ext);
  if (base.is_absolute()) {
    for (const fs::path& c : candidates)
      if (is_file(c)) return c.string();
    return {};
  }
  for (const std::string& dir : dirs) {
    for (const fs::path& c : candidates) {
      const fs::path p = dir == "." ? c : fs::path(dir) / c;
      if (is_file(p)) return p.string();
    }
  }
  return {};
}

std::string find_on_search_path(const std::string& name, std::string_view path,
                                const std::string& first_dir) {
  std::vector<std::string> dirs{first_dir.empty() ? std::string(".") : first_dir};
  for (std::string& entry : split_search_path(path)) dirs.push_back(std::move(entry));
  return find_in_dirs(name, dirs);
}

}  // namespace rib::filters
