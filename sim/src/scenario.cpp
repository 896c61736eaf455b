#include "tres/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "input_checks.hpp"
#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/common/input_file.hpp"
#include "tres/common/numfmt.hpp"
#include "tres/common/yaml_reader.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/validate.hpp"

namespace fs = std::filesystem;

namespace tres::sim {
namespace {

// Limits that keep a run's work bounded (README "Limits"); the table's are shared with validate().
using checks::kMaxTableRows;
using checks::range_problem;
using checks::table_value_problem;
constexpr double kMinOutputDt_s = 1e-4;
constexpr double kMaxOutputDt_s = 1.0;
// History rows: a run records one row every dt up to TMAX (and one per event), 59 doubles
// (472 bytes) each in memory and about 570 bytes each in history.csv (condition 1). TMAX / dt
// of 1,000,000 is 0.5 GB in memory and 0.6 GB on disk; it still admits the finest dt (1e-4 s)
// for runs of up to 100 s, and every dt of 0.6 ms or more up to TMAX's 600 s.
constexpr double kMaxOutputIntervals = 1'000'000;

constexpr std::string_view kTopKeys[] = {"title", "meta", "aircraft", "parameters", "output"};
constexpr std::string_view kAircraftKeys[] = {
    "PA2",     "airspeed", "flight_path_angle", "DPA",  "THAV", "THAB", "THAR", "interpolation",
    "columns", "table",    "table_csv",         "wind", "start"};
constexpr std::string_view kOutputKeys[] = {"dt"};
constexpr std::string_view kTableColumns[] = {"T", "DVA1", "DVA2", "DVA3", "WA1", "WA2", "WA3"};

constexpr FieldUnit kAltitude{dim::length, "ft"};
constexpr FieldUnit kSpeed{dim::speed, "ft/s"};
constexpr FieldUnit kAngle{dim::angle, "deg"};
constexpr FieldUnit kTime{dim::time, "s"};
constexpr FieldUnit kAccel{dim::acceleration, "ft/s^2"};
constexpr FieldUnit kRate{dim::angular_rate, "deg/s"};

double read_value(const YamlContext& c, const YAML::Node& n, const std::string& field, const FieldUnit& unit) {
  if (!n.IsScalar() || n.Tag() == "tag:yaml.org,2002:null" || (n.Scalar() == "~" && n.Tag() == "?") ||
      n.Scalar().empty())
    c.fail(n, field,
           fmt::format("expected a number{}, got {}",
                       unit.bare_unit.empty() ? "" : fmt::format(" (in {} or with a unit)", unit.bare_unit),
                       n.IsSequence() ? "a list"
                       : n.IsMap()    ? "a mapping"
                                      : "nothing"));
  std::string err;
  const auto v = parse_quantity(n.Scalar(), unit, err);
  if (!v) c.fail(n, field, err);
  return *v;
}

constexpr AircraftField kAircraftFields[] = {
    {"PA2", kAltitude, 0.0, checks::kMaxAltitude_ft, true, "ft", 1.0},
    {"airspeed", kSpeed, 0.0, 3000.0, false, "ft/s", 1.0},
    {"flight_path_angle", kAngle, -90.0, 90.0, false, "deg", kRadToDeg},
    {"THAV", kAngle, -90.0, 90.0, false, "deg", kRadToDeg},
    {"THAB", kAngle, -360.0, 360.0, false, "deg", kRadToDeg},
    {"THAR", kAngle, -360.0, 360.0, false, "deg", kRadToDeg},
    {"dt", kTime, kMinOutputDt_s, kMaxOutputDt_s, false, "s", 1.0},
};

const AircraftField* find_aircraft_field(std::string_view name) {
  for (const auto& f : kAircraftFields)
    if (f.name == name) return &f;
  return nullptr;
}

const AircraftField& aircraft_field(std::string_view name) {
  if (const AircraftField* f = find_aircraft_field(name)) return *f;
  throw InternalError(fmt::format("no aircraft field '{}'", name));
}

/// What is wrong with `v` (internal units) as the field `f`, or "".
std::string field_problem(const AircraftField& f, double v) {
  return range_problem(v * f.to_range, f.lo, f.hi, f.lo_exclusive, f.range_unit);
}

/// The field `name` of the mapping `m` (which has it), read and checked; `field` names it in messages.
double read_field(const YamlContext& c, const YAML::Node& m, std::string_view name, const std::string& field) {
  const AircraftField& f = aircraft_field(name);
  const YAML::Node n = m[std::string(name)];
  const double v = read_value(c, n, field, f.unit);
  if (std::string problem = field_problem(f, v); !problem.empty()) c.fail(n, field, problem);
  return v;
}

Vec3 read_vec3(const YamlContext& c, const YAML::Node& n, const std::string& field, const FieldUnit& unit) {
  if (!n.IsSequence() || n.size() != 3)
    c.fail(n, field, fmt::format("expected a list of three numbers [{0}1, {0}2, {0}3]", field));
  Vec3 v;
  for (std::size_t i = 0; i < 3; ++i)
    v(static_cast<int>(i)) = read_value(c, n[i], fmt::format("{}[{}]", field, i + 1), unit);
  return v;
}

const FieldUnit& column_unit(std::string_view col) {
  if (col == "T") return kTime;
  if (col.starts_with("DVA")) return kAccel;
  return kRate;
}

// Fills the table rows from a list of cell texts per row, checking everything.
struct Cell {
  std::string text;
  std::string where;  // FILE:LINE
};

void build_table(AircraftInput& ac, const std::vector<std::vector<Cell>>& rows, const std::string& where_columns) {
  const auto& cols = ac.columns;
  if (cols.empty() || cols.front() != "T")
    throw InputError(where_columns, "columns", "the first column must be T (time, s)");
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (std::find(std::begin(kTableColumns), std::end(kTableColumns), cols[i]) == std::end(kTableColumns)) {
      const std::string hint = nearest_name(cols[i], kTableColumns);
      throw InputError(where_columns, "columns",
                       fmt::format("unknown column '{}'{}; expected T, DVA1..DVA3, WA1..WA3", cols[i],
                                   hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
    }
    if (std::count(cols.begin(), cols.end(), cols[i]) > 1)
      throw InputError(where_columns, "columns", fmt::format("column '{}' appears twice", cols[i]));
  }
  if (rows.empty())
    throw InputError(where_columns, "table", "the table has no rows; expected at least the row at T = 0");
  if (rows.size() > kMaxTableRows)
    throw InputError(where_columns, "table",
                     fmt::format("{} rows is more than the limit of {}", rows.size(), kMaxTableRows));
  ac.table.clear();
  ac.table.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& cells = rows[r];
    const std::string field = fmt::format("table row {}", r + 1);
    if (cells.size() != cols.size())
      throw InputError(
          cells.empty() ? where_columns : cells.front().where, field,
          fmt::format("has {} values; expected {} ({})", cells.size(), cols.size(), fmt::join(cols, ", ")));
    AircraftRow row;
    for (std::size_t i = 0; i < cols.size(); ++i) {
      std::string err;
      const auto v = parse_quantity(cells[i].text, column_unit(cols[i]), err);
      if (!v) throw InputError(cells[i].where, fmt::format("{} {}", field, cols[i]), err);
      const std::string& c = cols[i];
      if (const std::string problem = table_value_problem(c, *v); !problem.empty())
        throw InputError(cells[i].where, fmt::format("{} {}", field, c), problem);
      if (c == "T")
        row.t_s = *v;
      else if (c.starts_with("DVA"))
        row.DVA_A(c.back() - '1') = *v;
      else
        row.w_EA_A(c.back() - '1') = *v;
    }
    if (std::string problem = checks::table_time_problem(r, row.t_s, r > 0 ? ac.table.back().t_s : 0.0);
        !problem.empty())
      throw InputError(cells.front().where, field + " T", problem);
    ac.table.push_back(row);
  }
}

std::vector<std::vector<Cell>> read_csv_table(const fs::path& file, const std::string& label,
                                              std::vector<std::string>& columns) {
  // At most 16 MiB, and only a regular file: /dev/zero (no newline, ever) used to be read forever.
  std::istringstream in(read_input_file(file, "table_csv", FileKinds::regular_only));
  std::vector<std::vector<Cell>> rows;
  std::string line;
  int line_no = 0;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t\r");
      const auto e = cell.find_last_not_of(" \t\r");
      out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    return out;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    if (columns.empty()) {
      columns = split(line);
      continue;
    }
    std::vector<Cell> cells;
    for (auto& c : split(line)) cells.push_back({c, location(label, line_no)});
    rows.push_back(std::move(cells));
    if (rows.size() > kMaxTableRows)
      throw InputError(location(label, line_no), "table", fmt::format("more than the limit of {} rows", kMaxTableRows));
  }
  if (columns.empty())
    throw InputError(location(label, 1), "table_csv", "the file is empty; expected a header line of column names");
  return rows;
}

void parse_aircraft(const YamlContext& c, const YAML::Node& a, AircraftInput& ac, const fs::path& base_dir) {
  if (!a.IsMap()) c.fail(a, "aircraft", "expected a mapping with PA2, airspeed (or DPA), THAV, THAB, THAR and a table");
  check_keys(c, a, kAircraftKeys, "aircraft.");
  if (!a["PA2"]) c.fail(a, "aircraft.PA2", "missing required field (the altitude, e.g. PA2: 10000 ft)");
  ac.PA2_ft = read_field(c, a, "PA2", "aircraft.PA2");
  if (a["airspeed"] && a["DPA"]) c.fail(a["DPA"], "aircraft.DPA", "give either airspeed or DPA, not both");
  if (!a["airspeed"] && !a["DPA"])
    c.fail(a, "aircraft.airspeed", "missing required field (airspeed, e.g. 110 kt, or DPA: [..] in E)");
  if (a["airspeed"]) ac.airspeed_ft_s = read_field(c, a, "airspeed", "aircraft.airspeed");
  if (a["flight_path_angle"]) {
    if (!a["airspeed"])
      c.fail(a["flight_path_angle"], "aircraft.flight_path_angle",
             "goes with airspeed; with DPA the flight path is DPA itself");
    ac.flight_path_angle_rad = read_field(c, a, "flight_path_angle", "aircraft.flight_path_angle");
  }
  if (a["DPA"]) {
    ac.DPA_E_ft_s = read_vec3(c, a["DPA"], "aircraft.DPA", kSpeed);
    if (ac.DPA_E_ft_s->norm() > 3000.0)
      c.fail(a["DPA"], "aircraft.DPA", "speed above 3000 ft/s; expected a ground velocity in ft/s");
  }
  if (a["THAV"]) ac.THAV_rad = read_field(c, a, "THAV", "aircraft.THAV");
  if (a["THAB"]) ac.THAB_rad = read_field(c, a, "THAB", "aircraft.THAB");
  if (a["THAR"]) ac.THAR_rad = read_field(c, a, "THAR", "aircraft.THAR");
  if (a["interpolation"]) {
    const auto& n = a["interpolation"];
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    if (v == "hold")
      ac.interpolation = Interpolation::hold;
    else if (v == "linear")
      ac.interpolation = Interpolation::linear;
    else
      c.fail(n, "aircraft.interpolation", fmt::format("'{}' is not an interpolation; expected hold or linear", v));
  }
  if (a["wind"]) ac.wind_E_ft_s = read_vec3(c, a["wind"], "aircraft.wind", kSpeed);
  if (a["start"]) {
    // Checked against the table once it is read (check_start).
    ac.start_s = read_value(c, a["start"], "aircraft.start", kTime);
    ac.start_where = c.at(a["start"]);
  }

  // The table: inline (columns + table) or from a CSV file.
  if (a["table_csv"] && (a["table"] || a["columns"]))
    c.fail(a["table_csv"], "aircraft.table_csv", "give either table_csv or columns and table, not both");
  if (a["table_csv"]) {
    const auto& n = a["table_csv"];
    if (!n.IsScalar()) c.fail(n, "aircraft.table_csv", "expected a file name");
    ac.table_csv = utf8_scalar(c, n, "aircraft.table_csv");
    const fs::path file = base_dir / ac.table_csv;
    // A device or a pipe here is a mistake (table_csv: /dev/zero used to be read forever).
    if (const std::string problem = input_file_problem(file, FileKinds::regular_only); problem == "not found")
      c.fail(n, "aircraft.table_csv", fmt::format("file '{}' not found (relative to the scenario)", file.string()));
    else if (!problem.empty())
      c.fail(n, "aircraft.table_csv", fmt::format("'{}' {}; expected a CSV file", file.string(), problem));
    ac.columns.clear();
    const auto rows = read_csv_table(file, file.string(), ac.columns);
    build_table(ac, rows, location(file.string(), 1));
    return;
  }
  if (!a["table"]) c.fail(a, "aircraft.table", "missing required field (a table of rows, or table_csv)");
  if (!a["columns"])
    c.fail(a, "aircraft.columns", "missing required field (e.g. columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3])");
  const auto& cols = a["columns"];
  if (!cols.IsSequence()) c.fail(cols, "aircraft.columns", "expected a list of column names");
  ac.columns.clear();
  for (const auto& col : cols) {
    if (!col.IsScalar()) c.fail(col, "aircraft.columns", "expected column names");
    ac.columns.push_back(col.Scalar());
  }
  const auto& t = a["table"];
  if (!t.IsSequence()) c.fail(t, "aircraft.table", "expected a list of rows, each a list of numbers");
  std::vector<std::vector<Cell>> rows;
  for (const auto& row : t) {
    if (!row.IsSequence()) c.fail(row, fmt::format("table row {}", rows.size() + 1), "expected a list of numbers");
    if (row.size() > ac.columns.size())
      c.fail(
          row, fmt::format("table row {}", rows.size() + 1),
          fmt::format("has {} values; expected {} ({})", row.size(), ac.columns.size(), fmt::join(ac.columns, ", ")));
    std::vector<Cell> cells;
    for (const auto& cell : row) {
      if (!cell.IsScalar()) c.fail(cell, fmt::format("table row {}", rows.size() + 1), "expected a number");
      cells.push_back({cell.Scalar(), c.at(cell)});
    }
    if (cells.empty()) cells.push_back({"", c.at(row)}), cells.clear();
    rows.push_back(std::move(cells));
    if (rows.size() > kMaxTableRows)
      c.fail(row, "aircraft.table", fmt::format("more than the limit of {} rows", kMaxTableRows));
  }
  build_table(ac, rows, c.at(cols));
}

void set_parameter(Parameters& p, const ParameterInfo& info, double value_internal) {
  p.*(info.field) = value_internal;
}

// Reads and checks one parameter given as text.
void parse_parameter(Parameters& p, const std::string& name, const std::string& text, const std::string& where,
                     const std::string& field) {
  if (name == "ignition") {
    if (text == "deploy")
      p.ignition = Ignition::deploy;
    else if (text == "timer")
      p.ignition = Ignition::timer;
    else
      throw InputError(where, field, fmt::format("'{}' is not an ignition mode; expected deploy or timer", text));
    return;
  }
  if (name == "JUDGE_HORIZON") {
    if (text == "exit")
      p.JUDGE_HORIZON = JudgeHorizon::exit;
    else if (text == "end")
      p.JUDGE_HORIZON = JudgeHorizon::end;
    else
      throw InputError(where, field, fmt::format("'{}' is not a judging horizon; expected exit or end", text));
    return;
  }
  if (name == "ROCKET_AERO" || name == "CREW_AERO") {
    AeroLaw& law = name == "ROCKET_AERO" ? p.ROCKET_AERO : p.CREW_AERO;
    if (text == "cg")
      law = AeroLaw::cg;
    else if (text == "distributed")
      law = AeroLaw::distributed;
    else
      throw InputError(where, field, fmt::format("'{}' is not a drag law; expected cg or distributed", text));
    return;
  }
  if (name == "TRF") {
    std::string err;
    const auto v = parse_quantity(text, kTime, err);
    if (!v) throw InputError(where, field, err);
    if (std::string problem = checks::timer_problem(*v); !problem.empty()) throw InputError(where, field, problem);
    p.TRF = *v;
    return;
  }
  const ParameterInfo* info = find_parameter(name);
  if (!info) {
    std::vector<std::string_view> names;
    for (const auto& i : named_parameter_table()) names.push_back(i.name);
    for (const auto& i : parameter_table()) names.push_back(i.name);
    const std::string hint = nearest_name(name, names);
    throw InputError(where, field,
                     hint.empty() ? "unknown parameter; `tres params` lists them"
                                  : fmt::format("unknown parameter; did you mean '{}'?", hint));
  }
  std::string err;
  const auto v = parse_quantity(text, info->unit, err);
  if (!v) throw InputError(where, field, err);
  if (std::string problem = parameter_problem(*info, *v); !problem.empty()) throw InputError(where, field, problem);
  set_parameter(p, *info, *v);
}

void check_scenario(const Scenario& s, const std::string& where) {
  const std::vector<Problem> problems = consistency_problems(s.params);
  if (!problems.empty()) throw InputError(where, "parameters." + problems.front().field, problems.front().message);
}

// TMAX / dt bounds the history's rows (kMaxOutputIntervals); `field` is the one to blame.
void check_history_rows(const Scenario& s, const std::string& where, const std::string& field) {
  const double intervals = s.params.TMAX / s.output_dt_s;
  if (intervals > kMaxOutputIntervals * (1.0 + 1e-12))
    throw InputError(where, field,
                     fmt::format("TMAX / dt = {:g} s / {:g} s asks for {:.0f} history rows; expected at most {:.0f} "
                                 "(a larger dt or a smaller TMAX; README \"Limits\")",
                                 s.params.TMAX, s.output_dt_s, std::floor(intervals) + 1, kMaxOutputIntervals));
}

// aircraft.start (docs/model.md §3): the rules are validate_start's, shared with library callers.
void check_start(const Scenario& s, const std::string& where) {
  if (s.aircraft.start_s == 0.0) return;  // always allowed; no need to build the motion
  const std::vector<Problem> problems = validate_start(s.motion_at_table_zero(), s.aircraft.start_s);
  if (!problems.empty()) throw InputError(where, problems.front().field, problems.front().message);
}

}  // namespace

