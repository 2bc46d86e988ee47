// Helpers shared by the image/oiio/ sources, the ones that talk to OpenImageIO.
#pragma once

#include <OpenImageIO/typedesc.h>

#include <string>

#include "image/files.h"
#include "image/image.h"

namespace image::detail {

// OpenImageIO's error text for a failed call: the object's message and the per-thread global
// one, both fetched (and cleared) so that stale text never leaks into a later error.
std::string oiio_error(const std::string& object_error);

OIIO::TypeDesc oiio_type(PixelType t);

}  // namespace image::detail
