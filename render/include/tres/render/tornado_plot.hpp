#pragma once
// The tornado chart of a one_at_a_time sweep (docs/sweeps.md, "One factor at a time"), drawn
// from the folder's two files through tres::sensitivity_of: a page 8.5 in wide (1700 px at
// 200 dpi), as tall as its rows need, with one panel per output (the miss distance or the
// clearance when struck, the snatch peak, the pull, the emergence time, the DRI) in two
// columns as the Monte Carlo page lays them out. Each panel has one row per factor, sorted by
// |output at high - output at low| (largest on top), and two bars per row from the base run's
// value: to the output at the factor's low value (upper bar) and at its high value (lower bar).
// A vertical line marks the base run's value, labelled with it; an output without a value
// (no emergence) is written "n/a" instead of a bar.
#include <cstddef>
#include <string>
#include <vector>

#include "tres/common/sensitivity.hpp"
#include "tres/render/plot.hpp"
#include "tres/render/sheets.hpp"
#include "tres/render/sweep_plot.hpp"

namespace tres::render {

/// One factor's row of one panel, in px (origin top left, y down).
struct TornadoRow {
  std::size_t factor = 0;                ///< index into Sensitivity::factors
  double y0 = 0.0, y1 = 0.0;             ///< the row's band
  Rect low_bar, high_bar;                ///< base's x to the output at low / at high; empty (x0 == x1) where n/a
  bool low_na = false, high_na = false;  ///< the output has no value: "n/a" is written instead
};

struct TornadoPanel {
  std::size_t output = 0;        ///< index into tres::sensitivity_outputs()
  Rect frame;                    ///< the bars' frame
  Rect cell;                     ///< the panel's whole cell: title, factor labels, frame and x axis
  Ticks x_ticks;                 ///< the x axis (its lo and hi are the frame's edges)
  double base_x = 0.0;           ///< the base run's value, px; NaN when the base run has none
  std::vector<TornadoRow> rows;  ///< top to bottom: the largest |high - low| first, ties in file order
};

struct TornadoLayout {
  int width_px = 0, height_px = 0;
  Rect notes;                        ///< the sixth cell: the base run and the factors' base values
  std::vector<TornadoPanel> panels;  ///< in sensitivity_outputs() order
};

/// Where the tornado page puts its panels, rows and bars (`text` measures the factor labels).
[[nodiscard]] TornadoLayout tornado_layout(TextEngine& text, const Sensitivity& sensitivity, double dpi = 200.0);

/// The tornado page of a one_at_a_time sweep (what sweep_figure draws for one). Throws
/// tres::InputError when the data are not a complete one-at-a-time set.
[[nodiscard]] Figure tornado_figure(FigureMaker& maker, const SweepData& data, const SweepPlotOptions& options = {});

}  // namespace tres::render
