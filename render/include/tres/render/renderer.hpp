#pragma once
// Draws a DrawList into an offscreen framebuffer object and reads it back as an Image (rows
// top-down). One Renderer owns one GL context, its shader program, buffers and atlas texture;
// create it once and render many figures with it.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tres/image/image.hpp"
#include "tres/render/antialias.hpp"
#include "tres/render/draw_list.hpp"
#include "tres/render/gl_context.hpp"

namespace tres::render {

struct FxaaScratch;
class DeferredFxaa;

struct RenderOptions {
  int width_px = 1700;
  int height_px = 2200;
  /// 1: analytic antialiasing only (the sheets' default, fastest). 2 or 4: geometry is drawn
  /// into a multisampled FBO and resolved before the text is drawn on top.
  int samples = 1;
  /// kFxaa ignores `samples`: everything is drawn single-sampled, then the FXAA pass smooths
  /// the edges it finds except inside the glyphs' quads (their coverage stays FreeType's).
  Antialias antialias = Antialias::kMsaa;
  /// With kFxaa: when set, the frame comes back unsmoothed and the pass is left to
  /// `deferred_fxaa->run(frame)`, which the caller may run on another thread (tres animate
  /// smooths frame k there while the next one is drawn).
  DeferredFxaa* deferred_fxaa = nullptr;
  Color background = rgb(0xFFFFFF);
};

/// One vertex of the 3-D pass, already projected: clip coordinates (x, y, z, w) as the vertex
/// shader's gl_Position, and a straight-alpha colour interpolated across the triangle (flat
/// shading gives all three vertices of a face the same colour). tres::render's scene renderer
/// (scene_renderer.hpp) makes these from a plain scene description on the CPU.
struct MeshVertex {
  float clip[4];
  std::uint8_t color[4];
};

/// Antialias::kFxaa's post pass, held back from render_into (RenderOptions::deferred_fxaa):
/// the frame's glyph mask and the pass's buffers. One per frame in flight; run() on any thread.
class DeferredFxaa {
 public:
  DeferredFxaa();
  DeferredFxaa(const DeferredFxaa&) = delete;
  DeferredFxaa& operator=(const DeferredFxaa&) = delete;
  ~DeferredFxaa();
  /// Smooths `frame` (the image render_into filled with this pass deferred) in place.
  void run(image::Image& frame);

 private:
  friend class Renderer;
  std::vector<std::uint8_t> keep_;  ///< one byte per pixel: inside a glyph quad
  std::unique_ptr<FxaaScratch> scratch_;
};

class Renderer {
 public:
  /// Takes a context (by default the headless backend's) and builds the program.
  explicit Renderer(std::unique_ptr<GlContext> context = create_headless_context());
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer();

  [[nodiscard]] image::Image render(const DrawList& list, const GlyphAtlas& atlas, const RenderOptions& options);
  /// The 3-D path: `background` drawn first without depth test (sky, ground), then `triangles`
  /// depth-tested (GL clips them against the view volume, so they may cross the near plane),
  /// then the 2-D `overlay` on top (its text after any MSAA resolve, as for the sheets).
  [[nodiscard]] image::Image render(std::span<const MeshVertex> background, std::span<const MeshVertex> triangles,
                                    const DrawList& overlay, const GlyphAtlas& atlas, const RenderOptions& options);
  /// The same into `out`, reusing its pixel buffer when it already has the capacity: a frame
  /// loop that hands back its images pays no fresh pages (about 500 page faults at 960 x 540).
  void render_into(image::Image& out, std::span<const MeshVertex> background, std::span<const MeshVertex> triangles,
                   const DrawList& overlay, const GlyphAtlas& atlas, const RenderOptions& options);

  /// Unbinds the context from the calling thread: a Renderer built on one thread and used on
  /// another (FigureMaker's) is released by the first. The next call binds it where it is made.
  void release_context();
  /// GL_RENDERER and GL_VERSION: they carry the Mesa and LLVM versions.
  [[nodiscard]] std::string gl_renderer() const;
  [[nodiscard]] std::string gl_version() const;
  [[nodiscard]] int max_samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One string naming everything that can change the pixels: GL_RENDERER, GL_VERSION, the
/// FreeType version and font hashes, the libpng version. Goes into every PNG's metadata and
/// keys the golden images (tests/golden/README.md).
[[nodiscard]] std::string stack_fingerprint(const Renderer& renderer, const TextEngine& text);
/// The golden store's directory name for a fingerprint: its first 12 FNV-1a hex digits.
[[nodiscard]] std::string fingerprint_key(const std::string& fingerprint);

}  // namespace tres::render
