#pragma once
// Draws a plain scene description (scene.hpp) in 3-D: the meshes it names, lit and flat-shaded
// on the CPU, projected in double precision and handed to the Renderer's depth-tested,
// multisampled pass; lines as screen-space ribbons at their depth; the horizon as two
// background polygons; the HUD as 2-D text on top. Knows nothing of runs or histories.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "tres/assets/model.hpp"
#include "tres/image/image.hpp"
#include "tres/render/renderer.hpp"
#include "tres/render/scene.hpp"
#include "tres/render/text.hpp"

namespace tres::render {

/// Meshes by (model, part): the parts of the loaded models plus the built-in "flame"/"cone".
class MeshLibrary {
 public:
  MeshLibrary();
  /// Adds every part of `model` under model.name.
  void add(const assets::Model& model);
  [[nodiscard]] const assets::MeshPart* find(std::string_view model, std::string_view part) const;

 private:
  std::map<std::string, assets::MeshPart, std::less<>> parts_;
};

/// A cone of unit length and radius along -x: apex at (-1, 0, 0), base circle at x = 0
/// (flat normals, closed, counter-clockwise from outside).
[[nodiscard]] assets::MeshPart unit_cone(int segments = 16);

/// Adds every part of `model` to setup.parts with its file colour (the propeller disc
/// translucent, as in the file), and records the rocket's and crewman's model sizes.
void add_model_parts(SceneSetup& setup, const assets::Model& model);

struct FrameOptions {
  int width_px = 1280, height_px = 720;
  int samples = 4;                         ///< MSAA samples (1: none)
  Antialias antialias = Antialias::kMsaa;  ///< kFxaa: one sample and a post pass (renderer.hpp)
  DeferredFxaa* deferred_fxaa = nullptr;   ///< with kFxaa: the pass left to the caller (renderer.hpp)
};

class SceneRenderer {
 public:
  /// Keeps references: the renderer, text engine and library must outlive it.
  SceneRenderer(Renderer& renderer, TextEngine& text, const MeshLibrary& library);
  /// Throws tres::InternalError when the scene names a mesh the library lacks.
  [[nodiscard]] image::Image render(const Scene& scene, const FrameOptions& options);
  /// The same into `out`, reusing its pixel buffer (a frame loop's images: no fresh pages).
  void render_into(image::Image& frame, const Scene& scene, const FrameOptions& options);
  /// Triangles drawn by the last render (after projection), for tests and benchmarks.
  [[nodiscard]] std::size_t last_triangle_count() const noexcept { return triangles_.size() / 3; }

 private:
  Renderer& renderer_;
  TextEngine& text_;
  const MeshLibrary& library_;
  std::vector<MeshVertex> background_, triangles_, translucent_;  // reused frame to frame
};

}  // namespace tres::render
