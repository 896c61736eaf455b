// The flight-condition sheet (the report's Figs. 2-9): for a group of conditions, airspeed,
// altitude, THAV/THAB/THAR (unwrapped) and WA1/WA2/WA3 against time, one line style per
// condition, in a 2 x 4 grid of panels.
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/version.hpp"
#include "tres/render/plot.hpp"
#include "tres/render/sheets.hpp"

namespace tres::render {
namespace {

using C = model::Column;
constexpr std::array<model::Column, 11> kColumns = {C::T,    C::PA2,  C::DPA1, C::DPA2, C::DPA3, C::THAV,
                                                    C::THAB, C::THAR, C::WA1,  C::WA2,  C::WA3};
constexpr double kFtPerSecondPerKnot = 1.6878098571011957;  // 1852 m / 3600 s in ft/s

/// One look per condition: colour and dash, distinct in grey print too.
Stroke condition_stroke(std::size_t i, double k) {
  static constexpr std::array<std::uint32_t, 6> colors = {0x111111, 0xC0302A, 0x1F4FB4, 0x2CA02C, 0x9467BD, 0xB8860B};
  const std::array<std::vector<double>, 6> dashes = {std::vector<double>{},
                                                     std::vector<double>{14 * k, 7 * k},
                                                     std::vector<double>{4 * k, 5 * k},
                                                     std::vector<double>{16 * k, 5 * k, 4 * k, 5 * k},
                                                     std::vector<double>{26 * k, 8 * k},
                                                     std::vector<double>{8 * k, 4 * k, 2 * k, 4 * k, 2 * k, 4 * k}};
  return {.width_px = 2.6 * k, .color = rgb(colors[i % colors.size()]), .dash = dashes[i % dashes.size()]};
}

struct Quantity {
  std::string title, unit;
  bool angle = false;  // unwrap
};

constexpr std::size_t kQuantities = 8;
using Series = std::array<std::vector<double>, kQuantities>;

/// The sheet's quantities, in panel order (2 columns x 4 rows).
std::array<Quantity, kQuantities> sheet_quantities() {
  return {Quantity{"Airspeed", "kt"},
          Quantity{"Altitude PA2", "ft"},
          Quantity{"Pitch THAV", "deg", true},
          Quantity{"Heading THAB", "deg", true},
          Quantity{"Bank THAR", "deg", true},
          Quantity{"Roll rate WA1", "deg/s"},
          Quantity{"Yaw rate WA2 (positive nose left)", "deg/s"},
          Quantity{"Pitch rate WA3", "deg/s"}};
}

/// One run's series of every quantity, in sheet_quantities()' order.
Series condition_series(const RunData& run) {
  const History& h = run.history;
  const auto& w = run.scenario.wind_ft_s;
  const auto& d1 = h.column(model::Column::DPA1);
  const auto& d2 = h.column(model::Column::DPA2);
  const auto& d3 = h.column(model::Column::DPA3);
  Series s;
  for (std::size_t i = 0; i < h.rows(); ++i) {
    // True airspeed: the ground velocity less the wind.
    s[0].push_back(std::hypot(d1[i] - w[0], d2[i] - w[1], d3[i] - w[2]) / kFtPerSecondPerKnot);
  }
  s[1] = h.column(model::Column::PA2);
  s[2] = unwrap_deg(h.column(model::Column::THAV));
  s[3] = unwrap_deg(h.column(model::Column::THAB));
  s[4] = unwrap_deg(h.column(model::Column::THAR));
  s[5] = h.column(model::Column::WA1);
  s[6] = h.column(model::Column::WA2);
  s[7] = h.column(model::Column::WA3);
  return s;
}

/// The page's geometry and look, fixed by the dpi.
struct Page {
  double k = 1.0;  ///< pixels per pixel at 200 dpi
  PlotStyle style;
  int width = 0, height = 0;
  double left = 0.0, right = 0.0;
  [[nodiscard]] double px(double v) const { return v * k; }
};

/// The title, the subtitle and the legend of conditions; returns the legend's y.
double draw_header(DrawList& list, TextEngine& text, const Page& page, std::span<const std::string> labels) {
  const PlotStyle& style = page.style;
  const double left = page.left;
  const int tsize = static_cast<int>(std::lround(12.0 * style.px_per_pt));
  list.text(text, {left, page.px(70)}, "Aircraft flight conditions (prescribed motion)",
            {.size_px = tsize, .color = style.text_color, .font = FontStyle::kBold, .valign = VAlign::kTop});
  list.text(text, {left, page.px(70) + 1.5 * tsize},
            "Representative reconstructions of the spin-test manoeuvres, not the test data",
            {.size_px = style.tick_font_px, .color = rgb(0x505050), .valign = VAlign::kTop});
  double legend_x = left;
  const double legend_y = page.px(70) + 1.5 * tsize + 2.0 * style.tick_font_px;
  for (std::size_t r = 0; r < labels.size(); ++r) {
    const std::string label = "Condition " + labels[r];
    const double sample = page.px(70);
    const double w = sample + page.px(12) + text.measure(label, style.label_font_px) + page.px(40);
    if (legend_x + w > page.right) legend_x = left;  // (a second legend row is not laid out: few conditions per page)
    const Point line[2] = {{legend_x, legend_y + 0.5 * style.label_font_px},
                           {legend_x + sample, legend_y + 0.5 * style.label_font_px}};
    list.polyline(line, condition_stroke(r, page.k));
    list.text(text, {legend_x + sample + page.px(12), legend_y + 0.5 * style.label_font_px}, label,
              {.size_px = style.label_font_px, .color = style.text_color, .valign = VAlign::kMiddle});
    legend_x += w;
  }
  return legend_y;
}

/// The caption, centred at the foot of the page, wrapped; returns the y above it.
double draw_caption(DrawList& list, TextEngine& text, const Page& page, const std::string& caption) {
  const int csize = static_cast<int>(std::lround(10.0 * page.style.px_per_pt));
  const auto caption_lines = wrap_text(text, caption, csize, page.width - page.px(240));
  double cy = page.height - page.px(60) - 1.3 * csize * static_cast<double>(caption_lines.size() - 1);
  const double caption_top = cy - csize - page.px(20);
  for (const auto& line : caption_lines) {
    list.text(text, {0.5 * page.width, cy}, line,
              {.size_px = csize, .color = page.style.text_color, .halign = HAlign::kCenter});
    cy += 1.3 * csize;
  }
  return caption_top;
}

/// A curve lying on the panel's frame is hidden by it (Fig. 2: conditions 1 and 22 hold
/// 10,000 ft, a whole tick, on the altitude panel's top edge): a quantity that varies and
/// reaches the range's end gets one step more on that side. A constant one is already opened
/// around its value by the ticks.
Ticks clear_of_frame(Ticks t, double lo, double hi) {
  if (!(hi > lo)) return t;
  const double tol = 1e-9 * t.step;
  if (hi >= t.hi - tol) {
    t.hi += t.step;
    t.values.push_back(t.hi);
  }
  if (lo <= t.lo + tol) {
    t.lo -= t.step;
    std::vector<double> values{t.lo};
    for (const double v : t.values) values.push_back(v);
    t.values = std::move(values);
  }
  return t;
}

/// The 2 x 4 panels between `top` and `bottom`, every run's series of each quantity, the first
/// run drawn last (on top).
void draw_panels(DrawList& list, TextEngine& text, const Page& page, std::span<const RunData> runs,
                 const std::vector<Series>& series, double t_max, double top, double bottom) {
  const std::array<Quantity, kQuantities> quantities = sheet_quantities();
  const double gap_x = page.px(190), gap_y = page.px(150);
  const double pw = (page.right - page.left - gap_x) / 2.0;
  const double ph = (bottom - page.px(70) - top - 3 * gap_y) / 4.0;
  const Ticks xt = loose_ticks(0.0, t_max, 6);
  for (std::size_t q = 0; q < quantities.size(); ++q) {
    const std::size_t col = q % 2, row = q / 2;
    const double x0 = page.left + static_cast<double>(col) * (pw + gap_x),
                 y0 = top + static_cast<double>(row) * (ph + gap_y);
    const Rect frame{x0, y0, x0 + pw, y0 + ph};
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : series) {
      for (const double v : s[q]) {
        if (std::isfinite(v)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
    }
    if (!std::isfinite(lo)) lo = hi = 0.0;
    const Ticks yt = clear_of_frame(loose_ticks(lo, hi, 5), lo, hi);
    const Axes axes(frame, xt.lo, xt.hi, yt.lo, yt.hi);
    const AxisDecor decor{.title = quantities[q].title,
                          .x_label = row == 3 ? "T (s)" : "",
                          .y_label = quantities[q].unit,
                          .x_ticks = xt,
                          .y_ticks = yt};
    draw_grid(list, axes, decor, page.style);
    for (std::size_t r = runs.size(); r-- > 0;) {
      plot_series(list, axes, runs[r].history.column(model::Column::T), series[r][q], condition_stroke(r, page.k));
    }
    draw_frame(list, text, axes, decor, page.style);
  }
}

}  // namespace

std::span<const model::Column> conditions_sheet_columns() { return kColumns; }

Figure FigureMaker::conditions_sheet(std::span<const RunData> runs, const SheetOptions& options) {
  if (runs.empty()) throw InputError("tres plot conditions", "", "no run directories given");
  if (!(options.dpi >= 50.0 && options.dpi <= 600.0)) {
    throw InputError("", "dpi", fmt::format("{} is out of range (50 to 600)", options.dpi));
  }
  for (const auto& run : runs) run.history.require(kColumns, "the flight-condition sheet");
  Figure fig;
  Page page{.k = options.dpi / 200.0,
            .style = PlotStyle::for_dpi(options.dpi),
            .width = static_cast<int>(std::lround(8.5 * options.dpi)),
            .height = static_cast<int>(std::lround(11.0 * options.dpi))};
  page.left = page.px(170);
  page.right = page.width - page.px(70);
  DrawList list;
  TextEngine& text = *text_;
  for (const auto& run : runs) fig.warnings.insert(fig.warnings.end(), run.warnings.begin(), run.warnings.end());

  std::vector<Series> series;
  double t_max = 0.0;
  for (const auto& run : runs) {
    series.push_back(condition_series(run));
    t_max = std::max(t_max, run.history.column(model::Column::T).back());
  }
  std::vector<std::string> labels;
  for (const auto& run : runs) labels.push_back(run.condition());
  const double legend_y = draw_header(list, text, page, labels);
  std::string caption = "Aircraft Flight Simulation Conditions " + condition_list(labels);
  if (options.figure) caption = fmt::format("Fig. {} {}", *options.figure, caption);
  const double caption_top = draw_caption(list, text, page, caption);
  draw_panels(list, text, page, runs, series, t_max, legend_y + page.px(140), caption_top);

  fig.image = draw(list, {.width_px = page.width, .height_px = page.height, .samples = options.samples});
  std::string conditions;
  for (std::size_t i = 0; i < labels.size(); ++i) conditions += (i ? "," : "") + labels[i];
  fig.metadata = {
      {"Software", fmt::format("tres {}", version())},
      {"Title", caption},
      {"tres_version", runs[0].summary.tres_version.empty() ? std::string(version()) : runs[0].summary.tres_version},
      {"conditions", conditions},
      {"figure", options.figure ? std::to_string(*options.figure) : ""},
      {"stack_fingerprint", fingerprint()},
  };
  return fig;
}

}  // namespace tres::render
