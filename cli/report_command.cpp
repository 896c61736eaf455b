// tres report: the report's 31 runs, Figs. 2-40, index.html and report.json in one folder,
// redoing only what changed (report/include/tres/report/report.hpp, docs/report.md).
#include <functional>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "tres/common/error.hpp"
#include "tres/report/report.hpp"
#include "tres/report/run_and_judge.hpp"
#include "tres/sweep/runner.hpp"
#include "tres/sweep/sweep.hpp"

namespace tres::cli {
namespace {

struct ReportArgs {
  std::string out = "out/report";
  std::string only;
  std::string conditions;
  int jobs = 0;
  int figure_threads = 0;
  bool animations = true;
  bool force = false;
  bool sweeps = false;
  std::string sweeps_dir;
};

/// The report's appendix sweeps, run by tres::sweep (which depends on tres::report, so the
/// report cannot call it itself).
class LibrarySweep final : public report::AppendixSweep {
 public:
  explicit LibrarySweep(const std::filesystem::path& file) : sweep_(sweep::load_sweep(file)) {
    info_.title = sweep_.base.title;
    info_.sampling = sweep::to_string(sweep_.sampling);
    info_.runs = sweep_.runs;
    info_.fingerprint = sweep::sweep_fingerprint(sweep_);
    const auto& meta = sweep_.base.meta;
    if (meta.is_object() && meta.contains("reference_outcome") && meta["reference_outcome"].is_string()) {
      info_.reference_outcome = meta["reference_outcome"].get<std::string>();
    }
  }
  [[nodiscard]] const report::SweepInfo& info() const override { return info_; }
  std::int64_t run(const std::filesystem::path& dir, int jobs,
                   const std::function<void(std::int64_t, std::int64_t)>& progress) const override {
    const report::Judge judge;
    sweep::RunOptions o;
    o.jobs = jobs;
    if (progress) o.progress = [&progress](const sweep::Progress& p) { progress(p.done, p.total); };
    const sweep::RunReport rep = sweep::run_sweep(sweep_, dir, judge, o);
    for (const auto& why : rep.redone) fmt::print(stderr, "note: {}/{}\n", dir.string(), why);  // what its resume redid
    return rep.computed;
  }

 private:
  sweep::Sweep sweep_;
  report::SweepInfo info_;
};

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Regenerate the report: all runs, Figs. 2-40, index.html and report.json");
  cmd->add_option("-o,--out", args->out, "Output folder (default out/report)");
  cmd->add_option("--jobs", args->jobs, "Simulation threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--only", args->only, "Only these runs, e.g. 1,8,8b (and the figures that show them)");
  cmd->add_flag("--animations,!--no-animations", args->animations,
                "One 3-D animation per run (review layout and pace, 960x540, 30 fps MP4) and its poster (the default; "
                "--no-animations skips them)");
  cmd->add_flag("--force", args->force, "Redo everything, ignoring what is up to date");
  cmd->add_option("--conditions", args->conditions, "Folder of the flight conditions (default: report/conditions of the source tree)");
  auto* sweeps = cmd->add_flag("--sweeps", args->sweeps,
                               "Add the appendix: the sweeps listed in the sweeps folder's appendix.txt, their figures and findings");
  cmd->add_option("--sweeps-dir", args->sweeps_dir,
                  "Folder of the appendix's sweep files and appendix.txt (default: report/sweeps of the source tree)")
      ->needs(sweeps);
  cmd->add_option("--figure-threads", args->figure_threads, "Threads drawing sheets, one GL context each (default 1)")
      ->check(CLI::Range(1, 64))
      ->group("");  // for measurement (docs/performance.md); the output does not depend on it
  cmd->footer("Only what changed is redone (each run's resolved scenario and the tres version, each figure's runs\n"
              "and the stack fingerprint, each sweep's file, base scenario and tres version are hashed into\n"
              "OUT/manifest.json with each item's file hashes: a damaged or edited output is redone, saying why).\n"
              "Every file is written atomically; an interrupted report (or sweep) is completed\n"
              "by the next one. Progress on a terminal; a summary line always.\n"
              "The flight conditions are representative reconstructions, not the report's test data.");
  cmd->callback([args, &exit_code] {
    report::ReportOptions options;
    options.out = args->out;
    options.jobs = args->jobs;
    if (!args->only.empty()) options.only = {args->only};
    options.conditions_dir = args->conditions;
    options.animations = args->animations;
    options.force = args->force;
    options.figure_threads = args->figure_threads;
    options.sweeps = args->sweeps;
    options.sweeps_dir = args->sweeps_dir;
    options.load_sweep = [](const std::filesystem::path& file) -> std::unique_ptr<report::AppendixSweep> {
      return std::make_unique<LibrarySweep>(file);
    };
    const report::ReportSummary s = report::make_report(options);
    for (const auto& n : s.notes) fmt::print(stderr, "note: {}\n", n);
    fmt::print(stderr, "{} -> {}\n", s.line(), (std::filesystem::path(args->out) / "index.html").string());
    exit_code = kExitOk;
  });
}

}  // namespace tres::cli
