#pragma once
// A made-up but plausible run directory, for the renderer's tests, benchmarks and golden
// images only: a crewman rising about 30 ft and drifting aft, a rocket ahead of him, GEES
// pulses, the aircraft flying straight or rolling. Every column of docs/file-format.md is
// written in order, so the renderer is exercised exactly as by `tres run`. It is not physics.
#include <filesystem>
#include <string>

namespace tres::render {

struct SyntheticRun {
  std::string condition = "1";  ///< meta.condition
  std::string title = "Condition 1: level, non-maneuvering, slow (synthetic test history)";
  double duration_s = 1.2;       ///< last row time
  double dt_s = 0.005;           ///< output interval
  double speed_ft_s = 185.6;     ///< aircraft ground speed along its forward axis
  double pitch_deg = 4.0;        ///< THAV at t = 0
  double roll_rate_deg_s = 0.0;  ///< WA1; THAR grows through +-180 deg when large
  double climb_ft = 30.0;        ///< the crewman's rise at the end
  double drift_aft_ft = 25.0;    ///< his drift aft at the end
  bool changed_tharv = false;    ///< marks THARV = 63 deg as changed in scenario.resolved.yaml
  bool with_outcome = true;      ///< writes summary.json's outcome.text
  /// 1: the flat outcome of format 1 (text and three flags). 2: docs/model.md §10's outcome with
  /// every key, made-up figures stated in synthetic_v2_outcome() (a late strike on wing_left,
  /// the propeller's minimum and the aircraft's rotation null), and format_version 2 in
  /// summary.json and history.units.json.
  int format_version = 1;
};

/// The outcome object written for format_version 2 (JSON text), for tests to compare against.
[[nodiscard]] std::string synthetic_v2_outcome(double box_exit_s);

/// Writes history.csv, history.units.json, summary.json and scenario.resolved.yaml into `dir`
/// (created if needed). events.box_exit is the first row at which the crewman's CG is outside
/// docs/aircraft.md's overall box grown by 10 ft (BOX_MARGIN), null if he never leaves it.
void write_synthetic_run(const std::filesystem::path& dir, const SyntheticRun& run = {});

}  // namespace tres::render
