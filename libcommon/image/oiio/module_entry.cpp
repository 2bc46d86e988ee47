// The two symbols the shared object ribkit_image exports (cmake/ribkit_image.map): what
// image::ModuleBackend (image/module.h) looks up after dlopen.
#include <dlfcn.h>

#include <OpenImageIO/thread.h>

#include "image/backend.h"

// nullptr when the caller was built against another Backend (kBackendAbi).
extern "C" const image::Backend* ribkit_image_backend(int abi) {
  return abi == image::kBackendAbi ? &image::direct_backend() : nullptr;
}

// Stops the worker threads that are still waiting for work when render is done, so that none
// is alive when the process exits (LeakSanitizer's exit-time check stops every thread, and its
// tracer crashed now and then since OpenImageIO is loaded in the background):
// - log4cplus's pool (4 threads, started by a static initialiser when the module's dependencies
//   load: OpenVDB links it), joined by log4cplus::shutdownThreadPool();
// - OpenEXR's global pool, started by the first EXR read or write;
// - OpenImageIO's default pool, started by a TIFF write among others. `used` says whether any
//   backend function ran: default_thread_pool() would start the pool otherwise. OpenImageIO 2.4
//   detaches the threads it drops (they end at once, but unjoined).
// Image functions called after it still work, on the calling thread.
extern "C" void ribkit_image_shutdown(int used) {
  // These libraries are dependencies of OpenImageIO, not of this module, and have no headers
  // here: their functions are found among the libraries this module loaded (dlopen of the
  // module itself with RTLD_NOLOAD gives a handle whose lookups search its dependencies). A
  // missing one (another version) is skipped.
  Dl_info self{};
  void* handle = nullptr;
  if (dladdr(reinterpret_cast<void*>(&ribkit_image_shutdown), &self) != 0 && self.dli_fname)
    handle = dlopen(self.dli_fname, RTLD_LAZY | RTLD_LOCAL | RTLD_NOLOAD);
  if (handle) {
    using Void = void (*)();
    using Count = int (*)();
    using SetCount = void (*)(int);
    if (auto log_pool =
            reinterpret_cast<Void>(dlsym(handle, "_ZN9log4cplus18shutdownThreadPoolEv")))
      log_pool();
    auto count = reinterpret_cast<Count>(dlsym(handle, "_ZN7Imf_3_117globalThreadCountEv"));
    auto set_count =
        reinterpret_cast<SetCount>(dlsym(handle, "_ZN7Imf_3_120setGlobalThreadCountEi"));
    if (count && set_count && count() > 0) set_count(0);
    dlclose(handle);  // drops the reference RTLD_NOLOAD took; the module stays loaded
  }
  if (used) OIIO::default_thread_pool()->resize(0);
}
