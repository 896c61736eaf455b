// scenario.resolved.yaml (docs/file-format.md) and the scenario hash over it.
//
// The text is the one yaml-cpp's YAML::Emitter gave (indent 2, the layout below), written
// directly: the emitter spent about 12 M instructions on each of the two copies a run made
// (the file and the hash), a third of `tres run`'s work. Every scalar is written here only when
// its form is certain (the fixed keys and units, numbers, plain words, double-quoted printable
// ASCII); anything else (a title or meta string with quotes, backslashes, control characters,
// non-ASCII text, YAML's special words, leading or trailing spaces) is handed to YAML::Emitter
// in the same context, so the bytes stay the emitter's. tests/sim/test_scenario_writer.cpp
// compares the text with the emitter's on every condition and example and on odd strings.
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "tres/common/hash.hpp"
#include "tres/common/numfmt.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/units.hpp"

namespace tres::sim {
namespace {

// Longest string written without the emitter (the emitter never folds or wraps a line; the
// bound only keeps the certain cases small and ordinary).
constexpr std::size_t kMaxDirectString = 4096;

bool is_alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

/// Characters that never make a plain scalar ambiguous, in block or flow context, after its
/// first character (an apostrophe inside a word, as in "aircraft's", stays plain).
bool is_plain_char(char c) {
  return is_alnum(c) || c == ' ' || c == '_' || c == '.' || c == '/' || c == '(' || c == ')' || c == '^' || c == '+' ||
         c == '-' || c == '\'';
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

/// True when the emitter surely writes `s` plain (without quotes), in block or flow context:
/// ordinary characters, starting with a letter, digit, '_' or '(' (or '-' before one of
/// those), not ending with a space, and not one of YAML's null or boolean words (true and
/// false, which it writes plain, excepted).
bool surely_plain(std::string_view s) {
  if (s.empty() || s.size() > kMaxDirectString || s.back() == ' ') return false;
  const char c0 = s.front();
  if (!(is_alnum(c0) || c0 == '_' || c0 == '(' || (c0 == '-' && s.size() > 1 && is_alnum(s[1])))) return false;
  for (const char c : s)
    if (!is_plain_char(c)) return false;
  if (s == "true" || s == "false") return true;
  for (const std::string_view word : {"null", "true", "false", "yes", "no", "on", "off", "y", "n"})
    if (equals_ignoring_case(s, word)) return false;
  return true;
}

/// True when the emitter surely writes `s` double-quoted as `"s"`: printable ASCII with no
/// quote or backslash to escape, and holding what a plain scalar cannot: ": " or " #"
/// anywhere, or (in a flow collection, `flow`) a comma.
bool surely_quoted(std::string_view s, bool flow) {
  if (s.size() > kMaxDirectString) return false;
  for (const char c : s)
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\') return false;
  return s.find(": ") != std::string_view::npos || s.find(" #") != std::string_view::npos ||
         (flow && s.find(',') != std::string_view::npos);
}

/// True when the double-quoted form of `s` is surely `"s"` (printable ASCII, nothing to escape).
bool surely_quotable(std::string_view s) {
  if (s.empty() || s.size() > kMaxDirectString) return false;
  for (const char c : s)
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\') return false;
  return true;
}

/// What the emitter writes for `value` under `key` in a block map: "key: value".
std::string emitter_block_entry(std::string_view key, const std::string& value, bool double_quoted) {
  YAML::Emitter e;
  e.SetIndent(2);
  e << YAML::BeginMap << YAML::Key << std::string(key) << YAML::Value;
  if (double_quoted) e << YAML::DoubleQuoted;
  e << value << YAML::EndMap;
  return e.c_str();
}

/// What the emitter writes for `value` inside a flow collection.
std::string emitter_flow_scalar(const std::string& value) {
  YAML::Emitter e;
  e << YAML::Flow << YAML::BeginSeq << value << YAML::EndSeq;
  const std::string_view seq = e.c_str();  // "[value]"
  return std::string(seq.substr(1, seq.size() - 2));
}

class Writer {
 public:
  std::string out;

  /// `indent` spaces, "key: " and a scalar of a block map, as the emitter would.
  void block_string(int indent, std::string_view key, const std::string& value, bool double_quoted) {
    out.append(static_cast<std::size_t>(indent), ' ');
    const bool plain = !double_quoted && surely_plain(value);
    // The empty string (the source in the hash) is "" in either style.
    const bool quoted =
        double_quoted || value.empty() ? value.empty() || surely_quotable(value) : surely_quoted(value, false);
    if (plain || quoted) {
      out.append(key).append(": ");
      if (quoted) {
        out.append(1, '"').append(value).append(1, '"');
      } else {
        out.append(value);
      }
    } else {
      out.append(emitter_block_entry(key, value, double_quoted));
    }
    out += '\n';
  }

  /// A string inside a flow collection.
  void flow_string(const std::string& value) {
    if (surely_plain(value)) {
      out.append(value);
    } else if (surely_quoted(value, true)) {
      out.append(1, '"').append(value).append(1, '"');
    } else {
      out.append(emitter_flow_scalar(value));
    }
  }

  void num(double v) { append_shortest(out, v); }
  void boolean(bool b) { out.append(b ? "true" : "false"); }

  /// "  key: {value: V, unit: U}"
  void quantity(std::string_view key, double v, std::string_view unit) {
    out.append("  ").append(key).append(": {value: ");
    num(v);
    out.append(", unit: ").append(unit).append("}\n");
  }
  /// "  key: {value: [x, y, z], unit: U}"
  void vector(std::string_view key, const Vec3& v, std::string_view unit) {
    out.append("  ").append(key).append(": {value: [");
    num(v.x());
    out.append(", ");
    num(v.y());
    out.append(", ");
    num(v.z());
    out.append("], unit: ").append(unit).append("}\n");
  }
};

/// True when `j` (meta, as JSON) is written here exactly as the emitter writes YAML::Load of
/// its JSON text: flow collections, JSON null as ~, numbers and booleans as their JSON text,
/// strings as flow_string, keys only when plain.
bool meta_is_direct(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object:
      for (const auto& [k, v] : j.items())
        if (!surely_plain(k) || k.size() > 256 || !meta_is_direct(v)) return false;
      return true;
    case nlohmann::json::value_t::array:
      for (const auto& v : j)
        if (!meta_is_direct(v)) return false;
      return true;
    case nlohmann::json::value_t::string: {
      const auto& s = j.get_ref<const std::string&>();
      return surely_plain(s) || surely_quoted(s, true);
    }
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::boolean:
      return true;
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return surely_plain(j.dump());
    default:
      return false;
  }
}

void write_meta_value(Writer& w, const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      w.out += '{';
      bool first = true;
      for (const auto& [k, v] : j.items()) {
        if (!first) w.out.append(", ");
        first = false;
        w.out.append(k).append(": ");
        write_meta_value(w, v);
      }
      w.out += '}';
      break;
    }
    case nlohmann::json::value_t::array: {
      w.out += '[';
      bool first = true;
      for (const auto& v : j) {
        if (!first) w.out.append(", ");
        first = false;
        write_meta_value(w, v);
      }
      w.out += ']';
      break;
    }
    case nlohmann::json::value_t::string:
      w.flow_string(j.get_ref<const std::string&>());
      break;
    case nlohmann::json::value_t::null:
      w.out += '~';
      break;
    default:  // booleans and numbers: their JSON text, which the emitter writes plain
      w.out.append(j.dump());
      break;
  }
}

