#include "rib/filters/dependencies.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "rib/filters/search_path.h"

namespace rib::filters {

namespace fs = std::filesystem;

std::string_view dependency_kind_name(DependencyKind k) {
  switch (k) {
    case DependencyKind::archive:
      return "archive";
    case DependencyKind::shader:
      return "shader";
    case DependencyKind::texture:
      return "texture";
    case DependencyKind::procedural:
      return "procedural";
  }
  return "?";
}

namespace {

bool is_shader_request(RequestId id) {
  switch (id) {
    case RequestId::Surface:
    case RequestId::Displacement:
    case RequestId::LightSource:
    case RequestId::AreaLightSource:
    case RequestId::Atmosphere:
    case RequestId::Interior:
    case RequestId::Exterior:
    case RequestId::Imager:
    case RequestId::Deformation:
      return true;
    default:
      return false;
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A string parameter of a shader names a map when its name says so (texturename,
// shadowname, envmap, the shadowpoint faces sfpx ... sfnz) or its value has a map's extension.
bool names_map(std::string_view param, std::string_view value) {
  if (value.empty()) return false;
  std::string p = lower(param);
  for (std::string_view word : {"tex", "map", "shadow", "env", "refl", "bump"})
    if (p.find(word) != std::string::npos) return true;
  if (p.size() == 4 && p[0] == 's' && p[1] == 'f' && (p[2] == 'p' || p[2] == 'n') &&
      (p[3] == 'x' || p[3] == 'y' || p[3] == 'z'))
    return true;
  std::string ext = lower(fs::path(std::string(value)).extension().string());
  for (std::string_view e :
       {".tex", ".tx", ".tdl", ".txr", ".tif", ".tiff", ".exr", ".png", ".jpg", ".jpeg", ".shd",
        ".sm", ".env", ".zfile", ".z", ".bkm", ".ptc", ".hdr", ".mip"})
    if (ext == e) return true;
  return false;
}

// "a, b,c" -> {"a", "b", "c"}.
std::vector<std::string> split_list(std::string_view text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    if (comma == std::string_view::npos) comma = text.size();
    std::string_view item = text.substr(start, comma - start);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.front())))
      item.remove_prefix(1);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back())))
      item.remove_suffix(1);
    if (!item.empty()) out.emplace_back(item);
    start = comma + 1;
  }
  return out;
}

// "Shaders a, b" -> "a, b" when the hint's keyword is `keyword`, else nullopt-like empty flag.
bool hint_body(std::string_view hint, std::string_view keyword, std::string_view* body) {
  if (hint.substr(0, keyword.size()) != keyword) return false;
  std::string_view rest = hint.substr(keyword.size());
  if (!rest.empty() && rest.front() != ' ' && rest.front() != '\t') return false;
  *body = rest;
  return true;
}

std::string escape_make(std::string_view name) {
  std::string out;
  for (char c : name) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

DependencyCollector::DependencyCollector(Handler& next, base::Diagnostics& diagnostics,
                                         DependencyOptions options)
    : ForwardingHandler(next),
      diag_(diagnostics),
      options_(std::move(options)),
      shader_path_(options_.default_path),
      texture_path_(options_.default_path),
      procedural_path_(options_.default_path),
      archive_path_(options_.default_path),
      builtin_(options_.builtin_shaders.begin(), options_.builtin_shaders.end()) {}

void DependencyCollector::add(DependencyKind kind, const std::string& name, const std::string& path,
                              const base::SourceLoc& loc) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
  std::string key = ec ? path : canonical.string();
  if (!seen_paths_.insert(key).second) return;
  found_.push_back(Dependency{kind, name, path, loc});
}

void DependencyCollector::add_archive(const std::string& name, const std::string& path,
                                      const base::SourceLoc& at) {
  // A missing archive is reported by the expander itself.
  if (!path.empty()) add(DependencyKind::archive, name, path, at);
}

void DependencyCollector::shader(const std::string& name, const base::SourceLoc& loc) {
  if (name.empty() || name == "null") return;
  bool builtin = builtin_.count(name) > 0;
  if (!builtin) used_shaders_.emplace_back(name, loc);
  std::string file = fs::path(name).has_extension() ? name : name + ".sl";
  std::string path = find_on_search_path(file, shader_path_);
  if (!path.empty()) {
    add(DependencyKind::shader, name, path, loc);
  } else if (!builtin && missing_.insert("shader:" + name).second) {
    diag_.warning(base::ErrorCode::noshader, loc,
                  "shader \"" + name + "\" not found on the shader search path (" + shader_path_ +
                      "); not listed");
  }
}

void DependencyCollector::texture(const std::string& name, const base::SourceLoc& loc) {
  used_textures_.emplace_back(name, loc);
  if (produced_.count(name) > 0) return;  // made earlier in this stream
  std::string path = find_on_search_path(name, texture_path_);
  if (!path.empty()) {
    add(DependencyKind::texture, name, path, loc);
  } else if (missing_.insert("texture:" + name).second) {
    diag_.warning(base::ErrorCode::nofile, loc,
                  "map \"" + name + "\" not found on the texture search path (" + texture_path_ +
                      ") and not made in this stream; not listed");
  }
}

