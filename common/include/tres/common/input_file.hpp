#pragma once
// Reading the files a user gives tres (a scenario, a sweep, a table), within bounds: the
// limits every text input shares (README "Limits", docs/reliability.md).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace tres {

/// The largest input file tres reads: 16 MiB. The largest legitimate input, a table_csv of
/// 100,000 rows, is about 4 MB; more would only feed a parser that builds trees many times the
/// text's size (yaml-cpp: about 100 bytes a node).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;

/// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing
/// above U+10FFFF), the rule nlohmann::json's dump() enforces on every string it writes.
[[nodiscard]] bool is_utf8(std::string_view text) noexcept;

/// Why a string read by yaml-cpp from UTF-8 text may not be UTF-8 (the InputError's text, one for
/// every YAML reader): yaml-cpp 0.7 writes the escapes \_ and \N (U+00A0, U+0085) as single
/// bytes, and takes a NUL byte in a plain scalar for the start of an escape.
inline constexpr std::string_view kNotUtf8AfterYaml =
    "not valid UTF-8 once read (the YAML escapes \\_ and \\N, or a NUL byte); expected UTF-8 text";

/// Refuses text of more than kMaxInputFileBytes, or that is not UTF-8: InputError at
/// "`file`:1" saying what was expected (`what`, e.g. "a YAML file").
void check_input_text(std::string_view text, const std::string& file, std::string_view what);

/// What read_input_file accepts besides regular files.
enum class FileKinds {
  regular_only,  ///< a file named inside another file (table_csv:, base:): a device or a pipe there is a mistake
  any,           ///< a file named on the command line: a pipe (`tres run <(...)`) is fine
};

/// What is wrong with `file` as an input file, or "" (symbolic links followed; never throws):
/// "not found", "is a folder", "is not a regular file (a device, a pipe or a socket)" (with
/// regular_only), or the system's reason it cannot be looked at ("cannot be read: File name
/// too long").
[[nodiscard]] std::string input_file_problem(const std::filesystem::path& file, FileKinds kinds);

/// Reads a whole input file, but never more than kMaxInputFileBytes + 1 bytes, so /dev/zero,
/// a file without newlines or one that keeps growing ends with an InputError naming the file
/// (and `field`, if not empty), as do a missing file, a folder and, with regular_only, a
/// device or a pipe.
[[nodiscard]] std::string read_input_file(const std::filesystem::path& file, const std::string& field, FileKinds kinds);

}  // namespace tres
