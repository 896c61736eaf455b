#include "tres/render/run_data.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include "tres/common/error.hpp"

namespace fs = std::filesystem;

namespace tres::render {
namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(file.string(), "", "cannot open (missing or unreadable)");
  std::string text(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)), '\0');
  in.seekg(0);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (!in) throw InputError(file.string(), "", "cannot read");
  return text;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// A value of scenario.resolved.yaml as one line of text, within the bounds of the scenario
// reader's meta (sim/src/scenario.cpp): in a hand-edited file a YAML alias can refer to itself
// ('a: &a [*a]' recursed until the stack overflowed) or expand into billions of values or
// gigabytes of text. tres writes meta within the same bounds.
constexpr long kTextMaxValues = 100000;
constexpr int kTextMaxDepth = 64;
constexpr std::size_t kTextMaxBytes = std::size_t{1} << 20;

struct TextBudget {
  std::string file;  ///< for messages
  long values = kTextMaxValues;
  std::size_t bytes = kTextMaxBytes;  ///< of strings
};

std::string scalar_text(const YAML::Node& node, TextBudget& budget, const std::string& field, int depth = 0) {
  if (!node) return "";
  const auto fail = [&](const std::string& what) {
    throw InputError(location(budget.file, node.Mark().line >= 0 ? node.Mark().line + 1 : 0), field, what);
  };
  if (--budget.values < 0) fail(fmt::format("more than {} values (YAML aliases expanding?)", kTextMaxValues));
  if (depth > kTextMaxDepth)
    fail(fmt::format("nested more than {} levels deep (a YAML alias referring to itself?)", kTextMaxDepth));
  if (node.IsScalar()) {
    if (node.Scalar().size() > budget.bytes) fail("more than 1 MiB of text (YAML aliases expanding?)");
    budget.bytes -= node.Scalar().size();
    return node.Scalar();
  }
  if (node.IsSequence()) {
    std::string out = "[";
    for (std::size_t i = 0; i < node.size(); ++i)
      out += (i ? ", " : "") + scalar_text(node[i], budget, field, depth + 1);
    return out + "]";
  }
  return "{...}";
}

std::map<std::string, std::string> json_meta(const nlohmann::json& j) {
  std::map<std::string, std::string> out;
  if (!j.is_object()) return out;
  for (const auto& [k, v] : j.items()) out[k] = v.is_string() ? v.get<std::string>() : v.dump();
  return out;
}

constexpr std::array<std::string_view, 7> kParts = {"fin",        "tailplane_left", "tailplane_right", "wing_left",
                                                    "wing_right", "fuselage",       "propeller"};

// Reading of summary.json's outcome (docs/model.md §10): an absent key or null is nullopt; a value of
// the wrong type is the file's mistake, named by its key path.
class OutcomeReader {
 public:
  explicit OutcomeReader(std::string file) : file_(std::move(file)) {}

  [[nodiscard]] std::optional<double> number(const nlohmann::json& j, std::string_view key,
                                             const std::string& path) const {
    const nlohmann::json* v = find(j, key);
    if (v == nullptr || v->is_null()) return std::nullopt;
    if (!v->is_number()) fail(path, key, "a number or null", *v);
    return v->get<double>();
  }
  [[nodiscard]] std::optional<bool> boolean(const nlohmann::json& j, std::string_view key,
                                            const std::string& path) const {
    const nlohmann::json* v = find(j, key);
    if (v == nullptr || v->is_null()) return std::nullopt;
    if (!v->is_boolean()) fail(path, key, "true, false or null", *v);
    return v->get<bool>();
  }
  [[nodiscard]] std::string text(const nlohmann::json& j, std::string_view key, const std::string& path) const {
    const nlohmann::json* v = find(j, key);
    if (v == nullptr || v->is_null()) return "";
    if (!v->is_string()) fail(path, key, "a string or null", *v);
    return v->get<std::string>();
  }
  /// The object at `key`, or nullptr when it is absent or null.
  [[nodiscard]] const nlohmann::json* object(const nlohmann::json& j, std::string_view key,
                                             const std::string& path) const {
    const nlohmann::json* v = find(j, key);
    if (v == nullptr || v->is_null()) return nullptr;
    if (!v->is_object()) fail(path, key, "an object or null", *v);
    return v;
  }

