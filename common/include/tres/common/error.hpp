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
#include <vector>

namespace tres {

/// Exit codes shared by every tres command.
enum ExitCode : int { kExitOk = 0, kExitDifferences = 1, kExitBadInput = 2, kExitInternal = 3, kExitEnvironment = 4 };

/// The line every `--help` ends with: what each exit code means.
inline constexpr const char* kExitCodesFooter =
    "Exit codes: 0 success, 1 differences (compare), 2 bad input or damaged input, 3 internal error, "
    "4 the environment failed (disk full, file-size limit, unwritable path).";

/// One thing wrong with an input: the field at fault (a parameter's name, "aircraft.table[2].T",
/// an options struct's member such as "dpi") and what is wrong with it, what was expected.
struct Problem {
  std::string field;
  std::string message;
};

class InputError : public std::runtime_error {
 public:
  /// `where` is "FILE:LINE" (or the source of a setting, such as the command line's "--set");
  /// `field` the key at fault. Library code that checks a struct given in code leaves `where`
  /// empty and names the struct's member in `field`: the command line maps such a field to its
  /// option (cli/option_fields.cpp), so no library error names a command-line flag.
  InputError(std::string where, std::string field, std::string message);
  /// Without a location: the message alone (used when the place is already in the text).
  explicit InputError(std::string message);
  /// Several problems at once (validate() of a library caller's Parameters and AircraftMotion):
  /// what() lists them "FIELD: message; FIELD: message", after "WHERE: " when there is a where.
  /// field() and message() are the first problem's. `problems` must not be empty.
  InputError(std::string where, std::vector<Problem> problems);

  [[nodiscard]] const std::string& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& field() const noexcept { return problems_.front().field; }
  [[nodiscard]] const std::string& message() const noexcept { return problems_.front().message; }
  /// Every problem; one (field(), message()) for an error made from a single field and message.
  [[nodiscard]] const std::vector<Problem>& problems() const noexcept { return problems_; }

 private:
  std::string where_;
  std::vector<Problem> problems_;  ///< never empty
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
