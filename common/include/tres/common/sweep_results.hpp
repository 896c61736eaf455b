#pragma once
// A sweep folder's results as data (docs/sweeps.md): DIR/sweep.json (what was varied) and
// DIR/results.csv (one judged run a row). Read by the sweep figures (render/) and by the
// report's appendix sentences (report/), which must not depend on each other.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tres {

struct SweepVariable {
  std::string name, unit, column;  ///< "airspeed", "kt", "airspeed [kt]"
  std::vector<double> values;      ///< grid axis values (empty for sampled variables)
};

struct SweepRow {
  std::int64_t run = 0;
  std::vector<double> values;      ///< one per variable, display units
  bool extracted = false, clear = false, success = false;
  double clearance_ft = 0.0;       ///< NaN when the file leaves it empty
  double peak_gees = 0.0, dri = 0.0;
  double emergence_s = 0.0;        ///< NaN when not extracted
};

struct SweepData {
  std::string title, sampling, tres_version, fingerprint;
  std::int64_t runs = 0;
  std::optional<std::uint64_t> seed;
  std::vector<SweepVariable> variables;
  std::map<std::string, std::string> plot;  ///< the sweep file's plot: hints (x, y, panels)
  std::vector<SweepRow> rows;                ///< in run order
};

/// Reads DIR/sweep.json and DIR/results.csv. Throws InputError naming the file and line.
[[nodiscard]] SweepData read_sweep_results(const std::filesystem::path& dir);

/// 95 % Wilson score interval of k successes in n trials (z = 1.959963984540054); [0, 1] for n = 0.
struct Interval { double lo = 0.0, hi = 0.0; };
[[nodiscard]] Interval wilson_interval(std::int64_t k, std::int64_t n);

}  // namespace tres
