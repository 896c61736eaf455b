#pragma once
// Runs the tres executable as a user would and captures its exit code and output; temporary
// folders and whole-file reads. Shared by the command-line, sweep, report and compare tests.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tres::test {

struct Invocation {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh folder under the system temp dir, removed on destruction.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("tres_test_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  [[nodiscard]] std::filesystem::path operator/(const std::string& s) const { return path / s; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return path / name;
  }
};

/// `env` (VAR=value shell words, may be empty) in front of the executable, `args` after it
/// (shell words: quote them yourself); stdout and stderr captured, no stdin.
inline Invocation run_tres_with(const std::string& env, const std::string& args, const TempDir& tmp) {
  const auto out = tmp / ".stdout", err = tmp / ".stderr";
  const std::string cmd =
      env + " '" + std::string(TRES_EXE) + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Invocation r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline Invocation run_tres(const std::string& args, const TempDir& tmp) { return run_tres_with("", args, tmp); }

/// With LD_DEBUG=libs the loader prints "find library=libX.so.N [0]; searching", then "trying
/// file=/lib/.../libX.so.N" for every library it opens, before main or by dlopen.
inline bool opens(const std::string& loader_log, const std::string& library) {
  return loader_log.find("library=" + library) != std::string::npos ||
         loader_log.find("/" + library) != std::string::npos;
}

inline std::string source_path(const std::string& rel) { return std::string(TRES_SOURCE_DIR) + "/" + rel; }

}  // namespace tres::test