AircraftMotion Scenario::motion() const {
  if (aircraft.start_s == 0.0) return motion_at_table_zero();
  return enter_at(motion_at_table_zero(), aircraft.start_s);
}

AircraftMotion Scenario::motion_at_table_zero() const {
  const AircraftInput& a = aircraft;
  AircraftMotion m;
  m.altitude_ft = a.PA2_ft;
  m.heading_rad = a.THAB_rad;
  m.pitch_rad = a.THAV_rad;
  m.bank_rad = a.THAR_rad;
  m.interpolation = a.interpolation;
  m.table = a.table;
  m.wind_E = a.wind_E_ft_s;
  if (a.DPA_E_ft_s) {
    m.v_EA_E = *a.DPA_E_ft_s;
  } else {
    // True airspeed along the forward axis, or along the flight path when its angle is given;
    // the ground velocity is that air velocity plus the wind (docs/model.md §3).
    const double V = a.airspeed_ft_s.value_or(0.0);
    const double gamma = a.flight_path_angle_rad.value_or(a.THAV_rad);
    const double psi = a.THAB_rad;
    Vec3 dir(std::cos(gamma) * std::cos(psi), std::sin(gamma), std::cos(gamma) * std::sin(psi));
    if (!a.flight_path_angle_rad) dir = R_EA_from_angles(a.THAB_rad, a.THAV_rad, a.THAR_rad).col(0);
    m.v_EA_E = V * dir + a.wind_E_ft_s;
  }
  return m;
}

