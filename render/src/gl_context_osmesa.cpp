// The OSMesa backend: the only file in tres that creates, binds or destroys a GL context.
// OSMesa renders on llvmpipe into client memory, with no display and no GPU. Mesa 25.1 removed
// it; an EGL-surfaceless backend implementing GlContext is the replacement (docs/rendering-stack.md).
//
// libOSMesa is opened with dlopen when the first context is made, not linked: it pulls in
// libLLVM (100 MB, 450,000 relocations, LLVM's static initialisers), which cost every tres
// process 80-95 ms before main even when it draws nothing (docs/performance.md, "Whole
// commands"). osmesa.h is included for its types only; every call goes through the pointers
// below, so the binary has no DT_NEEDED on libOSMesa, libGL or libLLVM.

#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tres/common/error.hpp"
#include "tres/common/shared_library.hpp"
#include "tres/render/gl_context.hpp"

#ifndef TRES_OSMESA_SONAME
#define TRES_OSMESA_SONAME "libOSMesa.so.8"
#endif

namespace tres::render {
namespace {

/// The five OSMesa entry points tres uses, resolved from the library opened at run time. Their
/// types come from osmesa.h (decltype is unevaluated: no symbol is referenced).
struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
  decltype(&OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&OSMesaGetCurrentContext) GetCurrentContext = nullptr;
  decltype(&OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&OSMesaGetProcAddress) GetProcAddress = nullptr;
};

/// $TRES_OSMESA_LIBRARY when set (another Mesa build, or a test of the error below), else the
/// SONAME found at configure time.
std::string osmesa_library_name() {
  if (const char* env = std::getenv("TRES_OSMESA_LIBRARY"); env != nullptr && *env != '\0') return env;
  return TRES_OSMESA_SONAME;
}

/// Opens the library and resolves the entry points. Throws tres::InputError naming the library
/// when it cannot be opened or lacks an entry point: an installation problem, like a missing
/// font, not a bug in tres.
OsmesaApi load_osmesa() {
  const std::string name = osmesa_library_name();
  void* lib = open_shared_library(name, "the OpenGL library needed to draw",
                                  "install Mesa's OSMesa (Debian: libosmesa6) or set TRES_OSMESA_LIBRARY to its path");
  OsmesaApi api;
  const auto resolve = [&](auto& slot, const char* symbol) {
    resolve_symbol(slot, lib, name, symbol, "this library is not OSMesa");
  };
  resolve(api.CreateContextAttribs, "OSMesaCreateContextAttribs");
  resolve(api.MakeCurrent, "OSMesaMakeCurrent");
  resolve(api.GetCurrentContext, "OSMesaGetCurrentContext");
  resolve(api.DestroyContext, "OSMesaDestroyContext");
  resolve(api.GetProcAddress, "OSMesaGetProcAddress");
  return api;
}

/// The library is opened once per process, by the first context (a static initialised on
/// first use, so concurrent first contexts are safe and a failure is retried next time), and
/// never closed: Mesa and LLVM keep process-wide state that does not survive dlclose.
const OsmesaApi& osmesa_api() {
  static const OsmesaApi api = load_osmesa();
  return api;
}

void* osmesa_loader(const char* name) { return reinterpret_cast<void*>(osmesa_api().GetProcAddress(name)); }

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() : api_(osmesa_api()) {
    // Ask for 3.3 core: the shaders are "#version 330 core" so an EGL backend runs them as is.
    const std::array<int, 11> attribs = {OSMESA_FORMAT,
                                         OSMESA_RGBA,
                                         OSMESA_DEPTH_BITS,
                                         0,
                                         OSMESA_PROFILE,
                                         OSMESA_CORE_PROFILE,
                                         OSMESA_CONTEXT_MAJOR_VERSION,
                                         3,
                                         OSMESA_CONTEXT_MINOR_VERSION,
                                         3,
                                         0};
    context_ = api_.CreateContextAttribs(attribs.data(), nullptr);
    if (context_ == nullptr) throw InternalError("OSMesa: cannot create a 3.3 core-profile context");
    // The default framebuffer is never drawn to (we render into FBOs), so 1x1 client memory.
    if (api_.MakeCurrent(context_, stub_.data(), GL_UNSIGNED_BYTE, 1, 1) == 0) {
      api_.DestroyContext(context_);
      throw InternalError("OSMesa: cannot make the context current");
    }
    try {
      gl_.load(osmesa_loader);
    } catch (...) {
      api_.DestroyContext(context_);
      throw;
    }
  }
  ~OsmesaContext() override {
    release();
    api_.DestroyContext(context_);
  }

  [[nodiscard]] const GlFunctions& gl() const noexcept override { return gl_; }
  void make_current() override {
    if (api_.GetCurrentContext() == context_) return;
    if (api_.MakeCurrent(context_, stub_.data(), GL_UNSIGNED_BYTE, 1, 1) == 0) {
      throw InternalError("OSMesa: cannot make the context current");
    }
  }
  void release() override {
    if (api_.GetCurrentContext() == context_) api_.MakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  [[nodiscard]] std::string_view backend() const noexcept override { return "osmesa"; }

 private:
  const OsmesaApi& api_;
  OSMesaContext context_ = nullptr;
  std::array<std::uint8_t, 4> stub_{};
  GlFunctions gl_;
};

}  // namespace

std::unique_ptr<GlContext> create_headless_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace tres::render
