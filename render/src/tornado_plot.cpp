// The tornado page of a one_at_a_time sweep (tornado_plot.hpp).
#include "tres/render/tornado_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "tres/common/version.hpp"

namespace tres::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Color kLow = rgb(0x4A7CC9);   // the factor at its low value
constexpr Color kHigh = rgb(0xE08A2E);  // at its high value
constexpr Color kBase = rgb(0x202020);

int px_round(double v) { return static_cast<int>(std::lround(v)); }

/// Sizes of the page at `dpi`, in px (the Monte Carlo page's margins and fonts).
struct Page {
  double k = 1.0;  ///< dpi / 200
  [[nodiscard]] double px(double at200) const { return at200 * k; }
};

/// A value for a label: four significant digits, a real minus sign.
std::string short_value(double v) {
  if (std::isnan(v)) return "n/a";
  std::string s = fmt::format("{:.4g}", v == 0.0 ? 0.0 : v);
  if (s.starts_with("-")) s = "\u2212" + s.substr(1);
  return s;
}

std::string with_unit(double v, std::string_view unit) {
  return unit.empty() || std::isnan(v) ? short_value(v) : fmt::format("{} {}", short_value(v), unit);
}

/// How far an output moves over the factor's range: the sort key, largest on top. One missing
/// end counts by the other's distance from the base; none at all sorts last.
double swing(double base, double low, double high) {
  if (std::isfinite(low) && std::isfinite(high)) return std::abs(high - low);
  if (std::isfinite(low) && std::isfinite(base)) return std::abs(low - base);
  if (std::isfinite(high) && std::isfinite(base)) return std::abs(high - base);
  return -1.0;
}

/// The panel's x axis: the base and every output, on nice ticks.
Ticks panel_ticks(const Sensitivity& s, double SensitivityOutputs::*field) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  take(s.base.*field);
  for (const auto& f : s.factors) {
    take(f.at_low.*field);
    take(f.at_high.*field);
  }
  if (!std::isfinite(lo)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi <= lo) {
    const double half = std::max(0.5 * std::abs(lo) * 0.1, 1e-3);
    lo -= half;
    hi += half;
  }
  return loose_ticks(lo, hi, 5);
}

/// A bar from the base's x to the output's, in the upper or the lower half of the row. Without
/// a base value the output is marked by a short bar centred on it; without an output, nothing.
Rect bar_of(const Axes& axes, double base, double value, double y0, double y1, double stub_px) {
  if (std::isnan(value)) {
    const double x = std::isnan(base) ? axes.frame().x0 : axes.to_px(base, 0.0).x;
    return {x, y0, x, y1};
  }
  const double xv = axes.to_px(value, 0.0).x;
  if (std::isnan(base)) return {xv - 0.5 * stub_px, y0, xv + 0.5 * stub_px, y1};
  const double xb = axes.to_px(base, 0.0).x;
  return {std::min(xb, xv), y0, std::max(xb, xv), y1};
}