 private:
  static const nlohmann::json* find(const nlohmann::json& j, std::string_view key) {
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const std::string& path, std::string_view key, std::string_view expected,
                         const nlohmann::json& v) const {
    std::string shown = v.dump();
    if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
    throw InputError(file_, fmt::format("{}.{}", path, key), fmt::format("{} is not {}", shown, expected));
  }
  std::string file_;
};

Outcome read_outcome(const nlohmann::json& j, const std::string& file) {
  const OutcomeReader in(file);
  const std::string p = "outcome";
  Outcome o;
  for (const auto& [key, value] : j.items()) o.keys.push_back(key);
  std::sort(o.keys.begin(), o.keys.end());
  o.text = in.text(j, "text", p);
  o.extracted = in.boolean(j, "extracted", p);
  o.clear = in.boolean(j, "clear", p);
  o.success = in.boolean(j, "success", p);
  o.emergence_s = in.number(j, "emergence_s", p);
  o.window_end_s = in.number(j, "window_end_s", p);
  o.clearance_ft = in.number(j, "clearance_ft", p);
  o.clearance_t_s = in.number(j, "clearance_t_s", p);
  o.clearance_part = in.text(j, "clearance_part", p);
  o.egress_s = in.number(j, "egress_s", p);
  o.egress_clearance_ft = in.number(j, "egress_clearance_ft", p);
  o.miss_ft = in.number(j, "miss_ft", p);
  o.miss_t_s = in.number(j, "miss_t_s", p);
  o.miss_part = in.text(j, "miss_part", p);
  o.tail_clearance_ft = in.number(j, "tail_clearance_ft", p);
  o.envelope_ft = in.number(j, "envelope_ft", p);
  o.envelope_t_s = in.number(j, "envelope_t_s", p);
  o.inside_envelope = in.boolean(j, "inside_envelope", p);
  o.line_fouled = in.boolean(j, "line_fouled", p);
  if (j.contains("parts")) {
    const nlohmann::json* parts = in.object(j, "parts", p);
    for (const auto name : kParts) {
      PartMinimum m{std::string(name), std::nullopt, std::nullopt};
      if (parts != nullptr) {
        if (const nlohmann::json* e = in.object(*parts, name, p + ".parts")) {
          const std::string ep = fmt::format("{}.parts.{}", p, name);
          m.min_ft = in.number(*e, "min_ft", ep);
          m.t_s = in.number(*e, "t_s", ep);
        }
      }
      o.parts.push_back(std::move(m));
    }
  }
  if (const nlohmann::json* e = in.object(j, "snatch", p)) {
    const std::string ep = p + ".snatch";
    o.snatch = Outcome::Snatch{in.number(*e, "t_s", ep), in.number(*e, "peak_g", ep), in.number(*e, "peak_t_s", ep),
                               in.number(*e, "peak_tension_lbf", ep), in.number(*e, "dv_ft_s", ep)};
  }
  if (const nlohmann::json* e = in.object(j, "tow", p)) {
    const std::string ep = p + ".tow";
    o.tow = Outcome::Tow{in.number(*e, "from_s", ep), in.number(*e, "to_s", ep), in.number(*e, "mean_gmm2_g", ep),
                         in.number(*e, "max_gmm2_g", ep), in.number(*e, "max_gees", ep)};
  }
  if (const nlohmann::json* e = in.object(j, "recontact", p)) {
    const std::string ep = p + ".recontact";
    o.recontact = Outcome::Recontact{in.number(*e, "t_s", ep), in.number(*e, "min_ft", ep), in.text(*e, "part", ep),
                                     in.boolean(*e, "late_strike", ep)};
  }
  if (const nlohmann::json* e = in.object(j, "misalignment", p)) {
    const std::string ep = p + ".misalignment";
    o.misalignment = {in.number(*e, "at_taut_deg", ep), in.number(*e, "at_emergence_deg", ep),
                      in.number(*e, "aircraft_rotation_deg", ep)};
  }
  return o;
}

