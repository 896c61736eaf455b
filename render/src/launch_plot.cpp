// The launch-instant figure (launch_plot.hpp): the margin of each run against its ejection
// instant, one stacked panel per run, in the style of the sweep pages (sweep_plot.cpp).
#include "tres/render/launch_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/version.hpp"

namespace tres::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The sweep pages' outcome colours (sweep_plot.cpp): its scatter's success and failure marks;
// the shading is its success cell colour halfway to white, light enough for the marks and the
// grid to read over it. The margin's line is the success map's margin contour colour.
constexpr Color kSuccessMark = rgb(0x3C9A3A);
constexpr Color kFailureMark = rgb(0xC8372D);
constexpr Color kShade = rgb(0xCFE9CC);
constexpr Color kMarginLine = rgb(0x1F4E99);
constexpr Color kZeroLine = rgb(0x101010);
constexpr Color kMarkOutline = rgb(0x202020);
constexpr Color kNote = rgb(0x505050);

int px_round(double v) { return static_cast<int>(std::lround(v)); }

/// Lengths given for 200 dpi, at `dpi`.
double scaled(double px200, double dpi) { return px200 * dpi / 200.0; }

/// Where the header's parts go (launch_layout reserves them, launch_figure fills them).
struct HeaderRows {
  double title_top = 0.0, note_top = 0.0, legend_top = 0.0, first_frame_top = 0.0;
  int note_lines = 0;  ///< reserved: 0 without a note, else 2
  double note_line_px = 0.0;
};
HeaderRows header_rows(const LaunchFigureData& data, const PlotStyle& style, double dpi) {
  HeaderRows h;
  h.title_top = scaled(50, dpi);
  h.note_top = scaled(100, dpi);
  h.note_lines = data.note.empty() ? 0 : 2;
  h.note_line_px = 1.3 * style.tick_font_px;
  h.legend_top = h.note_top + h.note_lines * h.note_line_px + (h.note_lines > 0 ? scaled(24, dpi) : 0.0);
  // Below the legend: the first panel's title row (drawn above its frame).
  h.first_frame_top = h.legend_top + 1.2 * style.label_font_px + scaled(75, dpi);
  return h;
}

/// 0 and the finite margins of one series, as [lo, hi]; lo > hi when it has none.
std::pair<double, double> margin_span(const LaunchSeries& s) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& i : s.instants) {
    if (!std::isfinite(i.margin_ft) || !std::isfinite(i.start_s)) continue;
    lo = std::min({lo, i.margin_ft, 0.0});
    hi = std::max({hi, i.margin_ft, 0.0});
  }
  return {lo, hi};
}

/// The axis range around [lo, hi]: a little room below the lowest point and more above the
/// highest, where the panel's "N of M succeed" sits; whole ticks.
Ticks margin_ticks(double lo, double hi) {
  if (!(hi > lo)) return loose_ticks(-1.0, 1.0, 5);
  const double span = hi - lo;
  return loose_ticks(lo - 0.08 * span, hi + 0.18 * span, 5);
}

struct Counted {
  int judged = 0, succeeded = 0, no_margin = 0, no_start = 0;
};
Counted count(const LaunchSeries& s) {
  Counted c;
  for (const auto& i : s.instants) {
    if (!std::isfinite(i.start_s)) {
      ++c.no_start;
      continue;
    }
    ++c.judged;
    c.succeeded += launch_counts_as_success(i) ? 1 : 0;
    c.no_margin += std::isfinite(i.margin_ft) ? 0 : 1;
  }
  return c;
}

/// A filled mark with a thin dark rim; a ring (white centre) for an instant without a margin.
void mark(DrawList& list, Point p, double radius_px, Color fill, bool ring) {
  list.dot(p, radius_px + 0.2 * radius_px, kMarkOutline);
  list.dot(p, radius_px, fill);
  if (ring) list.dot(p, 0.45 * radius_px, rgb(0xFFFFFF));
}