Scenario parse_scenario(const std::string& text, const std::string& file, const fs::path& base_dir) {
  const YamlContext c{file};
  const YAML::Node root = load_yaml(text, file);  // 16 MiB; UTF-8, as meta and title go into JSON
  if (!root || root.IsNull() || (root.IsScalar() && root.Scalar().empty()))
    throw InputError(
        location(file, 1), "",
        "the file is empty; expected a scenario with aircraft: (and optionally title, meta, parameters, output)");
  if (!root.IsMap()) c.fail(root, "", "expected a mapping of title, meta, aircraft, parameters, output");
  check_keys(c, root, kTopKeys, "");

  Scenario s;
  s.source = file;
  s.title = root["title"] && root["title"].IsScalar() ? utf8_scalar(c, root["title"], "title")
                                                      : fs::path(file).stem().string();
  if (root["meta"]) {
    if (!root["meta"].IsMap()) c.fail(root["meta"], "meta", "expected a mapping of free-form fields");
    // Free-form, so copied as it is, within the walker's bounds (1 MiB of text: meta labels a
    // run and is copied into every summary.json), unquoted scalars as YAML's plain types.
    s.meta = yaml_to_json<nlohmann::json>(c, root["meta"], "meta", YamlScalars::typed);
  }
  if (!root["aircraft"]) c.fail(root, "aircraft", "missing required field (the flight condition)");
  parse_aircraft(c, root["aircraft"], s.aircraft, base_dir);
  if (const auto& params = root["parameters"]) {
    if (!params.IsMap()) c.fail(params, "parameters", "expected a mapping of docs/model.md parameter names to values");
    for (const auto& kv : params) {
      const std::string name = kv.first.Scalar();
      const auto& v = kv.second;
      if (!v.IsScalar() || v.Scalar().empty())
        c.fail(v, "parameters." + name, "expected a number (bare in its unit or with a unit)");
      parse_parameter(s.params, name, v.Scalar(), c.at(kv.first), "parameters." + name);
    }
  }
  if (const auto& out = root["output"]) {
    if (!out.IsMap()) c.fail(out, "output", "expected a mapping (dt)");
    check_keys(c, out, kOutputKeys, "output.");
    if (out["dt"]) s.output_dt_s = read_field(c, out, "dt", "output.dt");
  }
  check_scenario(s, c.at(root["parameters"] ? root["parameters"] : root));
  check_start(s, s.aircraft.start_where.empty() ? c.at(root["aircraft"]) : s.aircraft.start_where);
  if (root["output"] && root["output"]["dt"])
    check_history_rows(s, c.at(root["output"]["dt"]), "output.dt");
  else if (root["parameters"] && root["parameters"]["TMAX"])
    check_history_rows(s, c.at(root["parameters"]["TMAX"]), "parameters.TMAX");
  else
    check_history_rows(s, c.at(root), "output.dt");
  return s;
}

