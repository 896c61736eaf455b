#pragma once
// Numbers, continued: two JSON documents (summary.json above all) field by field. Objects are
// compared key by key and arrays element by element, recursively, each leaf named by its path
// ("events.rail[2].t", "outcome.clearance_ft"). Numbers differ beyond tolerance when
// |new - base| > abs + rel * |base| (default 1e-9 abs + 1e-9 rel; an override may name the
// full path or the leaf's key); strings, booleans and null must be equal; a type change, a
// missing or an added key is a difference.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tres/compare/table_diff.hpp"

namespace tres::compare {

struct JsonDifference {
  std::string path;        ///< "outcome.clearance_ft", "" for the root
  std::string what;        ///< "value", "type", "added", "removed", "length"
  std::string base, next;  ///< the values as compact JSON ("" when absent)
  double abs_diff = 0.0;   ///< numbers only
  bool beyond = true;      ///< false: a numeric difference within tolerance (listed, not a change)
};

struct JsonDiffOptions {
  Tolerance default_tolerance{1e-9, 1e-9};
  Tolerances overrides;
  /// Keys whose values are not compared anywhere in the document (e.g. tres_version).
  std::vector<std::string> ignored_keys{
      "tres_version", "scenario_file", "files",
      "self_hash"};  // files, self_hash: the run directory's own check, not its content
};

struct JsonDiff {
  std::vector<JsonDifference> differences;  ///< beyond tolerance and within (numbers only)
  [[nodiscard]] bool changed() const noexcept;
};

[[nodiscard]] JsonDiff diff_json(const nlohmann::json& base, const nlohmann::json& next,
                                 const JsonDiffOptions& options = {});

}  // namespace tres::compare
