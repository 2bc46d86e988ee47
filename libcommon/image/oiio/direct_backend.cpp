// direct_backend(): the image/oiio/ functions behind the Backend interface, for the programs
// that link OpenImageIO and for the module render loads (module_entry.cpp).
#include <utility>

#include "image/backend.h"
#include "image/oiio/maps.h"

namespace image {

namespace {

class DirectBackend final : public Backend {
 public:
  Image read(const std::string& path) const override { return image::read(path); }
  void write(const std::string& path, const Image& img,
             const WriteOptions& options) const override {
    image::write(path, img, options);
  }
  DepthMap read_depth(const std::string& path) const override { return image::read_depth(path); }
  void write_depth(const std::string& path, const DepthMap& map) const override {
    image::write_depth(path, map);
  }
  MakeResult make_texture(const std::string& input, const std::string& output,
                          const MakeOptions& options) const override {
    return image::make_texture(input, output, options);
  }
  MakeResult make_shadow(const std::string& input, const std::string& output,
                         const MakeOptions& options) const override {
    return image::make_shadow(input, output, options);
  }
  MakeResult make_shadow_from(const DepthMap& depth, const std::string& output,
                              const MakeOptions& options) const override {
    return image::make_shadow(depth, output, options);
  }
  MakeResult make_latlong_environment(const std::string& input, const std::string& output,
                                      const MakeOptions& options) const override {
    return image::make_latlong_environment(input, output, options);
  }
  MakeResult make_cube_environment(const std::array<std::string, 6>& faces,
                                   const std::string& output,
                                   const MakeOptions& options) const override {
    return image::make_cube_environment(faces, output, options);
  }
  std::unique_ptr<MapLookup> open_maps(const MapSystemOptions& options) const override {
    return open_oiio_maps(options);
  }
};

}  // namespace

const Backend& direct_backend() {
  // Stateless, so one immutable instance serves every caller.
  static const DirectBackend backend;
  return backend;
}

MapSystem::MapSystem(MapSystemOptions options) : MapSystem(direct_backend(), std::move(options)) {}

}  // namespace image
