#pragma once
// Figures of a sweep folder (docs/sweeps.md), drawn from DIR/sweep.json and DIR/results.csv
// only (the renderer never links the simulation):
//  - grid sweeps: success maps over two variables (x, y), one panel per value of a third
//    (panels), cells coloured by outcome, the success boundary drawn along cell edges, and
//    contours of the margin (margin_ft, docs/model.md §10: the miss distance when clear, else the
//    strike depth; its zero contour is the success boundary) by marching squares over the cell
//    centres; a results.csv from before margin_ft is contoured on clearance_ft, as the page says;
//  - Monte Carlo and Latin hypercube: the probability of success with its 95 % Wilson
//    interval (as the sample grows), a scatter of the first two variables by outcome, and
//    histograms of the miss distance (miss_ft; clearance_ft for older files, stated on the
//    page), peak g and DRI split by outcome;
//  - one_at_a_time: the tornado page (tornado_plot.hpp).
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tres/common/sweep_results.hpp"
#include "tres/render/sheets.hpp"

namespace tres::render {

// The folder's data (tres::common, shared with the report's appendix).
using tres::read_sweep_results;
using tres::SweepData;
using tres::SweepRow;
using tres::SweepVariable;

struct SweepPlotOptions {
  double dpi = 200.0;
  std::string x, y, panels;  ///< variable names; empty: the file's plot: hints, else the first three
  int samples = 1;
};

using tres::Interval;
using tres::wilson_interval;

/// Which figure a success map's contours are drawn on.
enum class ContourField { kMargin, kClearance };

/// One contour level of one panel of a success map, in the map's data coordinates (x, y).
struct MapContour {
  std::size_t panel = 0;
  double level_ft = 0.0;
  std::vector<std::array<Eigen::Vector2d, 2>> segments;
};
struct SuccessMapContours {
  ContourField field = ContourField::kMargin;  ///< kClearance for a results.csv without margin_ft
  std::vector<MapContour> contours;            ///< what success_map draws, panel by panel, level by level
};
/// The contours the grid sweep's success map draws (cell means over the cell centres). Throws
/// tres::InputError for an unknown variable in `options`.
[[nodiscard]] SuccessMapContours success_map_contours(const SweepData& data, const SweepPlotOptions& options = {});

/// The sweep's figure: a success map for a grid, the tornado page for one_at_a_time (tornado_plot.hpp),
/// the Monte Carlo page otherwise.
[[nodiscard]] Figure sweep_figure(FigureMaker& maker, const SweepData& data, const SweepPlotOptions& options = {});
/// The same from a folder (for the report's appendix).
[[nodiscard]] Figure sweep_figure(FigureMaker& maker, const std::filesystem::path& sweep_dir,
                                  const SweepPlotOptions& options = {});

}  // namespace tres::render
