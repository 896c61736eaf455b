#pragma once
// Envelope sweeps, Monte Carlo and one-factor-at-a-time sensitivity (docs/sweeps.md). A sweep
// file names a base scenario and the variables to vary, as a full grid, a Latin hypercube, a
// Monte Carlo sample or one factor at a time. Each run is the base scenario with one value per
// variable applied through sim::apply_setting (so a variable is anything --set accepts: a
// docs/model.md §9 parameter, PA2, airspeed, flight_path_angle, THAV, THAB, THAR, or a table
// column WA1..WA3, DVA1..DVA3 as a constant), simulated and judged in memory
// (pipeline::run_and_judge). one_at_a_time varies the escape system's parameters only, and the
// two drag laws ROCKET_AERO and CREW_AERO by their level names.
//
// Values of a variable are kept in the unit the file gives them in ("display unit"; the
// parameter's bare unit when the file gives bare numbers), written into results.csv in that
// unit and applied as the text "VALUE UNIT", so the CSV shows exactly what each run used.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tres/sim/scenario.hpp"

namespace tres::sweep {

enum class Sampling { grid, latin_hypercube, monte_carlo, one_at_a_time };
[[nodiscard]] const char* to_string(Sampling s);

/// A sampled variable's distribution, in the variable's display unit.
struct Distribution {
  enum class Kind { uniform, normal } kind = Kind::uniform;
  double a = 0.0, b = 0.0;  ///< uniform: low, high; normal: mean, standard deviation
};

struct Variable {
  std::string name;            ///< as apply_setting knows it ("airspeed", "WA1", "THARV")
  std::string unit;            ///< display unit ("kt", "deg/s"); empty for a dimensionless parameter
  std::string where;           ///< "FILE:LINE" of its key, for messages
  std::string field;           ///< its place in the file ("grid.airspeed"), for messages
  std::vector<double> values;  ///< grid: the axis values in order; one_at_a_time: low, high
  Distribution distribution;   ///< latin_hypercube, monte_carlo
  /// A choice (one_at_a_time's ROCKET_AERO, CREW_AERO): its level names; its values are
  /// indices into them. Empty for a number.
  std::vector<std::string> levels;
  /// one_at_a_time: the base scenario's value, in the display unit (a choice: its level's index).
  double base = std::numeric_limits<double>::quiet_NaN();
  /// "airspeed [kt]", "CROPE": results.csv's column header.
  [[nodiscard]] std::string header() const;
  /// "1600 lbf", "0.1", "cg": a value as it is applied and written in messages.
  [[nodiscard]] std::string text(double value) const;
  /// results.csv's cell: the number's shortest text, or a choice's level name.
  [[nodiscard]] std::string cell(double value) const;
};

struct Sweep {
  std::filesystem::path file;       ///< the sweep file as given
  std::string text;                 ///< its text (recorded in sweep.json)
  std::filesystem::path base_file;  ///< the base scenario, resolved against the sweep file's folder
  sim::Scenario base;               ///< with the `set:` block applied
  std::vector<std::pair<std::string, std::string>> fixed;  ///< the `set:` block, name -> value text
  Sampling sampling = Sampling::grid;
  std::vector<Variable> variables;  ///< grid: first varies slowest, last fastest
  /// Number of runs. one_at_a_time: 1 + 2N for N factors; run 0 is the base, run 2i+1 factor i
  /// at its low value and run 2i+2 at its high value, every other factor at the base's value.
  std::int64_t runs = 0;
  std::uint64_t seed = 0;                                          ///< latin_hypercube and monte_carlo
  nlohmann::ordered_json plot = nlohmann::ordered_json::object();  ///< optional `plot:` hints, as given
  /// Latin hypercube: per variable, the stratum of each run (a permutation of 0..runs-1).
  std::vector<std::vector<std::uint32_t>> strata;
};

/// Reads and checks a sweep file. Mistakes are InputError "FILE:LINE: FIELD: message", among
/// them: an unknown variable (with the nearest name), a bad or mixed unit, steps < 1, an
/// unknown distribution, and any run whose value apply_setting refuses (out of range);
/// for one_at_a_time also a variable that is not a parameter, a count of values other than two,
/// an unknown level of a choice, and a runs: or seed: key.
[[nodiscard]] Sweep load_sweep(const std::filesystem::path& file);
[[nodiscard]] Sweep parse_sweep(const std::string& text, const std::filesystem::path& file);

/// The values of run `index` (0-based), one per variable, in display units (a choice: its
/// level's index); one_at_a_time gives the base's value for the factors not varied.
[[nodiscard]] std::vector<double> run_values(const Sweep& sweep, std::int64_t index);
/// The scenario of run `index`: the base with run_values applied (one_at_a_time: only the
/// varied factor's value, so run 0 is the base scenario unchanged).
[[nodiscard]] sim::Scenario run_scenario(const Sweep& sweep, std::int64_t index);

/// A fingerprint of what the sweep computes (sweep text, base scenario as resolved, tres
/// version): a resumed or merged sweep must have the same.
[[nodiscard]] std::string sweep_fingerprint(const Sweep& sweep);
/// sweep.json's content for a whole sweep (shard empty) or one shard.
struct Shard {
  int index = 1, count = 1;  ///< 1-based, as --shard I/N
  [[nodiscard]] bool whole() const noexcept { return count == 1; }
};
/// Parses "I/N" (1 <= I <= N). Throws InputError naming --shard.
[[nodiscard]] Shard parse_shard(const std::string& text);
/// Runs [first, last) of shard I of N: contiguous slices, floor((I-1) R / N) to floor(I R / N).
[[nodiscard]] std::pair<std::int64_t, std::int64_t> shard_range(std::int64_t runs, const Shard& shard);

[[nodiscard]] nlohmann::ordered_json sweep_json(const Sweep& sweep, const Shard& shard);

/// results.csv's header line (no newline).
[[nodiscard]] std::string results_header(const Sweep& sweep);

}  // namespace tres::sweep
