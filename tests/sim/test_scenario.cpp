// Scenario files: what is read, and every mistake named with FILE:LINE: FIELD.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tres/common/error.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/scenario.hpp"

using namespace tres::sim;

namespace {
const char* kGood = R"(title: "Condition 1b: level"
meta:
  condition: 1b
aircraft:
  PA2: 10000 ft
  airspeed: 110 kt
  flight_path_angle: 0 deg
  THAV: 4 deg
  THAB: 0 deg
  THAR: 0 deg
  interpolation: hold
  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]
  table:
    - [0.0, 0, 0, 0, 0, 0, 0]
    - [0.1, 0, 0, 0, 10, 0, 0]
parameters:
  THARV: 63 deg
  WTM: "90 kg"
output:
  dt: 0.005 s
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return s.replace(i, from.size(), to);
}

// Parses and returns the InputError's text ("" when it parsed).
std::string error_of(const std::string& text) {
  try {
    (void)parse_scenario(text, "s.yaml", ".");
  } catch (const tres::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Scenario, ReadsEveryField) {
  const Scenario s = parse_scenario(kGood, "s.yaml", ".");
  EXPECT_EQ(s.title, "Condition 1b: level");
  EXPECT_EQ(s.meta["condition"], "1b");
  EXPECT_DOUBLE_EQ(s.aircraft.PA2_ft, 10000.0);
  EXPECT_NEAR(*s.aircraft.airspeed_ft_s, 110 * kFtPerS_per_kt, 1e-12);
  EXPECT_DOUBLE_EQ(s.params.THARV, 63 * kDegToRad);
  EXPECT_NEAR(s.params.WTM, 90 / kKg_per_slug * kG0_ft_s2, 1e-12);
  ASSERT_EQ(s.aircraft.table.size(), 2u);
  EXPECT_DOUBLE_EQ(s.aircraft.table[1].w_EA_A.x(), 10 * kDegToRad);
  // Airspeed along the level flight path, not the 4 deg pitched nose.
  const AircraftMotion m = s.motion();
  EXPECT_NEAR(m.v_EA_E.x(), 110 * kFtPerS_per_kt, 1e-12);
  EXPECT_DOUBLE_EQ(m.v_EA_E.y(), 0.0);
}

TEST(Scenario, ResolvedFileMarksChangedParameters) {
  const std::string y = resolved_yaml(parse_scenario(kGood, "s.yaml", "."));
  EXPECT_NE(y.find("THARV: {value: 63, unit: deg, default: 77, changed: true"), std::string::npos) << y;
  EXPECT_NE(y.find("TL: {value: 10, unit: ft, default: 10, changed: false"), std::string::npos);
}

TEST(Scenario, HashIgnoresSpellingButNotValues) {
  const Scenario a = parse_scenario(kGood, "a.yaml", ".");
  const Scenario b = parse_scenario(replace(kGood, "63 deg", "63"), "b.yaml", ".");
  const Scenario c = parse_scenario(replace(kGood, "63 deg", "64 deg"), "a.yaml", ".");
  EXPECT_EQ(scenario_hash(a), scenario_hash(b));
  EXPECT_NE(scenario_hash(a), scenario_hash(c));
}

struct BadCase {
  const char* name;
  std::string text;
  std::string expected;  // a part of the message, with its FILE:LINE: FIELD prefix
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, NamesFileLineAndField) {
  const std::string msg = error_of(GetParam().text);
  EXPECT_NE(msg.find(GetParam().expected), std::string::npos) << "got: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Errors, BadScenario,
    ::testing::Values(
        BadCase{"syntax", replace(kGood, "  PA2: 10000 ft", "  PA2: [10000 ft"), "s.yaml:"},
        BadCase{"empty", "", "s.yaml:1: the file is empty"},
        BadCase{"unknown_key", replace(kGood, "  THAB: 0 deg", "  thab: 0 deg"),
                "s.yaml:9: aircraft.thab: unknown key; did you mean 'THAB'?"},
        BadCase{"unknown_param", replace(kGood, "  THARV: 63 deg", "  THARW: 63 deg"),
                "s.yaml:17: parameters.THARW: unknown parameter; did you mean 'THARV'?"},
        BadCase{"unknown_unit", replace(kGood, "110 kt", "110 knots"),
                "s.yaml:6: aircraft.airspeed: unknown unit 'knots'"},
        BadCase{"wrong_dimension", replace(kGood, "63 deg", "63 ft"),
                "s.yaml:17: parameters.THARV: unit 'ft' is a length, expected a angle"},
        BadCase{"wrong_type", replace(kGood, "PA2: 10000 ft", "PA2: [1, 2]"),
                "s.yaml:5: aircraft.PA2: expected a number"},
        BadCase{"nan", replace(kGood, "63 deg", ".nan"), "parameters.THARV: '.nan' is not a number"},
        BadCase{"inf", replace(kGood, "63 deg", "inf deg"), "parameters.THARV: 'inf deg' is not a finite number"},
        BadCase{"negative_mass", replace(kGood, "WTM: \"90 kg\"", "WTM: -200 lb"),
                "s.yaml:18: parameters.WTM: -200 lb is out of range; expected above 0"},
        BadCase{"short_line", replace(kGood, "THARV: 63 deg", "TL: 1.5 ft"),
                "parameters.TL: 1.5 ft is not greater than the initial distance between the tie points"},
        BadCase{"rate_too_high", replace(kGood, "[0.1, 0, 0, 0, 10, 0, 0]", "[0.1, 0, 0, 0, 20000, 0, 0]"),
                "s.yaml:15: table row 2 WA1: 20000 deg/s is out of range"},
        BadCase{"altitude_range", replace(kGood, "10000 ft", "70000 ft"),
                "s.yaml:5: aircraft.PA2: 70000 ft is out of range"},
        BadCase{"altitude_zero", replace(kGood, "10000 ft", "0"),
                "aircraft.PA2: 0 ft is out of range; expected above 0"},
        BadCase{"times_not_increasing", replace(kGood, "[0.1, 0, 0, 0, 10, 0, 0]", "[0.0, 0, 0, 0, 10, 0, 0]"),
                "s.yaml:15: table row 2 T: T = 0 s does not increase"},
        BadCase{"first_time", replace(kGood, "[0.0, 0, 0, 0, 0, 0, 0]", "[0.2, 0, 0, 0, 0, 0, 0]"),
                "s.yaml:14: table row 1 T: the first row is at T = 0.2 s; expected T = 0"},
        BadCase{"row_length", replace(kGood, "[0.1, 0, 0, 0, 10, 0, 0]", "[0.1, 0, 0, 10, 0, 0]"),
                "s.yaml:15: table row 2: has 6 values; expected 7"},
        BadCase{"missing_aircraft", "title: x\n", "s.yaml:1: aircraft: missing required field"},
        BadCase{"missing_altitude", replace(kGood, "  PA2: 10000 ft\n", ""), "aircraft.PA2: missing required field"},
        BadCase{"missing_speed", replace(kGood, "  airspeed: 110 kt\n  flight_path_angle: 0 deg\n", ""),
                "aircraft.airspeed: missing required field"},
        BadCase{
            "missing_csv",
            replace(replace(kGood, "  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n", "  table_csv: nowhere.csv\n"),
                    "  table:\n    - [0.0, 0, 0, 0, 0, 0, 0]\n    - [0.1, 0, 0, 0, 10, 0, 0]\n", ""),
            "s.yaml:12: aircraft.table_csv: file './nowhere.csv' not found"},
        BadCase{"tiny_dt", replace(kGood, "dt: 0.005 s", "dt: 1e-9 s"),
                "s.yaml:20: output.dt: 1e-09 s is out of range; expected at least 0.0001 s and at most 1 s"},
        BadCase{"huge_tmax", replace(kGood, "THARV: 63 deg", "TMAX: 86400 s"),
                "parameters.TMAX: 86400 s is out of range"},
        BadCase{"bad_ignition", replace(kGood, "THARV: 63 deg", "ignition: fuse"),
                "parameters.ignition: 'fuse' is not an ignition mode; expected deploy or timer"},
        BadCase{"timer_without_time", replace(kGood, "THARV: 63 deg", "ignition: timer"),
                "TRF: ignition is 'timer' but no TRF"},
        BadCase{"chimney_zero", replace(kGood, "THARV: 63 deg", "CHIMNEY_HEIGHT: 0 ft"),
                "s.yaml:17: parameters.CHIMNEY_HEIGHT: 0 ft is out of range; expected above 0 ft and at most 20 ft"},
        BadCase{"chimney_tall", replace(kGood, "THARV: 63 deg", "CHIMNEY_HEIGHT: 25 ft"),
                "s.yaml:17: parameters.CHIMNEY_HEIGHT: 25 ft is out of range"},
        BadCase{"snatch_window_long", replace(kGood, "THARV: 63 deg", "SNATCH_WINDOW: 0.6 s"),
                "s.yaml:17: parameters.SNATCH_WINDOW: 0.6 s is out of range; expected above 0 s and at most 0.5 s"},
        BadCase{"snatch_window_zero", replace(kGood, "THARV: 63 deg", "SNATCH_WINDOW: 0"),
                "s.yaml:17: parameters.SNATCH_WINDOW: 0 s is out of range"},
        BadCase{"bad_horizon", replace(kGood, "THARV: 63 deg", "JUDGE_HORIZON: later"),
                "s.yaml:17: parameters.JUDGE_HORIZON: 'later' is not a judging horizon; expected exit or end"},
        BadCase{"bad_rocket_aero", replace(kGood, "THARV: 63 deg", "ROCKET_AERO: strips"),
                "s.yaml:17: parameters.ROCKET_AERO: 'strips' is not a drag law; expected cg or distributed"},
        BadCase{"bad_crew_aero", replace(kGood, "THARV: 63 deg", "CREW_AERO: Distributed"),
                "s.yaml:17: parameters.CREW_AERO: 'Distributed' is not a drag law; expected cg or distributed"},
        // aircraft.start (docs/model.md §3): the line of `start:` and the field, whatever is wrong.
        BadCase{"start_negative",
                replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: -0.05 s\n"),
                "s.yaml:12: aircraft.start: -0.05 s is negative; expected a start at or after table time 0"},
        BadCase{"start_at_last_row",
                replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: 0.1 s\n"),
                "s.yaml:12: aircraft.start: 0.1 s is at or beyond the table's last row (0.1 s); expected a start "
                "before it"},
        BadCase{"start_within_1ns_of_last_row",
                replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: 0.0999999999995\n"),
                "s.yaml:12: aircraft.start: 0.0999999999995 s is at or beyond the table's last row (0.1 s)"},
        BadCase{"start_beyond", replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: 2 min\n"),
                "s.yaml:12: aircraft.start: 120 s is at or beyond the table's last row (0.1 s)"},
        BadCase{"start_not_a_time",
                replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: 1.3 ft\n"),
                "s.yaml:12: aircraft.start: unit 'ft' is a length, expected a time"},
        BadCase{"start_not_a_number",
                replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: soon\n"),
                "s.yaml:12: aircraft.start: 'soon' is not a number"},
        BadCase{
            "start_one_row",
            replace(replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: 0.05 s\n"),
                    "    - [0.1, 0, 0, 0, 10, 0, 0]\n", ""),
            "s.yaml:12: aircraft.start: a start of 0.05 s on a one-row table; a one-row table admits only start 0 s"},
        BadCase{"start_carry_too_long",
                replace(replace(kGood, "  interpolation: hold\n", "  interpolation: linear\n  start: 15000 s\n"),
                        "[0.1, 0, 0, 0, 10, 0, 0]", "[20000, 0, 0, 0, 10, 0, 0]"),
                "s.yaml:12: aircraft.start: carrying the aircraft to 15000 s takes 1.5e+07 steps"},
        BadCase{"start_after_ground",
                replace(replace(replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: 0.09 s\n"),
                                "PA2: 10000 ft", "PA2: 10 ft"),
                        "flight_path_angle: 0 deg", "flight_path_angle: -60 deg"),
                "s.yaml:12: aircraft.start: the aircraft reaches the ground (altitude 0) at table time 0.06219 s, "
                "before the start 0.09 s"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Scenario, StartAndDragLawsAreReadAndResolved) {
  Scenario s =
      parse_scenario(replace(replace(kGood, "  interpolation: hold\n", "  interpolation: hold\n  start: 50 ms\n"),
                             "THARV: 63 deg", "ROCKET_AERO: distributed"),
                     "s.yaml", ".");
  EXPECT_DOUBLE_EQ(s.aircraft.start_s, 0.05);
  EXPECT_EQ(s.params.ROCKET_AERO, AeroLaw::distributed);
  EXPECT_EQ(s.params.CREW_AERO, AeroLaw::cg);
  const std::string yaml = resolved_yaml(s);
  EXPECT_NE(yaml.find("start: {value: 0.05, unit: s}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("ROCKET_AERO: {value: distributed, default: cg, changed: true, choice: true}"), std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("CREW_AERO: {value: cg, default: cg, changed: false, choice: true}"), std::string::npos) << yaml;
  // The resolved file gives the aircraft as the file does, at table time 0 (the carry is the run's).
  EXPECT_NE(yaml.find("PA2: {value: 10000, unit: ft}"), std::string::npos) << yaml;
  const std::string before = scenario_hash(s);
  apply_set_option(s, "start=0", "--set");
  EXPECT_NE(scenario_hash(s), before);
  apply_set_option(s, "CREW_AERO=distributed", "--set");
  EXPECT_EQ(s.params.CREW_AERO, AeroLaw::distributed);
  auto msg = [&](const char* set) {
    try {
      apply_set_option(s, set, "--set");
    } catch (const tres::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(msg("start=0.2s"),
            "--set: aircraft.start: 0.2 s is at or beyond the table's last row (0.1 s); expected a start before it");
  EXPECT_EQ(msg("start=-1s"), "--set: aircraft.start: -1 s is negative; expected a start at or after table time 0");
  EXPECT_EQ(msg("start=3deg"), "--set: aircraft.start: unit 'deg' is a angle, expected a time such as s");
}

TEST(Scenario, TableFromCsvWithLineNumbers) {
  const auto dir = std::filesystem::temp_directory_path() / "tres_test_csv";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "t.csv") << "T,WA1\n0,0\n0.1,45\n0.2,abc\n"; }
  std::string text = replace(kGood, "  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n", "  table_csv: t.csv\n");
  text = replace(text, "  table:\n    - [0.0, 0, 0, 0, 0, 0, 0]\n    - [0.1, 0, 0, 0, 10, 0, 0]\n", "");
  try {
    (void)parse_scenario(text, "s.yaml", dir);
    FAIL() << "expected an error";
  } catch (const tres::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:4: table row 3 WA1: 'abc' is not a number"), std::string::npos)
        << e.what();
  }
  { std::ofstream(dir / "t.csv") << "T,WA1\n0,0\n0.1,45\n"; }
  const Scenario s = parse_scenario(text, "s.yaml", dir);
  ASSERT_EQ(s.aircraft.table.size(), 2u);
  EXPECT_DOUBLE_EQ(s.aircraft.table[1].w_EA_A.x(), 45 * kDegToRad);
  EXPECT_DOUBLE_EQ(s.aircraft.table[1].DVA_A.y(), 0.0);  // columns left out are zero
}

TEST(Scenario, SetOverridesAreCheckedLikeTheFile) {
  Scenario s = parse_scenario(kGood, "s.yaml", ".");
  apply_set_option(s, "THARV=70deg", "--set");
  EXPECT_DOUBLE_EQ(s.params.THARV, 70 * kDegToRad);
  apply_set_option(s, "airspeed=200 kt", "--set");
  EXPECT_NEAR(*s.aircraft.airspeed_ft_s, 200 * kFtPerS_per_kt, 1e-12);
  apply_set_option(s, "WA3=30", "--set");
  EXPECT_DOUBLE_EQ(s.aircraft.table[0].w_EA_A.z(), 30 * kDegToRad);
  EXPECT_DOUBLE_EQ(s.aircraft.table[1].w_EA_A.z(), 30 * kDegToRad);
  auto msg = [&](const char* set) {
    try {
      apply_set_option(s, set, "--set");
    } catch (const tres::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The source is the caller's to name (tres run passes "--set"); the library names no flag.
  EXPECT_EQ(msg("THARV"), "--set: THARV: expected NAME=VALUE, e.g. THARV=63deg or \"airspeed=250 kt\"");
  EXPECT_NE(msg("THARW=3").find("--set: THARW: unknown parameter; did you mean 'THARV'?"), std::string::npos);
  EXPECT_NE(msg("WTM=-3").find("--set: WTM: -3 lb is out of range"), std::string::npos);
}

TEST(Scenario, AirspeedOnADpaBaseScalesTheVector) {
  std::string text = replace(kGood, "  airspeed: 110 kt\n  flight_path_angle: 0 deg\n", "  DPA: [100, -100, 0]\n");
  Scenario s = parse_scenario(text, "s.yaml", ".");
  apply_setting(s, "airspeed", "200", "test");
  EXPECT_NEAR(s.aircraft.DPA_E_ft_s->norm(), 200.0, 1e-12);
  EXPECT_NEAR(s.aircraft.DPA_E_ft_s->x(), -s.aircraft.DPA_E_ft_s->y(), 1e-12);  // direction kept
}

TEST(Scenario, NearestName) {
  constexpr std::string_view names[] = {"THARV", "THARB", "TL"};
  EXPECT_EQ(nearest_name("THARW", names), "THARV");
  EXPECT_EQ(nearest_name("zzzzzzzz", names), "");
}
