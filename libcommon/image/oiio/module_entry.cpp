// The one symbol the shared object ribkit_image exports (cmake/ribkit_image.map): what
// image::ModuleBackend (image/module.h) looks up after dlopen.
#include "image/backend.h"

// nullptr when the caller was built against another Backend (kBackendAbi).
extern "C" const image::Backend* ribkit_image_backend(int abi) {
  return abi == image::kBackendAbi ? &image::direct_backend() : nullptr;
}
