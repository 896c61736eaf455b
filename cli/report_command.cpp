// tres report: the report's 31 runs, Figs. 2-40, index.html and report.json in one folder,
// redoing only what changed (report/include/tres/report/report.hpp, docs/report.md).
#include <functional>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "tres/common/error.hpp"
#include "tres/report/report.hpp"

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
  cmd->add_option("--conditions", args->conditions,
                  "Folder of the flight conditions (default: report/conditions of the source tree)");
  auto* sweeps = cmd->add_flag(
      "--sweeps", args->sweeps,
      "Add the appendix: the sweeps listed in the sweeps folder's appendix.txt, their figures and findings");
  cmd->add_option("--sweeps-dir", args->sweeps_dir,
                  "Folder of the appendix's sweep files and appendix.txt (default: report/sweeps of the source tree)")
      ->needs(sweeps);
  cmd->add_option("--figure-threads", args->figure_threads, "Threads drawing sheets, one GL context each (default 1)")
      ->check(CLI::Range(1, 64))
      ->group("");  // for measurement (docs/performance.md); the output does not depend on it
  cmd->footer(
      "Only what changed is redone (each run's resolved scenario and the tres version, each figure's runs\n"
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
    const report::ReportSummary s = report::make_report(options);
    for (const auto& n : s.notes) fmt::print(stderr, "note: {}\n", n);
    fmt::print(stderr, "{} -> {}\n", s.line(), (std::filesystem::path(args->out) / "index.html").string());
    exit_code = kExitOk;
  });
}

}  // namespace tres::cli
