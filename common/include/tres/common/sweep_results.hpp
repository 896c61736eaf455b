#pragma once
// A sweep folder's results as data (docs/sweeps.md): DIR/sweep.json (what was varied) and
// DIR/results.csv (one judged run a row). Read by the sweep figures (render/) and by the
// report's appendix sentences (report/), which must not depend on each other.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tres {

constexpr double kSweepNaN = std::numeric_limits<double>::quiet_NaN();

struct SweepVariable {
  std::string name, unit, column;  ///< "airspeed", "kt", "airspeed [kt]"
  std::vector<double> values;      ///< grid axis values (empty for sampled variables)
  /// A choice (one_at_a_time's ROCKET_AERO, CREW_AERO): its level names; its results.csv
  /// cells ("cg") are read as indices into them. Empty for a number.
  std::vector<std::string> names;
  /// one_at_a_time: the low, high and base values, display unit (a choice: indices into names).
  double low = kSweepNaN, high = kSweepNaN, base = kSweepNaN;
  /// "1600 lbf", "0.1", "cg": a value as the sweep file writes it.
  [[nodiscard]] std::string text(double value) const;
};

/// One judged run of results.csv. Numbers are NaN where the cell is empty (null) or the
/// column is absent (a sweep written before it existed); optional flags are nullopt then.
struct SweepRow {
  std::int64_t run = 0;
  std::vector<double> values;                              ///< one per variable, display units
  bool extracted = false, clear = false, success = false;  ///< `clear` empty (never extracted) reads false
  double clearance_ft = 0.0;                               ///< the strike test's least distance, ft
  double peak_gees = 0.0, dri = 0.0;
  double emergence_s = 0.0;  ///< s; NaN when not extracted
  // docs/model.md §10's figures (results.csv of format 2, docs/sweeps.md):
  double egress_s = 0.0;           ///< s
  double miss_ft = 0.0;            ///< the miss distance, the ranking figure, ft
  std::string miss_part;           ///< "" when null
  double tail_clearance_ft = 0.0;  ///< ft above the fin tip
  double envelope_ft = 0.0;        ///< his CG to the aircraft's hull, ft, negative inside
  std::optional<bool> inside_envelope;
  double snatch_peak_g = 0.0;    ///< g
  double tow_mean_gmm2_g = 0.0;  ///< g
  std::optional<bool> recontact_late_strike, line_fouled;
  double margin_ft = 0.0;  ///< miss_ft when clear, else clearance_ft (<= 0): its zero is the success boundary
};

struct SweepData {
  std::string title, sampling, tres_version, fingerprint;
  std::filesystem::path dir;  ///< the folder read (empty for data made in memory), for messages
  std::int64_t runs = 0;
  std::optional<std::uint64_t> seed;
  std::vector<SweepVariable> variables;
  std::map<std::string, std::string> plot;  ///< the sweep file's plot: hints (x, y, panels)
  std::vector<SweepRow> rows;               ///< in run order
  std::vector<std::string> columns;         ///< results.csv's header, in file order

  /// Whether results.csv has the column (older sweeps lack docs/model.md §10's newer figures).
  [[nodiscard]] bool has_column(const std::string& name) const;
};

/// Reads DIR/sweep.json and DIR/results.csv. Throws InputError naming the file and line.
[[nodiscard]] SweepData read_sweep_results(const std::filesystem::path& dir);

/// How many of `rows` succeeded (extracted and clear): the one tally of the success map, the
/// Monte Carlo page and the report's sweep findings.
[[nodiscard]] std::int64_t successes(std::span<const SweepRow> rows);

/// 95 % Wilson score interval of k successes in n trials (z = 1.959963984540054); [0, 1] for n = 0.
struct Interval {
  double lo = 0.0, hi = 0.0;
};
[[nodiscard]] Interval wilson_interval(std::int64_t k, std::int64_t n);

}  // namespace tres