Scenario load_scenario(const fs::path& file, std::span<const std::string> sets, const std::string& sets_where) {
  // Any kind of file (tres run <(generate) is a pipe), but at most 16 MiB of it.
  Scenario s = parse_scenario(read_input_file(file, "", FileKinds::any), file.string(), file.parent_path());
  for (const auto& set : sets) apply_set_option(s, set, sets_where);
  return s;
}

void apply_setting(Scenario& s, const std::string& name, const std::string& value, const std::string& where) {
  AircraftInput& a = s.aircraft;
  std::string err;
  auto read = [&](const FieldUnit& u) {
    const auto v = parse_quantity(value, u, err);
    if (!v) throw InputError(where, name, err);
    return *v;
  };
  // A field of the table, read and checked by its rule.
  auto read_checked = [&](std::string_view field) {
    const AircraftField& f = aircraft_field(field);
    const double v = read(f.unit);
    if (std::string problem = field_problem(f, v); !problem.empty()) throw InputError(where, name, problem);
    return v;
  };
  if (name == "PA2")
    a.PA2_ft = read_checked(name);
  else if (name == "airspeed") {
    const double V = read_checked(name);
    if (a.DPA_E_ft_s) {
      // On a base that gives DPA, the airspeed scales that vector, keeping its direction.
      const double n = a.DPA_E_ft_s->norm();
      if (n == 0.0) throw InputError(where, name, "the scenario's DPA is zero, so it has no direction to keep");
      *a.DPA_E_ft_s *= V / n;
    } else {
      a.airspeed_ft_s = V;
    }
  } else if (name == "flight_path_angle")
    a.flight_path_angle_rad = read_checked(name);
  else if (name == "THAV")
    a.THAV_rad = read_checked(name);
  else if (name == "THAB")
    a.THAB_rad = read_checked(name);
  else if (name == "THAR")
    a.THAR_rad = read_checked(name);
  else if (name == "interpolation") {
    if (value == "hold")
      a.interpolation = Interpolation::hold;
    else if (value == "linear")
      a.interpolation = Interpolation::linear;
    else
      throw InputError(where, name, fmt::format("'{}' is not an interpolation; expected hold or linear", value));
  } else if (name == "start") {
    const auto v = parse_quantity(value, kTime, err);
    if (!v) throw InputError(where, "aircraft.start", err);
    a.start_s = *v;
    a.start_where = where;
  } else if (name == "dt") {
    s.output_dt_s = read_checked(name);
  } else if (std::find(std::begin(kTableColumns) + 1, std::end(kTableColumns), name) != std::end(kTableColumns)) {
    // A table column given as a constant replaces that column for the whole run.
    const double v = read(column_unit(name));
    try {
      set_table_column(s, name, v);
    } catch (const InputError& e) {
      throw InputError(where, e.field(), e.message());
    }
  } else {
    parse_parameter(s.params, name, value, where, name);
  }
  check_scenario(s, where);
  check_start(s, where);
  check_history_rows(s, where, name);
}

