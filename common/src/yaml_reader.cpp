#include "tres/common/yaml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/input_file.hpp"
#include "tres/common/names.hpp"

namespace tres {

std::string YamlContext::at(const YAML::Node& n) const {
  return location(file, n.Mark().line >= 0 ? n.Mark().line + 1 : 0);
}

void YamlContext::fail(const YAML::Node& n, const std::string& field, const std::string& message) const {
  throw InputError(at(n), field, message);
}

YAML::Node load_yaml(const std::string& text, const std::string& file) {
  check_input_text(text, file, "a YAML file");  // 16 MiB; UTF-8, as what is copied goes into JSON
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(location(file, e.mark.line + 1), "", "YAML syntax error: " + e.msg);
  }
}

void check_keys(const YamlContext& c, const YAML::Node& map, std::span<const std::string_view> allowed,
                const std::string& prefix) {
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const std::string hint = nearest_name(key, allowed);
    c.fail(kv.first, prefix + key,
           hint.empty() ? fmt::format("unknown key; expected one of: {}", fmt::join(allowed, ", "))
                        : fmt::format("unknown key; did you mean '{}'?", hint));
  }
}

const std::string& utf8_scalar(const YamlContext& c, const YAML::Node& n, const std::string& field) {
  if (!is_utf8(n.Scalar())) c.fail(n, field, std::string(kNotUtf8AfterYaml));
  return n.Scalar();
}

namespace {

/// What is left of the bounds while one section is walked.
struct Budget {
  long values;
  std::size_t bytes;
};

/// YAML's plain types for an unquoted scalar (YamlScalars::typed): the scalar policy.
template <class Json>
Json typed_scalar(const YAML::Node& n, const std::string& s) {
  if (n.Tag() == "!") return s;  // quoted: a string, whatever it says
  if (s == "true" || s == "True") return true;
  if (s == "false" || s == "False") return false;
  if (s == "null" || s == "~") return nullptr;
  // std::stod's reading without its exceptions: every word of a scenario that is not a number
  // (a name, a unit) threw one, and the first throw of a process costs it the unwinder's
  // set-up. Not a number: nothing read, out of range, or not the whole scalar.
  const char* begin = s.c_str();
  char* end = nullptr;
  const int saved_errno = errno;
  errno = 0;
  const double d = std::strtod(begin, &end);
  const bool out_of_range = errno == ERANGE;
  errno = saved_errno;
  if (end != begin && !out_of_range && static_cast<std::size_t>(end - begin) == s.size() && std::isfinite(d)) {
    // Integers as integers while a double holds them exactly (and JSON readers keep them).
    if (s.find_first_of(".eE") == std::string::npos && std::abs(d) < 9e15) return static_cast<long long>(d);
    return d;
  }
  return s;
}

template <class Json>
class Walker {
 public:
  Walker(const YamlContext& c, const std::string& field, YamlScalars scalars, const YamlJsonBounds& bounds)
      : c_(c), field_(field), scalars_(scalars), bounds_(bounds), left_{bounds.max_values, bounds.max_bytes} {}

  Json walk(const YAML::Node& n, int depth) {
    if (--left_.values < 0)
      c_.fail(
          n, field_,
          fmt::format("more than {} values (YAML aliases expanding?); expected a small mapping", bounds_.max_values));
    if (depth > bounds_.max_depth)
      c_.fail(n, field_,
              fmt::format("nested more than {} levels deep (a YAML alias referring to itself?)", bounds_.max_depth));
    if (n.IsMap()) {
      Json j = Json::object();
      for (const auto& kv : n) {
        spend_text(kv.first, kv.first.Scalar().size());
        j[utf8_scalar(c_, kv.first, field_)] = walk(kv.second, depth + 1);
      }
      return j;
    }
    if (n.IsSequence()) {
      Json j = Json::array();
      for (const auto& e : n) j.push_back(walk(e, depth + 1));
      return j;
    }
    if (!n.IsScalar()) return nullptr;
    const std::string& s = utf8_scalar(c_, n, field_);
    spend_text(n, s.size());
    return scalars_ == YamlScalars::typed ? typed_scalar<Json>(n, s) : Json(s);
  }

 private:
  void spend_text(const YAML::Node& n, std::size_t bytes) {
    if (bytes > left_.bytes)
      c_.fail(n, field_,
              fmt::format("more than {} of text (YAML aliases expanding?); expected a small mapping",
                          mib(bounds_.max_bytes)));
    left_.bytes -= bytes;
  }
  static std::string mib(std::size_t bytes) {
    return bytes % (std::size_t{1} << 20) == 0 ? fmt::format("{} MiB", bytes >> 20) : fmt::format("{} bytes", bytes);
  }

  const YamlContext& c_;
  const std::string& field_;
  YamlScalars scalars_;
  YamlJsonBounds bounds_;
  Budget left_;
};

}  // namespace

template <class Json>
Json yaml_to_json(const YamlContext& c, const YAML::Node& n, const std::string& field, YamlScalars scalars,
                  const YamlJsonBounds& bounds) {
  return Walker<Json>(c, field, scalars, bounds).walk(n, 0);
}

template nlohmann::json yaml_to_json<nlohmann::json>(const YamlContext&, const YAML::Node&, const std::string&,
                                                     YamlScalars, const YamlJsonBounds&);
template nlohmann::ordered_json yaml_to_json<nlohmann::ordered_json>(const YamlContext&, const YAML::Node&,
                                                                     const std::string&, YamlScalars,
                                                                     const YamlJsonBounds&);

}  // namespace tres