void draw_header(DrawList& list, TextEngine& text, const LaunchFigureData& data, const LaunchLayout& layout,
                 const PlotStyle& style, double dpi, bool any_ring) {
  const HeaderRows rows = header_rows(data, style, dpi);
  const double left = layout.panels.empty() ? scaled(170, dpi) : layout.panels.front().frame.x0;
  const double right = layout.width_px - scaled(60, dpi);
  const int title_px = px_round(12.0 * style.px_per_pt);
  list.text(text, {left, rows.title_top}, data.title.empty() ? "Launch instant" : data.title,
            {.size_px = title_px, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop});
  if (rows.note_lines > 0) {
    std::vector<std::string> lines = wrap_text(text, data.note, style.tick_font_px, right - left);
    if (lines.size() > 2) {  // the layout holds two lines: the second ends in an ellipsis
      std::string second = lines[1];
      while (!second.empty() && text.measure(second + " \u2026", style.tick_font_px) > right - left) {
        const auto space = second.rfind(' ');
        second.erase(space == std::string::npos ? 0 : space);
      }
      lines = {lines[0], second + " \u2026"};
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
      list.text(text, {left, rows.note_top + static_cast<double>(i) * rows.note_line_px}, lines[i],
                {.size_px = style.tick_font_px, .color = kNote, .valign = VAlign::kTop});
    }
  }
  // The legend: marks, shading, the line, and the ring when some instant has no margin.
  const int size = style.label_font_px;
  const double sw = 1.2 * size, r = layout.marker_radius_px;
  const double cy = rows.legend_top + 0.5 * sw;
  double x = left;
  const TextStyle ts{.size_px = size, .color = style.text_color, .valign = VAlign::kMiddle};
  const auto label = [&](double sample_w, const std::string& s) {
    x += sample_w + 0.4 * size;
    x = list.text(text, {x, cy}, s, ts).x1 + 1.2 * size;
  };
  mark(list, {x + 0.5 * sw, cy}, r, kSuccessMark, false);
  label(sw, "success");
  mark(list, {x + 0.5 * sw, cy}, r, kFailureMark, false);
  label(sw, "failure");
  list.fill_rect({x, rows.legend_top, x + sw, rows.legend_top + sw}, kShade);
  list.rect_outline({x, rows.legend_top, x + sw, rows.legend_top + sw}, 1.0, rgb(0x808080));
  label(sw, "around a successful instant (\u00b1 half the spacing)");
  list.segment({x, cy}, {x + 2.2 * sw, cy}, 2.0 * style.grid_width_px, kMarginLine);
  label(2.2 * sw, "margin");
  if (any_ring) {
    mark(list, {x + 0.5 * sw, cy}, r, kFailureMark, true);
    label(sw, "no margin (failure)");
  }
}

/// One panel: shading, grid, zero line, the margin's line, the marks, the frame and the count.
void draw_panel(DrawList& list, TextEngine& text, const LaunchFigureData& data, const LaunchLayout& layout,
                const PlotStyle& style, std::size_t p) {
  const LaunchSeries& s = data.series[p];
  const LaunchPanelLayout& panel = layout.panels[p];
  const Rect& f = panel.frame;
  const bool last = p + 1 == layout.panels.size();
  const Axes axes(f, 0.0, layout.period_s, panel.y_ticks.lo, panel.y_ticks.hi);
  std::string x_label;
  if (last) {
    x_label = !data.x_label.empty()
                  ? data.x_label
                  : fmt::format("ejection instant T\u2080 (s into the manoeuvre; period P = {:g} s)", layout.period_s);
  }
  const AxisDecor decor{.title = !s.label.empty() ? s.label : (!s.run.empty() ? "run " + s.run : ""),
                        .x_label = x_label,
                        .y_label = "margin (ft)",
                        .x_ticks = layout.x_ticks,
                        .y_ticks = panel.y_ticks,
                        .x_tick_labels = last};
  list.set_clip(f);
  for (const LaunchInterval& iv : launch_success_intervals(s, layout.period_s)) {
    list.fill_rect({layout.x_px(iv.lo_s), f.y0, layout.x_px(iv.hi_s), f.y1}, kShade);
  }
  list.clear_clip();
  draw_grid(list, axes, decor, style);
  list.set_clip(f);
  list.segment({f.x0, layout.y_px(p, 0.0)}, {f.x1, layout.y_px(p, 0.0)}, style.frame_width_px, kZeroLine);
  list.clear_clip();

  std::vector<LaunchInstant> sorted;
  for (const auto& i : s.instants)
    if (std::isfinite(i.start_s)) sorted.push_back(i);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const LaunchInstant& a, const LaunchInstant& b) { return a.start_s < b.start_s; });
  std::vector<double> xs, ys;
  for (const auto& i : sorted) {
    xs.push_back(i.start_s);
    ys.push_back(std::isfinite(i.margin_ft) ? i.margin_ft : kNaN);
  }
  plot_series(list, axes, xs, ys, {.width_px = 2.0 * style.grid_width_px, .color = kMarginLine});
  draw_frame(list, text, axes, decor, style);
  // The marks over the frame: T0 = 0 sits on its left edge, and a mark stays whole there.
  const double r = layout.marker_radius_px;
  list.set_clip(f.grown(r + 3.0));
  for (const auto& i : sorted) {
    const bool judged = std::isfinite(i.margin_ft);
    const Point at{layout.x_px(i.start_s), judged ? layout.y_px(p, i.margin_ft) : f.y1};
    mark(list, at, r, launch_counts_as_success(i) ? kSuccessMark : kFailureMark, !judged);
  }
  list.clear_clip();

  const Counted c = count(s);
  const TextStyle ts{
      .size_px = style.label_font_px, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop};
  const Point anchor{f.x0 + 0.6 * style.label_font_px, f.y0 + 0.45 * style.label_font_px};
  const std::string n_of_m = fmt::format("{} of {} succeed", c.succeeded, c.judged);
  list.fill_rect(DrawList::text_box(text, anchor, n_of_m, ts).grown(0.25 * style.label_font_px), rgb(0xFFFFFF, 225));
  list.text(text, anchor, n_of_m, ts);
}

