// What image/ does through OpenImageIO, as one interface: reading and writing images and depth
// maps, baking maps, opening a map cache. image/oiio/ implements it; programs that link
// OpenImageIO use direct_backend(), render loads the same code as a shared object
// (image/module.h) so that it does not wait for OpenImageIO's libraries before it can start.
// Each member promises what the free function of the same name (image.h, depth_map.h,
// map_make.h) promises, and throws the same ImageError.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "image/depth_map.h"
#include "image/image.h"
#include "image/map_lookup.h"
#include "image/map_make.h"

namespace image {

// Raised whenever Backend or the module's entry points (image/module.h) change; a module built
// from other sources is refused. 2: the module exports ribkit_image_shutdown too.
constexpr int kBackendAbi = 2;

class Backend {
 public:
  virtual ~Backend() = default;

  virtual Image read(const std::string& path) const = 0;
  virtual void write(const std::string& path, const Image& img,
                     const WriteOptions& options) const = 0;
  virtual DepthMap read_depth(const std::string& path) const = 0;
  virtual void write_depth(const std::string& path, const DepthMap& map) const = 0;

  virtual MakeResult make_texture(const std::string& input, const std::string& output,
                                  const MakeOptions& options) const = 0;
  virtual MakeResult make_shadow(const std::string& input, const std::string& output,
                                 const MakeOptions& options) const = 0;
  // make_shadow(const DepthMap&, ...).
  virtual MakeResult make_shadow_from(const DepthMap& depth, const std::string& output,
                                      const MakeOptions& options) const = 0;
  virtual MakeResult make_latlong_environment(const std::string& input, const std::string& output,
                                              const MakeOptions& options) const = 0;
  virtual MakeResult make_cube_environment(const std::array<std::string, 6>& faces,
                                           const std::string& output,
                                           const MakeOptions& options) const = 0;

  // A map cache with these options (what MapSystem forwards to). Throws ImageError.
  virtual std::unique_ptr<MapLookup> open_maps(const MapSystemOptions& options) const = 0;
};

// The backend that calls image/oiio/ directly. Defined in common_image_io (links OpenImageIO):
// render must not use it.
const Backend& direct_backend();

}  // namespace image
