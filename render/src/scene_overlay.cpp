// The timeline, the on-top markers and the review insets (scene_overlay.hpp).
#include "scene_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tres/render/plot.hpp"
#include "tres/render/story.hpp"

namespace tres::render {
namespace {

std::uint8_t encode(double linear) {
  const double c = std::pow(std::clamp(linear, 0.0, 1.0), 1.0 / 2.2);
  return static_cast<std::uint8_t>(std::lround(255.0 * c));
}

Color mix(Color a, Color b, double w) {
  const auto m = [w](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + w * (y - x)));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), 255};
}

void ring(DrawList& list, Point c, double r, double width, Color color) {
  constexpr int kSegments = 32;
  for (int k = 0; k < kSegments; ++k) {
    const double a0 = 2.0 * std::numbers::pi * k / kSegments, a1 = 2.0 * std::numbers::pi * (k + 1) / kSegments;
    list.segment({c.x + r * std::cos(a0), c.y + r * std::sin(a0)}, {c.x + r * std::cos(a1), c.y + r * std::sin(a1)},
                 width, color);
  }
}

PlotStyle inset_style(int height_px) {
  const double s = height_px / 540.0;
  PlotStyle st;
  st.px_per_pt = s;
  st.tick_font_px = std::max(8, static_cast<int>(std::lround(10.0 * s)));
  st.label_font_px = std::max(8, static_cast<int>(std::lround(10.0 * s)));
  st.title_font_px = std::max(9, static_cast<int>(std::lround(11.0 * s)));
  st.frame_width_px = std::max(1.0, s);
  st.grid_width_px = 1.0;
  st.tick_length_px = 4.0 * s;
  return st;
}

void draw_inset(DrawList& list, TextEngine& text, const SceneInset& in, const PlotStyle& style) {
  const Axes axes(in.frame_px, in.x_lo, in.x_hi, in.y_lo, in.y_hi, in.y_down);
  const AxisDecor decor{.title = in.title,
                        .x_label = in.x_label,
                        .y_label = in.y_label,
                        .x_ticks = inner_ticks(in.x_lo, in.x_hi, 4),
                        .y_ticks = inner_ticks(in.y_lo, in.y_hi, 4)};
  list.fill_rect(in.frame_px, rgb(0xFFFFFF));
  draw_grid(list, axes, decor, style);
  list.set_clip(in.frame_px);
  const auto px = [&](const Eigen::Vector2d& q) { return axes.to_px(q.x(), q.y()); };
  if (in.silhouette != nullptr) {
    // The sheet's fills and outline (result_sheet.cpp); the highlighted part in its tint.
    const Color fill = rgb(0xD3D9E1), prop = rgb(0xE9ECF0), outline = rgb(0x5A626C);
    for (const auto& part : *in.silhouette) {
      const bool is_prop = part.name.find("propeller") != std::string::npos;
      const Color c = part.name == in.tinted_part ? overlay_color(in.tint) : (is_prop ? prop : fill);
      for (const auto& t : part.triangles) list.fill_triangle(px(t[0]), px(t[1]), px(t[2]), c);
      for (const auto& e : part.outline)
        list.segment(px(e[0]), px(e[1]), std::max(1.0, 0.8 * style.px_per_pt), outline);
    }
  }
  for (const auto& s : in.series) {
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
      const double w = s.fade.empty() ? 1.0 : s.fade[i + 1];
      list.segment(px(s.points[i]), px(s.points[i + 1]), s.width_px * style.px_per_pt, mix(rgb(0xFFFFFF), s.color, w));
    }
  }
  for (const auto& d : in.dots) list.dot(px(d.p), d.radius_px * style.px_per_pt, d.color);
  list.clear_clip();
  draw_frame(list, text, axes, decor, style);
}

}  // namespace

Color overlay_color(const Eigen::Vector3f& linear_f, double alpha) {
  const Eigen::Vector3d linear = linear_f.cast<double>();
  return {encode(linear.x()), encode(linear.y()), encode(linear.z()),
          static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(alpha, 0.0, 1.0)))};
}

