// Filtered map lookups for the shading language (shading.md 2.6, 4.1–4.5): texture() and
// environment() through OpenImageIO's TextureSystem (lat-long maps, RenderMan's +z-up layout),
// shadow() with percentage-closer filtering written here (OpenImageIO 2.4 has none), and
// textureinfo(). One MapSystem is shared by every shading thread; its cache is bounded.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "image/depth_map.h"

namespace image {

// The lookup parameters of 2.6 (names as in RSL).
struct LookupOptions {
  float blur = 0, sblur = 0, tblur = 0;  // in texture-coordinate units (1 = the whole map)
  float width = 1, swidth = 1, twidth = 1;
  std::string filter = "box";  // box (trilinear), gaussian (anisotropic), none/closest
  float fill = 0;
  float samples = 16;  // shadow(): percentage-closer samples
  float bias = 0;      // shadow(): added to the map depth before comparing
};

struct MapInfo {
  int width = 0, height = 0, channels = 0;
  std::string type;  // "texture", "shadow" or "environment"
  Matrix4 world_to_camera = identity_matrix();
  Matrix4 world_to_screen = identity_matrix();
  bool has_matrices = false;
};

struct MapSystemOptions {
  std::string search_path;    // colon-separated directories for relative names ("" = cwd)
  float max_memory_mb = 256;  // Option "limits" "texturememory"
};

// The lookups of one map cache, as a backend (backend.h) provides them; MapSystem's members
// say what each promises. Lookups may run concurrently; set_search_path may not run during one.
class MapLookup {
 public:
  virtual ~MapLookup() = default;
  virtual void set_search_path(const std::string& path) = 0;
  virtual bool texture(const std::string& name, int first_channel, int nchannels,
                       const LookupOptions& opt, int count, const float* s, const float* t,
                       float* out) = 0;
  virtual bool environment(const std::string& name, int first_channel, int nchannels,
                           const LookupOptions& opt, int count, const float* dir, float* out) = 0;
  virtual bool shadow(const std::string& name, const LookupOptions& opt, int count, const float* p,
                      float* out) = 0;
  virtual std::optional<MapInfo> info(const std::string& name) = 0;
};

// The file `name` stands for along `search_path` (colon-separated directories, "" = the
// current one; absolute names are taken as they are): the first that is a regular file, or "".
std::string resolve_map_name(const std::string& search_path, const std::string& name);

class Backend;

// The maps of one frame. The cache behind it (OpenImageIO's TextureSystem) is opened at the
// first call that needs it, so a frame without maps never waits for the backend.
class MapSystem {
 public:
  // Straight through OpenImageIO: defined in common_image_io (image/oiio/), which the tools
  // and tests that link OpenImageIO use; render passes its backend to the other constructor.
  explicit MapSystem(MapSystemOptions options = {});
  // Through `backend`, which must outlive this MapSystem. When the backend cannot be loaded,
  // every map is unreadable (the lookups return false).
  MapSystem(const Backend& backend, MapSystemOptions options);
  ~MapSystem();
  MapSystem(const MapSystem&) = delete;
  MapSystem& operator=(const MapSystem&) = delete;

  // Not during a lookup on another thread.
  void set_search_path(const std::string& path);

  // For `count` points: corners (s[4i+k], t[4i+k]), k = 0..3 in order around the quad
  // ((u,v), (u+du,v), (u+du,v+dv), (u,v+dv)); the filter covers that quadrilateral. Results:
  // `nchannels` floats per point starting at channel `first_channel` (missing channels get
  // `fill`). False when the map cannot be read: `out` then holds `fill`.
  bool texture(const std::string& name, int first_channel, int nchannels, const LookupOptions& opt,
               int count, const float* s, const float* t, float* out);
  // Directions: dir[12i + 3k ...] for the four corners (all equal for a single direction).
  bool environment(const std::string& name, int first_channel, int nchannels,
                   const LookupOptions& opt, int count, const float* dir, float* out);
  // World-space points p[12i + 3k ...], four corners per point. out[i] ∈ [0,1]: the fraction
  // of the footprint in shadow (1 = fully shadowed). False (out = 0) when unreadable.
  bool shadow(const std::string& name, const LookupOptions& opt, int count, const float* p,
              float* out);
  // nullopt when the map does not exist or cannot be read.
  std::optional<MapInfo> info(const std::string& name);

  // The file a name stands for along the search path ("" when none).
  std::string resolve(const std::string& name) const;

 private:
  // The open cache; nullptr when the backend failed to load.
  MapLookup* lookup() const;

  const Backend* backend_;
  MapSystemOptions options_;
  mutable std::once_flag opened_;
  mutable std::unique_ptr<MapLookup> lookup_;
};

// One shadow-map comparison set-up, exposed for tests: the light-camera depth and the map
// coordinates (s, t) of world point p under the map's matrices.
void shadow_project(const Matrix4& world_to_camera, const Matrix4& world_to_screen, const float* p,
                    float* depth, float* s, float* t);

}  // namespace image
