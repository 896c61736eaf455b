#pragma once
// Two kinds of failure, kept apart on purpose:
//  - InputError: the user's mistake (a scenario file, a --set, a CSV). Reported as
//    "FILE:LINE: FIELD: what is wrong, what was expected", exit code 2.
//  - InternalError: a broken invariant inside tres (NaN in a state, a non-unit quaternion).
//    It names the body and quantity; exit code 3.
// and a third that is nobody's mistake:
//  - EnvironmentError: the machine failed a write (a full disk, a file-size limit, a path that
//    is a file or not writable). It names the file and the system's reason; exit code 4.
#include <stdexcept>
#include <string>

namespace tres {

/// Exit codes shared by every tres command.
enum ExitCode : int { kExitOk = 0, kExitDifferences = 1, kExitBadInput = 2, kExitInternal = 3, kExitEnvironment = 4 };

/// The line every `--help` ends with: what each exit code means.
inline constexpr const char* kExitCodesFooter =
    "Exit codes: 0 success, 1 differences (compare), 2 bad input or damaged input, 3 internal error, "
    "4 the environment failed (disk full, file-size limit, unwritable path).";

class InputError : public std::runtime_error {
 public:
  /// `where` is "FILE:LINE" (or an option name such as "--set"); `field` the key at fault.
  InputError(std::string where, std::string field, std::string message);
  /// Without a location: the message alone (used when the place is already in the text).
  explicit InputError(std::string message);

  [[nodiscard]] const std::string& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::string where_, field_, message_;
};

class InternalError : public std::runtime_error {
 public:
  explicit InternalError(const std::string& message) : std::runtime_error(message) {}
};

class EnvironmentError : public std::runtime_error {
 public:
  /// "PATH: what was being done: the system's reason", e.g. "out/summary.json: cannot write: No space left on device".
  EnvironmentError(const std::string& path, const std::string& doing, int errno_value);
  EnvironmentError(const std::string& path, const std::string& doing, const std::string& reason);

  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& doing() const noexcept { return doing_; }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }
  /// The same failure said of `final_path` (a file written in a staging folder is named by
  /// the name it was going to have).
  [[nodiscard]] EnvironmentError renamed(const std::string& final_path) const { return {final_path, doing_, reason_}; }

 private:
  std::string path_, doing_, reason_;
};

/// "FILE:LINE" with a 1-based line; line <= 0 gives just FILE.
[[nodiscard]] std::string location(const std::string& file, int line);

}  // namespace tres
