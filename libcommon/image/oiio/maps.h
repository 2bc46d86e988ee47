// The map cache behind MapSystem, through OpenImageIO (internal to image/oiio/).
#pragma once

#include <memory>

#include "image/map_lookup.h"

namespace image {

// A cache with these options on OpenImageIO's shared TextureSystem (emptied first: files may
// have been rewritten since an earlier one).
std::unique_ptr<MapLookup> open_oiio_maps(const MapSystemOptions& options);

}  // namespace image
