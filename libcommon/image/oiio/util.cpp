#include "image/oiio/util.h"

#include <OpenImageIO/imageio.h>

namespace image::detail {

// OIIO keeps a per-thread global error for failures that happen before an ImageInput/Output
// exists; both kinds of message are fetched (and cleared) so that stale text never leaks into
// a later error.
std::string oiio_error(const std::string& object_error) {
  std::string global = OIIO::geterror();
  if (object_error.empty()) return global.empty() ? "unknown OpenImageIO error" : global;
  if (global.empty()) return object_error;
  return object_error + "; " + global;
}

OIIO::TypeDesc oiio_type(PixelType t) {
  switch (t) {
    case PixelType::uint8:
      return OIIO::TypeDesc::UINT8;
    case PixelType::uint16:
      return OIIO::TypeDesc::UINT16;
    case PixelType::half:
      return OIIO::TypeDesc::HALF;
    case PixelType::float32:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

}  // namespace image::detail
