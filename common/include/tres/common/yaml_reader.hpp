#pragma once
// The one toolkit every YAML reader (scenario, sweep) uses: where a node is for messages
// ("FILE:LINE: FIELD: what is wrong, what was expected"), loading within the input limits, the
// unknown-key check with its "did you mean" hint, the UTF-8 check of a scalar bound for JSON,
// and one bounded YAML -> JSON walker for the free-form sections (a scenario's meta:, a
// sweep's plot:). Library tres::yaml, apart from tres::common so that the modules that read no
// YAML (image, compare) do not link yaml-cpp.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

namespace tres {

/// The file being read, for messages: at(node) is "FILE:LINE" (1-based; FILE alone when the
/// node has no mark).
struct YamlContext {
  std::string file;
  [[nodiscard]] std::string at(const YAML::Node& n) const;
  /// Throws InputError(at(n), field, message).
  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& message) const;
};

/// Parses `text` (refused first by check_input_text when over 16 MiB or not UTF-8): a syntax
/// error is InputError "FILE:LINE: YAML syntax error: ...".
[[nodiscard]] YAML::Node load_yaml(const std::string& text, const std::string& file);

/// Every key of `map` must be one of `allowed`; otherwise InputError at the key, field
/// prefix + key, "unknown key; did you mean 'X'?" or "unknown key; expected one of: A, B".
void check_keys(const YamlContext& c, const YAML::Node& map, std::span<const std::string_view> allowed,
                const std::string& prefix);

/// A scalar that goes into JSON, where it must be UTF-8: the file was, but yaml-cpp's escapes
/// may not be (kNotUtf8AfterYaml). Found by fuzzing: 'a: x<NUL>_' became 0xA0.
[[nodiscard]] const std::string& utf8_scalar(const YamlContext& c, const YAML::Node& n, const std::string& field);

/// How yaml_to_json turns a scalar into JSON.
enum class YamlScalars {
  typed,  ///< an unquoted scalar as YAML's plain types (true/false, null/~, integers, numbers); quoted ones are strings
  strings,  ///< every scalar a string, as written
};

/// The bounds of yaml_to_json. YAML aliases can make a short file expand into billions of values
/// ("billion laughs") or gigabytes of text (one long string aliased many times), or refer to
/// themselves ('plot: &p {x: *p}' recursed until the stack overflowed). A free-form section
/// labels a run or holds a few plotting hints: 1 MiB of text is a thousand times a generous one.
struct YamlJsonBounds {
  long max_values = 100000;                      ///< nodes visited, aliases counted each time
  int max_depth = 64;                            ///< nesting
  std::size_t max_bytes = std::size_t{1} << 20;  ///< of keys and strings
};

/// Copies the free-form YAML `n` as JSON (nlohmann::json or nlohmann::ordered_json), within
/// `bounds`; every error names `field`. A null or undefined node is JSON null.
template <class Json>
[[nodiscard]] Json yaml_to_json(const YamlContext& c, const YAML::Node& n, const std::string& field,
                                YamlScalars scalars, const YamlJsonBounds& bounds = {});

extern template nlohmann::json yaml_to_json<nlohmann::json>(const YamlContext&, const YAML::Node&, const std::string&,
                                                            YamlScalars, const YamlJsonBounds&);
extern template nlohmann::ordered_json yaml_to_json<nlohmann::ordered_json>(const YamlContext&, const YAML::Node&,
                                                                            const std::string&, YamlScalars,
                                                                            const YamlJsonBounds&);

}  // namespace tres