/// format_version of summary.json and history.units.json: 1 (flat outcome) or 2 (docs/model.md §10's
/// objects) are read; absent reads as 0 (older files); anything else is refused.
int read_format_version(const nlohmann::json& j, const std::string& file) {
  if (!j.contains("format_version")) return 0;
  const nlohmann::json& v = j["format_version"];
  if (v == 1) return 1;
  if (v == 2) return 2;
  throw InputError(file, "format_version", fmt::format("{} is not supported (expected 1 or 2)", v.dump()));
}

Summary read_summary(const fs::path& file) {
  Summary s;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(file.string(), "", "expected a JSON object");
  s.present = true;
  s.format_version = read_format_version(j, file.string());
  const auto text = [&](const char* key) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
  };
  s.tres_version = text("tres_version");
  s.scenario_hash = text("scenario_hash");
  s.title = text("title");
  s.end_reason = text("end_reason");
  if (j.contains("meta")) s.meta = json_meta(j["meta"]);
  if (j.contains("events") && j["events"].is_object()) {
    for (const auto& [name, value] : j["events"].items()) {
      if (value.is_number()) s.events.push_back({name, value.get<double>()});
    }
    std::stable_sort(s.events.begin(), s.events.end(), [](const Event& a, const Event& b) { return a.t_s < b.t_s; });
  }
  if (j.contains("outcome") && j["outcome"].is_object()) {
    s.outcome = read_outcome(j["outcome"], file.string());
    s.outcome_text = s.outcome.text;
  }
  return s;
}

Scenario read_scenario(const fs::path& file) {
  Scenario sc;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(location(file.string(), e.mark.line + 1), "", std::string("not valid YAML: ") + e.msg);
  }
  sc.present = true;
  TextBudget budget{file.string()};
  try {
    if (root["title"]) sc.title = root["title"].as<std::string>();
    if (const auto meta = root["meta"]; meta && meta.IsMap()) {
      for (const auto& kv : meta) {
        const std::string key = kv.first.as<std::string>();
        sc.meta[key] = scalar_text(kv.second, budget, "meta." + key);
      }
    }
    if (const auto wind = root["aircraft"]["wind"]["value"]; wind && wind.IsSequence() && wind.size() == 3) {
      for (std::size_t i = 0; i < 3; ++i) sc.wind_ft_s[i] = wind[i].as<double>();
    }
    if (const auto params = root["parameters"]; params && params.IsMap()) {
      for (const auto& kv : params) {
        const std::string name = kv.first.as<std::string>();
        const YAML::Node p = kv.second;
        if (!p.IsMap()) continue;
        const YAML::Node value = p["value"];
        if (value && value.IsScalar()) {
          double x = 0.0;
          const std::string t = value.as<std::string>();
          const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
          if (ec == std::errc() && end == t.data() + t.size()) sc.parameters[name] = x;
        }
        if (p["changed"] && p["changed"].as<bool>()) {
          sc.changed.push_back({name, scalar_text(value, budget, "parameters." + name),
                                p["unit"] ? p["unit"].as<std::string>() : "",
                                scalar_text(p["default"], budget, "parameters." + name + ".default"),
                                p["meaning"] ? p["meaning"].as<std::string>() : ""});
        }
      }
    }
  } catch (const YAML::Exception& e) {
    throw InputError(location(file.string(), e.mark.line + 1), "", std::string("unexpected content: ") + e.msg);
  }
  return sc;
}

}  // namespace

bool History::has(std::string_view name) const noexcept {
  for (const auto& n : names) {
    if (n == name) return true;
  }
  return false;
}

const std::vector<double>& History::column(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return columns[i];
  }
  throw InputError(file.string(), "", fmt::format("missing column {}", name));
}

void History::require(std::span<const model::Column> wanted, std::string_view purpose) const {
  std::string missing;
  int n = 0;
  for (const model::Column c : wanted) {
    if (!has(model::name(c))) {
      missing += (n++ ? ", " : "") + std::string(model::name(c));
    }
  }
  if (n > 0) {
    throw InputError(file.string(), "",
                     fmt::format("missing column{} {} (needed by {})", n > 1 ? "s" : "", missing, purpose));
  }
}

