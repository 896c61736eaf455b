#pragma once
// The 2-D parts of a scene drawn over the 3-D pass (scene_renderer.cpp): the event timeline,
// the on-top markers and the review layout's insets. Plain scene data in, draw-list items out.
#include "tres/render/draw_list.hpp"
#include "tres/render/scene.hpp"
#include "tres/render/text.hpp"

namespace tres::render {

/// A scene's linear RGB as 8-bit sRGB-ish (gamma 2.2), for the 3-D pass and the overlay alike.
[[nodiscard]] Color overlay_color(const Eigen::Vector3f& linear, double alpha = 1.0);

/// `scale`: the image height / 720 (the sizes are given at 720 px).
void draw_timeline(DrawList& list, TextEngine& text, const SceneTimeline& timeline, const Rect& view, double scale);
/// On-top markers (rings with a cross and a label) at their projected pixels.
void draw_top_markers(DrawList& list, TextEngine& text, const Scene& scene, const Rect& view, double scale);
/// The insets' background (the image right of the view) and each inset.
void draw_insets(DrawList& list, TextEngine& text, const Scene& scene, int width_px, int height_px);

}  // namespace tres::render
