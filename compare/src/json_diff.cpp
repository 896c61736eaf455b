#include "tres/compare/json_diff.hpp"

#include <algorithm>
#include <cmath>

namespace tres::compare {
namespace {

using nlohmann::json;

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string compact(const json& j) {
  std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 200) s = s.substr(0, 197) + "...";
  return s;
}

void walk(const json& a, const json& b, const std::string& path, const std::string& key, const JsonDiffOptions& o,
          std::vector<JsonDifference>& out) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    if (x == y) return;
    Tolerance tol = o.default_tolerance;
    if (auto it = o.overrides.find(path); it != o.overrides.end()) {
      tol = it->second;
    } else if (auto k = o.overrides.find(key); k != o.overrides.end()) {
      tol = k->second;
    }
    const double d = std::abs(y - x);
    out.push_back({path, "value", compact(a), compact(b), d, !(d <= tol.abs + tol.rel * std::abs(x))});
    return;
  }
  if (a.type() != b.type()) {
    out.push_back({path, "type", compact(a), compact(b), 0.0, true});
    return;
  }
  if (a.is_object()) {
    for (const auto& [k, va] : a.items()) {
      if (std::find(o.ignored_keys.begin(), o.ignored_keys.end(), k) != o.ignored_keys.end()) continue;
      const auto it = b.find(k);
      if (it == b.end()) {
        out.push_back({join(path, k), "removed", compact(va), "", 0.0, true});
      } else {
        walk(va, *it, join(path, k), k, o, out);
      }
    }
    for (const auto& [k, vb] : b.items()) {
      if (std::find(o.ignored_keys.begin(), o.ignored_keys.end(), k) != o.ignored_keys.end()) continue;
      if (!a.contains(k)) out.push_back({join(path, k), "added", "", compact(vb), 0.0, true});
    }
    return;
  }
  if (a.is_array()) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) walk(a[i], b[i], path + "[" + std::to_string(i) + "]", key, o, out);
    if (a.size() != b.size()) {
      out.push_back(
          {path, "length", std::to_string(a.size()) + " elements", std::to_string(b.size()) + " elements", 0.0, true});
    }
    return;
  }
  if (a != b) out.push_back({path, "value", compact(a), compact(b), 0.0, true});
}

}  // namespace

bool JsonDiff::changed() const noexcept {
  return std::any_of(differences.begin(), differences.end(), [](const JsonDifference& d) { return d.beyond; });
}

JsonDiff diff_json(const json& base, const json& next, const JsonDiffOptions& options) {
  JsonDiff d;
  walk(base, next, "", "", options, d.differences);
  return d;
}

}  // namespace tres::compare
