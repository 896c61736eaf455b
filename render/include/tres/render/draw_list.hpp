#pragma once
// A 2-D draw list: everything a figure needs, expressed as triangles on the CPU, drawn by the
// Renderer in submission order. Wide and dashed lines are expanded here (glLineWidth > 1 is
// not portable), and every line segment is a capsule antialiased analytically in the fragment
// shader: coverage = clamp(half_width + 0.5 - distance_to_segment, 0, 1). That gives round caps
// and joins and costs no extra samples (docs/rendering-stack.md: MSAA on a 3.7 Mpx target dominates).
//
// Coordinates: pixels, origin at the top-left corner of the image, y down; pixel (i, j) covers
// [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5).
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "tres/render/text.hpp"

namespace tres::render {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};
[[nodiscard]] constexpr Color rgb(std::uint32_t hex, std::uint8_t alpha = 255) noexcept {
  return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8), static_cast<std::uint8_t>(hex),
          alpha};
}

struct Point {
  double x = 0.0, y = 0.0;  ///< px
};

struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  ///< px, x0 <= x1, y0 <= y1
  [[nodiscard]] double width() const noexcept { return x1 - x0; }
  [[nodiscard]] double height() const noexcept { return y1 - y0; }
  [[nodiscard]] bool contains(Point p) const noexcept { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  [[nodiscard]] bool overlaps(const Rect& o) const noexcept { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  [[nodiscard]] Rect grown(double d) const noexcept { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
};

/// A line's look. `dash` lists on/off lengths in px (empty: solid), starting with "on".
struct Stroke {
  double width_px = 1.0;
  Color color{};
  std::vector<double> dash{};
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kBaseline, kTop, kMiddle, kBottom };

struct TextStyle {
  int size_px = 20;
  Color color{};
  FontStyle font = FontStyle::kRegular;
  HAlign halign = HAlign::kLeft;
  VAlign valign = VAlign::kBaseline;
};

/// One vertex as the shader sees it (see renderer.cpp for the meaning of `shape`).
struct Vertex {
  float x, y;             ///< position, px
  float shape[4];         ///< segment: a.x a.y b.x b.y; glyph: atlas x y, quad x y
  float half_width;       ///< segment half width, px
  float mode;             ///< 0 fill, 1 antialiased segment, 2 glyph
  float clip[4];          ///< x0 y0 x1 y1 px; fragments outside are discarded
  std::uint8_t color[4];  ///< straight-alpha RGBA
};

class DrawList {
 public:
  /// Fragments outside `r` are discarded until the next set_clip / clear_clip.
  void set_clip(const Rect& r) noexcept;
  void clear_clip() noexcept;

  void fill_triangle(Point a, Point b, Point c, Color color);
  void fill_rect(const Rect& r, Color color);
  /// A convex polygon, fanned from its first vertex.
  void fill_convex(std::span<const Point> polygon, Color color);
  /// An antialiased capsule from a to b, `width_px` wide (round caps).
  void segment(Point a, Point b, double width_px, Color color);
  /// An antialiased disc.
  void dot(Point centre, double radius_px, Color color);
  void rect_outline(const Rect& r, double width_px, Color color);
  /// A polyline; a point with a NaN coordinate breaks it. Dashes run continuously across
  /// vertices (the pattern does not restart at each point).
  void polyline(std::span<const Point> points, const Stroke& stroke);

  /// Draws one line of text; returns its box (advance x ascent+descent) in px. The anchor is
  /// rounded to whole pixels so glyphs land on the pixel grid.
  Rect text(TextEngine& engine, Point anchor, std::string_view utf8, const TextStyle& style);
  /// The box text() would fill, without drawing.
  [[nodiscard]] static Rect text_box(TextEngine& engine, Point anchor, std::string_view utf8, const TextStyle& style);

  [[nodiscard]] const std::vector<Vertex>& geometry() const noexcept { return geometry_; }
  [[nodiscard]] const std::vector<Vertex>& glyphs() const noexcept { return glyphs_; }
  void clear() noexcept;

 private:
  void push(std::vector<Vertex>& out, Point p, const float shape[4], float half_width, float mode, Color color);

  std::vector<Vertex> geometry_;  ///< fills and segments, drawn first
  std::vector<Vertex> glyphs_;    ///< text quads, drawn last (after any MSAA resolve)
  float clip_[4] = {-1e9F, -1e9F, 1e9F, 1e9F};
};

}  // namespace tres::render
