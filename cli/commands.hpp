#pragma once
// Each command group registers its subcommands on the top-level app. A subcommand's callback
// does the work and stores its exit code in `exit_code`; it reports a user's mistake by
// throwing tres::InputError (exit 2) and a bug by throwing anything else (exit 3). main()
// turns those into messages on stderr.
#include <CLI/CLI.hpp>

namespace tres::cli {
void add_run_commands(CLI::App& app, int& exit_code);     // run, validate, params
void add_plot_command(CLI::App& app, int& exit_code);     // plot sheet | conditions | sequence
void add_animate_command(CLI::App& app, int& exit_code);  // animate
void add_report_command(CLI::App& app, int& exit_code);   // report
void add_compare_command(CLI::App& app, int& exit_code);  // compare (exit 1 = differences)
/// sweep and sweep merge; also `plot sweep` on the plot subcommand when the renderer is built
/// (so it is registered after add_plot_command).
void add_sweep_commands(CLI::App& app, int& exit_code);
}  // namespace tres::cli