void write_meta(Writer& w, const nlohmann::json& meta) {
  if (meta.is_object() && meta_is_direct(meta)) {
    w.out.append("meta: ");
    write_meta_value(w, meta);
    w.out += '\n';
    return;
  }
  // meta, as JSON text turned back into YAML flow: keep it simple and lossless.
  YAML::Emitter e;
  e.SetIndent(2);
  e << YAML::BeginMap << YAML::Key << "meta" << YAML::Value << YAML::Load(meta.dump()) << YAML::EndMap;
  w.out.append(e.c_str()).append(1, '\n');
}

/// The resolved text of `s` with `source` in place of s.source.
std::string resolved_text(const Scenario& s, const std::string& source) {
  Writer w;
  w.out.reserve(8192 + s.aircraft.table.size() * 32);
  w.block_string(0, "title", s.title, true);
  w.block_string(0, "source", source, false);
  write_meta(w, s.meta);

  const AircraftInput& a = s.aircraft;
  const AircraftMotion m = s.motion_at_table_zero();  // the file's aircraft, before any carry to start
  w.out.append("aircraft:\n");
  w.quantity("PA2", a.PA2_ft, "ft");
  if (a.airspeed_ft_s) w.quantity("airspeed", *a.airspeed_ft_s, "ft/s");
  if (a.flight_path_angle_rad) w.quantity("flight_path_angle", *a.flight_path_angle_rad * kRadToDeg, "deg");
  w.vector("DPA", m.v_EA_E, "ft/s");
  w.quantity("THAV", a.THAV_rad * kRadToDeg, "deg");
  w.quantity("THAB", a.THAB_rad * kRadToDeg, "deg");
  w.quantity("THAR", a.THAR_rad * kRadToDeg, "deg");
  w.vector("wind", a.wind_E_ft_s, "ft/s");
  w.out.append("  interpolation: ").append(a.interpolation == Interpolation::hold ? "hold" : "linear").append(1, '\n');
  w.quantity("start", a.start_s, "s");
  if (!a.table_csv.empty()) w.block_string(2, "table_csv", a.table_csv, false);
  w.out.append("  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n");
  w.out.append("  units: [s, ft/s^2, ft/s^2, ft/s^2, deg/s, deg/s, deg/s]\n");
  if (a.table.empty()) {
    w.out.append("  table: []\n");
  } else {
    w.out.append("  table:\n");
    for (const auto& r : a.table) {
      w.out.append("    - [");
      w.num(r.t_s);
      for (int i = 0; i < 3; ++i) {
        w.out.append(", ");
        w.num(r.DVA_A(i));
      }
      for (int i = 0; i < 3; ++i) {
        w.out.append(", ");
        w.num(r.w_EA_A(i) * kRadToDeg);
      }
      w.out.append("]\n");
    }
  }

  const Parameters defaults;
  w.out.append("parameters:\n");
  for (const auto& info : parameter_table()) {
    const double scale = bare_scale(info.unit);
    const double v = s.params.*(info.field) / scale;
    const double d = defaults.*(info.field) / scale;
    w.out.append("  ").append(info.name).append(": {value: ");
    w.num(v);
    w.out.append(", unit: ").append(info.unit.bare_unit.empty() ? "1" : info.unit.bare_unit).append(", default: ");
    w.num(d);
    w.out.append(", changed: ");
    w.boolean(s.params.*(info.field) != defaults.*(info.field));
    w.out.append(", meaning: ");
    w.flow_string(std::string(info.meaning));
    w.out.append(", choice: ");
    w.boolean(info.choice);
    w.out.append("}\n");
  }
  w.out.append("  ignition: {value: ").append(s.params.ignition == Ignition::deploy ? "deploy" : "timer");
  w.out.append(", default: deploy, changed: ");
  w.boolean(s.params.ignition != Ignition::deploy);
  w.out.append("}\n");
  w.out.append("  JUDGE_HORIZON: {value: ").append(s.params.JUDGE_HORIZON == JudgeHorizon::exit ? "exit" : "end");
  w.out.append(", default: exit, changed: ");
  w.boolean(s.params.JUDGE_HORIZON != JudgeHorizon::exit);
  w.out.append("}\n");
  for (const auto& [key, law] :
       {std::pair{"ROCKET_AERO", s.params.ROCKET_AERO}, std::pair{"CREW_AERO", s.params.CREW_AERO}}) {
    w.out.append("  ").append(key).append(": {value: ").append(to_string(law)).append(", default: cg, changed: ");
    w.boolean(law != AeroLaw::cg);
    w.out.append(", choice: true}\n");
  }
  if (s.params.TRF) {
    w.out.append("  TRF: {value: ");
    w.num(*s.params.TRF);
    w.out.append(", unit: s, changed: true}\n");
  }
  w.out.append("output:\n");
  w.quantity("dt", s.output_dt_s, "s");
  return std::move(w.out);
}

}  // namespace

std::string resolved_yaml(const Scenario& s) { return resolved_text(s, s.source); }

std::string scenario_hash(const Scenario& s) {
  // The source path is left out: the same scenario from another folder is the same run.
  return hash_hex(resolved_text(s, std::string()));
}

}  // namespace tres::sim
