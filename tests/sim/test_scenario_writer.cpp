// scenario.resolved.yaml is written by our own writer (sim/src/scenario_writer.cpp); its bytes
// must be the ones yaml-cpp's YAML::Emitter gave before. The emitter version is kept here as
// the reference and both are compared on every condition, example and fuzz seed, with the
// choices --set can make, and on titles, sources, table_csv names and meta values chosen to
// need quoting or escaping (where the writer hands the scalar to the emitter).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/common/numfmt.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/units.hpp"

namespace fs = std::filesystem;
using namespace tres::sim;

namespace {

// The emitter-based writer as it was (sim/src/scenario.cpp before the writer of our own).
std::string reference_resolved_yaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::BeginMap;
  out << YAML::Key << "title" << YAML::Value << YAML::DoubleQuoted << s.title;
  out << YAML::Key << "source" << YAML::Value << s.source;
  out << YAML::Key << "meta" << YAML::Value << YAML::Load(s.meta.dump());
  auto num = [](double v) { return tres::shortest_reference(v); };
  auto quantity = [&](const char* key, double v, const char* unit) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value" << YAML::Value
        << num(v) << YAML::Key << "unit" << YAML::Value << unit << YAML::EndMap;
  };
  auto vector = [&](const char* key, const Vec3& v, const char* unit) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value" << YAML::Value
        << YAML::Flow << YAML::BeginSeq << num(v.x()) << num(v.y()) << num(v.z()) << YAML::EndSeq << YAML::Key << "unit"
        << YAML::Value << unit << YAML::EndMap;
  };
  const AircraftInput& a = s.aircraft;
  const AircraftMotion m = s.motion_at_table_zero();
  out << YAML::Key << "aircraft" << YAML::Value << YAML::BeginMap;
  quantity("PA2", a.PA2_ft, "ft");
  if (a.airspeed_ft_s) quantity("airspeed", *a.airspeed_ft_s, "ft/s");
  if (a.flight_path_angle_rad) quantity("flight_path_angle", *a.flight_path_angle_rad * kRadToDeg, "deg");
  vector("DPA", m.v_EA_E, "ft/s");
  quantity("THAV", a.THAV_rad * kRadToDeg, "deg");
  quantity("THAB", a.THAB_rad * kRadToDeg, "deg");
  quantity("THAR", a.THAR_rad * kRadToDeg, "deg");
  vector("wind", a.wind_E_ft_s, "ft/s");
  out << YAML::Key << "interpolation" << YAML::Value << (a.interpolation == Interpolation::hold ? "hold" : "linear");
  quantity("start", a.start_s, "s");
  if (!a.table_csv.empty()) out << YAML::Key << "table_csv" << YAML::Value << a.table_csv;
  out << YAML::Key << "columns" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const char* col : {"T", "DVA1", "DVA2", "DVA3", "WA1", "WA2", "WA3"}) out << col;
  out << YAML::EndSeq;
  out << YAML::Key << "units" << YAML::Value << YAML::Flow << YAML::BeginSeq << "s"
      << "ft/s^2"
      << "ft/s^2"
      << "ft/s^2"
      << "deg/s"
      << "deg/s"
      << "deg/s" << YAML::EndSeq;
  out << YAML::Key << "table" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : a.table) {
    out << YAML::Flow << YAML::BeginSeq << num(r.t_s);
    for (int i = 0; i < 3; ++i) out << num(r.DVA_A(i));
    for (int i = 0; i < 3; ++i) out << num(r.w_EA_A(i) * kRadToDeg);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq << YAML::EndMap;

  const Parameters defaults;
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const auto& info : parameter_table()) {
    const double scale = bare_scale(info.unit);
    const double v = s.params.*(info.field) / scale;
    const double d = defaults.*(info.field) / scale;
    out << YAML::Key << std::string(info.name) << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value"
        << YAML::Value << num(v) << YAML::Key << "unit" << YAML::Value
        << std::string(info.unit.bare_unit.empty() ? "1" : info.unit.bare_unit) << YAML::Key << "default" << YAML::Value
        << num(d) << YAML::Key << "changed" << YAML::Value << (s.params.*(info.field) != defaults.*(info.field))
        << YAML::Key << "meaning" << YAML::Value << std::string(info.meaning) << YAML::Key << "choice" << YAML::Value
        << info.choice << YAML::EndMap;
  }
  out << YAML::Key << "ignition" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value" << YAML::Value
      << (s.params.ignition == Ignition::deploy ? "deploy" : "timer") << YAML::Key << "default" << YAML::Value
      << "deploy" << YAML::Key << "changed" << YAML::Value << (s.params.ignition != Ignition::deploy) << YAML::EndMap;
  out << YAML::Key << "JUDGE_HORIZON" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value"
      << YAML::Value << (s.params.JUDGE_HORIZON == JudgeHorizon::exit ? "exit" : "end") << YAML::Key << "default"
      << YAML::Value << "exit" << YAML::Key << "changed" << YAML::Value
      << (s.params.JUDGE_HORIZON != JudgeHorizon::exit) << YAML::EndMap;
  for (const auto& [key, law] :
       {std::pair{"ROCKET_AERO", s.params.ROCKET_AERO}, std::pair{"CREW_AERO", s.params.CREW_AERO}})
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value" << YAML::Value
        << to_string(law) << YAML::Key << "default" << YAML::Value << "cg" << YAML::Key << "changed" << YAML::Value
        << (law != AeroLaw::cg) << YAML::Key << "choice" << YAML::Value << true << YAML::EndMap;
  if (s.params.TRF)
    out << YAML::Key << "TRF" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value" << YAML::Value
        << num(*s.params.TRF) << YAML::Key << "unit" << YAML::Value << "s" << YAML::Key << "changed" << YAML::Value
        << true << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  quantity("dt", s.output_dt_s, "s");
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string reference_hash(Scenario s) {
  s.source.clear();
  return tres::hash_hex(reference_resolved_yaml(s));
}