void DependencyCollector::procedural(const Call& call) {
  if (call.args.size() < 2 || call.args[1].strings.empty()) return;
  const std::string& kind = call.args[0].s;
  const std::string& first = call.args[1].strings[0];
  if (kind == "DelayedReadArchive") {
    std::string path = find_on_search_path(first, archive_path_);
    if (!path.empty()) add(DependencyKind::archive, first, path, call.loc);
    return;
  }
  if (kind != "RunProgram" && kind != "DynamicLoad") return;
  // The program is the first word of the string; DSOs may be named without their suffix.
  std::string program = first.substr(0, first.find_first_of(" \t"));
  std::string path = find_on_search_path(program, procedural_path_);
  if (path.empty() && kind == "DynamicLoad")
    path = find_on_search_path(program + ".so", procedural_path_);
  if (!path.empty()) {
    add(DependencyKind::procedural, program, path, call.loc);
  } else if (missing_.insert("procedural:" + program).second) {
    diag_.warning(base::ErrorCode::nofile, call.loc,
                  "Procedural \"" + kind + "\": \"" + program +
                      "\" not found on the procedural search path (" + procedural_path_ +
                      "); not listed");
  }
}

void DependencyCollector::update_search_paths(const Call& call) {
  if (call.args.empty() || call.args[0].s != "searchpath") return;
  auto update = [&](std::string_view name, std::string& path) {
    const Param* p = call.find(name);
    if (p && !p->strings.empty())
      path = expand_search_path(p->strings[0], path, options_.default_path);
  };
  update("shader", shader_path_);
  update("texture", texture_path_);
  update("procedural", procedural_path_);
  update("archive", archive_path_);
}

void DependencyCollector::request(const Call& call) {
  if (call.id == RequestId::Option) update_search_paths(call);
  if (is_shader_request(call.id) && !call.args.empty()) {
    shader(call.args[0].s, call.loc);
    for (const Param& p : call.params)
      for (const std::string& value : p.strings)
        if (names_map(p.decl.name, value)) texture(value, call.loc);
  }
  switch (call.id) {
    case RequestId::MakeTexture:
    case RequestId::MakeBump:
    case RequestId::MakeLatLongEnvironment:
    case RequestId::MakeShadow:
      if (call.args.size() >= 2) {
        texture(call.args[0].s, call.loc);
        produced_.insert(call.args[1].s);
      }
      break;
    case RequestId::MakeCubeFaceEnvironment:
      if (call.args.size() >= 7) {
        for (int face = 0; face < 6; ++face) texture(call.args[face].s, call.loc);
        produced_.insert(call.args[6].s);
      }
      break;
    case RequestId::MakeBrickMap:
    case RequestId::MakeOcclusion:
      if (call.args.size() >= 2) {
        for (const std::string& in : call.args[0].strings) texture(in, call.loc);
        produced_.insert(call.args[1].s);
      }
      break;
    case RequestId::Display:
      // What a frame writes (a "shadowmap" display, a picture used as a texture later) is made
      // in this stream too.
      if (!call.args.empty()) {
        std::string_view name = call.args[0].s;
        if (!name.empty() && name.front() == '+') name.remove_prefix(1);
        produced_.emplace(name);
      }
      break;
    case RequestId::Procedural:
      procedural(call);
      break;
    default:
      break;
  }
  ForwardingHandler::request(call);
}

void DependencyCollector::hint(std::string_view text, const base::SourceLoc& loc) {
  std::string_view body;
  if (hint_body(text, "Shaders", &body)) {
    for (std::string& s : split_list(body)) hinted_shaders_.names.insert(std::move(s));
    if (!hinted_shaders_.present) hinted_shaders_.loc = loc;
    hinted_shaders_.present = true;
  } else if (hint_body(text, "Textures", &body)) {
    for (std::string& s : split_list(body)) hinted_textures_.names.insert(std::move(s));
    if (!hinted_textures_.present) hinted_textures_.loc = loc;
    hinted_textures_.present = true;
  }
  ForwardingHandler::hint(text, loc);
}

void DependencyCollector::finish() {
  auto compare = [&](const Hinted& hinted,
                     const std::vector<std::pair<std::string, base::SourceLoc>>& used,
                     std::string_view hint, std::string_view what) {
    if (!hinted.present) return;
    std::set<std::string, std::less<>> used_names;
    for (const auto& [name, loc] : used) {
      if (!used_names.insert(name).second) continue;
      if (hinted.names.count(name) == 0) {
        std::string msg = "##";
        msg += hint;
        msg += " hint (at ";
        msg += hinted.loc.to_string();
        msg += ") does not list ";
        msg += what;
        msg += " \"" + name + "\", which the stream uses here";
        diag_.warning(base::ErrorCode::consistency, loc, std::move(msg));
      }
    }
    for (const std::string& name : hinted.names) {
      if (used_names.count(name) > 0) continue;
      std::string msg = "##";
      msg += hint;
      msg += " hint lists ";
      msg += what;
      msg += " \"" + name + "\", which the stream never uses";
      diag_.warning(base::ErrorCode::consistency, hinted.loc, std::move(msg));
    }
  };
  compare(hinted_shaders_, used_shaders_, "Shaders", "shader");
  compare(hinted_textures_, used_textures_, "Textures", "texture");
}

std::string make_rule(std::string_view target, const std::vector<std::string>& prerequisites) {
  std::string out = escape_make(target);
  out += ':';
  for (const std::string& p : prerequisites) {
    out += " \\\n  ";
    out += escape_make(p);
  }
  out += '\n';
  for (const std::string& p : prerequisites) {
    out += '\n';
    out += escape_make(p);
    out += ":\n";
  }
  return out;
}

}  // namespace rib::filters
