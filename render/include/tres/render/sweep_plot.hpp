#pragma once
// Figures of a sweep folder (docs/sweeps.md), drawn from DIR/sweep.json and DIR/results.csv
// only (the renderer never links the simulation):
//  - grid sweeps: success maps over two variables (x, y), one panel per value of a third
//    (panels), cells coloured by outcome, the success boundary drawn along cell edges, and
//    contours of the crewman's clearance (marching squares over the cell centres);
//  - Monte Carlo and Latin hypercube: the probability of success with its 95 % Wilson
//    interval (as the sample grows), a scatter of the first two variables by outcome, and
//    histograms of clearance, peak g and DRI split by outcome.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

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

/// The sweep's figure: a success map for a grid, the Monte Carlo page otherwise.
[[nodiscard]] Figure sweep_figure(FigureMaker& maker, const SweepData& data, const SweepPlotOptions& options = {});
/// The same from a folder (for the report's appendix).
[[nodiscard]] Figure sweep_figure(FigureMaker& maker, const std::filesystem::path& sweep_dir,
                                  const SweepPlotOptions& options = {});

}  // namespace tres::render
