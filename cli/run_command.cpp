// tres run | validate | params: one scenario into a run directory, checking scenario files,
// and the parameter table.
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "model_cache.hpp"
#include "option_fields.hpp"
#include "tres/common/error.hpp"
#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sim/run_directory.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/units.hpp"

namespace tres::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  double rtol = sim::RunOptions{}.rtol;
  bool quiet = false;
};

void run(const RunArgs& a) {
  const sim::Scenario s = load_scenario_with_sets(a.scenario, a.sets);
  if (!(a.rtol > 0.0 && a.rtol < 1e-2))
    throw InputError("--rtol", "", fmt::format("{} is out of range; expected 0 < rtol < 0.01", a.rtol));
  sim::RunOptions options;
  options.rtol = a.rtol;
  // The judged surfaces from the model's copy, which keeps them: building the trees and the
  // hull was 1.5-2 ms of the command (docs/performance.md, "Whole commands").
  const pipeline::Judge judge(judged_surfaces());
  const pipeline::JudgedRun jr = pipeline::run_and_judge(judge, s, options);
  sim::write_run_directory(a.out, s, jr.result, jr.outcome.json);
  if (!a.quiet) {
    fmt::print("{}: {}\n", a.out, s.title);
    fmt::print("  {}\n", jr.outcome.text);
    fmt::print("  {} ({}, {} rows, {} derivative evaluations)\n", jr.outcome.success ? "success" : "failure",
               sim::to_string(jr.result.end_reason), jr.result.history.rows.size(), jr.result.derivative_evaluations);
  }
}

void validate(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  for (const auto& f : files) {
    const sim::Scenario s = load_scenario_with_sets(f, sets);
    fmt::print("{}: ok ({}; {} table rows)\n", f, s.title, s.aircraft.table.size());
  }
}

void params() {
  fmt::print("{:<17} {:>9} {:<11} {}\n", "name", "default", "unit",
             "meaning ([choice]: filled in where the report is silent)");
  const sim::Parameters d;
  for (const auto& info : sim::parameter_table()) {
    const double v = d.*(info.field) / sim::bare_scale(info.unit);
    fmt::print("{:<17} {:>9} {:<11} {}{}\n", info.name, fmt::format("{:g}", v), info.unit.bare_unit, info.meaning,
               info.choice ? " [choice]" : "");
  }
  for (const auto& info : sim::named_parameter_table())
    fmt::print("{:<17} {:>9} {:<11} {}{}\n", info.name, info.default_text, info.unit, info.meaning,
               info.choice ? " [choice]" : "");
}

}  // namespace

void add_run_commands(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  auto* run_cmd = app.add_subcommand("run", "Simulate one scenario and judge it into a run directory");
  run_cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  run_cmd->add_option("-o,--out", args->out, "Run directory to write (history.csv, summary.json, ...)")->required();
  run_cmd->add_option("--set", args->sets,
                      "Override a parameter or aircraft field: NAME=VALUE (repeatable), e.g. THARV=63deg");
  run_cmd->add_option(
      "--rtol", args->rtol,
      fmt::format("Integrator relative tolerance (default {:g}, with DOP853: every event of the report's conditions "
                  "within 4e-8 s of a tight solution; docs/integrator.md)",
                  sim::RunOptions{}.rtol));
  run_cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  run_cmd->footer("Writes DIR atomically: a temporary folder renamed into place when complete.");
  run_cmd->callback([args, &exit_code] {
    run(*args);
    exit_code = kExitOk;
  });

  auto files = std::make_shared<std::vector<std::string>>();
  auto vsets = std::make_shared<std::vector<std::string>>();
  auto* val = app.add_subcommand("validate", "Check scenario files without running them");
  val->add_option("scenarios", *files, "Scenario files")->required();
  val->add_option("--set", *vsets, "Override as for `tres run`");
  val->callback([files, vsets, &exit_code] {
    validate(*files, *vsets);
    exit_code = kExitOk;
  });

  auto* par = app.add_subcommand("params", "List the model's parameters with defaults, units and meanings");
  par->callback([&exit_code] {
    params();
    exit_code = kExitOk;
  });
}

}  // namespace tres::cli
