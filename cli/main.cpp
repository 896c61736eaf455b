// tres: the tractor-rocket escape simulator's command line.
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include <fmt/core.h>

#include "commands.hpp"
#include "option_fields.hpp"
#include "tres/common/error.hpp"
#include "tres/common/huge_page_heap.hpp"
#include "tres/common/version.hpp"

namespace {
/// Appends the exit codes to the footer of `app` and of every subcommand below it.
void add_exit_code_footers(CLI::App& app) {
  const std::string old = app.get_footer();
  app.footer(old.empty() ? std::string(tres::kExitCodesFooter) : old + "\n" + tres::kExitCodesFooter);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_exit_code_footers(*sub);
}
}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f) write() then fails with EFBIG, which names the file and
  // exits 4, instead of the signal killing tres without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  // The first 8 MB of the main heap on huge pages for every command that does work: its memory is
  // nearly all fresh, and `tres run` of the static case spent 5 of its 29 ms in 900 page faults
  // (huge_page_heap.hpp). Before the command line's own objects are made, so that they are
  // on those pages too (a fault costs about 10 us on this VM; 3 to 13 fewer). Not for
  // --version, --help, validate and params: a few hundred KB, where the first huge page's
  // zeroing would cost more than it saves.
  if (argc > 1 && argv[1][0] != '-' && std::string_view(argv[1]) != "validate" && std::string_view(argv[1]) != "params")
    tres::prepare_heap_for(std::size_t{8} << 20);
  CLI::App app{
      "tres: six-degree-of-freedom simulation of a tractor-rocket escape system,\n"
      "its judgement, and the report's figures.",
      "tres"};
  app.set_version_flag("--version", std::string(tres::version()));
  app.require_subcommand(1);
  app.fallthrough();
  int exit_code = tres::kExitOk;
  tres::cli::add_run_commands(app, exit_code);
#ifdef TRES_HAVE_RENDER
  tres::cli::add_plot_command(app, exit_code);
  tres::cli::add_animate_command(app, exit_code);
#endif
  tres::cli::add_report_command(app, exit_code);
  tres::cli::add_compare_command(app, exit_code);
  tres::cli::add_sweep_commands(app, exit_code);
  add_exit_code_footers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? tres::kExitOk : tres::kExitBadInput;
  } catch (const tres::InputError& e) {
    fmt::print(stderr, "{}\n", tres::cli::user_message(e));
    return tres::kExitBadInput;
  } catch (const tres::EnvironmentError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return tres::kExitEnvironment;
  } catch (const std::filesystem::filesystem_error& e) {
    // Creating, renaming or removing a folder failed: the machine's reason, with the paths.
    std::string paths = e.path1().string();
    if (!e.path2().empty()) paths += " -> " + e.path2().string();
    fmt::print(stderr, "{}: {}\n", paths, e.code().message());
    return tres::kExitEnvironment;
  } catch (const tres::InternalError& e) {
    fmt::print(stderr, "internal error (a bug in tres, please report it): {}\n", e.what());
    return tres::kExitInternal;
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error (a bug in tres, please report it): {}\n", e.what());
    return tres::kExitInternal;
  }
  return exit_code;
}
