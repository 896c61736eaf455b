#include "tres/render/plot.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace tres::render {

double nice_number(double x, bool round) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);
  double nice = 10.0;
  if (round) {
    if (fraction < 1.5) {
      nice = 1.0;
    } else if (fraction < 3.0) {
      nice = 2.0;
    } else if (fraction < 7.0) {
      nice = 5.0;
    }
  } else {
    if (fraction <= 1.0) {
      nice = 1.0;
    } else if (fraction <= 2.0) {
      nice = 2.0;
    } else if (fraction <= 5.0) {
      nice = 5.0;
    }
  }
  return nice * std::pow(10.0, exponent);
}

namespace {
Ticks heckbert(double lo, double hi, int target) {
  if (!(hi > lo)) {  // a flat series: open a unit around it
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 2);
  const double range = nice_number(hi - lo, false);
  Ticks t;
  t.step = nice_number(range / (target - 1), true);
  t.lo = std::floor(lo / t.step) * t.step;
  t.hi = std::ceil(hi / t.step) * t.step;
  t.decimals = std::max(static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)), 0);
  return t;
}
}  // namespace

Ticks loose_ticks(double lo, double hi, int target) {
  Ticks t = heckbert(lo, hi, target);
  const int n = static_cast<int>(std::lround((t.hi - t.lo) / t.step));
  for (int i = 0; i <= n; ++i) t.values.push_back(t.lo + i * t.step);
  return t;
}

Ticks inner_ticks(double lo, double hi, int target) {
  Ticks t = heckbert(lo, hi, target);
  const double first = std::ceil(lo / t.step - 1e-9) * t.step;
  for (double v = first; v <= hi + 1e-9 * t.step; v += t.step)
    t.values.push_back(std::abs(v) < 1e-12 * t.step ? 0.0 : v);
  t.lo = lo;
  t.hi = hi;
  return t;
}

std::string format_number(double value, int decimals) {
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.front() == '-') {
    if (s.find_first_not_of("-0.") == std::string::npos) return s.substr(1);  // "-0.0" -> "0.0"
    return "\u2212" + s.substr(1);
  }
  return s;
}

Axes::Axes(const Rect& frame_px, double x_lo, double x_hi, double y_lo, double y_hi, bool y_down)
    : frame_(frame_px), x_lo_(x_lo), x_hi_(x_hi), y_lo_(y_lo), y_hi_(y_hi), y_down_(y_down) {}

Point Axes::to_px(double x, double y) const noexcept {
  const double fx = (x - x_lo_) / (x_hi_ - x_lo_);
  const double fy = (y - y_lo_) / (y_hi_ - y_lo_);
  return {frame_.x0 + fx * frame_.width(),
          y_down_ ? frame_.y0 + fy * frame_.height() : frame_.y1 - fy * frame_.height()};
}

PlotStyle PlotStyle::for_dpi(double dpi) {
  PlotStyle s;
  const double k = dpi / 200.0;
  s.px_per_pt = dpi / 72.0;
  s.tick_font_px = std::max(8, static_cast<int>(std::lround(8.0 * s.px_per_pt)));
  s.label_font_px = std::max(9, static_cast<int>(std::lround(9.0 * s.px_per_pt)));
  s.title_font_px = std::max(10, static_cast<int>(std::lround(10.0 * s.px_per_pt)));
  s.frame_width_px = std::max(1.0, 2.0 * k);
  s.grid_width_px = std::max(1.0, 1.0 * k);
  s.tick_length_px = 9.0 * k;
  return s;
}

void draw_grid(DrawList& list, const Axes& axes, const AxisDecor& decor, const PlotStyle& style) {
  if (!decor.grid) return;
  const Rect& f = axes.frame();
  for (const double x : decor.x_ticks.values) {
    const double px = axes.to_px(x, axes.y_lo()).x;
    list.segment({px, f.y0}, {px, f.y1}, style.grid_width_px, style.grid_color);
  }
  for (const double y : decor.y_ticks.values) {
    const double py = axes.to_px(axes.x_lo(), y).y;
    list.segment({f.x0, py}, {f.x1, py}, style.grid_width_px, style.grid_color);
  }
}

