#pragma once
// Where tres's data is at run time: the 3-D models, the report's flight conditions and sweeps
// (README "Installing", docs/installing.md). Nothing absolute is compiled in, so an installed
// tree can be moved and a build-tree binary can be installed as it is. In order:
//  1. an environment variable naming the one folder (TRES_ASSETS_DIR, TRES_CONDITIONS_DIR,
//     TRES_SWEEPS_DIR; set and not empty), taken as given;
//  2. the installed layout beside the executable: <exe>/../share/tres (the relative path from
//     the install's bin/ to its data, CMAKE_INSTALL_BINDIR and CMAKE_INSTALL_DATADIR);
//  3. for a program of a build tree that is not in its bin/ (the test programs, the
//     benchmarks): the nearest folder above the executable's with share/tres/tres-build-tree.txt,
//     which CMake writes in build trees only (cmake/TresData.cmake); there share/tres holds
//     symbolic links to the source tree's folders, and build/bin/tres finds it by rule 2.
// The executable is /proc/self/exe with its symbolic links resolved, so a link to an installed
// tres (/usr/local/bin/tres -> /opt/tres/bin/tres) finds the data of the tree it points into.
#include <filesystem>
#include <string_view>

namespace tres {

/// The file whose presence marks a build tree's share/tres (rule 3 above).
inline constexpr std::string_view kBuildTreeMarker = "tres-build-tree.txt";

/// The data folder, share/tres of the installed tree or of the build tree (rules 2 and 3).
/// Throws EnvironmentError (exit code 4) saying where it looked and which variable to set:
/// `env_var` names the variable the caller honours and `holding` what it must hold
/// ("models/"), both only for that message.
[[nodiscard]] std::filesystem::path data_dir(std::string_view env_var = "TRES_ASSETS_DIR",
                                             std::string_view holding = "models/");

/// $`env_var` when set and not empty, else data_dir() / `subfolder` (data_dir() itself for an
/// empty `subfolder`). `holding` says what the folder holds, for the message when the data
/// is not found: "models/", "groups.json and the condition files".
[[nodiscard]] std::filesystem::path data_folder(std::string_view env_var, std::string_view subfolder,
                                                std::string_view holding);

/// The running program's own file (/proc/self/exe, links resolved); empty when it cannot be read.
[[nodiscard]] std::filesystem::path executable_path();

}  // namespace tres
