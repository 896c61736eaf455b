#pragma once
// The check every drawing command makes of the run directories it reads (tres plot, animate,
// compare; docs/reliability.md): a damaged one is refused, exit 2, naming the file and what is
// wrong, unless --accept-damaged; a file-format-1 one (no `files`) is drawn with a warning.
#include <filesystem>
#include <string>
#include <vector>

namespace tres::cli {

/// Throws InputError unless `dir` is a folder: a mistyped path is said to be one ("no such run
/// directory"), not reported as a damaged run. Cheap: the drawing commands call it before they
/// start GL, so that a wrong path fails at once.
void require_run_directory(const std::filesystem::path& dir);

/// The warnings to show on the figure ("unverified (format 1)", or with `accept_damaged` the
/// damage found); empty for a verified directory. Throws InputError for a damaged one.
[[nodiscard]] std::vector<std::string> check_run_for_use(const std::filesystem::path& dir, bool accept_damaged);

/// The help text of --accept-damaged.
inline constexpr const char* kAcceptDamagedHelp =
    "Draw a run directory whose files do not match its summary.json anyway, with a warning on the figure";

}  // namespace tres::cli