std::vector<std::string> warnings_of(const LaunchFigureData& data) {
  std::vector<std::string> out;
  for (const auto& s : data.series) {
    const Counted c = count(s);
    if (c.no_margin > 0) {
      out.push_back(fmt::format("run {}: {} instant(s) without a margin, drawn as failures on the axis' bottom", s.run,
                                c.no_margin));
    }
    if (c.no_start > 0) {
      out.push_back(fmt::format("run {}: {} instant(s) without a start time left out", s.run, c.no_start));
    }
  }
  return out;
}

}  // namespace

bool launch_counts_as_success(const LaunchInstant& instant) {
  return instant.success && std::isfinite(instant.margin_ft);
}

std::vector<LaunchInterval> launch_success_intervals(const LaunchSeries& series, double period_s) {
  std::vector<LaunchInterval> parts;
  if (series.instants.empty() || !(period_s > 0.0) || !std::isfinite(period_s)) return parts;
  const double h = period_s / static_cast<double>(series.instants.size());
  for (const auto& i : series.instants) {
    if (!launch_counts_as_success(i) || !std::isfinite(i.start_s)) continue;
    // The interval and its copies one period either side, each cut to [0, P].
    for (const double shift : {-period_s, 0.0, period_s}) {
      const double lo = std::max(0.0, i.start_s - 0.5 * h + shift);
      const double hi = std::min(period_s, i.start_s + 0.5 * h + shift);
      if (hi > lo) parts.push_back({lo, hi});
    }
  }
  std::sort(parts.begin(), parts.end(),
            [](const LaunchInterval& a, const LaunchInterval& b) { return a.lo_s < b.lo_s; });
  std::vector<LaunchInterval> merged;
  const double touch = 1e-9 * period_s;  // k h + h/2 and (k + 1) h - h/2 differ by rounding only
  for (const auto& iv : parts) {
    if (!merged.empty() && iv.lo_s <= merged.back().hi_s + touch) {
      merged.back().hi_s = std::max(merged.back().hi_s, iv.hi_s);
    } else {
      merged.push_back(iv);
    }
  }
  return merged;
}

double LaunchLayout::x_px(double start_s) const noexcept {
  if (panels.empty()) return kNaN;
  const Rect& f = panels.front().frame;
  return f.x0 + start_s / period_s * f.width();
}

double LaunchLayout::y_px(std::size_t panel, double margin_ft) const noexcept {
  if (panel >= panels.size()) return kNaN;
  const LaunchPanelLayout& p = panels[panel];
  return p.frame.y1 - (margin_ft - p.y_ticks.lo) / (p.y_ticks.hi - p.y_ticks.lo) * p.frame.height();
}