/// The page's title, the legend and what the bars mean; returns the bottom of the text, px.
/// The layout calls it on a scratch list to know where the panels may start.
double draw_header(DrawList& list, TextEngine& text, const PlotStyle& style, const Page& pg, const std::string& title,
                   const std::string& subtitle, double right) {
  const double left = pg.px(60);
  const int tsize = px_round(12.0 * style.px_per_pt);
  list.text(text, {left, pg.px(50)}, title,
            {.size_px = tsize, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop});
  const Rect sub = list.text(text, {left, pg.px(50) + 1.5 * tsize}, subtitle,
                             {.size_px = style.tick_font_px, .color = rgb(0x505050), .valign = VAlign::kTop});
  const int size = style.label_font_px;
  const double sw = 1.2 * size;
  double x = left, y = std::max(pg.px(190), sub.y1 + 0.8 * size);
  struct Item {
    std::string label;
    Color color;
    bool line;
  };
  const Item items[] = {{"low: the factor at its low value", kLow, false},
                        {"high: at its high value", kHigh, false},
                        {"base run (every factor at the base's value)", kBase, true}};
  for (const auto& it : items) {
    const double w = sw + 0.4 * size + text.measure(it.label, size);
    if (x > left && x + w > right) {  // on to the next line
      x = left;
      y += 1.8 * sw;
    }
    if (it.line)
      list.segment({x + 0.5 * sw, y - 0.1 * sw}, {x + 0.5 * sw, y + 1.1 * sw}, 1.5 * style.frame_width_px, it.color);
    else
      list.fill_rect({x, y, x + sw, y + sw}, it.color);
    list.text(text, {x + sw + 0.4 * size, y + 0.5 * sw}, it.label,
              {.size_px = size, .color = style.text_color, .valign = VAlign::kMiddle});
    x += w + 1.5 * size;
  }
  const std::string note =
      "Each row: the output with one factor at its low value (upper bar) and at its high value (lower bar), "
      "from the base run's value; rows sorted by |high \u2212 low|, the largest on top.";
  double ny = y + 1.9 * sw;
  for (const auto& line : wrap_text(text, note, style.tick_font_px, right - left)) {
    list.text(text, {left, ny}, line, {.size_px = style.tick_font_px, .color = rgb(0x505050), .valign = VAlign::kTop});
    ny += 1.35 * style.tick_font_px;
  }
  return ny;
}

}  // namespace

TornadoLayout tornado_layout(TextEngine& text, const Sensitivity& s, double dpi) {
  const Page pg{dpi / 200.0};
  const PlotStyle style = PlotStyle::for_dpi(dpi);
  TornadoLayout out;
  out.width_px = px_round(8.5 * dpi);
  const double left = pg.px(60), right = out.width_px - pg.px(60), gap_x = pg.px(90);
  const double cell_w = (right - left - gap_x) / 2.0;
  double label_w = 0.0;
  for (const auto& f : s.factors)
    label_w = std::max(label_w, static_cast<double>(text.measure(f.label, style.tick_font_px)));
  label_w = std::min(label_w + pg.px(20), 0.6 * cell_w);  // a frame of 40 % of the cell at least

  const std::size_t n = s.factors.size();
  const double pad = pg.px(6);
  const double row_h = std::max(pg.px(40), (pg.px(200) - 2.0 * pad) / static_cast<double>(std::max<std::size_t>(n, 1)));
  const double frame_h = row_h * static_cast<double>(n) + 2.0 * pad;
  const double above = pg.px(110), below = pg.px(120);
  // The panels start below the header; the first titles sit 52 px (at 200 dpi) above their frames.
  DrawList scratch;
  const double header_bottom = draw_header(scratch, text, style, pg, "", "", out.width_px - pg.px(60));
  const double top = std::max(pg.px(300), header_bottom + pg.px(20) - (above - pg.px(52) - 1.2 * style.title_font_px));
  const double cell_h = above + frame_h + below;
  out.height_px = px_round(top + 3.0 * cell_h + pg.px(60));
  const double bar_h = std::min(0.36 * row_h, pg.px(24));

  const auto outputs = sensitivity_outputs();
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const double x0 = left + static_cast<double>(o % 2) * (cell_w + gap_x);
    const double y0 = top + static_cast<double>(o / 2) * cell_h + above;
    TornadoPanel p;
    p.output = o;
    p.frame = {x0 + label_w, y0, x0 + cell_w, y0 + frame_h};
    p.cell = {x0, y0 - above, x0 + cell_w, y0 + frame_h + below};
    const auto field = outputs[o].field;
    p.x_ticks = panel_ticks(s, field);
    const Axes axes(p.frame, p.x_ticks.lo, p.x_ticks.hi, 0.0, 1.0);
    const double base = s.base.*field;
    p.base_x = std::isnan(base) ? kNaN : axes.to_px(base, 0.0).x;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return swing(base, s.factors[a].at_low.*field, s.factors[a].at_high.*field) >
             swing(base, s.factors[b].at_low.*field, s.factors[b].at_high.*field);
    });
    for (std::size_t r = 0; r < n; ++r) {
      const SensitivityFactor& f = s.factors[order[r]];
      TornadoRow row;
      row.factor = order[r];
      row.y0 = p.frame.y0 + pad + static_cast<double>(r) * row_h;
      row.y1 = row.y0 + row_h;
      const double mid = 0.5 * (row.y0 + row.y1), split = pg.px(1);
      row.low_na = std::isnan(f.at_low.*field);
      row.high_na = std::isnan(f.at_high.*field);
      row.low_bar = bar_of(axes, base, f.at_low.*field, mid - split - bar_h, mid - split, pg.px(6));
      row.high_bar = bar_of(axes, base, f.at_high.*field, mid + split, mid + split + bar_h, pg.px(6));
      p.rows.push_back(row);
    }
    out.panels.push_back(std::move(p));
  }
  const double nx0 = left + cell_w + gap_x, ny0 = top + 2.0 * cell_h + pg.px(40);
  out.notes = {nx0, ny0, nx0 + cell_w, ny0 + cell_h - pg.px(60)};
  return out;
}

