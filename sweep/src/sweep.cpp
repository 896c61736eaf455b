#include "tres/sweep/sweep.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/common/input_file.hpp"
#include "tres/common/names.hpp"
#include "tres/common/numfmt.hpp"
#include "tres/common/version.hpp"
#include "tres/common/yaml_reader.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sweep/random.hpp"

namespace fs = std::filesystem;

namespace tres::sweep {
namespace {

constexpr std::string_view kTopKeys[] = {"title",           "base",        "set",           "grid",
                                         "latin_hypercube", "monte_carlo", "one_at_a_time", "plot"};
constexpr std::string_view kSampleKeys[] = {"runs", "seed", "vary"};
constexpr std::string_view kOneAtATimeKeys[] = {"vary"};
// The model-variant choices one_at_a_time may vary, with their levels in sim::AeroLaw's order.
constexpr std::string_view kChoices[] = {"ROCKET_AERO", "CREW_AERO"};
constexpr std::string_view kAeroLevels[] = {"cg", "distributed"};
constexpr std::string_view kRangeKeys[] = {"from", "to", "steps"};
constexpr std::string_view kDistributions[] = {"uniform", "normal"};
constexpr std::int64_t kMaxRuns = 100'000'000;

/// The unit a variable's values are read in: the scenario reader's settable fields, then the parameters.
std::optional<sim::FieldUnit> variable_unit(std::string_view name) {
  for (const sim::SettableField& f : sim::settable_fields())
    if (f.name == name) return f.unit;
  if (const sim::ParameterInfo* p = sim::find_parameter(name)) return p->unit;
  return std::nullopt;
}

std::vector<std::string_view> variable_names() {
  std::vector<std::string_view> names;
  for (const sim::SettableField& f : sim::settable_fields()) names.push_back(f.name);
  for (const auto& p : sim::parameter_table()) names.push_back(p.name);
  return names;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

/// A number with an optional unit, as a variable's value.
struct Quantity {
  double number = 0.0;  ///< as written, in `unit`
  std::string unit;     ///< as written; the bare unit when none was given
};

Quantity read_quantity(const YamlContext& c, const YAML::Node& n, const std::string& field, const sim::FieldUnit& fu) {
  if (!n.IsScalar() || n.Scalar().empty())
    c.fail(
        n, field,
        fmt::format("expected a number, bare in {} or with a unit", fu.bare_unit.empty() ? "no unit" : fu.bare_unit));
  const std::string text = trim(n.Scalar());
  std::string err;
  if (!sim::parse_quantity(text, fu, err)) c.fail(n, field, err);
  Quantity q;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (*begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, q.number);
  if (ec != std::errc()) c.fail(n, field, "expected a number first, then its unit (e.g. 250 kt)");
  q.unit = trim(std::string_view(ptr, static_cast<std::size_t>(end - ptr)));
  if (q.unit.empty()) q.unit = std::string(fu.bare_unit);
  if (!std::isfinite(q.number)) c.fail(n, field, "expected a finite number");
  return q;
}

void same_unit(const YamlContext& c, const YAML::Node& n, const std::string& field, Variable& v, const Quantity& q,
               bool first) {
  if (first) {
    v.unit = q.unit;
    return;
  }
  if (q.unit != v.unit)
    c.fail(n, field,
           fmt::format("mixed units '{}' and '{}'; give every value of one variable in the same unit", v.unit, q.unit));
}

std::int64_t read_int(const YamlContext& c, const YAML::Node& n, const std::string& field, std::int64_t lo,
                      std::int64_t hi) {
  std::int64_t v = 0;
  const std::string text = n.IsScalar() ? trim(n.Scalar()) : std::string{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    c.fail(n, field, "expected a whole number");
  if (v < lo || v > hi) c.fail(n, field, fmt::format("{} is out of range; expected {} to {}", v, lo, hi));
  return v;
}

Variable start_variable(const YamlContext& c, const YAML::Node& key, const std::string& prefix) {
  Variable v;
  v.name = key.Scalar();
  v.where = c.at(key);
  v.field = prefix + v.name;
  if (!variable_unit(v.name)) {
    const auto names = variable_names();
    const std::string hint = nearest_name(v.name, names);
    if (v.name == "ignition" || v.name == "interpolation" || v.name == "dt")
      c.fail(key, prefix + v.name, "not a numeric variable; set it in the base scenario or under set:");
    c.fail(key, prefix + v.name,
           hint.empty() ? "unknown variable; expected a docs/model.md §9 parameter (tres params), PA2, airspeed, "
                          "flight_path_angle, THAV, THAB, THAR, start, WA1..WA3 or DVA1..DVA3"
                        : fmt::format("unknown variable; did you mean '{}'?", hint));
  }
  return v;
}

Variable read_grid_axis(const YamlContext& c, const YAML::Node& key, const YAML::Node& n) {
  Variable v = start_variable(c, key, "grid.");
  const std::string field = "grid." + v.name;
  const sim::FieldUnit fu = *variable_unit(v.name);
  if (n.IsSequence()) {
    if (n.size() == 0) c.fail(n, field, "expected at least one value");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const Quantity q = read_quantity(c, n[i], fmt::format("{}[{}]", field, i), fu);
      same_unit(c, n[i], fmt::format("{}[{}]", field, i), v, q, i == 0);
      v.values.push_back(q.number);
    }
  } else if (n.IsMap()) {
    check_keys(c, n, kRangeKeys, field + ".");
    if (!n["from"]) c.fail(n, field + ".from", "missing; a range is {from: VALUE, to: VALUE, steps: N}");
    if (!n["steps"]) c.fail(n, field + ".steps", "missing; a range is {from: VALUE, to: VALUE, steps: N}");
    const std::int64_t steps = read_int(c, n["steps"], field + ".steps", 1, 1'000'000);
    if (steps > 1 && !n["to"]) c.fail(n, field + ".to", "missing; a range is {from: VALUE, to: VALUE, steps: N}");
    const Quantity from = read_quantity(c, n["from"], field + ".from", fu);
    same_unit(c, n["from"], field + ".from", v, from, true);
    Quantity to = from;
    if (n["to"]) {
      to = read_quantity(c, n["to"], field + ".to", fu);
      same_unit(c, n["to"], field + ".to", v, to, false);
    }
    // v_k = from + (to - from) k / (steps - 1); the last is `to` exactly.
    for (std::int64_t k = 0; k < steps; ++k) {
      if (k == steps - 1 && steps > 1)
        v.values.push_back(to.number);
      else
        v.values.push_back(from.number + (to.number - from.number) * static_cast<double>(k) /
                                             static_cast<double>(std::max<std::int64_t>(1, steps - 1)));
    }
  } else if (n.IsScalar()) {
    const Quantity q = read_quantity(c, n, field, fu);
    same_unit(c, n, field, v, q, true);
    v.values.push_back(q.number);
  } else {
    c.fail(n, field, "expected a list of values or {from: VALUE, to: VALUE, steps: N}");
  }
  return v;
}

Variable read_sampled(const YamlContext& c, const YAML::Node& key, const YAML::Node& n, const std::string& section) {
  Variable v = start_variable(c, key, section + ".vary.");
  const std::string field = section + ".vary." + v.name;
  const sim::FieldUnit fu = *variable_unit(v.name);
  if (!n.IsMap() || n.size() != 1)
    c.fail(n, field, "expected one distribution: {uniform: [LOW, HIGH]} or {normal: [MEAN, SD]}");
  const auto kv = *n.begin();
  const std::string kind = kv.first.Scalar();
  if (std::find(std::begin(kDistributions), std::end(kDistributions), kind) == std::end(kDistributions)) {
    const std::string hint = nearest_name(kind, kDistributions);
    c.fail(kv.first, field + "." + kind,
           hint.empty() ? "unknown distribution; expected uniform or normal"
                        : fmt::format("unknown distribution; did you mean '{}'? (uniform or normal)", hint));
  }
  const std::string dfield = field + "." + kind;
  const YAML::Node& args = kv.second;
  if (!args.IsSequence() || args.size() != 2)
    c.fail(args, dfield, kind == "uniform" ? "expected [LOW, HIGH]" : "expected [MEAN, SD]");
  const Quantity a = read_quantity(c, args[0], dfield + "[0]", fu);
  same_unit(c, args[0], dfield + "[0]", v, a, true);
  const Quantity b = read_quantity(c, args[1], dfield + "[1]", fu);
  same_unit(c, args[1], dfield + "[1]", v, b, false);
  v.distribution.a = a.number;
  v.distribution.b = b.number;
  if (kind == "uniform") {
    v.distribution.kind = Distribution::Kind::uniform;
    if (!(b.number > a.number)) c.fail(args, dfield, "expected LOW below HIGH");
  } else {
    v.distribution.kind = Distribution::Kind::normal;
    if (!(b.number > 0.0)) c.fail(args[1], dfield + "[1]", "the standard deviation must be above zero");
  }
  return v;
}

bool is_choice(std::string_view name) {
  return std::find(std::begin(kChoices), std::end(kChoices), name) != std::end(kChoices);
}

/// Why `name` cannot be a one_at_a_time factor (it is neither a parameter nor a choice).
std::string not_a_factor(const std::string& name) {
  constexpr std::string_view only =
      "one_at_a_time varies parameters only (docs/model.md §9, tres params) and ROCKET_AERO, CREW_AERO";
  if (variable_unit(name) || name == "ignition" || name == "interpolation" || name == "dt" || name == "JUDGE_HORIZON")
    return fmt::format("not an escape-system parameter; {}; vary it in a grid or fix it under set:", only);
  std::vector<std::string_view> names(std::begin(kChoices), std::end(kChoices));
  for (const auto& p : sim::parameter_table()) names.push_back(p.name);
  const std::string hint = nearest_name(name, names);
  return hint.empty() ? fmt::format("unknown parameter; {}", only)
                      : fmt::format("unknown parameter; did you mean '{}'? ({})", hint, only);
}

/// One factor of one_at_a_time: NAME: [LOW, HIGH], a parameter in its units or a choice by its
/// level names, and the base scenario's value in the same display unit.
Variable read_factor(const YamlContext& c, const YAML::Node& key, const YAML::Node& n, const sim::Scenario& base) {
  Variable v;
  v.name = key.Scalar();
  v.where = c.at(key);
  v.field = "one_at_a_time.vary." + v.name;
  const bool choice = is_choice(v.name);
  const sim::ParameterInfo* info = choice ? nullptr : sim::find_parameter(v.name);
  if (!choice && !info) c.fail(key, v.field, not_a_factor(v.name));
  if (choice) v.levels.assign(std::begin(kAeroLevels), std::end(kAeroLevels));
  if (!n.IsSequence() || n.size() != 2)
    c.fail(n, v.field,
           !n.IsSequence()
               ? std::string("expected two values, [LOW, HIGH]")
               : fmt::format("{} given; expected exactly two, [LOW, HIGH]",
                             n.size() == 1 ? std::string("one value") : fmt::format("{} values", n.size())));
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string field = fmt::format("{}[{}]", v.field, i);
    if (choice) {
      const auto it = n[i].IsScalar() ? std::find(std::begin(kAeroLevels), std::end(kAeroLevels), trim(n[i].Scalar()))
                                      : std::end(kAeroLevels);
      if (it == std::end(kAeroLevels))
        c.fail(
            n[i], field,
            fmt::format("'{}' is not a drag law; expected cg or distributed", n[i].IsScalar() ? n[i].Scalar() : "?"));
      v.values.push_back(static_cast<double>(it - std::begin(kAeroLevels)));
    } else {
      const Quantity q = read_quantity(c, n[i], field, info->unit);
      same_unit(c, n[i], field, v, q, i == 0);
      v.values.push_back(q.number);
    }
  }
  if (v.values[0] == v.values[1])
    c.fail(n, v.field, fmt::format("LOW and HIGH are both {}; expected two different values", v.text(v.values[0])));
  if (choice) {
    const sim::AeroLaw law = v.name == "ROCKET_AERO" ? base.params.ROCKET_AERO : base.params.CREW_AERO;
    v.base = static_cast<double>(std::find(v.levels.begin(), v.levels.end(), sim::to_string(law)) - v.levels.begin());
  } else {
    const auto shown = sim::number_in_unit(base.params.*(info->field), info->unit, v.unit);
    if (!shown) throw InternalError(fmt::format("{}: the base's {} cannot be shown in '{}'", v.where, v.name, v.unit));
    v.base = *shown;
  }
  return v;
}

/// one_at_a_time: {vary: {NAME: [LOW, HIGH], ...}}; the run count follows from the factors.
void read_one_at_a_time(const YamlContext& c, const YAML::Node& o, Sweep& sw) {
  sw.sampling = Sampling::one_at_a_time;
  if (!o.IsMap()) c.fail(o, "one_at_a_time", "expected a mapping with vary:");
  for (const auto& kv : o) {
    const std::string key = kv.first.Scalar();
    if (key == "runs")
      c.fail(kv.first, "one_at_a_time.runs",
             "not for one_at_a_time: the runs follow from the factors (1 + 2 per factor)");
    if (key == "seed") c.fail(kv.first, "one_at_a_time.seed", "not for one_at_a_time: nothing in it is random");
  }
  check_keys(c, o, kOneAtATimeKeys, "one_at_a_time.");
  const YAML::Node& vary = o["vary"];
  if (!vary || !vary.IsMap() || vary.size() == 0)
    c.fail(vary ? vary : o, "one_at_a_time.vary", "expected a mapping of parameters to [LOW, HIGH]");
  for (const auto& kv : vary) {
    for (const auto& v : sw.variables)
      if (v.name == kv.first.Scalar()) c.fail(kv.first, "one_at_a_time.vary." + v.name, "given twice");
    sw.variables.push_back(read_factor(c, kv.first, kv.second, sw.base));
  }
  sw.runs = 1 + 2 * static_cast<std::int64_t>(sw.variables.size());
}

/// one_at_a_time: the factor run `index` varies; none for run 0, the base.
std::optional<std::size_t> one_at_a_time_factor(const Sweep& sw, std::int64_t index) {
  if (index < 0 || index >= sw.runs) throw InternalError(fmt::format("run {} of a sweep of {} runs", index, sw.runs));
  if (index == 0) return std::nullopt;
  return static_cast<std::size_t>((index - 1) / 2);
}

/// Applies one variable, rethrowing apply_setting's complaint at the variable's place.
void apply_variable(sim::Scenario& s, const Variable& v, double value, const std::string& what) {
  try {
    sim::apply_setting(s, v.name, v.text(value), v.where);
  } catch (const InputError& e) {
    throw InputError(v.where, e.field() == v.name ? v.field : e.field(),
                     what.empty() ? e.message() : fmt::format("{}: {}", what, e.message()));
  }
}

}  // namespace

const char* to_string(Sampling s) {
  switch (s) {
    case Sampling::grid:
      return "grid";
    case Sampling::latin_hypercube:
      return "latin_hypercube";
    case Sampling::monte_carlo:
      return "monte_carlo";
    case Sampling::one_at_a_time:
      return "one_at_a_time";
  }
  return "?";
}

std::string Variable::header() const { return unit.empty() ? name : fmt::format("{} [{}]", name, unit); }

std::string Variable::cell(double value) const {
  if (levels.empty()) return shortest(value);
  const auto k = static_cast<std::size_t>(value);
  if (!(value >= 0.0) || k >= levels.size() || static_cast<double>(k) != value)
    throw InternalError(fmt::format("{}: level index {} of {} levels", name, shortest(value), levels.size()));
  return levels[k];
}

std::string Variable::text(double value) const { return unit.empty() ? cell(value) : cell(value) + " " + unit; }

namespace {

/// base: the base scenario, relative to the sweep file, loaded; then set:, the fixed settings
/// applied to it, each refused at its key.
void read_base(const YamlContext& c, const YAML::Node& root, const fs::path& file, Sweep& sw) {
  if (!root["base"] || !root["base"].IsScalar() || root["base"].Scalar().empty())
    c.fail(root["base"] ? root["base"] : root, "base",
           "missing; expected the base scenario file, relative to this file");
  sw.base_file = file.parent_path() / root["base"].Scalar();
  // A device or a pipe here is a mistake (base: /dev/stdin used to wait for ever).
  if (const std::string problem = input_file_problem(sw.base_file, FileKinds::regular_only); problem == "not found")
    c.fail(root["base"], "base", fmt::format("'{}' not found", sw.base_file.string()));
  else if (!problem.empty())
    c.fail(root["base"], "base", fmt::format("'{}' {}; expected a scenario file", sw.base_file.string(), problem));
  sw.base = sim::load_scenario(sw.base_file);
  const auto& set = root["set"];
  if (!set) return;
  if (!set.IsMap()) c.fail(set, "set", "expected a mapping NAME: VALUE of fixed settings");
  for (const auto& kv : set) {
    const std::string name = kv.first.Scalar();
    if (!kv.second.IsScalar()) c.fail(kv.second, "set." + name, "expected a value");
    try {
      sim::apply_setting(sw.base, name, kv.second.Scalar(), c.at(kv.first));
    } catch (const InputError& e) {
      throw InputError(c.at(kv.first), "set." + e.field(), e.message());
    }
    sw.fixed.emplace_back(name, utf8_scalar(c, kv.second, "set." + name));
  }
}

/// A variable named twice in one section.
void check_duplicate(const YamlContext& c, const Sweep& sw, const YAML::Node& key, const std::string& field) {
  for (const auto& v : sw.variables)
    if (v.name == key.Scalar()) c.fail(key, field, "given twice");
}

/// grid: {NAME: values, ...}; the runs are the product of the axes' sizes.
void read_grid(const YamlContext& c, const YAML::Node& g, Sweep& sw) {
  sw.sampling = Sampling::grid;
  if (!g.IsMap() || g.size() == 0) c.fail(g, "grid", "expected a mapping of variables to their values");
  std::int64_t runs = 1;
  for (const auto& kv : g) {
    check_duplicate(c, sw, kv.first, "grid." + kv.first.Scalar());
    sw.variables.push_back(read_grid_axis(c, kv.first, kv.second));
    runs *= static_cast<std::int64_t>(sw.variables.back().values.size());
    if (runs > kMaxRuns) c.fail(kv.first, "grid", fmt::format("more than {} runs", kMaxRuns));
  }
  sw.runs = runs;
}

/// latin_hypercube: or monte_carlo: {runs, seed, vary: {NAME: distribution, ...}}, and a Latin
/// hypercube's strata.
void read_sampling(const YamlContext& c, const YAML::Node& root, bool lhs, Sweep& sw) {
  const std::string section = lhs ? "latin_hypercube" : "monte_carlo";
  sw.sampling = lhs ? Sampling::latin_hypercube : Sampling::monte_carlo;
  const YAML::Node& m = root[section];
  if (!m.IsMap()) c.fail(m, section, "expected a mapping with runs, seed and vary");
  check_keys(c, m, kSampleKeys, section + ".");
  if (!m["runs"]) c.fail(m, section + ".runs", "missing; the number of runs");
  sw.runs = read_int(c, m["runs"], section + ".runs", 1, lhs ? 10'000'000 : kMaxRuns);
  if (!m["seed"]) c.fail(m, section + ".seed", "missing; an integer, so the sample can be reproduced");
  sw.seed = static_cast<std::uint64_t>(
      read_int(c, m["seed"], section + ".seed", 0, std::numeric_limits<std::int64_t>::max()));
  if (!m["vary"] || !m["vary"].IsMap() || m["vary"].size() == 0)
    c.fail(m["vary"] ? m["vary"] : m, section + ".vary", "expected a mapping of variables to distributions");
  for (const auto& kv : m["vary"]) {
    check_duplicate(c, sw, kv.first, section + ".vary." + kv.first.Scalar());
    sw.variables.push_back(read_sampled(c, kv.first, kv.second, section));
  }
  if (!lhs) return;
  // Each variable's strata: a Fisher-Yates shuffle of 0..runs-1 drawn from stream ~v.
  for (std::size_t v = 0; v < sw.variables.size(); ++v) {
    std::vector<std::uint32_t> perm(static_cast<std::size_t>(sw.runs));
    std::iota(perm.begin(), perm.end(), 0U);
    Xoshiro256 shuffle(stream_key(sw.seed, ~static_cast<std::uint64_t>(v)));
    for (std::size_t j = perm.size(); j-- > 1;) std::swap(perm[j], perm[shuffle.below(j + 1)]);
    sw.strata.push_back(std::move(perm));
  }
}

/// Every value must be one apply_setting accepts: each grid value alone, then every run
/// (run_scenario names the run in its message).
void check_every_run(const Sweep& sw) {
  for (const auto& v : sw.variables) {
    for (const double x : v.values) {
      sim::Scenario s = sw.base;
      apply_variable(s, v, x, "");
    }
  }
  for (std::int64_t i = 0; i < sw.runs; ++i) (void)run_scenario(sw, i);
}

}  // namespace

Sweep parse_sweep(const std::string& text, const fs::path& file) {
  const YamlContext c{file.string()};
  const YAML::Node root = load_yaml(text, c.file);  // 16 MiB; UTF-8, as the title and the text go into sweep.json
  if (!root || !root.IsMap())
    throw InputError(location(c.file, 1), "",
                     "expected a mapping with base: and one of grid:, latin_hypercube:, monte_carlo:, one_at_a_time:");
  check_keys(c, root, kTopKeys, "");

  Sweep sw;
  sw.file = file;
  sw.text = text;
  read_base(c, root, file, sw);
  if (root["title"] && root["title"].IsScalar()) sw.base.title = utf8_scalar(c, root["title"], "title");
  if (root["plot"]) {
    if (!root["plot"].IsMap()) c.fail(root["plot"], "plot", "expected a mapping (x, y, panels)");
    // Copied into sweep.json as it is, every scalar as its text, within the walker's bounds (a
    // few hints, x, y, panels: 1 MiB of text is far more than enough).
    sw.plot = yaml_to_json<nlohmann::ordered_json>(c, root["plot"], "plot", YamlScalars::strings);
  }

  const int sections = (root["grid"] ? 1 : 0) + (root["latin_hypercube"] ? 1 : 0) + (root["monte_carlo"] ? 1 : 0) +
                       (root["one_at_a_time"] ? 1 : 0);
  if (sections != 1)
    c.fail(root, sections == 0 ? "grid" : "monte_carlo",
           sections == 0 ? "missing; give one of grid:, latin_hypercube:, monte_carlo:, one_at_a_time:"
                         : "give only one of grid:, latin_hypercube:, monte_carlo:, one_at_a_time:");
  if (const auto& g = root["grid"])
    read_grid(c, g, sw);
  else if (const auto& o = root["one_at_a_time"])
    read_one_at_a_time(c, o, sw);
  else
    read_sampling(c, root, static_cast<bool>(root["latin_hypercube"]), sw);
  check_every_run(sw);
  return sw;
}

Sweep load_sweep(const fs::path& file) {
  // Any kind of file (a pipe is fine), but at most 16 MiB of it.
  return parse_sweep(read_input_file(file, "", FileKinds::any), file);
}

std::vector<double> run_values(const Sweep& sw, std::int64_t index) {
  std::vector<double> out;
  out.reserve(sw.variables.size());
  if (sw.sampling == Sampling::grid) {
    // Mixed radix, last variable fastest.
    std::int64_t rest = index;
    out.resize(sw.variables.size());
    for (std::size_t v = sw.variables.size(); v-- > 0;) {
      const auto n = static_cast<std::int64_t>(sw.variables[v].values.size());
      out[v] = sw.variables[v].values[static_cast<std::size_t>(rest % n)];
      rest /= n;
    }
    return out;
  }
  if (sw.sampling == Sampling::one_at_a_time) {
    for (const auto& v : sw.variables) out.push_back(v.base);
    if (const auto factor = one_at_a_time_factor(sw, index))
      out[*factor] = sw.variables[*factor].values[static_cast<std::size_t>((index - 1) % 2)];
    return out;
  }
  Xoshiro256 g(stream_key(sw.seed, static_cast<std::uint64_t>(index)));
  for (std::size_t v = 0; v < sw.variables.size(); ++v) {
    double u = g.uniform();
    if (sw.sampling == Sampling::latin_hypercube)
      u = (static_cast<double>(sw.strata[v][static_cast<std::size_t>(index)]) + u) / static_cast<double>(sw.runs);
    const Distribution& d = sw.variables[v].distribution;
    out.push_back(d.kind == Distribution::Kind::uniform ? d.a + (d.b - d.a) * u : d.a + d.b * normal_quantile(u));
  }
  return out;
}

sim::Scenario run_scenario(const Sweep& sw, std::int64_t index) {
  sim::Scenario s = sw.base;
  const auto values = run_values(sw, index);
  if (sw.sampling == Sampling::one_at_a_time) {
    // Only the varied factor: the others keep the base's own values, not their display text.
    if (const auto f = one_at_a_time_factor(sw, index))
      apply_variable(s, sw.variables[*f], values[*f],
                     fmt::format("run {} ({} = {})", index, sw.variables[*f].name, sw.variables[*f].text(values[*f])));
    return s;
  }
  for (std::size_t v = 0; v < values.size(); ++v)
    apply_variable(s, sw.variables[v], values[v],
                   fmt::format("run {} ({} = {})", index, sw.variables[v].name, sw.variables[v].text(values[v])));
  return s;
}

std::string sweep_fingerprint(const Sweep& sw) {
  return hash_hex(fmt::format("{}\n{}\n{}\n{}", version(), format_version(), sim::scenario_hash(sw.base), sw.text));
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  auto num = [&](std::string_view t, int& out) {
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
    return !t.empty() && ec == std::errc() && p == t.data() + t.size();
  };
  if (slash == std::string::npos || !num(std::string_view(text).substr(0, slash), s.index) ||
      !num(std::string_view(text).substr(slash + 1), s.count) || s.count < 1 || s.index < 1 || s.index > s.count)
    throw InputError("", "shard",
                     (text.empty() ? "" : text + ": ") + "expected I/N with 1 <= I <= N, e.g. --shard 3/8");
  return s;
}

std::pair<std::int64_t, std::int64_t> shard_range(std::int64_t runs, const Shard& s) {
  // floor(k R / N) without overflow: R = q N + r, so k R / N = k q + floor(k r / N).
  const std::int64_t q = runs / s.count, r = runs % s.count;
  auto cut = [&](std::int64_t k) { return k * q + k * r / s.count; };
  return {cut(s.index - 1), cut(s.index)};
}

nlohmann::ordered_json sweep_json(const Sweep& sw, const Shard& shard) {
  nlohmann::ordered_json j;
  j["format"] = "tres-sweep";
  j["format_version"] = 1;
  j["tres_version"] = std::string(version());
  j["title"] = sw.base.title;
  j["sweep_file"] = sw.file.filename().string();
  j["base_scenario_hash"] = sim::scenario_hash(sw.base);
  j["fingerprint"] = sweep_fingerprint(sw);
  j["sampling"] = to_string(sw.sampling);
  j["runs"] = sw.runs;
  const bool random = sw.sampling == Sampling::latin_hypercube || sw.sampling == Sampling::monte_carlo;
  if (!random)
    j["seed"] = nullptr;
  else
    j["seed"] = sw.seed;
  j["random"] = !random ? nlohmann::ordered_json(nullptr)
                        : nlohmann::ordered_json(
                              "xoshiro256** per run, keyed by mix64(mix64(seed) ^ mix64(0x9E3779B97F4A7C15 (i + 1))); "
                              "uniform ((x >> 11) + 0.5) 2^-53; normal by AS 241 (docs/sweeps.md)");
  auto& vars = j["variables"] = nlohmann::ordered_json::array();
  for (const auto& v : sw.variables) {
    nlohmann::ordered_json jv;
    jv["name"] = v.name;
    jv["unit"] = v.unit;
    jv["column"] = v.header();
    if (sw.sampling == Sampling::grid) {
      jv["values"] = v.values;
    } else if (sw.sampling == Sampling::one_at_a_time) {
      // Numbers in the display unit, or a choice's level names (with every level it has).
      auto value = [&](double x) {
        return v.levels.empty() ? nlohmann::ordered_json(x) : nlohmann::ordered_json(v.cell(x));
      };
      jv["low"] = value(v.values[0]);
      jv["high"] = value(v.values[1]);
      jv["base"] = value(v.base);
      if (!v.levels.empty()) jv["levels"] = v.levels;
    } else {
      const bool uni = v.distribution.kind == Distribution::Kind::uniform;
      jv["distribution"] = uni ? "uniform" : "normal";
      jv[uni ? "low" : "mean"] = v.distribution.a;
      jv[uni ? "high" : "sd"] = v.distribution.b;
    }
    vars.push_back(jv);
  }
  auto& fixed = j["set"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : sw.fixed) fixed[k] = v;
  j["plot"] = sw.plot;
  j["columns"] = results_header(sw);
  if (!shard.whole()) {
    const auto [first, last] = shard_range(sw.runs, shard);
    j["shard"] = {{"index", shard.index}, {"count", shard.count}, {"first_run", first}, {"end_run", last}};
  }
  j["sweep_text"] = sw.text;
  return j;
}

std::string results_header(const Sweep& sw) {
  std::string h = "run";
  for (const auto& v : sw.variables) {
    const std::string col = v.header();
    h += ',';
    h += col.find_first_of(",\"") == std::string::npos ? col : "\"" + col + "\"";
  }
  // The judged outcome (docs/model.md §10), in result_row's order (docs/sweeps.md).
  h += ",extracted,clear,success,clearance_ft,peak_gees,dri,emergence_s";
  h += ",egress_s,miss_ft,miss_part,tail_clearance_ft,envelope_ft,inside_envelope,snatch_peak_g,tow_mean_gmm2_g,"
       "recontact_late_strike,line_fouled,margin_ft";
  return h;
}

}  // namespace tres::sweep
