#include "tres/common/sweep_results.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tres/common/error.hpp"
#include "tres/common/input_file.hpp"

namespace fs = std::filesystem;

namespace tres {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (const char ch : line) {
    if (ch == '"')
      quoted = !quoted;
    else if (ch == ',' && !quoted) {
      out.push_back(cur);
      cur.clear();
    } else
      cur += ch;
  }
  out.push_back(cur);
  return out;
}

double number(const std::string& text, const std::string& where, const std::string& field) {
  if (text.empty()) return kNaN;
  double v = 0.0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size())
    throw InputError(where, field, fmt::format("'{}' is not a number", text));
  return v;
}

bool boolean(const std::string& text, const std::string& where, const std::string& field) {
  if (text == "true") return true;
  if (text == "false") return false;
  throw InputError(where, field, fmt::format("'{}' is not true or false", text));
}

std::optional<bool> optional_boolean(const std::string& text, const std::string& where, const std::string& field) {
  if (text.empty()) return std::nullopt;
  return boolean(text, where, field);
}

/// A choice's level name as its index into `names`.
double level_index(const std::vector<std::string>& names, const std::string& text, const std::string& where,
                   const std::string& field) {
  const auto it = std::find(names.begin(), names.end(), text);
  if (it == names.end())
    throw InputError(where, field, fmt::format("'{}' is not one of its levels ({})", text, fmt::join(names, ", ")));
  return static_cast<double>(it - names.begin());
}

/// sweep.json's low, high or base of a one_at_a_time variable: a number, or a level's name.
double factor_value(const nlohmann::json& v, const SweepVariable& sv, const char* key, const std::string& where) {
  if (!v.contains(key)) return kNaN;
  const auto& x = v.at(key);
  if (x.is_string())
    return level_index(sv.names, x.get<std::string>(), where, fmt::format("variables.{}.{}", sv.name, key));
  return x.get<double>();
}

}  // namespace

std::string SweepVariable::text(double value) const {
  if (!names.empty()) {
    const auto k = static_cast<std::size_t>(value);
    return value >= 0.0 && k < names.size() && static_cast<double>(k) == value ? names[k] : "?";
  }
  std::string s = std::isnan(value) ? std::string("n/a") : fmt::format("{}", value);
  return unit.empty() ? s : s + " " + unit;
}

std::int64_t successes(std::span<const SweepRow> rows) {
  return std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) { return r.success; });
}

