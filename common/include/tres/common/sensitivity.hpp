#pragma once
// A one_at_a_time sweep read back as a sensitivity (docs/sweeps.md, "One factor at a time"):
// the base run's outputs and, per factor, the outputs with that factor at its low and at its
// high value. For the tornado figure (render/) and the report's sentences (report/), which must
// not depend on each other, so it lives here beside sweep_results.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tres/common/sweep_results.hpp"

namespace tres {

/// One run's outputs that a sensitivity compares; NaN where results.csv's cell is empty.
struct SensitivityOutputs {
  double margin_ft = kSweepNaN;        ///< the miss distance when clear, else the clearance when struck (<= 0), ft
  double snatch_peak_g = kSweepNaN;    ///< the snatch's peak GEES, g
  double tow_mean_gmm2_g = kSweepNaN;  ///< the pull: the mean GMM2 over the tow, g
  double emergence_s = kSweepNaN;      ///< s; NaN when he never emerged
  double dri = kSweepNaN;              ///< the dynamic response index
};

/// How an output is named and shown; sensitivity_outputs() lists them in the figure's order.
struct SensitivityOutputInfo {
  std::string_view column;  ///< results.csv's column ("margin_ft")
  std::string_view title;   ///< "Miss distance / clearance when struck"
  std::string_view unit;    ///< "ft", "g", "s"; empty for the DRI
  double SensitivityOutputs::*field;
};
[[nodiscard]] std::span<const SensitivityOutputInfo> sensitivity_outputs();

/// The outputs of one results.csv row.
[[nodiscard]] SensitivityOutputs outputs_of(const SweepRow& row);

struct SensitivityFactor {
  std::string name, unit;                      ///< "LJTMAX", "lbf"; unit empty for a choice or a pure number
  std::string low_text, high_text, base_text;  ///< "1600 lbf", "2400 lbf", "2000 lbf"; "cg", "distributed"
  std::string label;                           ///< "LJTMAX 1600 / 2400 lbf", "ROCKET_AERO cg / distributed"
  double low = kSweepNaN, high = kSweepNaN, base = kSweepNaN;  ///< display unit; a choice: indices into its names
  SensitivityOutputs at_low, at_high;                          ///< runs 2i+1 and 2i+2
};

struct Sensitivity {
  std::string title;
  SensitivityOutputs base;                 ///< run 0, the base scenario unchanged
  std::vector<SensitivityFactor> factors;  ///< in the sweep file's order
};

/// The sensitivity of a one_at_a_time sweep. Throws InputError naming DIR/sweep.json or
/// DIR/results.csv (data.dir) when the data are not a complete one-at-a-time set: another
/// sampling, a run missing or given twice, or a run whose values are not the ones its index
/// implies (run 0 all at the base, run 2i+1 factor i low, run 2i+2 factor i high).
[[nodiscard]] Sensitivity sensitivity_of(const SweepData& data);

}  // namespace tres