namespace {

void draw_panel(DrawList& list, TextEngine& text, const PlotStyle& style, const Page& pg, const Sensitivity& s,
                const TornadoPanel& p) {
  const SensitivityOutputInfo& info = sensitivity_outputs()[p.output];
  const Axes axes(p.frame, p.x_ticks.lo, p.x_ticks.hi, 0.0, 1.0);
  const std::string x_label =
      info.unit.empty() ? std::string(info.column) : fmt::format("{} ({})", info.column, info.unit);
  const AxisDecor decor{.x_label = x_label, .x_ticks = p.x_ticks};
  // The panel's title above the frame, flush with the cell's left edge (the factor labels).
  list.text(
      text, {p.cell.x0, p.frame.y0 - pg.px(52)},
      fmt::format("{}{}", info.title, info.unit.empty() ? "" : fmt::format(" ({})", info.unit)),
      {.size_px = style.title_font_px, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kBottom});
  draw_grid(list, axes, decor, style);
  for (std::size_t r = 1; r < p.rows.size(); ++r)
    list.segment({p.frame.x0, p.rows[r].y0}, {p.frame.x1, p.rows[r].y0}, style.grid_width_px, style.grid_color);
  list.set_clip(p.frame);
  const int small = std::max(8, px_round(0.85 * style.tick_font_px));
  for (const auto& row : p.rows) {
    for (const bool high : {false, true}) {
      const Rect& bar = high ? row.high_bar : row.low_bar;
      const Color c = high ? kHigh : kLow;
      if (high ? row.high_na : row.low_na) {
        list.text(text, {bar.x0 + pg.px(6), 0.5 * (bar.y0 + bar.y1)}, "n/a",
                  {.size_px = small, .color = c, .font = FontStyle::kBold, .valign = VAlign::kMiddle});
      } else {
        // At least a hairline, so a factor that changes nothing still shows where it stands.
        const Rect r = bar.width() >= 1.0 ? bar : Rect{bar.x0 - 0.5, bar.y0, bar.x0 + 0.5, bar.y1};
        list.fill_rect(r, c);
      }
    }
  }
  list.clear_clip();
  // The base run's value: a line through every row, labelled above the frame.
  const double base = s.base.*info.field;
  if (!std::isnan(p.base_x))
    list.segment({p.base_x, p.frame.y0}, {p.base_x, p.frame.y1}, 1.5 * style.frame_width_px, kBase);
  const std::string base_label = fmt::format("base {}", with_unit(base, info.unit));
  const double half = 0.5 * text.measure(base_label, style.tick_font_px);
  const double bx = std::isnan(p.base_x)
                        ? 0.5 * (p.frame.x0 + p.frame.x1)
                        : std::clamp(p.base_x, p.frame.x0 + half, std::max(p.frame.x0 + half, p.frame.x1 - half));
  list.text(text, {bx, p.frame.y0 - pg.px(8)}, base_label,
            {.size_px = style.tick_font_px, .color = kBase, .halign = HAlign::kCenter, .valign = VAlign::kBottom});
  draw_frame(list, text, axes, decor, style);
  for (const auto& row : p.rows)
    list.text(text, {p.frame.x0 - pg.px(12), 0.5 * (row.y0 + row.y1)}, s.factors[row.factor].label,
              {.size_px = style.tick_font_px,
               .color = style.text_color,
               .halign = HAlign::kRight,
               .valign = VAlign::kMiddle});
}

/// The sixth cell: the base run's outputs and the factors' base values.
void draw_notes(DrawList& list, TextEngine& text, const PlotStyle& style, const Sensitivity& s, const Rect& cell) {
  double y = cell.y0;
  const TextStyle bold{
      .size_px = style.label_font_px, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop};
  const TextStyle body{.size_px = style.tick_font_px, .color = rgb(0x404040), .valign = VAlign::kTop};
  auto paragraph = [&](const std::string& t) {
    for (const auto& line : wrap_text(text, t, body.size_px, cell.width())) {
      if (y + 1.4 * body.size_px > cell.y1) return;  // the cell is full: the rest is in results.csv
      list.text(text, {cell.x0, y}, line, body);
      y += 1.4 * body.size_px;
    }
  };
  list.text(text, {cell.x0, y}, "Base run (run 0)", bold);
  y += 1.5 * style.label_font_px;
  std::string outs;
  for (const auto& o : sensitivity_outputs())
    outs += fmt::format("{}{} {}", outs.empty() ? "" : ", ", o.column, with_unit(s.base.*o.field, o.unit));
  paragraph(outs);
  y += 0.6 * style.label_font_px;
  list.text(text, {cell.x0, y}, "Base values of the factors", bold);
  y += 1.5 * style.label_font_px;
  std::string bases;
  for (const auto& f : s.factors) bases += fmt::format("{}{} {}", bases.empty() ? "" : ", ", f.name, f.base_text);
  paragraph(bases);
  y += 0.6 * style.label_font_px;
  paragraph(
      "n/a: the run has no value for that output (he never emerged: no emergence time, no miss distance). "
      "margin_ft is the miss distance when clear, else the clearance when struck (at or below CLEAR_MARGIN).");
}

}  // namespace