Interval wilson_interval(std::int64_t k, std::int64_t n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double denom = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

SweepData read_sweep_results(const fs::path& dir) {
  SweepData d;
  d.dir = dir;
  const fs::path jf = dir / "sweep.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_input_file(jf, "", FileKinds::any));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(jf.string(), "", fmt::format("not valid JSON: {}", e.what()));
  }
  try {
    if (j.value("format", "") != "tres-sweep") throw InputError(jf.string(), "format", "not a tres sweep folder");
    d.title = j.value("title", "");
    d.sampling = j.value("sampling", "grid");
    d.tres_version = j.value("tres_version", "");
    d.fingerprint = j.value("fingerprint", "");
    d.runs = j.value("runs", std::int64_t{0});
    if (j.contains("seed") && j["seed"].is_number()) d.seed = j["seed"].get<std::uint64_t>();
    for (const auto& v : j.at("variables")) {
      SweepVariable sv;
      sv.name = v.at("name").get<std::string>();
      sv.unit = v.value("unit", "");
      sv.column = v.value("column", sv.name);
      if (v.contains("values")) sv.values = v["values"].get<std::vector<double>>();
      if (v.contains("levels")) sv.names = v["levels"].get<std::vector<std::string>>();
      if (d.sampling == "one_at_a_time") {
        sv.low = factor_value(v, sv, "low", jf.string());
        sv.high = factor_value(v, sv, "high", jf.string());
        sv.base = factor_value(v, sv, "base", jf.string());
      }
      d.variables.push_back(sv);
    }
    if (j.contains("plot") && j["plot"].is_object())
      for (const auto& [key, val] : j["plot"].items())
        if (val.is_string()) d.plot[key] = val.get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(jf.string(), "", fmt::format("unexpected content: {}", e.what()));
  }
  const fs::path cf = dir / "results.csv";
  std::istringstream in(read_input_file(cf, "", FileKinds::any));
  std::string line;
  if (!std::getline(in, line)) throw InputError(location(cf.string(), 1), "", "empty file; expected a header");
  const auto head = split_csv(line);
  auto col = [&](const std::string& name) -> std::size_t {
    const auto it = std::find(head.begin(), head.end(), name);
    if (it == head.end()) throw InputError(location(cf.string(), 1), name, "column missing");
    return static_cast<std::size_t>(it - head.begin());
  };
  const std::size_t c_run = col("run"), c_ext = col("extracted"), c_clear = col("clear"), c_ok = col("success"),
                    c_cl = col("clearance_ft"), c_g = col("peak_gees"), c_dri = col("dri"), c_em = col("emergence_s");
  // Columns added with docs/model.md §10's format 2; a sweep written before them has none of them.
  constexpr std::size_t kAbsent = std::numeric_limits<std::size_t>::max();
  auto optional_col = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    return it == head.end() ? kAbsent : static_cast<std::size_t>(it - head.begin());
  };
  const std::size_t c_egress = optional_col("egress_s"), c_miss = optional_col("miss_ft"),
                    c_miss_part = optional_col("miss_part"), c_tail = optional_col("tail_clearance_ft"),
                    c_env = optional_col("envelope_ft"), c_inside = optional_col("inside_envelope"),
                    c_snatch = optional_col("snatch_peak_g"), c_tow = optional_col("tow_mean_gmm2_g"),
                    c_late = optional_col("recontact_late_strike"), c_fouled = optional_col("line_fouled"),
                    c_margin = optional_col("margin_ft");
  std::vector<std::size_t> c_vars;
  for (const auto& v : d.variables) c_vars.push_back(col(v.column));
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto f = split_csv(line);
    const std::string where = location(cf.string(), line_no);
    if (f.size() != head.size())
      throw InputError(where, "", fmt::format("{} fields; the header has {}", f.size(), head.size()));
    SweepRow r;
    r.run = static_cast<std::int64_t>(number(f[c_run], where, "run"));
    for (std::size_t v = 0; v < c_vars.size(); ++v) {
      const std::string& cell = f[c_vars[v]];
      const auto& names = d.variables[v].names;
      r.values.push_back(names.empty() ? number(cell, where, head[c_vars[v]])
                                       : level_index(names, cell, where, head[c_vars[v]]));
    }
    r.extracted = boolean(f[c_ext], where, "extracted");
    r.clear = f[c_clear].empty() ? false : boolean(f[c_clear], where, "clear");  // empty: never extracted
    r.success = boolean(f[c_ok], where, "success");
    r.clearance_ft = number(f[c_cl], where, "clearance_ft");
    r.peak_gees = number(f[c_g], where, "peak_gees");
    r.dri = number(f[c_dri], where, "dri");
    r.emergence_s = number(f[c_em], where, "emergence_s");
    const auto num = [&](std::size_t c) { return c == kAbsent ? kNaN : number(f[c], where, head[c]); };
    const auto flag = [&](std::size_t c) {
      return c == kAbsent ? std::nullopt : optional_boolean(f[c], where, head[c]);
    };
    r.egress_s = num(c_egress);
    r.miss_ft = num(c_miss);
    if (c_miss_part != kAbsent) r.miss_part = f[c_miss_part];
    r.tail_clearance_ft = num(c_tail);
    r.envelope_ft = num(c_env);
    r.inside_envelope = flag(c_inside);
    r.snatch_peak_g = num(c_snatch);
    r.tow_mean_gmm2_g = num(c_tow);
    r.recontact_late_strike = flag(c_late);
    r.line_fouled = flag(c_fouled);
    r.margin_ft = num(c_margin);
    d.rows.push_back(std::move(r));
  }
  d.columns = head;
  return d;
}

bool SweepData::has_column(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

}  // namespace tres