void draw_timeline(DrawList& list, TextEngine& text, const SceneTimeline& tl, const Rect& view, double scale) {
  if (!tl.shown) return;
  const Rect bar = timeline_bar(view);
  const double h = view.height();
  const int size = std::max(9, static_cast<int>(std::lround(13.0 * scale)));
  // A dark band under the bar and its labels, so they read over sky and ground alike.
  list.fill_rect({view.x0, bar.y0 - 0.055 * h, view.x1, view.y1}, rgb(0x101418, 150));
  list.fill_rect(bar, rgb(0x5A6470));
  const double x_now = timeline_x(bar, tl.t0_s, tl.t1_s, tl.t_s);
  list.fill_rect({bar.x0, bar.y0, x_now, bar.y1}, rgb(0xE8ECF0));
  // Marks: a tick and the label, above the bar; a label that would overlap the previous one
  // goes below it instead (and, if that is taken too, is left to the tick).
  double last_above = -1e9, last_below = -1e9;
  for (const auto& m : tl.marks) {
    const double x = timeline_x(bar, tl.t0_s, tl.t1_s, m.t_s);
    const Color c = overlay_color(m.color);
    list.segment({x, bar.y0 - 0.018 * h}, {x, bar.y1 + 0.018 * h}, std::max(1.5, 2.0 * scale), c);
    const double width = text.measure(m.label, size, FontStyle::kRegular);
    const double left = x - 0.5 * width;
    if (left > last_above + 4.0 * scale) {
      list.text(text, {x, bar.y0 - 0.024 * h}, m.label,
                {size, c, FontStyle::kRegular, HAlign::kCenter, VAlign::kBottom});
      last_above = left + width;
    } else if (left > last_below + 4.0 * scale) {
      list.text(text, {x, bar.y1 + 0.022 * h}, m.label, {size, c, FontStyle::kRegular, HAlign::kCenter, VAlign::kTop});
      last_below = left + width;
    }
  }
  // The cursor: a bright bar across the track with a small head.
  const Color cursor = rgb(0xFFD23C);
  list.segment({x_now, bar.y0 - 0.03 * h}, {x_now, bar.y1 + 0.03 * h}, std::max(2.0, 3.0 * scale), cursor);
  list.dot({x_now, bar.y0 - 0.03 * h}, std::max(2.5, 4.0 * scale), cursor);
}

void draw_top_markers(DrawList& list, TextEngine& text, const Scene& scene, const Rect& view, double scale) {
  const int w = static_cast<int>(std::lround(view.width())), h = static_cast<int>(std::lround(view.height()));
  for (const SceneMarker& m : scene.markers) {
    if (!m.on_top) continue;
    const Eigen::Vector3d q = scene.camera.to_pixel(m.p_W, w, h);
    if (!(q.z() > 0.0)) continue;
    const Point c{view.x0 + q.x(), view.y0 + q.y()};
    const double r = 0.5 * m.size_px * scale;
    const Color col = overlay_color(m.color);
    ring(list, c, r, std::max(2.0, 2.5 * scale), col);
    list.segment({c.x - 0.5 * r, c.y}, {c.x + 0.5 * r, c.y}, std::max(1.5, 1.5 * scale), col);
    list.segment({c.x, c.y - 0.5 * r}, {c.x, c.y + 0.5 * r}, std::max(1.5, 1.5 * scale), col);
    if (m.label.empty()) continue;
    const int size = std::max(10, static_cast<int>(std::lround(16.0 * scale)));
    const TextStyle style{size, rgb(0xFFFFFF), FontStyle::kBold, HAlign::kLeft, VAlign::kMiddle};
    const Rect box = DrawList::text_box(text, {c.x + r + 6.0 * scale, c.y}, m.label, style);
    list.fill_rect(box.grown(4.0 * scale), overlay_color(m.color, 0.85));
    list.text(text, {c.x + r + 6.0 * scale, c.y}, m.label, style);
  }
}

void draw_insets(DrawList& list, TextEngine& text, const Scene& scene, int width_px, int height_px) {
  if (scene.insets.empty()) return;
  list.fill_rect({scene.view_px.x1, 0.0, static_cast<double>(width_px), static_cast<double>(height_px)},
                 overlay_color(scene.inset_background));
  const PlotStyle style = inset_style(height_px);
  for (const auto& in : scene.insets) draw_inset(list, text, in, style);
}

}  // namespace tres::render
