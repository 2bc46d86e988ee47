// The map cache of map_lookup.h through OpenImageIO's TextureSystem, and shadow() lookups.
#include "image/oiio/maps.h"

#include <Imath/ImathVec.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>

namespace image {

namespace fs = std::filesystem;

namespace {

// Deterministic jitter: a hash of the sample's inputs, so shadows do not depend on which
// thread or bucket shades a point.
uint32_t hash(uint32_t a, uint32_t b) {
  uint32_t h = a * 0x9E3779B1u ^ (b + 0x7F4A7C15u + (a << 6) + (a >> 2));
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

float unit(uint32_t h) {
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

void configure(OIIO::TextureOpt& o, const LookupOptions& opt, int first_channel) {
  o.firstchannel = first_channel;
  o.fill = opt.fill;
  o.sblur = opt.blur + opt.sblur;
  o.tblur = opt.blur + opt.tblur;
  o.swidth = opt.width * opt.swidth;
  o.twidth = opt.width * opt.twidth;
  if (opt.width == 0 || opt.filter == "none" || opt.filter == "closest") {
    // Point sampling: exactly the texel under (s, t) of the finest level.
    o.interpmode = OIIO::TextureOpt::InterpClosest;
    o.mipmode = OIIO::TextureOpt::MipModeNoMIP;
  } else if (opt.filter == "gaussian") {
    o.mipmode = OIIO::TextureOpt::MipModeAniso;
    o.interpmode = OIIO::TextureOpt::InterpSmartBicubic;
  } else {
    o.mipmode = OIIO::TextureOpt::MipModeTrilinear;
    o.interpmode = OIIO::TextureOpt::InterpBilinear;
  }
}

struct ShadowMap {
  int width = 0, height = 0;
  std::vector<float> depth;
  Matrix4 world_to_camera, world_to_screen;
};

}  // namespace

// One frame's cache: OpenImageIO's shared TextureSystem and the shadow maps read so far.
class OiioMaps final : public MapLookup {
 public:
  explicit OiioMaps(MapSystemOptions options);
  ~OiioMaps() override;
  OiioMaps(const OiioMaps&) = delete;
  OiioMaps& operator=(const OiioMaps&) = delete;
  void set_search_path(const std::string& path) override;
  bool texture(const std::string& name, int first_channel, int nchannels, const LookupOptions& opt,
               int count, const float* s, const float* t, float* out) override;
  bool environment(const std::string& name, int first_channel, int nchannels,
                   const LookupOptions& opt, int count, const float* dir, float* out) override;
  bool shadow(const std::string& name, const LookupOptions& opt, int count, const float* p,
              float* out) override;
  std::optional<MapInfo> info(const std::string& name) override;

 private:
  std::string resolve(const std::string& name) const {
    return resolve_map_name(options.search_path, name);
  }

  OIIO::TextureSystem* ts = nullptr;
  MapSystemOptions options;
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const ShadowMap>> shadows;  // by resolved path
  std::map<std::string, bool> unreadable;

  std::shared_ptr<const ShadowMap> shadow_map(const std::string& path) {
    std::lock_guard lock(mutex);
    auto it = shadows.find(path);
    if (it != shadows.end()) return it->second;
    if (unreadable.count(path)) return nullptr;
    try {
      DepthMap d = read_depth(path);
      auto m = std::make_shared<ShadowMap>();
      m->width = d.depth.width;
      m->height = d.depth.height;
      m->depth = std::move(d.depth.pixels);
      m->world_to_camera = d.world_to_camera;
      m->world_to_screen = d.world_to_screen;
      shadows[path] = m;
      return m;
    } catch (const std::exception&) {
      unreadable[path] = true;
      return nullptr;
    }
  }
};

OiioMaps::OiioMaps(MapSystemOptions o) : options(std::move(o)) {
  // The process's shared TextureSystem: OpenImageIO 2.4 frees a private one through the wrong
  // type (AddressSanitizer: new-delete-type-mismatch in TextureSystem::destroy). Files may have
  // been rewritten since an earlier MapSystem (MakeTexture, txmake), so its cache is emptied.
  ts = OIIO::TextureSystem::create(/*shared=*/true);
  ts->invalidate_all(/*force=*/true);
  ts->attribute("max_memory_MB", options.max_memory_mb);
  ts->attribute("latlong_up", "z");  // RenderMan's lat-long layout (4.4, 4.7)
  ts->attribute("accept_untiled", 1);
  ts->attribute("accept_unmipped", 1);
  ts->attribute("autotile", 64);
  ts->attribute("automip", 1);
}

OiioMaps::~OiioMaps() {
  OIIO::TextureSystem::destroy(ts);
}

void OiioMaps::set_search_path(const std::string& path) {
  options.search_path = path;
  std::lock_guard lock(mutex);
  unreadable.clear();
}

bool OiioMaps::texture(const std::string& name, int first_channel, int nchannels,
                       const LookupOptions& opt, int count, const float* s, const float* t,
                       float* out) {
  std::fill(out, out + static_cast<size_t>(count) * nchannels, opt.fill);
  std::string path = resolve(name);
  if (path.empty()) return false;
  OIIO::ustring file(path);
  OIIO::TextureOpt o;
  configure(o, opt, first_channel);
  for (int i = 0; i < count; ++i) {
    const float* si = s + 4 * i;
    const float* ti = t + 4 * i;
    // The quad as a parallelogram: centre and the mean edge vectors (4.7).
    float sc = (si[0] + si[1] + si[2] + si[3]) * 0.25f;
    float tc = (ti[0] + ti[1] + ti[2] + ti[3]) * 0.25f;
    float dsdx = ((si[1] - si[0]) + (si[2] - si[3])) * 0.5f;
    float dtdx = ((ti[1] - ti[0]) + (ti[2] - ti[3])) * 0.5f;
    float dsdy = ((si[3] - si[0]) + (si[2] - si[1])) * 0.5f;
    float dtdy = ((ti[3] - ti[0]) + (ti[2] - ti[1])) * 0.5f;
    if (!ts->texture(file, o, sc, tc, dsdx, dtdx, dsdy, dtdy, nchannels,
                     out + static_cast<size_t>(i) * nchannels)) {
      ts->geterror();  // consumed: the caller reports the map once
      std::fill(out, out + static_cast<size_t>(count) * nchannels, opt.fill);
      return false;
    }
  }
  return true;
}

bool OiioMaps::environment(const std::string& name, int first_channel, int nchannels,
                           const LookupOptions& opt, int count, const float* dir, float* out) {
  std::fill(out, out + static_cast<size_t>(count) * nchannels, opt.fill);
  std::string path = resolve(name);
  if (path.empty()) return false;
  OIIO::ustring file(path);
  OIIO::TextureOpt o;
  configure(o, opt, first_channel);
  for (int i = 0; i < count; ++i) {
    const float* d = dir + 12 * i;
    Imath::V3f c[4] = {
        {d[0], d[1], d[2]}, {d[3], d[4], d[5]}, {d[6], d[7], d[8]}, {d[9], d[10], d[11]}};
    Imath::V3f r = (c[0] + c[1] + c[2] + c[3]) * 0.25f;
    Imath::V3f drdx = ((c[1] - c[0]) + (c[2] - c[3])) * 0.5f;
    Imath::V3f drdy = ((c[3] - c[0]) + (c[2] - c[1])) * 0.5f;
    if (!ts->environment(file, o, r, drdx, drdy, nchannels,
                         out + static_cast<size_t>(i) * nchannels)) {
      ts->geterror();
      std::fill(out, out + static_cast<size_t>(count) * nchannels, opt.fill);
      return false;
    }
  }
  return true;
}

bool OiioMaps::shadow(const std::string& name, const LookupOptions& opt, int count, const float* p,
                      float* out) {
  std::fill(out, out + count, 0.0f);
  std::string path = resolve(name);
  if (path.empty()) return false;
  std::shared_ptr<const ShadowMap> map = shadow_map(path);
  if (!map) return false;
  const float w = static_cast<float>(map->width), h = static_cast<float>(map->height);
  const int samples = std::max(1, static_cast<int>(opt.samples));
  for (int i = 0; i < count; ++i) {
    float z[4], s[4], t[4];
    for (int k = 0; k < 4; ++k)
      shadow_project(map->world_to_camera, map->world_to_screen, p + 12 * i + 3 * k, &z[k], &s[k],
                     &t[k]);
    float zc = (z[0] + z[1] + z[2] + z[3]) * 0.25f;
    float sc = (s[0] + s[1] + s[2] + s[3]) * 0.25f, tc = (t[0] + t[1] + t[2] + t[3]) * 0.25f;
    // Half-extents of the footprint, scaled by the widths and grown by the blur.
    float hs = 0, ht = 0;
    for (int k = 0; k < 4; ++k) {
      hs = std::max(hs, std::fabs(s[k] - sc));
      ht = std::max(ht, std::fabs(t[k] - tc));
    }
    hs = hs * opt.width * opt.swidth + 0.5f * (opt.blur + opt.sblur);
    ht = ht * opt.width * opt.twidth + 0.5f * (opt.blur + opt.tblur);
    auto occluded = [&](float ss, float tt) -> bool {
      if (!(ss >= 0 && ss < 1 && tt >= 0 && tt < 1)) return false;  // outside: unoccluded
      int x = std::min(static_cast<int>(ss * w), map->width - 1);
      int y = std::min(static_cast<int>(tt * h), map->height - 1);
      return zc > map->depth[static_cast<size_t>(y) * map->width + x] + opt.bias;
    };
    // Texels whose centres the footprint covers (at least the one under its centre); when
    // fewer than the samples, each is visited once (Aqsis).
    auto range = [](float c, float half, float size, int* lo, int* hi) {
      *lo = static_cast<int>(std::ceil((c - half) * size - 0.5f));
      *hi = static_cast<int>(std::floor((c + half) * size - 0.5f));
      if (*hi < *lo) *lo = *hi = static_cast<int>(std::floor(c * size));
    };
    int x0, x1, y0, y1;
    range(sc, hs, w, &x0, &x1);
    range(tc, ht, h, &y0, &y1);
    long texels = static_cast<long>(x1 - x0 + 1) * static_cast<long>(y1 - y0 + 1);
    int hit = 0, total = 0;
    if (texels <= samples) {
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          hit += occluded((static_cast<float>(x) + 0.5f) / w, (static_cast<float>(y) + 0.5f) / h);
          ++total;
        }
    } else {
      // Stratified: an n×n grid of cells with one jittered sample each.
      int n = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(samples))));
      uint32_t seed = hash(bits(sc), hash(bits(tc), bits(zc)));
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          uint32_t hsh = hash(seed, static_cast<uint32_t>(a * n + b));
          float u = (static_cast<float>(a) + unit(hsh)) / static_cast<float>(n);
          float v = (static_cast<float>(b) + unit(hash(hsh, 1))) / static_cast<float>(n);
          hit += occluded(sc - hs + 2 * hs * u, tc - ht + 2 * ht * v);
          ++total;
        }
    }
    out[i] = static_cast<float>(hit) / static_cast<float>(total);
  }
  return true;
}

