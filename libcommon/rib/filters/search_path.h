// RenderMan search paths (`Option "searchpath" "archive" "shader" "texture" "procedural"`):
// colon-separated directories where `&` stands for the previous value and `@` for the tool's
// default.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rib::filters {

// "a:b::c" -> {"a", "b", "c"} (empty entries dropped).
std::vector<std::string> split_search_path(std::string_view path);

// The new value of a search path set to `value`, with `&` replaced by `previous` and `@` by
// `default_path`.
std::string expand_search_path(std::string_view value, std::string_view previous,
                               std::string_view default_path);

// The regular file `name` stands for, looked for in `dirs` in order ("." is the working
// directory): an absolute name as it is, a relative one in each directory. When `name` has no
// extension, each of `extensions` (".sl", ".slx", ...) is tried after the bare name in each
// directory. "" when none exists. The one lookup behind every search below.
std::string find_in_dirs(std::string_view name, const std::vector<std::string>& dirs,
                         const std::vector<std::string>& extensions = {});

// The file `name` stands for, the way ReadArchive and ##Include find theirs: first in
// `first_dir` (the including file's directory; "" for the working directory), then in each
// directory of `path` (find_in_dirs).
std::string find_on_search_path(const std::string& name, std::string_view path,
                                const std::string& first_dir = {});

}  // namespace rib::filters