LaunchLayout launch_layout(const LaunchFigureData& data, double dpi) {
  if (!(data.period_s > 0.0) || !std::isfinite(data.period_s)) {
    throw InputError("launch figure", "period_s",
                     fmt::format("{} s: the period must be a finite number of seconds > 0", data.period_s));
  }
  if (!(dpi >= 50.0 && dpi <= 1200.0)) {
    throw InputError("launch figure", "dpi", fmt::format("{}: expected 50 to 1200", dpi));
  }
  const PlotStyle style = PlotStyle::for_dpi(dpi);
  const HeaderRows rows = header_rows(data, style, dpi);
  LaunchLayout out;
  out.width_px = px_round(8.5 * dpi);
  out.period_s = data.period_s;
  out.x_ticks = inner_ticks(0.0, data.period_s, 8);
  out.marker_radius_px = scaled(8.0, dpi);
  const double left = scaled(170, dpi), right = out.width_px - scaled(60, dpi);
  const double panel_h = scaled(440, dpi), gap = scaled(75, dpi);

  // The shared range, and whether every panel with a margin spans at least a third of it.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : data.series) {
    const auto [a, b] = margin_span(s);
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  }
  out.shared_y = true;
  for (const auto& s : data.series) {
    const auto [a, b] = margin_span(s);
    if (a <= b && 3.0 * (b - a) < hi - lo) out.shared_y = false;
  }
  double y = rows.first_frame_top;
  for (const auto& s : data.series) {
    const auto [a, b] = margin_span(s);
    const Ticks own = out.shared_y || !(a <= b) ? margin_ticks(lo, hi) : margin_ticks(a, b);
    out.panels.push_back({{left, y, right, y + panel_h}, own});
    y += panel_h + gap;
  }
  // Below the last frame: its tick labels, the axis' label and a caption of up to two lines.
  out.height_px = px_round(data.series.empty() ? rows.first_frame_top + scaled(200, dpi) : y - gap + scaled(170, dpi));
  return out;
}

Figure launch_figure(FigureMaker& maker, const LaunchFigureData& data, double dpi) {
  TextEngine& text = maker.text();
  const PlotStyle style = PlotStyle::for_dpi(dpi);
  const LaunchLayout layout = launch_layout(data, dpi);
  bool any_ring = false;
  for (const auto& s : data.series) any_ring = any_ring || count(s).no_margin > 0;

  DrawList list;
  draw_header(list, text, data, layout, style, dpi, any_ring);
  for (std::size_t p = 0; p < layout.panels.size(); ++p) draw_panel(list, text, data, layout, style, p);
  const double left = scaled(170, dpi), right = layout.width_px - scaled(60, dpi);
  if (layout.panels.empty()) {
    list.text(text, {left, header_rows(data, style, dpi).first_frame_top}, "no runs to show",
              {.size_px = style.label_font_px, .color = kNote, .valign = VAlign::kTop});
  }
  const int caption_px = px_round(8.0 * style.px_per_pt);
  double cy = layout.height_px - scaled(75, dpi);
  const std::string caption = fmt::format(
      "Margin: the miss distance when clear, else the strike test's clearance (\u2264 0), ft. Shading: half the "
      "instants' spacing either side of each success, wrapping round the period. Y axis: {}.",
      layout.shared_y ? "one range for every panel" : "each panel its own range (their spreads differ)");
  for (const auto& line : wrap_text(text, caption, caption_px, right - left)) {
    list.text(text, {0.5 * (left + right), cy}, line,
              {.size_px = caption_px, .color = kNote, .halign = HAlign::kCenter});
    cy += 1.3 * caption_px;
  }

  Figure fig;
  fig.image = maker.draw(list, {.width_px = layout.width_px, .height_px = layout.height_px});
  std::string outcomes;
  for (const auto& s : data.series) {
    const Counted c = count(s);
    outcomes += fmt::format("{}{}: {}/{}", outcomes.empty() ? "" : "; ", s.run, c.succeeded, c.judged);
  }
  fig.metadata = {{"Software", fmt::format("tres {}", version())},
                  {"Title", data.title},
                  {"tres_version", std::string(version())},
                  {"period_s", fmt::format("{:.6g}", data.period_s)},
                  {"succeed", outcomes},
                  {"y_range", layout.shared_y ? "shared" : "per panel"},
                  {"stack_fingerprint", maker.fingerprint()}};
  fig.warnings = warnings_of(data);
  return fig;
}

}  // namespace tres::render