void draw_frame(DrawList& list, TextEngine& text, const Axes& axes, const AxisDecor& decor, const PlotStyle& style) {
  const Rect& f = axes.frame();
  list.clear_clip();
  list.rect_outline(f, style.frame_width_px, style.frame_color);
  const TextStyle tick_style{
      .size_px = style.tick_font_px, .color = style.text_color, .halign = HAlign::kCenter, .valign = VAlign::kTop};
  const double gap = style.tick_length_px * 0.6;
  for (const double x : decor.x_ticks.values) {
    const double px = axes.to_px(x, axes.y_lo()).x;
    list.segment({px, f.y1}, {px, f.y1 - style.tick_length_px}, style.frame_width_px * 0.75, style.frame_color);
    if (decor.x_tick_labels) list.text(text, {px, f.y1 + gap}, format_number(x, decor.x_ticks.decimals), tick_style);
  }
  double widest = 0.0;
  TextStyle ytick = tick_style;
  ytick.halign = HAlign::kRight;
  ytick.valign = VAlign::kMiddle;
  for (const double y : decor.y_ticks.values) {
    const double py = axes.to_px(axes.x_lo(), y).y;
    list.segment({f.x0, py}, {f.x0 + style.tick_length_px, py}, style.frame_width_px * 0.75, style.frame_color);
    const Rect box = list.text(text, {f.x0 - gap, py}, format_number(y, decor.y_ticks.decimals), ytick);
    widest = std::max(widest, box.width());
  }
  const TextStyle label{
      .size_px = style.label_font_px, .color = style.text_color, .halign = HAlign::kCenter, .valign = VAlign::kTop};
  if (!decor.x_label.empty()) {
    const double below = decor.x_tick_labels ? gap + style.tick_font_px * 1.25 : gap;
    list.text(text, {0.5 * (f.x0 + f.x1), f.y1 + below}, decor.x_label, label);
  }
  Rect y_label_box{f.x0, f.y0, f.x0, f.y0};
  if (!decor.y_label.empty()) {
    // Horizontal label above the tick labels, left of the frame: rotated text is avoided so
    // glyphs stay on the pixel grid.
    TextStyle yl = label;
    yl.halign = HAlign::kLeft;
    yl.valign = VAlign::kBottom;
    y_label_box = list.text(text, {f.x0 - gap - widest, f.y0 - 0.35 * style.label_font_px}, decor.y_label, yl);
  }
  if (!decor.title.empty()) {
    const TextStyle title{.size_px = style.title_font_px,
                          .color = style.text_color,
                          .font = FontStyle::kBold,
                          .halign = HAlign::kRight,
                          .valign = VAlign::kBottom};
    Point anchor{f.x1, f.y0 - 0.35 * style.label_font_px};
    // A narrow frame: the title goes one line above the y label rather than over it.
    if (DrawList::text_box(text, anchor, decor.title, title).grown(0.3 * style.label_font_px).overlaps(y_label_box)) {
      anchor.y = y_label_box.y0 - 0.25 * style.label_font_px;
    }
    list.text(text, anchor, decor.title, title);
  }
}

void plot_series(DrawList& list, const Axes& axes, std::span<const double> x, std::span<const double> y,
                 const Stroke& stroke, double break_jump) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<Point> pts;
  pts.reserve(n + 8);
  const Point gap{std::numeric_limits<double>::quiet_NaN(), 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && std::abs(y[i] - y[i - 1]) > break_jump) pts.push_back(gap);
    pts.push_back(std::isfinite(x[i]) && std::isfinite(y[i]) ? axes.to_px(x[i], y[i]) : gap);
  }
  list.set_clip(axes.frame());
  list.polyline(pts, stroke);
  list.clear_clip();
}

namespace {
/// draw_legend's proportions, in its font's size.
struct LegendMetrics {
  explicit LegendMetrics(const PlotStyle& style)
      : size(style.tick_font_px), sample(2.6 * size), pad(0.45 * size), row(1.3 * size) {}
  int size;
  double sample, pad, row;
};
}  // namespace

Point legend_size(TextEngine& text, std::span<const LegendEntry> entries, const PlotStyle& style) {
  const LegendMetrics m(style);
  double widest = 0.0;
  for (const auto& e : entries) widest = std::max(widest, static_cast<double>(text.measure(e.label, m.size)));
  return {m.pad * 3 + m.sample + widest, m.pad * 2 + m.row * static_cast<double>(entries.size())};
}

namespace {
/// The length of segment a-b inside `box` (Liang-Barsky clipping), px.
double length_inside(Point a, Point b, const Rect& box) {
  double t0 = 0.0;
  double t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double p0[2] = {a.x, a.y};
  const double lo[2] = {box.x0, box.y0};
  const double hi[2] = {box.x1, box.y1};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (p0[k] < lo[k] || p0[k] > hi[k]) return 0.0;
      continue;
    }
    double e0 = (lo[k] - p0[k]) / d[k];
    double e1 = (hi[k] - p0[k]) / d[k];
    if (e0 > e1) std::swap(e0, e1);
    t0 = std::max(t0, e0);
    t1 = std::min(t1, e1);
    if (t0 >= t1) return 0.0;
  }
  return (t1 - t0) * std::hypot(d[0], d[1]);
}
}  // namespace

