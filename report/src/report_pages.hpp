#pragma once
// index.html and report.json from the plan and the run directories' summary.json files.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "claims.hpp"
#include "launch_study.hpp"
#include "sweep_info.hpp"
#include "tres/common/sweep_results.hpp"
#include "tres/report/report.hpp"

namespace tres::report::detail {

/// What the pages show of one run: its plan entry and its summary.json (null if missing).
struct RunPage {
  const PlannedRun* plan = nullptr;
  nlohmann::json summary;             ///< the run directory's summary.json
  bool animation = false;             ///< animations/<run>/animation.mp4 exists
  bool poster = false;                ///< animations/<run>/poster.png exists
  bool sequence = false;              ///< runs/<run>/sequence.png exists
  std::optional<LaunchStudy> launch;  ///< its launch-instant study (with --sweeps)
};

/// One launch-instant figure: fig-launch-NN.png for the rotating conditions of Fig. NN.
struct LaunchFigurePage {
  int conditions_figure = 0;
  std::string file, title;
  std::vector<std::string> runs;
  bool exists = false, thumb = false;
};

struct FigurePage {
  PlannedFigure figure;
  bool exists = false;  ///< fig-NN.png is there
  bool thumb = false;   ///< thumbs/fig-NN.png is there
};

/// What a sweep shows, measured from its rows and set against the report's claims (success
/// while roll and pitch rates stay below about 100 deg/s; about 15 deg of launcher tilt
/// suffices up to 340 kt), or P(success) with its 95 % interval for a sampled sweep.
struct SweepFinding {
  std::int64_t runs = 0, successes = 0;
  std::string text;                ///< plain UTF-8 sentences (escape for HTML)
  nlohmann::ordered_json numbers;  ///< the measured numbers the text states, for report.json
};
/// From the folder's results (tres::read_sweep_results).
[[nodiscard]] SweepFinding sweep_finding(const SweepData& table, const SweepInfo& info);

/// "fig-sweep-<name>.png": the figure of the appendix's sweep <name> (and its thumbnail's name);
/// a one-at-a-time sweep's is its tornado chart, "fig-<name>.png" (tornado-01: fig-tornado-01.png).
[[nodiscard]] inline std::string sweep_figure_file(const std::string& name, const std::string& sampling) {
  return (sampling == "one_at_a_time" ? "fig-" : "fig-sweep-") + name + ".png";
}

/// One sweep of the appendix.
struct SweepPage {
  std::string name;  ///< the sweep file's stem: sweeps/<name>/, fig-sweep-<name>.png
  std::string file;  ///< the sweep file's name in the sweeps folder
  SweepInfo info;
  SweepFinding finding;
  bool figure = false;  ///< fig-sweep-<name>.png is there
  bool thumb = false;   ///< thumbs/fig-sweep-<name>.png is there
  [[nodiscard]] std::string figure_file() const { return sweep_figure_file(name, info.sampling); }
  [[nodiscard]] std::string dir() const { return "sweeps/" + name; }
};

struct PageInput {
  const Plan* plan = nullptr;
  std::vector<RunPage> runs;
  std::vector<FigurePage> figures;
  std::string fingerprint;                  ///< empty when built without the renderer
  bool fig01 = false, fig01_thumb = false;  ///< fig-01.png (run 1's sequence still) and its thumbnail
  bool appendix = false;                    ///< --sweeps: the page and report.json have the appendix
  std::vector<SweepPage> sweeps;
  std::vector<LaunchFigurePage> launch_figures;
  /// The report's three claims tested (with --sweeps; none when their conditions are missing).
  std::optional<std::vector<claims::ClaimResult>> claims;
};

/// Our outcome of a run from its summary: "success", "failure" or "" (not judged).
[[nodiscard]] std::string our_outcome(const nlohmann::json& summary);
/// How many of `runs` are our successes: the one tally of report.json's counts, the counts'
/// HTML and the command's closing line.
[[nodiscard]] int successes(const std::vector<RunPage>& runs);

/// Our outcomes against the report's stated ones (report.json's counts.confusion). A run
/// without a stated outcome ("success" or "failure") or without ours is not compared.
struct Confusion {
  int both_success = 0, both_failure = 0;
  int ours_success_report_failure = 0, ours_failure_report_success = 0;
  int not_compared = 0;
  [[nodiscard]] int agreements() const { return both_success + both_failure; }
  [[nodiscard]] int compared() const {
    return agreements() + ours_success_report_failure + ours_failure_report_success;
  }
  /// What answering "success" for every compared run would agree on.
  [[nodiscard]] int report_successes() const { return both_success + ours_failure_report_success; }
};
[[nodiscard]] Confusion confusion(const std::vector<RunPage>& runs);
/// The same for "success at the majority of the launch instants" (at least 13 of 24); runs
/// without a study are not compared.
[[nodiscard]] Confusion launch_confusion(const std::vector<RunPage>& runs);

[[nodiscard]] std::string report_json(const PageInput& in);
[[nodiscard]] std::string index_html(const PageInput& in);

}  // namespace tres::report::detail
