#pragma once
#include "tres/common/html.hpp"
// `tres report`: the report's 31 runs and its Figs. 2-40 regenerated into one folder, with an
// HTML index (index.html) and the same numbers for machines (report.json). docs/report.md.
//
// Layout of the output folder:
//   runs/<run>/                 run directories (docs/file-format.md), e.g. runs/8b/
//   fig-NN.png                  Figs. 02-09 (flight conditions) and 10-40 (result sheets)
//   thumbs/fig-NN.png           small copies for the index page
//   animations/<run>/           animation.mp4 and poster.png (with --animations)
//   sweeps/<name>/              the appendix's sweep folders (with --sweeps; docs/sweeps.md)
//   fig-sweep-<name>.png        their figures (thumbs/fig-sweep-<name>.png: small copies)
//   launch/<run>.json           with --sweeps: each run judged at 24 launch instants
//   fig-launch-NN.png           their figures, one per group of rotating conditions (Fig. NN's)
//   claims.json                 with --sweeps: the report's three claims, tested
//   index.html, report.json     the page and its numbers
//   manifest.json               the input hash of every finished item (incremental reruns)
// Every file appears under its final name only when complete (temporary sibling + rename),
// and an item is entered in the manifest only after its files are in place, so a killed
// report is completed by the next one. Nothing written depends on --jobs or on the clock.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tres::report {

/// One run of the report (report/conditions/groups.json).
struct PlannedRun {
  std::string run;                       ///< "8", "8b"
  std::string condition;                 ///< the flight condition, "8"
  int figure = 0;                        ///< its result sheet, 10-40
  std::optional<int> conditions_figure;  ///< its flight-condition sheet, 2-9 (none for 24, 25)
  double THARV_deg = 77.0;
  std::string description;        ///< what the condition represents
  std::string reference_outcome;  ///< the report's stated outcome: "success" | "failure"
  std::string file;               ///< scenario file, relative to the conditions folder
};

/// One flight-condition sheet (Figs. 2-9) and the conditions it shows, in the report's order.
struct ConditionsFigure {
  int figure = 0;
  std::vector<std::string> conditions;
};

struct Plan {
  std::filesystem::path conditions_dir;
  std::string reconstruction_note;                   ///< "Representative reconstruction, not the test data: ..."
  std::vector<PlannedRun> runs;                      ///< in figure order (10-40)
  std::vector<ConditionsFigure> conditions_figures;  ///< in figure order (2-9)

  [[nodiscard]] const PlannedRun* find(std::string_view run) const;
};

/// The committed flight conditions: $TRES_CONDITIONS_DIR if set, else share/tres/conditions of
/// the installed or build tree (tres::data_folder(), tres/common/data_dir.hpp; the build tree's
/// links to report/conditions). Throws tres::EnvironmentError saying where it looked when there is none.
[[nodiscard]] std::filesystem::path default_conditions_dir();
/// Reads groups.json. Throws tres::InputError naming the file for a missing or malformed one.
[[nodiscard]] Plan load_plan(const std::filesystem::path& conditions_dir);
/// "1,8,8b" -> {"1", "8", "8b"} in the plan's order; leading zeros are ignored ("08b" is "8b").
/// Throws tres::InputError (field "only") naming an unknown run and listing the valid ones.
[[nodiscard]] std::vector<std::string> parse_only(std::string_view text, const Plan& plan);

/// One figure to draw: a flight-condition sheet (runs = one run per shown condition) or a
/// result sheet (runs = the one run).
struct PlannedFigure {
  int figure = 0;
  bool conditions_sheet = false;
  std::vector<std::string> runs;
  [[nodiscard]] std::string file_name() const;  ///< "fig-02.png"
};
/// The figures for the selected runs: every flight-condition sheet that shows at least one of
/// them (drawn from the 13° run of each shown condition when selected, else its "b" run) and
/// each run's result sheet, in figure order.
[[nodiscard]] std::vector<PlannedFigure> plan_figures(const Plan& plan, const std::vector<std::string>& selected);

/// The appendix's envelope sweeps (docs/report.md, "Appendix"): $TRES_SWEEPS_DIR if set, else
/// share/tres/sweeps of the installed or build tree (the build tree's links to report/sweeps;
/// tres::data_folder()). Its appendix.txt lists the sweep files the appendix shows.
[[nodiscard]] std::filesystem::path default_sweeps_dir();
/// Reads `dir`/appendix.txt: one sweep file per line, relative to `dir`, in the appendix's
/// order ('#' starts a comment). Throws tres::InputError "FILE:LINE: NAME: ..." for a missing
/// file, a name used twice, or a name that is not a plain file name.
[[nodiscard]] std::vector<std::filesystem::path> load_appendix_list(const std::filesystem::path& dir);

struct ReportOptions {
  std::filesystem::path out = "out/report";
  std::filesystem::path conditions_dir;  ///< empty: default_conditions_dir()
  int jobs = 0;                          ///< simulation threads; <= 0: all cores
  std::vector<std::string> only;         ///< run labels as given to --only; empty: all 31
  bool animations = false;
  bool force = false;            ///< redo everything, ignoring the manifest
  std::optional<bool> progress;  ///< live progress on stderr; unset: when stderr is a tty
  /// Threads drawing sheets, each with its own GL context (0: the measured default, one;
  /// docs/performance.md). Output bytes do not depend on it.
  int figure_threads = 0;
  /// The appendix (--sweeps): every sweep of sweeps_dir/appendix.txt run into OUT/sweeps/<name>/,
  /// its figure, and a sentence on what it shows against the report's claims; the launch-instant
  /// study of every selected run (OUT/launch/, fig-launch-NN.png); the report's three claims
  /// tested by simulation. The sweeps are read and run by tres::sweep.
  bool sweeps = false;
  std::filesystem::path sweeps_dir;  ///< empty: default_sweeps_dir()
};

