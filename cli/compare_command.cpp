// tres compare BASE NEW -o DIFF_DIR: what changed between two output trees (compare/).
// Exit 0: no change beyond limits; 1: changes (including added and removed files); bad input
// (a missing tree, an unreadable PNG, CSV or JSON, a bad option) is tres::InputError, exit 2.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "run_check.hpp"
#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/compare/compare.hpp"
#include "tres/image/image.hpp"

namespace tres::cli {
namespace {

struct CompareArgs {
  std::string base, next, out, limits, fingerprint_of;
  double threshold = 0.1;
  int ssim_window = 8;
  bool perceptual = false, quiet = false, accept_damaged = false;
  std::vector<std::string> tolerances;
};

/// "COLUMN=ABS[,REL]" -> the override.
void parse_tolerance(const std::string& text, compare::Tolerances& out) {
  const auto eq = text.find('=');
  const auto bad = [&](const std::string& why) {
    return InputError("--tolerance", "",
                      fmt::format("'{}': {}, expected NAME=ABS[,REL] (e.g. PM1=1e-4,1e-6)", text, why));
  };
  if (eq == std::string::npos || eq == 0) throw bad("no NAME=");
  const std::string name = text.substr(0, eq), rest = text.substr(eq + 1);
  const auto comma = rest.find(',');
  compare::Tolerance t;
  try {
    std::size_t used = 0;
    const std::string abs_text = rest.substr(0, comma);
    t.abs = std::stod(abs_text, &used);
    if (used != abs_text.size()) throw bad("ABS is not a number");
    if (comma != std::string::npos) {
      const std::string rel_text = rest.substr(comma + 1);
      t.rel = std::stod(rel_text, &used);
      if (used != rel_text.size()) throw bad("REL is not a number");
    }
  } catch (const std::logic_error&) {
    throw bad("not a number");
  }
  if (!(t.abs >= 0.0) || !(t.rel >= 0.0)) throw bad("tolerances must be >= 0");
  out[name] = t;
}

/// Checks every run directory (a folder holding summary.json and history.csv) under `root`
/// (itself included) before it is compared; warnings on stderr.
void check_runs_under(const std::filesystem::path& root, bool accept_damaged) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto check = [&](const fs::path& dir) {
    if (fs::exists(dir / "summary.json", ec) && fs::exists(dir / "history.csv", ec)) {
      for (const auto& w : check_run_for_use(dir, accept_damaged)) fmt::print(stderr, "warning: {}\n", w);
    }
  };
  if (!fs::is_directory(root, ec)) return;  // compare says what is wrong with it
  check(root);
  for (fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    if (it->is_directory(ec)) check(it->path());
  }
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare",
                                 "Compare two output trees (report folders, run directories): numbers, exact pixels "
                                 "(same stack fingerprint) or perceptual; exit 1 when something changed");
  cmd->add_option("BASE", args->base, "The reference tree");
  cmd->add_option("NEW", args->next, "The tree to compare with it");
  cmd->add_option("-o,--out", args->out, "DIFF_DIR: index.html, report.json and the figures' base/new/diff PNGs");
  cmd->add_option("--threshold", args->threshold, "Perceptual: YIQ distance (0-1) above which a pixel differs")
      ->capture_default_str();
  cmd->add_option("--limits", args->limits,
                  "JSON file of perceptual pass/fail limits per figure kind (docs/compare.md)");
  cmd->add_option("--tolerance", args->tolerances,
                  "NAME=ABS[,REL]: tolerance of a CSV column or a JSON path/key (repeatable)");
  cmd->add_option("--ssim-window", args->ssim_window, "Side of the SSIM window, pixels")->capture_default_str();
  cmd->add_flag("--perceptual", args->perceptual, "Compare figures perceptually even when their fingerprints match");
  cmd->add_flag("-q,--quiet", args->quiet, "Print only the totals");
  cmd->add_option("--fingerprint-of", args->fingerprint_of,
                  "Print the golden-store key and stack fingerprint of this PNG and exit (for scripts)");
  cmd->add_flag("--accept-damaged", args->accept_damaged,
                "Compare run directories whose files do not match their summary.json anyway (a warning each)");
  cmd->callback([args, &exit_code] {
    if (!args->fingerprint_of.empty()) {
      const auto png = image::read_png(args->fingerprint_of);
      const auto it = png.metadata.find("stack_fingerprint");
      if (it == png.metadata.end() || it->second.empty()) {
        throw InputError(args->fingerprint_of, "stack_fingerprint", "the PNG carries no stack fingerprint");
      }
      fmt::print("{} {}\n", hash_hex(it->second).substr(0, 12), it->second);
      exit_code = kExitOk;
      return;
    }
    if (args->base.empty() || args->next.empty()) throw InputError("compare", "", "expected BASE and NEW folders");
    if (args->out.empty()) throw InputError("--out", "", "expected -o DIFF_DIR");
    check_runs_under(args->base, args->accept_damaged);
    check_runs_under(args->next, args->accept_damaged);
    compare::CompareOptions options;
    options.threshold = args->threshold;
    options.ssim_window = args->ssim_window;
    options.force_perceptual = args->perceptual;
    if (!args->limits.empty()) options.limits = compare::read_limits(args->limits);
    for (const auto& t : args->tolerances) parse_tolerance(t, options.tolerances);
    const auto result = compare::compare_to_directory(args->base, args->next, args->out, options);
    std::string text = compare::summary_text(result, args->out);
    if (args->quiet) text = text.substr(text.find("tres compare:"));
    fmt::print("{}", text);
    std::fflush(stdout);
    exit_code = result.has_changes() ? kExitDifferences : kExitOk;
  });
}

}  // namespace tres::cli
