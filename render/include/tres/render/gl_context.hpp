#pragma once
// The headless GL context, behind the smallest interface that lets a backend be swapped:
// OSMesa today (src/gl_context_osmesa.cpp, the only file that touches the context), EGL
// surfaceless when Mesa >= 25.1 removes OSMesa (docs/rendering-stack.md says how). A context is created
// current on the calling thread, owns its function table, and is destroyed with the object.
// Draw into framebuffer objects only: the backend's default framebuffer is a 1x1 stub.
#include <memory>
#include <string_view>

#include "tres/render/gl_functions.hpp"

namespace tres::render {

class GlContext {
 public:
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  virtual ~GlContext() = default;

  /// The entry points, loaded from this backend's GetProcAddress.
  [[nodiscard]] virtual const GlFunctions& gl() const noexcept = 0;
  /// Binds this context to the calling thread. A process may hold several contexts (the CLI's
  /// sheets and an animation); the Renderer calls this before each use.
  virtual void make_current() = 0;
  /// Unbinds this context from the calling thread, if bound, so that another thread may bind
  /// it (a context is current on at most one thread: FigureMaker makes its own on a worker).
  virtual void release() = 0;
  /// "osmesa" (or "egl" for a future backend).
  [[nodiscard]] virtual std::string_view backend() const noexcept = 0;
};

/// A 3.3-or-later core-profile context, current on this thread. Throws tres::InternalError
/// with the reason when no context can be made.
[[nodiscard]] std::unique_ptr<GlContext> create_headless_context();

}  // namespace tres::render