Figure tornado_figure(FigureMaker& maker, const SweepData& d, const SweepPlotOptions& o) {
  const Sensitivity s = sensitivity_of(d);
  TextEngine& text = maker.text();
  const PlotStyle style = PlotStyle::for_dpi(o.dpi);
  const Page pg{o.dpi / 200.0};
  const TornadoLayout layout = tornado_layout(text, s, o.dpi);
  DrawList list;
  (void)draw_header(list, text, style, pg, d.title.empty() ? std::string("Sensitivity") : d.title,
                    fmt::format("One factor at a time: {} factors, {} runs; tres {}", s.factors.size(), d.rows.size(),
                                d.tres_version),
                    layout.width_px - pg.px(60));
  for (const auto& p : layout.panels) draw_panel(list, text, style, pg, s, p);
  draw_notes(list, text, style, s, layout.notes);
  Figure fig;
  fig.image = maker.draw(list, {.width_px = layout.width_px, .height_px = layout.height_px, .samples = o.samples});
  fig.metadata = {{"Software", fmt::format("tres {}", version())},
                  {"Title", d.title},
                  {"tres_version", d.tres_version},
                  {"sweep_fingerprint", d.fingerprint},
                  {"stack_fingerprint", maker.fingerprint()}};
  return fig;
}

}  // namespace tres::render
