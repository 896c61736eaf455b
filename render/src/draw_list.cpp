#include "tres/render/draw_list.hpp"

#include <cmath>
#include <cstddef>

namespace tres::render {
namespace {
constexpr float kModeFill = 0.0F;
constexpr float kModeSegment = 1.0F;
constexpr float kModeGlyph = 2.0F;
constexpr double kFeatherPx = 1.0;  // the capsule quad extends this far past the edge for AA
// A sheet holds some 40,000 vertices. Growing by doubling from nothing copies them a dozen
// times into fresh pages (2,500 page faults, about 8 ms on a cold sheet); one reservation of
// this size (3.9 MB of address space, of which only the pages written are ever backed) gives
// each vertex one home.
constexpr std::size_t kFirstReserve = 65536;

bool finite(Point p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

void DrawList::set_clip(const Rect& r) noexcept {
  clip_[0] = static_cast<float>(r.x0);
  clip_[1] = static_cast<float>(r.y0);
  clip_[2] = static_cast<float>(r.x1);
  clip_[3] = static_cast<float>(r.y1);
}

void DrawList::clear_clip() noexcept {
  clip_[0] = clip_[1] = -1e9F;
  clip_[2] = clip_[3] = 1e9F;
}

void DrawList::clear() noexcept {
  geometry_.clear();
  glyphs_.clear();
  clear_clip();
}

void DrawList::push(std::vector<Vertex>& out, Point p, const float shape[4], float half_width, float mode,
                    Color color) {
  Vertex v{};
  v.x = static_cast<float>(p.x);
  v.y = static_cast<float>(p.y);
  for (int i = 0; i < 4; ++i) {
    v.shape[i] = shape[i];
    v.clip[i] = clip_[i];
  }
  v.half_width = half_width;
  v.mode = mode;
  v.color[0] = color.r;
  v.color[1] = color.g;
  v.color[2] = color.b;
  v.color[3] = color.a;
  if (out.capacity() == 0) out.reserve(kFirstReserve);
  out.push_back(v);
}

void DrawList::fill_triangle(Point a, Point b, Point c, Color color) {
  constexpr float none[4] = {0, 0, 0, 0};
  push(geometry_, a, none, 0.0F, kModeFill, color);
  push(geometry_, b, none, 0.0F, kModeFill, color);
  push(geometry_, c, none, 0.0F, kModeFill, color);
}

void DrawList::fill_rect(const Rect& r, Color color) {
  fill_triangle({r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, color);
  fill_triangle({r.x0, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}, color);
}

void DrawList::fill_convex(std::span<const Point> polygon, Color color) {
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) fill_triangle(polygon[0], polygon[i], polygon[i + 1], color);
}

void DrawList::segment(Point a, Point b, double width_px, Color color) {
  if (!finite(a) || !finite(b) || width_px <= 0.0) return;
  const double half = 0.5 * width_px;
  double dx = b.x - a.x;
  double dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (len > 1e-9) {
    dx /= len;
    dy /= len;
  } else {
    dx = 1.0;
    dy = 0.0;
  }
  const double e = half + kFeatherPx;
  const double nx = -dy * e;
  const double ny = dx * e;
  const Point a0{a.x - dx * e + nx, a.y - dy * e + ny};
  const Point a1{a.x - dx * e - nx, a.y - dy * e - ny};
  const Point b0{b.x + dx * e + nx, b.y + dy * e + ny};
  const Point b1{b.x + dx * e - nx, b.y + dy * e - ny};
  const float shape[4] = {static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(b.x),
                          static_cast<float>(b.y)};
  const auto hw = static_cast<float>(half);
  push(geometry_, a0, shape, hw, kModeSegment, color);
  push(geometry_, a1, shape, hw, kModeSegment, color);
  push(geometry_, b0, shape, hw, kModeSegment, color);
  push(geometry_, a1, shape, hw, kModeSegment, color);
  push(geometry_, b1, shape, hw, kModeSegment, color);
  push(geometry_, b0, shape, hw, kModeSegment, color);
}

void DrawList::dot(Point centre, double radius_px, Color color) { segment(centre, centre, 2.0 * radius_px, color); }

void DrawList::rect_outline(const Rect& r, double width_px, Color color) {
  segment({r.x0, r.y0}, {r.x1, r.y0}, width_px, color);
  segment({r.x1, r.y0}, {r.x1, r.y1}, width_px, color);
  segment({r.x1, r.y1}, {r.x0, r.y1}, width_px, color);
  segment({r.x0, r.y1}, {r.x0, r.y0}, width_px, color);
}

void DrawList::polyline(std::span<const Point> points, const Stroke& stroke) {
  if (stroke.dash.empty()) {
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (finite(points[i - 1]) && finite(points[i])) segment(points[i - 1], points[i], stroke.width_px, stroke.color);
    }
    return;
  }
  double pattern = 0.0;
  for (const double d : stroke.dash) pattern += d;
  if (pattern <= 0.0) return;
  std::size_t dash_index = 0;
  double left_in_dash = stroke.dash[0];  // length still to go in the current on/off piece
  for (std::size_t i = 1; i < points.size(); ++i) {
    Point a = points[i - 1];
    const Point b = points[i];
    if (!finite(a) || !finite(b)) continue;
    double remaining = std::hypot(b.x - a.x, b.y - a.y);
    if (remaining <= 0.0) continue;
    const double ux = (b.x - a.x) / remaining;
    const double uy = (b.y - a.y) / remaining;
    while (remaining > 0.0) {
      const double step = std::min(remaining, left_in_dash);
      const Point next{a.x + ux * step, a.y + uy * step};
      if (dash_index % 2 == 0) segment(a, next, stroke.width_px, stroke.color);
      a = next;
      remaining -= step;
      left_in_dash -= step;
      if (left_in_dash <= 1e-9) {
        dash_index = (dash_index + 1) % stroke.dash.size();
        left_in_dash = stroke.dash[dash_index];
      }
    }
  }
}

namespace {
Point aligned_origin(const TextLayout& layout, Point anchor, const TextStyle& style) {
  double x = anchor.x;
  if (style.halign == HAlign::kCenter) x -= 0.5 * layout.advance;
  if (style.halign == HAlign::kRight) x -= layout.advance;
  double y = anchor.y;
  switch (style.valign) {
    case VAlign::kBaseline:
      break;
    case VAlign::kTop:
      y += layout.ascent;
      break;
    case VAlign::kMiddle:
      y += 0.5 * (layout.ascent - layout.descent);
      break;
    case VAlign::kBottom:
      y -= layout.descent;
      break;
  }
  return {std::round(x), std::round(y)};
}
}  // namespace

Rect DrawList::text_box(TextEngine& engine, Point anchor, std::string_view utf8, const TextStyle& style) {
  const TextLayout layout = engine.layout(utf8, style.size_px, style.font);
  const Point o = aligned_origin(layout, anchor, style);
  return {o.x, o.y - layout.ascent, o.x + layout.advance, o.y + layout.descent};
}

Rect DrawList::text(TextEngine& engine, Point anchor, std::string_view utf8, const TextStyle& style) {
  const TextLayout layout = engine.layout(utf8, style.size_px, style.font);
  const Point o = aligned_origin(layout, anchor, style);
  for (const PlacedGlyph& g : layout.glyphs) {
    const double qx = o.x + g.x;
    const double qy = o.y + g.y;
    const float shape[4] = {static_cast<float>(g.atlas_x), static_cast<float>(g.atlas_y), static_cast<float>(qx),
                            static_cast<float>(qy)};
    const Point p00{qx, qy};
    const Point p10{qx + g.width, qy};
    const Point p01{qx, qy + g.height};
    const Point p11{qx + g.width, qy + g.height};
    push(glyphs_, p00, shape, 0.0F, kModeGlyph, style.color);
    push(glyphs_, p10, shape, 0.0F, kModeGlyph, style.color);
    push(glyphs_, p11, shape, 0.0F, kModeGlyph, style.color);
    push(glyphs_, p00, shape, 0.0F, kModeGlyph, style.color);
    push(glyphs_, p11, shape, 0.0F, kModeGlyph, style.color);
    push(glyphs_, p01, shape, 0.0F, kModeGlyph, style.color);
  }
  return {o.x, o.y - layout.ascent, o.x + layout.advance, o.y + layout.descent};
}

}  // namespace tres::render