HistoryColumns::HistoryColumns(const History& history, std::span<const model::Column> wanted,
                               std::string_view purpose) {
  history.require(wanted, purpose);
  for (const model::Column c : wanted) columns_[model::index(c)] = &history.column(c);
}

const std::vector<double>& HistoryColumns::operator[](model::Column c) const {
  const std::vector<double>* column = columns_[model::index(c)];
  if (column == nullptr) throw InternalError(fmt::format("column {} was not asked for", model::name(c)));
  return *column;
}

bool Outcome::has(std::string_view key) const noexcept { return std::binary_search(keys.begin(), keys.end(), key); }

std::optional<double> Summary::event(std::string_view name) const {
  for (const auto& e : events) {
    if (e.name == name) return e.t_s;
  }
  return std::nullopt;
}

double Scenario::parameter(const std::string& name, double fallback) const {
  const auto it = parameters.find(name);
  return it == parameters.end() ? fallback : it->second;
}

std::string RunData::condition() const {
  if (const auto it = summary.meta.find("condition"); it != summary.meta.end()) return it->second;
  if (const auto it = scenario.meta.find("condition"); it != scenario.meta.end()) return it->second;
  return dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
}

std::string RunData::title() const { return !summary.title.empty() ? summary.title : scenario.title; }

History read_history(const fs::path& file) {
  const std::string text = read_text(file);
  History h;
  h.file = file;
  std::size_t pos = 0;
  int line_no = 0;
  const auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    line = std::string_view(text).substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    return true;
  };
  std::string_view line;
  if (!next_line(line) || line.empty()) throw InputError(file.string(), "", "empty file: no header line");
  for (const auto name : split_commas(line)) {
    if (name.empty()) throw InputError(location(file.string(), 1), "", "empty column name in the header");
    h.names.emplace_back(name);
  }
  h.columns.resize(h.names.size());
  while (next_line(line)) {
    if (line.empty()) continue;
    const auto fields = split_commas(line);
    if (fields.size() != h.names.size()) {
      throw InputError(location(file.string(), line_no), "",
                       fmt::format("expected {} fields, found {}", h.names.size(), fields.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto f = fields[i];
      double x = std::numeric_limits<double>::quiet_NaN();
      if (!f.empty()) {
        const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
        if (ec != std::errc() || end != f.data() + f.size()) {
          throw InputError(location(file.string(), line_no), h.names[i], fmt::format("'{}' is not a number", f));
        }
      }
      h.columns[i].push_back(x);
    }
  }
  if (h.rows() == 0) throw InputError(file.string(), "", "no data rows after the header");
  if (h.has("T")) {
    const auto& t = h.column(model::Column::T);
    for (std::size_t r = 0; r < t.size(); ++r) {
      if (!std::isfinite(t[r])) throw InputError(location(file.string(), static_cast<int>(r) + 2), "T", "empty time");
      if (r > 0 && t[r] < t[r - 1]) {
        throw InputError(location(file.string(), static_cast<int>(r) + 2), "T", "time goes backwards");
      }
    }
  }
  return h;
}

RunData read_run(const fs::path& dir) {
  RunData run;
  run.dir = dir;
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "not a run directory (does not exist)");
  run.history = read_history(dir / "history.csv");
  const fs::path units = dir / "history.units.json";
  if (fs::exists(units)) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_text(units));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(units.string(), "", std::string("not valid JSON: ") + e.what());
    }
    (void)read_format_version(j, units.string());
  } else {
    run.warnings.push_back(fmt::format("{}: missing", units.string()));
  }
  const fs::path summary = dir / "summary.json";
  if (fs::exists(summary)) {
    run.summary = read_summary(summary);
  } else {
    run.warnings.push_back(fmt::format("{}: missing: no events, title or outcome on the sheet", summary.string()));
  }
  const fs::path scenario = dir / "scenario.resolved.yaml";
  if (fs::exists(scenario)) {
    run.scenario = read_scenario(scenario);
  } else {
    run.warnings.push_back(fmt::format("{}: missing: parameters taken at their defaults", scenario.string()));
  }
  return run;
}

}  // namespace tres::render
