#include "run_check.hpp"

#include <system_error>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/verify.hpp"

namespace tres::cli {

void require_run_directory(const std::filesystem::path& dir) {
  // Not "DIR/not found" with the advice to run it again, which is for a run whose files were
  // damaged.
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(dir.string(), "",
                     std::filesystem::exists(dir, ec) ? "not a folder; expected a run directory (tres run -o DIR)"
                                                      : "no such run directory");
  }
}

std::vector<std::string> check_run_for_use(const std::filesystem::path& dir, bool accept_damaged) {
  require_run_directory(dir);
  const RunCheck c = check_run_directory(dir);
  if (c.status == RunCheck::Status::kVerified) return {};
  if (c.status == RunCheck::Status::kUnverified) return {fmt::format("{}: {}", dir.string(), c.text())};
  if (!accept_damaged) {
    std::string text;
    for (const auto& p : c.problems) text += fmt::format("{}{}/{}", text.empty() ? "" : "\n", dir.string(), p);
    throw InputError(text +
                     "\n(the run directory is damaged: run it again, or give --accept-damaged to draw it anyway)");
  }
  std::vector<std::string> out;
  for (const auto& p : c.problems) out.push_back(fmt::format("DAMAGED, drawn anyway: {}/{}", dir.string(), p));
  return out;
}

}  // namespace tres::cli
