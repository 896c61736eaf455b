#pragma once
#include "tres/common/html.hpp"
// tres compare: two output trees (report folders, run directories, any folder) file by file.
//
// Every regular file under BASE and NEW is matched by its relative path; files only in one
// are "added" or "removed". Matched files are compared by kind:
//   .png   decoded pixels: exact when both carry the same `stack_fingerprint` text chunk,
//          perceptual otherwise (or always with `force_perceptual`), with pass/fail limits per
//          figure kind; a size mismatch is a change with its reason;
//   .csv   numbers, column by column (table_diff.hpp);
//   .json  numbers and values, field by field (json_diff.hpp);
//   video  (.mp4 .gif .webm .mkv .mov .avi) never byte-compared: the encoder's bytes are not
//          reproducible; listed as skipped (added and removed still count);
//   other  bytes.
// Temporary siblings of atomic writes (".NAME.tmp-PID-N") and the DIFF_DIR itself, when it lies
// inside a tree, are not part of the trees.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tres/compare/image_diff.hpp"
#include "tres/compare/table_diff.hpp"

namespace tres::compare {

enum class FigureKind { kResultSheet, kConditionsPage, kAnimationFrame, kOther };
[[nodiscard]] const char* to_string(FigureKind kind) noexcept;  // "result_sheet", ...

/// Pass/fail limits of the perceptual level for one figure kind. A figure passes when every
/// limit holds.
struct FigureLimits {
  double max_diff_fraction = 0.0;    ///< differing pixels / all pixels
  std::int64_t max_cluster_px = 0;   ///< pixels in the largest 8-connected cluster
  std::optional<double> min_ssim{};  ///< minimum windowed SSIM; unset: reported, not judged
};

struct Limits {
  std::map<FigureKind, FigureLimits> by_kind;
  [[nodiscard]] const FigureLimits& operator[](FigureKind kind) const;
};
/// The defaults (docs/compare.md says why): sheets and conditions pages 0.1 % of the pixels,
/// clusters up to 25 px; animation frames 0.5 %, 100 px; SSIM reported, not judged.
[[nodiscard]] Limits default_limits();
/// Reads a limits file (JSON), overriding the defaults key by key:
///   {"result_sheet": {"max_diff_fraction": 0.001, "max_cluster_px": 25, "min_ssim": 0.5},
///    "conditions_page": {...}, "animation_frame": {...}, "other": {...}}
/// Throws tres::InputError naming the file and key.
[[nodiscard]] Limits read_limits(const std::filesystem::path& file);

struct CompareOptions {
  double threshold = 0.1;         ///< perceptual YIQ threshold, 0-1
  int ssim_window = 8;            ///< pixels
  bool force_perceptual = false;  ///< perceptual even when fingerprints match
  Limits limits = default_limits();
  Tolerances tolerances;              ///< CSV columns and JSON paths or keys
  std::filesystem::path assets_dir;   ///< when set: base/new/diff PNGs of each changed figure go here
  std::filesystem::path exclude_dir;  ///< a folder not part of either tree (DIFF_DIR)
};

enum class Status { kSame, kWithinLimits, kChanged, kAdded, kRemoved, kSkipped };
[[nodiscard]] const char* to_string(Status status) noexcept;  // "same", "within_limits", ...

struct FileResult {
  std::string path;  ///< relative, '/'-separated
  std::string type;  ///< "png", "csv", "json", "video", "bytes"
  Status status = Status::kSame;
  std::string level;       ///< "exact", "perceptual", "numbers", "bytes", ""
  std::string reason;      ///< one line for the terminal
  nlohmann::json details;  ///< everything measured (report.json)
  // Figures only: where the pictures for the page were written, relative to assets_dir's parent.
  std::string base_image, new_image, diff_image;
};

struct CompareResult {
  std::filesystem::path base, next;
  std::vector<FileResult> files;  ///< sorted by path
  int perceptual_fallbacks = 0;   ///< figures compared perceptually because fingerprints differed
  [[nodiscard]] int count(Status s) const noexcept;
  /// Changed, added or removed files: the exit code is 1.
  [[nodiscard]] bool has_changes() const noexcept;
};

/// Compares the trees. Throws tres::InputError for a missing tree or an unreadable PNG, CSV or
/// JSON (naming the file).
[[nodiscard]] CompareResult compare_trees(const std::filesystem::path& base, const std::filesystem::path& next,
                                          const CompareOptions& options = {});

/// report.json's document.
[[nodiscard]] nlohmann::json report_json(const CompareResult& result);
/// index.html: a self-contained static page (no scripts, no external resources; the images it
/// shows are the files under the assets folder beside it). Every input string is HTML-escaped.
[[nodiscard]] std::string report_html(const CompareResult& result);
/// The terminal summary: one line per file that is not the same, then the totals.
[[nodiscard]] std::string summary_text(const CompareResult& result, const std::string& diff_dir);
/// Escapes & < > " ' for HTML text and attributes.
using tres::html_escape;  // one implementation, in tres::common

/// Compares and writes DIFF_DIR (index.html, report.json, figures/) as one staged directory
/// that replaces any previous one only when complete.
[[nodiscard]] CompareResult compare_to_directory(const std::filesystem::path& base, const std::filesystem::path& next,
                                                 const std::filesystem::path& diff_dir, CompareOptions options);

}  // namespace tres::compare
