#include "tres/common/data_dir.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "tres/common/error.hpp"

// The installed data relative to the installed executable's folder, "../share/tres" by default
// (common/CMakeLists.txt computes it from GNUInstallDirs). Relative on purpose: the binary that
// gets installed carries no absolute path of the source, build or install tree.
#ifndef TRES_DATA_FROM_BIN
#error "TRES_DATA_FROM_BIN (the data folder relative to bin/) must be defined by the build"
#endif

namespace tres {
namespace fs = std::filesystem;

namespace {

bool is_folder(const fs::path& p) {
  std::error_code ec;  // an unreadable candidate is a candidate that is not there
  return fs::is_directory(p, ec);
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

fs::path executable_path() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty() || !exe.is_absolute()) return {};
  // The kernel's "/proc/self/exe" is the binary itself, links resolved; a binary removed since it
  // started reads "PATH (deleted)", whose folder may still hold the data.
  constexpr std::string_view kDeleted = " (deleted)";
  if (std::string s = exe.string(); s.size() > kDeleted.size() && s.ends_with(kDeleted)) {
    exe = s.substr(0, s.size() - kDeleted.size());
  }
  return exe;
}

fs::path data_dir(std::string_view env_var, std::string_view holding) {
  const fs::path exe = executable_path();
  if (exe.empty()) {
    throw EnvironmentError(
        "/proc/self/exe", "finding tres's data (share/tres) beside the executable",
        fmt::format("the executable's path cannot be read; set {} to the folder holding {}", env_var, holding));
  }
  const fs::path bin = exe.parent_path();
  // 2. The installed layout (and the build tree's bin/, which has the same neighbour).
  const fs::path installed = (bin / TRES_DATA_FROM_BIN).lexically_normal();
  if (is_folder(installed)) return installed;
  // 3. A build tree's program outside its bin/: the nearest marked share/tres above it.
  for (fs::path up = bin; !up.empty(); up = up.parent_path()) {
    const fs::path candidate = up / "share" / "tres";
    if (is_file(candidate / kBuildTreeMarker)) return candidate;
    if (up == up.root_path()) break;
  }
  throw EnvironmentError(installed.string(), "finding tres's data",
                         fmt::format("no such folder beside {} (the installed layout is bin/tres and share/tres/), and "
                                     "no build tree's share/tres/{} above it; set {} to the folder holding {}, or "
                                     "reinstall with cmake --install (README, \"Installing\")",
                                     exe.string(), kBuildTreeMarker, env_var, holding));
}

fs::path data_folder(std::string_view env_var, std::string_view subfolder, std::string_view holding) {
  const std::string name(env_var);
  if (const char* env = std::getenv(name.c_str()); env != nullptr && *env != '\0') return env;
  const fs::path root = data_dir(env_var, holding);
  return subfolder.empty() ? root : root / subfolder;
}

}  // namespace tres