Point legend_place(const Axes& axes, Point size, double inset, std::span<const double> x,
                   std::span<const LegendAvoid> series) {
  const Rect& f = axes.frame();
  const Point top{f.x1 - inset, f.y0 + inset};
  const Point bottom{f.x1 - inset, f.y1 - inset - size.y};
  const auto hidden = [&](Point top_right) {
    const Rect box{top_right.x - size.x, top_right.y, top_right.x, top_right.y + size.y};
    double length = 0.0;
    for (const LegendAvoid& s : series) {
      for (std::size_t i = 1; i < std::min(x.size(), s.y.size()); ++i) {
        const double x0 = x[i - 1], y0 = s.y[i - 1], x1 = x[i], y1 = s.y[i];
        if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) continue;
        if (std::abs(y1 - y0) > s.break_jump) continue;
        length += length_inside(axes.to_px(x0, y0), axes.to_px(x1, y1), box);
      }
    }
    return length;
  };
  return hidden(bottom) < hidden(top) ? bottom : top;
}

Rect draw_legend(DrawList& list, TextEngine& text, Point top_right, std::span<const LegendEntry> entries,
                 const PlotStyle& style) {
  const LegendMetrics m(style);
  const int size = m.size;
  const double sample = m.sample;
  const double pad = m.pad;
  const double row = m.row;
  const Point wh = legend_size(text, entries, style);
  const double w = wh.x;
  const double h = wh.y;
  const Rect box{top_right.x - w, top_right.y, top_right.x, top_right.y + h};
  list.fill_rect(box, rgb(0xFFFFFF, 235));
  list.rect_outline(box, style.grid_width_px, rgb(0xA0A0A0));
  const TextStyle ts{.size_px = size, .color = style.text_color, .valign = VAlign::kMiddle};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double cy = box.y0 + pad + row * (static_cast<double>(i) + 0.5);
    const Point line[2] = {{box.x0 + pad, cy}, {box.x0 + pad + sample, cy}};
    list.polyline(line, entries[i].stroke);
    list.text(text, {box.x0 + 2 * pad + sample, cy}, entries[i].label, ts);
  }
  return box;
}

void draw_event_markers(DrawList& list, TextEngine& text, const Axes& axes,
                        std::span<const std::pair<std::string, double>> events, const PlotStyle& style) {
  const Rect& f = axes.frame();
  // Merge events that fall within 3 px of each other under one label.
  std::vector<std::pair<std::string, double>> merged;
  for (const auto& [name, t] : events) {
    if (t < axes.x_lo() || t > axes.x_hi()) continue;
    const double px = axes.to_px(t, 0.0).x;
    if (!merged.empty() && std::abs(axes.to_px(merged.back().second, 0.0).x - px) < 3.0) {
      merged.back().first += ", " + name;
    } else {
      merged.emplace_back(name, t);
    }
  }
  const Color color = rgb(0x6A6A6A);
  const Stroke dashed{.width_px = style.grid_width_px * 1.5,
                      .color = color,
                      .dash = {8.0 * style.grid_width_px, 6.0 * style.grid_width_px}};
  const int size = std::max(8, style.tick_font_px - 3);
  const TextStyle ts{.size_px = size, .color = color, .valign = VAlign::kTop};
  std::vector<Rect> placed;
  for (const auto& [name, t] : merged) {
    const double px = axes.to_px(t, 0.0).x;
    const Point line[2] = {{px, f.y0}, {px, f.y1}};
    list.polyline(line, dashed);
    // Label right of the line, in the first row (from the top) where it overlaps nothing.
    for (int rowi = 0; rowi < 8; ++rowi) {
      const Point anchor{px + 0.3 * size, f.y0 + 0.25 * size + rowi * 1.15 * size};
      const Rect box = DrawList::text_box(text, anchor, name, ts).grown(0.15 * size);
      const bool clash = std::any_of(placed.begin(), placed.end(), [&](const Rect& r) { return r.overlaps(box); });
      if (!clash || rowi == 7) {
        list.fill_rect(box, rgb(0xFFFFFF, 220));
        list.text(text, anchor, name, ts);
        placed.push_back(box);
        break;
      }
    }
  }
}

std::vector<double> unwrap_deg(std::span<const double> deg) {
  std::vector<double> out(deg.begin(), deg.end());
  double offset = 0.0;
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (!std::isfinite(deg[i]) || !std::isfinite(deg[i - 1])) {
      out[i] = deg[i] + offset;
      continue;
    }
    const double d = deg[i] - deg[i - 1];
    if (d > 180.0) offset -= 360.0;
    if (d < -180.0) offset += 360.0;
    out[i] = deg[i] + offset;
  }
  return out;
}

}  // namespace tres::render