std::optional<MapInfo> OiioMaps::info(const std::string& name) {
  std::string path = resolve(name);
  if (path.empty()) return std::nullopt;
  OIIO::ustring file(path);
  MapInfo m;
  int res[2] = {0, 0};
  int channels = 0;
  if (!ts->get_texture_info(file, 0, OIIO::ustring("resolution"),
                            OIIO::TypeDesc(OIIO::TypeDesc::INT, 2), res) ||
      !ts->get_texture_info(file, 0, OIIO::ustring("channels"), OIIO::TypeInt, &channels)) {
    ts->geterror();
    return std::nullopt;
  }
  m.width = res[0];
  m.height = res[1];
  m.channels = channels;
  OIIO::ustring format;
  ts->get_texture_info(file, 0, OIIO::ustring("textureformat"), OIIO::TypeString, &format);
  std::string f = format.string();
  m.type = f == "Shadow" ? "shadow"
                         : (f.find("Environment") != std::string::npos ? "environment" : "texture");
  m.has_matrices = ts->get_texture_info(file, 0, OIIO::ustring("worldtocamera"), OIIO::TypeMatrix,
                                        m.world_to_camera.data()) &&
                   ts->get_texture_info(file, 0, OIIO::ustring("worldtoscreen"), OIIO::TypeMatrix,
                                        m.world_to_screen.data());
  ts->geterror();
  return m;
}

std::unique_ptr<MapLookup> open_oiio_maps(const MapSystemOptions& options) {
  return std::make_unique<OiioMaps>(options);
}

}  // namespace image