void expect_same(const Scenario& s, const std::string& what) {
  std::string reference;
  try {
    reference = reference_resolved_yaml(s);
  } catch (const YAML::Exception&) {
    // yaml-cpp cannot read back its own JSON for a few meta keys: the writer fails alike.
    EXPECT_THROW((void)resolved_yaml(s), YAML::Exception) << what;
    return;
  }
  ASSERT_EQ(resolved_yaml(s), reference) << what;
  ASSERT_EQ(scenario_hash(s), reference_hash(s)) << what;
}

std::vector<fs::path> scenario_files() {
  std::vector<fs::path> files;
  for (const char* dir :
       {"/report/conditions", "/examples", "/fuzz/seeds/scenario", "/tests/fuzz_regressions/scenario"}) {
    const fs::path d = fs::path(TRES_SOURCE_DIR) / (std::string(dir).substr(1));
    if (!fs::is_directory(d)) continue;
    for (const auto& e : fs::directory_iterator(d))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

const Scenario& condition_1() {
  static const Scenario s = load_scenario(TRES_SOURCE_DIR "/report/conditions/condition-01.yaml");
  return s;
}

// Strings that need the emitter's judgement: quoting, escapes, YAML's special words and
// indicators, spaces at the ends, non-ASCII and control characters, the empty string.
const std::vector<std::string>& odd_strings() {
  static const std::vector<std::string> v = {"",
                                             " ",
                                             "a",
                                             " a",
                                             "a ",
                                             "a  b",
                                             "a: b",
                                             "a:b",
                                             "a:",
                                             ":a",
                                             "a #b",
                                             "a#b",
                                             "#a",
                                             "-",
                                             "--",
                                             "---",
                                             "- a",
                                             "-a",
                                             "-1",
                                             "-1.5",
                                             "?",
                                             "?a",
                                             "? a",
                                             "null",
                                             "Null",
                                             "NULL",
                                             "~",
                                             "true",
                                             "True",
                                             "TRUE",
                                             "false",
                                             "False",
                                             "yes",
                                             "Yes",
                                             "no",
                                             "No",
                                             "on",
                                             "off",
                                             "y",
                                             "n",
                                             "Y",
                                             "N",
                                             "1",
                                             "1.5",
                                             "1e5",
                                             "0x1f",
                                             ".5",
                                             "...",
                                             ".",
                                             "a,b",
                                             "a, b",
                                             "[a]",
                                             "{a}",
                                             "a]",
                                             "a}",
                                             "'a'",
                                             "a'b",
                                             "\"a\"",
                                             "a\"b",
                                             "back\\slash",
                                             "tab\there",
                                             "new\nline",
                                             "cr\rhere",
                                             "\x01",
                                             "\x7f",
                                             "caf\xc3\xa9",
                                             "\xe6\x97\xa5",
                                             "nb\xc2\xa0sp",
                                             "\xef\xbb\xbf"
                                             "bom",
                                             "&anchor",
                                             "*alias",
                                             "!tag",
                                             "|",
                                             ">",
                                             "%",
                                             "@",
                                             "`",
                                             "a=b",
                                             "(x)",
                                             "/abs/path",
                                             "C:\\dir\\f.yaml",
                                             "x/y z.csv",
                                             "Condition 1: level, non-maneuvering, slow",
                                             std::string(5000, 'x'),
                                             std::string(300, ' ') + "x",
                                             "<string>",
                                             "a\tb",
                                             "lbf/(ft/s)",
                                             "slug ft^2",
                                             "=",
                                             "a|b",
                                             "a>b",
                                             "a%b",
                                             "a@b",
                                             "a`b",
                                             "a!b",
                                             "a&b",
                                             "a*b"};
  return v;
}

TEST(ScenarioWriter, EveryConditionExampleAndSeedAsTheEmitterWroteIt) {
  int compared = 0;
  for (const auto& f : scenario_files()) {
    Scenario s;
    try {
      s = load_scenario(f);
    } catch (const tres::InputError&) {
      continue;  // the seeds and regressions that are meant to be refused
    } catch (const tres::EnvironmentError&) {
      continue;
    }
    expect_same(s, f.string());
    ++compared;
  }
  EXPECT_GE(compared, 32);
}

TEST(ScenarioWriter, TheChoicesSetCanMake) {
  const fs::path c1 = TRES_SOURCE_DIR "/report/conditions/condition-01.yaml";
  for (const std::vector<std::string>& sets : std::vector<std::vector<std::string>>{
           {"TRF=0.25 s", "ignition=timer"},
           {"JUDGE_HORIZON=end"},
           {"ROCKET_AERO=distributed", "CREW_AERO=distributed"},
           {"THARV=63deg", "WTM=90 kg", "airspeed=250 kt", "flight_path_angle=-3 deg"},
           {"interpolation=linear", "start=0.35 s", "dt=0.001 s"},
           {"PA2=1e-3 ft", "THAV=1e-7 deg", "TL=987.654321 ft"},
       }) {
    expect_same(load_scenario(c1, sets), sets.front());
  }
}

TEST(ScenarioWriter, OddTitlesSourcesAndTableFiles) {
  for (const auto& text : odd_strings()) {
    Scenario s = condition_1();
    s.title = text;
    s.source = text;
    s.aircraft.table_csv = text;
    expect_same(s, text);
  }
}

TEST(ScenarioWriter, OddMeta) {
  Scenario s = condition_1();
  for (const auto& text : odd_strings()) {
    s.meta = nlohmann::json::object({{"note", text}, {"list", {text, 1, text}}});
    expect_same(s, "meta value " + text);
    if (text.empty()) continue;  // JSON allows an empty key, YAML's flow map does not read it back alike
    s.meta = nlohmann::json::object({{text, 1}});
    expect_same(s, "meta key " + text);
  }
  for (
      const auto& meta : std::vector<nlohmann::json>{
          nlohmann::json::object(), nlohmann::json(nullptr), nlohmann::json::array(),
          nlohmann::json::parse(R"({"a": {}, "b": []})"),
          nlohmann::json::parse(R"({"a": {"b": {"c": [1, [2, [3, {"d": null}]]]}}})"),
          nlohmann::json::parse(
              R"({"f": 0.1, "g": 1e20, "h": -0.0, "i": -5, "j": 1.5e-300, "k": 18446744073709551615, "t": true, "u": false})"),
          nlohmann::json::parse(R"({"s": "1", "n": "null", "e": "", "q": "a \"q\""})")}) {
    s.meta = meta;
    expect_same(s, meta.dump());
  }
}

TEST(ScenarioWriter, RandomStringsOfYamlIndicators) {
  // Short strings of YAML's indicators and a few ordinary characters.
  const std::string alphabet = " a-:#,[]{}?'\"\\!&*|>%@`~.1eE+\t\n/()^_=";
  std::mt19937 rng(20);
  std::uniform_int_distribution<std::size_t> len(0, 6), pick(0, alphabet.size() - 1);
  Scenario s = condition_1();
  for (int i = 0; i < 1500; ++i) {
    std::string text;
    for (std::size_t n = len(rng); n > 0; --n) text += alphabet[pick(rng)];
    s.title = text;
    s.source = text;
    s.meta = nlohmann::json::object({{"v", text}});
    expect_same(s, text);
  }
}

TEST(ScenarioWriter, LongTable) {
  Scenario s = condition_1();
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  s.aircraft.table.resize(2000, s.aircraft.table.front());
  for (std::size_t i = 0; i < s.aircraft.table.size(); ++i) {
    auto& r = s.aircraft.table[i];
    r.t_s = 0.01 * static_cast<double>(i);
    for (int k = 0; k < 3; ++k) {
      r.DVA_A(k) = u(rng);
      r.w_EA_A(k) = u(rng) * kDegToRad;
    }
  }
  expect_same(s, "2000 rows");
}

}  // namespace
