#pragma once
// The launch-instant study of the report's appendix (docs/report.md, "The launch instant"): every
// run judged again with the ejection entered at 24 instants of its manoeuvre's first period
// (docs/model.md §3, aircraft.start), T0_k = k P / 24, k = 0..23 (k = 0 is the standard run), so
// that a verdict no longer hangs on the one instant the reconstruction happens to start at.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tres/common/sweep_results.hpp"
#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sim/scenario.hpp"

namespace tres::report::detail {

using pipeline::Outcome;

inline constexpr int kLaunchInstants = 24;

/// The manoeuvre's period P: the condition's meta.rate_period_s (docs/conditions.md) for a
/// rotating condition, 1 s for a non-rotating one or a scenario without that meta.
[[nodiscard]] double launch_period_s(const sim::Scenario& s);
/// Whether the condition rotates: a non-zero mean or amplitude of any rate in its meta, or
/// (without that meta) a non-zero WA1..WA3 anywhere in its table.
[[nodiscard]] bool rotating(const sim::Scenario& s);
/// T0_k = k P / kLaunchInstants, k = 0..kLaunchInstants-1.
[[nodiscard]] std::vector<double> launch_instants(double period_s);
/// The scenario entered at `start_s` (aircraft.start), otherwise the same.
[[nodiscard]] sim::Scenario at_instant(const sim::Scenario& s, double start_s);

/// One judged instant, with the outcome's figures as summary.json has them (null: absent).
struct LaunchPoint {
  double start_s = 0.0;
  std::optional<bool> extracted, clear, success;
  std::optional<double> miss_ft;       ///< the miss distance (null without egress)
  std::optional<double> clearance_ft;  ///< the strike test's least distance
  /// The miss distance when clear, else the strike's clearance (<= 0): a sweep's margin_ft.
  [[nodiscard]] std::optional<double> margin_ft() const;
};
[[nodiscard]] LaunchPoint launch_point(double start_s, const Outcome& outcome);

struct LaunchStudy {
  std::string run;
  double period_s = 1.0;
  bool rotating = false;
  std::vector<LaunchPoint> points;  ///< in instant order

  [[nodiscard]] int successes() const;
  /// "Success at the majority of instants": at least 13 of 24 (more than half).
  [[nodiscard]] bool majority_success() const { return 2 * successes() > static_cast<int>(points.size()); }
  [[nodiscard]] Interval interval_95() const;
  [[nodiscard]] std::optional<double> miss_min_ft() const;
  [[nodiscard]] std::optional<double> miss_median_ft() const;  ///< of the instants that have one
};

/// The study's file (launch/<run>.json in the report folder) and back; from_json throws
/// tres::InputError naming `where` for a malformed one.
[[nodiscard]] nlohmann::ordered_json to_json(const LaunchStudy& study);
[[nodiscard]] LaunchStudy launch_study_from_json(const nlohmann::json& j, const std::string& where);
/// report.json's per-run `launch_instants`: {"n", "successes", "p_success", "interval_95",
/// "miss_min_ft", "miss_median_ft"}.
[[nodiscard]] nlohmann::ordered_json launch_instants_json(const LaunchStudy& study);

}  // namespace tres::report::detail
