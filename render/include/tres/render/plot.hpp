#pragma once
// The plot engine: nice-number ticks (Heckbert, "Nice numbers for graph labels", Graphics Gems
// 1990), axes mapping data to pixels, frames with ticks, grid and labels, data series (solid or
// dashed, broken at gaps or wraps), markers, legends and event markers.
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "tres/render/draw_list.hpp"

namespace tres::render {

/// Heckbert's nice number: 1, 2, 5 or 10 times a power of ten near x; `round` picks the
/// nearest, otherwise the smallest not below x.
[[nodiscard]] double nice_number(double x, bool round);

struct Ticks {
  double lo = 0.0, hi = 1.0;  ///< the axis range (loose: extended to whole ticks)
  double step = 0.2;
  int decimals = 1;  ///< digits after the point that show the step
  std::vector<double> values;
};
/// Loose labelling: about `target` ticks, range extended outward to whole steps.
[[nodiscard]] Ticks loose_ticks(double lo, double hi, int target = 5);
/// The same step as loose_ticks would pick, but the range kept as given and only the ticks
/// inside it listed (for equal-aspect views whose range is set by the layout).
[[nodiscard]] Ticks inner_ticks(double lo, double hi, int target = 5);
/// A tick label: fixed decimals, a real minus sign (U+2212), never "-0".
[[nodiscard]] std::string format_number(double value, int decimals);

/// Maps data coordinates into a frame in pixels.
class Axes {
 public:
  Axes(const Rect& frame_px, double x_lo, double x_hi, double y_lo, double y_hi, bool y_down = false);
  [[nodiscard]] Point to_px(double x, double y) const noexcept;
  [[nodiscard]] const Rect& frame() const noexcept { return frame_; }
  [[nodiscard]] double x_lo() const noexcept { return x_lo_; }
  [[nodiscard]] double x_hi() const noexcept { return x_hi_; }
  [[nodiscard]] double y_lo() const noexcept { return y_lo_; }
  [[nodiscard]] double y_hi() const noexcept { return y_hi_; }
  [[nodiscard]] bool y_down() const noexcept { return y_down_; }

 private:
  Rect frame_;
  double x_lo_, x_hi_, y_lo_, y_hi_;
  bool y_down_;
};

/// Sizes for one page, in pixels (scale with the dpi).
struct PlotStyle {
  double px_per_pt = 200.0 / 72.0;
  int tick_font_px = 22;
  int label_font_px = 25;
  int title_font_px = 28;
  double frame_width_px = 2.0;
  double grid_width_px = 1.0;
  double tick_length_px = 9.0;
  Color frame_color = rgb(0x202020);
  Color grid_color = rgb(0xDCDCDC);
  Color text_color = rgb(0x101010);
  [[nodiscard]] static PlotStyle for_dpi(double dpi);
};

struct AxisDecor {
  std::string title{};  ///< above the frame, right-aligned
  std::string x_label{};
  std::string y_label{};
  Ticks x_ticks{};
  Ticks y_ticks{};
  bool grid = true;
  bool x_tick_labels = true;
};

/// Grid (under the data), frame, ticks and labels. Call draw_grid before the data and
/// draw_frame after it.
void draw_grid(DrawList& list, const Axes& axes, const AxisDecor& decor, const PlotStyle& style);
void draw_frame(DrawList& list, TextEngine& text, const Axes& axes, const AxisDecor& decor, const PlotStyle& style);

/// Plots y(x), clipped to the frame. The line breaks at NaN, and where |y[i] - y[i-1]| >
/// `break_jump` (angles that wrap at +-180 deg).
void plot_series(DrawList& list, const Axes& axes, std::span<const double> x, std::span<const double> y,
                 const Stroke& stroke, double break_jump = std::numeric_limits<double>::infinity());

struct LegendEntry {
  std::string label{};
  Stroke stroke{};
};
/// A boxed legend whose top-right corner is at `top_right`; returns its box.
Rect draw_legend(DrawList& list, TextEngine& text, Point top_right, std::span<const LegendEntry> entries,
                 const PlotStyle& style);
/// The width and height (x, y) of draw_legend's box for these entries.
[[nodiscard]] Point legend_size(TextEngine& text, std::span<const LegendEntry> entries, const PlotStyle& style);
/// A series a legend should keep clear of: y(x) as plot_series draws it (no line across a jump
/// larger than `break_jump`).
struct LegendAvoid {
  std::span<const double> y;
  double break_jump = std::numeric_limits<double>::infinity();
};
/// Where a legend of `size` goes, `inset` inside the frame: its top-right corner (the place
/// the eye looks first) unless the bottom-right one hides less of the series' lines (their
/// length inside the box, px); the left side is left to the event markers' labels. Returns
/// the box's top-right point, as draw_legend takes it.
[[nodiscard]] Point legend_place(const Axes& axes, Point size, double inset, std::span<const double> x,
                                 std::span<const LegendAvoid> series);

/// Vertical dashed lines at event times with their names stacked so they never overlap;
/// events closer than a few pixels share one label ("deploy, ignition").
void draw_event_markers(DrawList& list, TextEngine& text, const Axes& axes,
                        std::span<const std::pair<std::string, double>> events, const PlotStyle& style);

/// Unwraps angles in degrees: removes the 360 deg jumps so a bank through +-180 is continuous.
[[nodiscard]] std::vector<double> unwrap_deg(std::span<const double> deg);

}  // namespace tres::render
