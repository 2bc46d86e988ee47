#include "image/map_lookup.h"

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <utility>

#include "image/backend.h"

namespace image {

namespace fs = std::filesystem;

void shadow_project(const Matrix4& nl, const Matrix4& np, const float* p, float* depth, float* s,
                    float* t) {
  auto row = [&](const Matrix4& m, int col) {
    return p[0] * m[0 * 4 + col] + p[1] * m[1 * 4 + col] + p[2] * m[2 * 4 + col] + m[3 * 4 + col];
  };
  float cw = row(nl, 3);
  *depth = cw != 0 ? row(nl, 2) / cw : row(nl, 2);
  float w = row(np, 3);
  if (w == 0) w = 1e-30f;
  float x = row(np, 0) / w, y = row(np, 1) / w;
  *s = (x + 1) * 0.5f;
  *t = (1 - y) * 0.5f;
}

std::string resolve_map_name(const std::string& search_path, const std::string& name) {
  std::error_code ec;
  if (name.empty()) return {};
  fs::path p(name);
  if (p.is_absolute()) return fs::is_regular_file(p, ec) ? name : std::string();
  const std::string& path = search_path;
  if (path.empty()) return fs::is_regular_file(p, ec) ? name : std::string();
  size_t start = 0;
  while (start <= path.size()) {
    size_t colon = path.find(':', start);
    if (colon == std::string::npos) colon = path.size();
    std::string dir = path.substr(start, colon - start);
    start = colon + 1;
    if (dir.empty()) continue;
    fs::path candidate = dir == "." ? p : fs::path(dir) / p;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  return {};
}

MapSystem::MapSystem(const Backend& backend, MapSystemOptions options)
    : backend_(&backend), options_(std::move(options)) {}

MapSystem::~MapSystem() = default;

MapLookup* MapSystem::lookup() const {
  // Opened once, by whichever shading thread gets here first; the others wait for it.
  std::call_once(opened_, [this] {
    try {
      lookup_ = backend_->open_maps(options_);
    } catch (const std::exception&) {
      lookup_.reset();  // no backend: every map reads as missing (map_lookup.h)
    }
  });
  return lookup_.get();
}

void MapSystem::set_search_path(const std::string& path) {
  options_.search_path = path;
  if (lookup_) lookup_->set_search_path(path);
}

std::string MapSystem::resolve(const std::string& name) const {
  return resolve_map_name(options_.search_path, name);
}

bool MapSystem::texture(const std::string& name, int first_channel, int nchannels,
                        const LookupOptions& opt, int count, const float* s, const float* t,
                        float* out) {
  if (MapLookup* l = lookup())
    return l->texture(name, first_channel, nchannels, opt, count, s, t, out);
  std::fill(out, out + static_cast<size_t>(count) * nchannels, opt.fill);
  return false;
}

bool MapSystem::environment(const std::string& name, int first_channel, int nchannels,
                            const LookupOptions& opt, int count, const float* dir, float* out) {
  if (MapLookup* l = lookup())
    return l->environment(name, first_channel, nchannels, opt, count, dir, out);
  std::fill(out, out + static_cast<size_t>(count) * nchannels, opt.fill);
  return false;
}

bool MapSystem::shadow(const std::string& name, const LookupOptions& opt, int count, const float* p,
                       float* out) {
  if (MapLookup* l = lookup()) return l->shadow(name, opt, count, p, out);
  std::fill(out, out + count, 0.0f);
  return false;
}

std::optional<MapInfo> MapSystem::info(const std::string& name) {
  if (MapLookup* l = lookup()) return l->info(name);
  return std::nullopt;
}

}  // namespace image
