#pragma once
// Self-checking run directories (docs/file-format.md, "files" and "self_hash"): summary.json
// lists every other file of its directory with its size, its row count (CSV) and its XXH3-64
// hash, and carries the hash of its own bytes with that hash zeroed. A reader checks them
// before it trusts the directory; docs/reliability.md says who checks and what follows.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tres {

/// XXH3-64 (libxxhash, seed 0) of `bytes` as 16 lowercase hex digits.
[[nodiscard]] std::string xxh3_hex(std::string_view bytes);

/// The placeholder the self hash is computed over: 16 ASCII '0'.
inline constexpr std::string_view kZeroHash = "0000000000000000";

/// One entry of summary.json's `files`.
struct FileRecord {
  std::uint64_t bytes = 0;
  std::optional<std::uint64_t> rows;  ///< CSV only: lines after the header
  std::string hash;                   ///< xxh3_hex of the content
};

/// The record of a file named `name` holding `content` (rows counted when the name ends in .csv).
[[nodiscard]] FileRecord file_record(std::string_view name, std::string_view content);

/// A file's record as an index of tres's outputs states it: summary.json (a run directory) and
/// results.check.json (a sweep) give its size, rows and hash; the report's manifest.json only
/// the hash.
struct StatedRecord {
  std::optional<std::uint64_t> bytes;
  std::optional<std::uint64_t> rows;  ///< CSV only
  std::string hash;
};

/// The one staleness test of tres's outputs: whether the file `root`/`name` still is what the
/// index `index` ("summary.json", "results.check.json", "manifest.json") recorded of it when it
/// was written. "" when it is; otherwise why, in the same words whichever index recorded it
/// ("history.csv: 311 rows, summary.json says 725: truncated or edited"). Size and rows are
/// compared before the hash because they say how the file was damaged. `found_hash`, when
/// given, gets the file's hash as found (when it could be read).
[[nodiscard]] std::string record_problem(const std::filesystem::path& root, std::string_view name,
                                         const StatedRecord& stated, std::string_view index,
                                         std::string* found_hash = nullptr);

/// Puts the self hash into `text`, which holds `"self_hash": "0000000000000000"` exactly once:
/// the hash of `text` as given replaces the zeros. Throws InternalError if the placeholder is
/// not there exactly once.
[[nodiscard]] std::string seal_self_hash(std::string text);

/// What a check of a run directory found.
struct RunCheck {
  enum class Status {
    kVerified,    ///< every listed file matches, and summary.json its own hash
    kUnverified,  ///< summary.json has no `files` (file format 1): nothing to check against
    kDamaged,     ///< something does not match; `problems` says what
  } status = Status::kVerified;
  std::vector<std::string> problems;          ///< "history.csv: 311 rows, summary.json says 725: truncated or edited"
  std::map<std::string, std::string> hashes;  ///< file name -> its hash as found (summary.json: its self hash)
  std::string unverified_why;                 ///< "format 1", or "no summary.json" (a history alone)

  [[nodiscard]] bool ok() const noexcept { return status != Status::kDamaged; }
  /// One line for a warning: "unverified (format 1)", "unverified (no summary.json)" or the
  /// problems joined by "; ".
  [[nodiscard]] std::string text() const;
};

/// Checks the run directory `dir` against its summary.json (never throws for damage; the
/// system's failure to read a file is a problem too). Without summary.json it is damaged when
/// the other files tres writes beside it are there, unverified when history.csv is alone.
[[nodiscard]] RunCheck check_run_directory(const std::filesystem::path& dir);

/// Reads a whole file as bytes; nullopt when it cannot be opened.
[[nodiscard]] std::optional<std::string> read_bytes_if_any(const std::filesystem::path& file);

}  // namespace tres