std::span<const AircraftField> aircraft_fields() { return kAircraftFields; }

std::span<const SettableField> settable_fields() {
  static const std::vector<SettableField> fields = [] {
    std::vector<SettableField> f;
    for (const AircraftField& a : kAircraftFields)
      if (a.name != "dt") f.push_back({a.name, a.unit});  // dt is the output's interval, not the aircraft's
    for (const std::string_view prefix : {"WA", "DVA"})   // rates first, as `tres sweep` has always listed them
      for (const std::string_view c : kTableColumns)
        if (c.starts_with(prefix)) f.push_back({c, column_unit(c)});
    f.push_back({"TRF", kTime});
    f.push_back({"start", kTime});
    return f;
  }();
  return fields;
}

void set_table_column(Scenario& s, const std::string& column, double value) {
  if ((column != "WA1" && column != "WA2" && column != "WA3" && column != "DVA1" && column != "DVA2" &&
       column != "DVA3"))
    throw InputError("", column, "not a table column; expected WA1..WA3 or DVA1..DVA3");
  // The limits of a table cell (a constant column is a table column).
  if (const std::string problem = table_value_problem(column, value); !problem.empty())
    throw InputError("", column, problem);
  const bool rate = column.starts_with("WA");
  const int i = column.back() - '1';
  for (auto& row : s.aircraft.table) (rate ? row.w_EA_A : row.DVA_A)(i) = value;
  if (std::find(s.aircraft.columns.begin(), s.aircraft.columns.end(), column) == s.aircraft.columns.end())
    s.aircraft.columns.push_back(column);
}

void apply_set_option(Scenario& s, const std::string& text, const std::string& where) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(where, text, "expected NAME=VALUE, e.g. THARV=63deg or \"airspeed=250 kt\"");
  apply_setting(s, text.substr(0, eq), text.substr(eq + 1), where);
}

}  // namespace tres::sim
