#pragma once
// Orthographic views of the aircraft model (tres::assets, A axes, ft) for the sheets' three
// trajectory panels: each triangle projected onto the view plane (filled), plus the outline
// edges (silhouette edges, where a front- and a back-facing triangle meet, and open edges).
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tres/assets/model.hpp"

namespace tres::render {

/// Which view, and how A maps to the panel's (horizontal, vertical) data axes:
/// side (from the right): (A1, A2); rear (looking forward): (A3, A2); top (from above): (A1, A3),
/// drawn with A3 increasing downward so the right wing is at the bottom.
enum class View { kSide, kRear, kTop };

[[nodiscard]] Eigen::Vector2d project(View view, const Eigen::Vector3d& p_A) noexcept;

struct SilhouettePart {
  std::string name;
  std::vector<std::array<Eigen::Vector2d, 3>> triangles;
  std::vector<std::array<Eigen::Vector2d, 2>> outline;
};

[[nodiscard]] std::vector<SilhouettePart> silhouette(const assets::Model& model, View view);

/// silhouette() remembered by model content and view: every result sheet of a report draws the
/// same aircraft's three views (93 silhouettes of 3 distinct ones, 3 % of the report's CPU). A
/// model is known by its parts' names and the XXH3 of their vertices, normals and triangles, so
/// another model, even one at the same address, is not mistaken for it.
class SilhouetteCache {
 public:
  [[nodiscard]] const std::vector<SilhouettePart>& get(const assets::Model& model, View view);

 private:
  std::map<std::pair<std::string, View>, std::vector<SilhouettePart>> views_;
};
/// Bounds over every part's vertices (does not need the assets library's code).
[[nodiscard]] Eigen::AlignedBox3d model_bounds_ft(const assets::Model& model);
/// The aircraft's overall box (docs/aircraft.md), A axes, ft: the views' frame when the model
/// file is absent.
[[nodiscard]] Eigen::AlignedBox3d fallback_aircraft_box();

}  // namespace tres::render