struct ReportSummary {
  int runs = 0, runs_done = 0;  ///< selected; simulated this time
  int successes = 0, agreements = 0;
  /// Our outcome against the report's stated one, over the runs that have both.
  int both_success = 0, both_failure = 0, ours_success_report_failure = 0, ours_failure_report_success = 0;
  int figures = 0, figures_drawn = 0;
  int sequences_drawn = 0;  ///< runs/<run>/sequence.png (and fig-01.png) drawn now
  int animations = 0, animations_done = 0;
  bool figures_available = true;                     ///< false when tres was built without the renderer
  int sweeps = 0, sweeps_done = 0;                   ///< the appendix's sweeps; run (or resumed) this time
  std::int64_t sweep_runs = 0, sweep_runs_done = 0;  ///< their runs; simulated this time
  int sweep_figures_drawn = 0;
  /// The launch-instant study (with --sweeps): runs judged at 24 instants each; simulated now.
  std::int64_t launch_runs = 0, launch_runs_done = 0;
  int launch_figures = 0, launch_figures_drawn = 0;
  bool claims_done = false;  ///< the report's three claims simulated this time
  double simulation_s = 0.0, sheets_s = 0.0, sweeps_s = 0.0, animations_s = 0.0, html_s = 0.0, total_s = 0.0;
  std::vector<std::string> notes;          ///< e.g. why no animation video
  [[nodiscard]] std::string line() const;  ///< the one-line summary printed at the end
};

/// Runs, draws and writes what is out of date. Throws tres::InputError for bad options or
/// conditions; a failing run is a bug (rethrown after the other threads stop).
[[nodiscard]] ReportSummary make_report(const ReportOptions& options);

/// Escapes &, <, >, " and ' for HTML text and attribute values.
using tres::html_escape;  // one implementation, in tres::common

/// A launch-instant figure (docs/report.md, "The launch instant"): per run of a group of rotating
/// conditions, the margin at each of its instants. Plain data; the drawer hands it to the renderer.
struct LaunchPlot {
  struct Point {
    double start_s = 0.0;
    bool success = false;
    double margin_ft = 0.0;  ///< the miss distance when clear, else the strike's clearance; NaN when neither
  };
  struct Series {
    std::string run, label;  ///< "8b", "8b: THARV 63°"
    double period_s = 1.0;   ///< the x axis of its panel runs 0..period_s
    std::vector<Point> points;
  };
  std::string title;
  std::vector<Series> series;
};

// The drawing side, implemented in report_figures.cpp when tres is built with the renderer
// (report_figures_none.cpp otherwise).

/// Draws figures from run directories and writes them (with their thumbnails) atomically.
class FigureDrawer {
 public:
  virtual ~FigureDrawer() = default;
  /// Everything that can change the pixels (tres::render::stack_fingerprint).
  [[nodiscard]] virtual const std::string& fingerprint() const = 0;
  /// Draws `figure` from `run_dirs` into `out`/fig-NN.png and `out`/thumbs/fig-NN.png.
  /// `note` is printed under the caption and stored in the PNG's metadata. The files may be
  /// written after the call returns, by the drawer's writer thread, which then calls `written`
  /// (there: it must be thread-safe); flush() waits for them and throws a failed write's error.
  virtual void draw(const PlannedFigure& figure, const std::vector<std::filesystem::path>& run_dirs,
                    const std::filesystem::path& out, const std::string& note, std::function<void()> written) = 0;
  /// Draws the figure of the finished sweep folder `sweep_dir` (tres::render::sweep_figure)
  /// into `out`/`file_name` and `out`/thumbs/`file_name`, `note` in the PNG's metadata.
  virtual void draw_sweep(const std::filesystem::path& sweep_dir, const std::filesystem::path& out,
                          const std::string& file_name, const std::string& note) = 0;
  /// Draws the sequence still of `run_dir` (tres::render::sequence_figure) once and writes it
  /// to each of `pngs` (a run's sequence.png, and fig-01.png for run 1) and, when `thumb` is not
  /// empty, its thumbnail there; written later, as draw() says.
  virtual void draw_sequence(const std::filesystem::path& run_dir, const std::vector<std::filesystem::path>& pngs,
                             const std::filesystem::path& thumb, const std::string& note,
                             std::function<void()> written) = 0;
  /// Waits until every file of draw() and draw_sequence() is written; throws the first error.
  virtual void flush() = 0;
  /// Draws a launch-instant figure into `out`/`file_name` and `out`/thumbs/`file_name`.
  virtual void draw_launch(const LaunchPlot& plot, const std::filesystem::path& out, const std::string& file_name,
                           const std::string& note) = 0;
};
/// A drawer owning its GL context (make one per drawing thread, in that thread); null when
/// tres was built without the renderer.
[[nodiscard]] std::unique_ptr<FigureDrawer> make_figure_drawer();

struct AnimationOutcome {
  bool video = false;
  std::string note;
};
/// Renders animations/<run>/animation.mp4 (the review layout and pace, 960x540, 30 fps, H.264
/// yuv420p, +faststart) and poster.png (the frame at the strike's clearance_t_s of a failure,
/// the nearest approach's miss_t_s of a success, else emergence) for one run directory (staged
/// and renamed into place). Throws when tres was built without the renderer.
AnimationOutcome write_animation(const std::filesystem::path& run_dir, const std::filesystem::path& out_dir);
[[nodiscard]] bool animations_available();

}  // namespace tres::report
