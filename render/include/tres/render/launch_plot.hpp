#pragma once
// The launch-instant study (docs/render.md, "Launch-instant figure"): each run of a group of
// rotating flight conditions judged at 24 ejection instants T0_k = k P / 24 over its manoeuvre's
// period P, one panel per run, the margin (docs/model.md §10: the miss distance when clear, else
// the strike test's clearance, <= 0) against the instant, the successful instants shaded.
// Drawn from a plain struct the report fills (the renderer never links the simulation).
#include <cstddef>
#include <string>
#include <vector>

#include "tres/render/plot.hpp"
#include "tres/render/sheets.hpp"

namespace tres::render {

/// One judged ejection instant of a run.
struct LaunchInstant {
  double start_s = 0.0;  ///< T0, s into the manoeuvre
  bool success = false;
  double margin_ft = 0.0;  ///< the miss distance when clear, else the strike test's clearance (<= 0), ft
};
/// One run's instants (sorted by start_s), e.g. run "8" at THARV 77° and run "8b" at 63°.
struct LaunchSeries {
  std::string run;    ///< "8b"
  std::string label;  ///< "8b: THARV 63°"
  std::vector<LaunchInstant> instants;
};
struct LaunchFigureData {
  std::string title;                 ///< "Launch instant, Fig. 4 conditions (8, 9)"
  std::string note;                  ///< a line under the title (the reconstruction note), may be empty
  double period_s = 1.0;             ///< the x axis runs 0..period_s
  std::vector<LaunchSeries> series;  ///< one panel each, in this order
  /// The x axis' label; empty: "ejection instant T₀ (s into the manoeuvre; period P = … s)". The
  /// report, whose panels have periods of their own, draws T₀/P from 0 to 1 and says so here.
  std::string x_label;
};

/// An interval of the instant axis, s.
struct LaunchInterval {
  double lo_s = 0.0, hi_s = 0.0;
};
/// The shaded part of a series' axis: each successful instant T0_k with a finite margin shades
/// [T0_k - h/2, T0_k + h/2], h = period_s / n (n: the series' instants), within [0, period_s].
/// The manoeuvre is periodic, so what falls beyond an end wraps round to the other (T0 and
/// T0 + P are the same instant): 24 successes at k P / 24 shade the whole axis. Sorted, merged
/// where they touch. Empty for a series without instants or a period that is not > 0.
[[nodiscard]] std::vector<LaunchInterval> launch_success_intervals(const LaunchSeries& series, double period_s);

/// Whether an instant counts as a success on the figure: its flag, and a finite margin (an
/// instant without a margin was not judged, and is drawn as a failure on the axis' bottom).
[[nodiscard]] bool launch_counts_as_success(const LaunchInstant& instant);

/// One panel of the launch figure.
struct LaunchPanelLayout {
  Rect frame;     ///< the plot frame, px
  Ticks y_ticks;  ///< its margin axis: y_ticks.lo at the bottom, y_ticks.hi at the top, ft
};
/// Where launch_figure puts things (no text engine needed, so tests and tools can compute it).
struct LaunchLayout {
  int width_px = 0, height_px = 0;
  double period_s = 1.0;
  Ticks x_ticks;         ///< the instant axis' ticks, inside 0..period_s, s
  bool shared_y = true;  ///< one margin range for every panel (see launch_layout)
  double marker_radius_px = 0.0;
  std::vector<LaunchPanelLayout> panels;  ///< one per series, top to bottom

  /// The pixel column of instant `start_s` (every panel shares the x axis).
  [[nodiscard]] double x_px(double start_s) const noexcept;
  /// The pixel row of `margin_ft` in panel `panel`.
  [[nodiscard]] double y_px(std::size_t panel, double margin_ft) const noexcept;
  [[nodiscard]] Point point_px(std::size_t panel, double start_s, double margin_ft) const noexcept {
    return {x_px(start_s), y_px(panel, margin_ft)};
  }
};
/// The layout: 8.5 in wide at `dpi`; a header (title, up to two lines of note, the legend), then
/// the panels stacked, 2.2 in each plus the gap for the panel's title, then the shared axis'
/// labels and a caption. Each panel's margin range holds 0 and every finite margin, padded; it
/// is shared across panels unless one panel's own span is under a third of the shared span (a
/// shared range would flatten it). Throws tres::InputError when period_s is not a finite
/// number > 0 or dpi is not from 50 to 1200.
[[nodiscard]] LaunchLayout launch_layout(const LaunchFigureData& data, double dpi = 200.0);

/// The figure: one panel per series, stacked, sharing the x axis (the instant T0 from 0 to P, s);
/// y the margin in ft with its zero line; the points joined by a line, each point marked
/// (filled green for success, red for failure), the intervals around successful instants shaded
/// light green; in each panel's corner "N of M succeed". 1700 px wide at dpi 200.
/// An instant with a NaN or infinite margin breaks the line and is drawn as a red ring on the
/// frame's bottom edge, and counts as a failure (launch_counts_as_success); one with a start_s
/// that is not finite is left out (and not counted); instants are drawn in start_s order
/// whatever the input's. Both add a line to Figure::warnings.
[[nodiscard]] Figure launch_figure(FigureMaker& maker, const LaunchFigureData& data, double dpi = 200.0);

}  // namespace tres::render
