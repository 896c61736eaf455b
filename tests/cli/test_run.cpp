// tres run / validate / params / --version as a user sees them: exit codes, messages, files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"
#include "tres/common/hash.hpp"

using namespace tres::test;
namespace fs = std::filesystem;

namespace {
const std::string kGood = R"(title: "Condition 1: level, non-maneuvering, slow"
meta:
  condition: "1"
aircraft:
  PA2: 10000 ft
  airspeed: 110 kt
  flight_path_angle: 0 deg
  THAV: 4 deg
  THAB: 0 deg
  THAR: 0 deg
  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]
  table:
    - [0.0, 0, 0, 0, 0, 0, 0]
output:
  dt: 0.005 s
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return s.replace(i, from.size(), to);
}
}  // namespace

TEST(CliRun, WritesTheFourFilesWithTheContract) {
  TempDir tmp("run");
  tmp.write("s.yaml", kGood);
  const auto r = run_tres("run " + (tmp / "s.yaml").string() + " -o " + (tmp / "out").string(), tmp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"history.csv", "history.units.json", "summary.json", "scenario.resolved.yaml"})
    EXPECT_TRUE(fs::exists(tmp / "out" / f)) << f;
  const std::string csv = slurp(tmp / "out" / "history.csv");
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "T,PA1,PA2,PA3,DPA1,DPA2,DPA3,THAV,THAB,THAR,WA1,WA2,WA3,TL,PR1,PR2,PR3,DPR1,DPR2,DPR3,THRV,THRB,WR1,WR2,WR3,"
      "PM1,PM2,PM3,DPM1,DPM2,DPM3,WM1,WM2,WM3,AMA1,AMA2,AMA3,GMM1,GMM2,GMM3,GEES,GMMV,GMMB,ARA1,ARA2,ARA3,TENSION,"
      "THRUST,S,LINE,CREW,QR0,QR1,QR2,QR3,QM0,QM1,QM2,QM3");
  const auto summary = nlohmann::json::parse(slurp(tmp / "out" / "summary.json"));
  for (const char* k : {"deploy", "ignition", "emergence", "burnout", "release", "apogee", "ground", "rail", "line"})
    EXPECT_TRUE(summary["events"].contains(k)) << k;
  EXPECT_TRUE(summary["events"]["ground"].is_null());
  EXPECT_EQ(summary["format_version"], 2);
  for (const char* k : {"egress_s", "miss_ft", "miss_part", "tail_clearance_ft", "parts", "envelope_ft", "recontact",
                        "snatch", "tow", "axes", "time_above", "onset", "dri_rail", "misalignment"})
    EXPECT_TRUE(summary["outcome"].contains(k)) << k;
  EXPECT_EQ(summary["meta"]["condition"], "1");
  EXPECT_TRUE(summary["extracted"].get<bool>());
  EXPECT_TRUE(summary["outcome"]["success"].get<bool>());
  const auto units = nlohmann::json::parse(slurp(tmp / "out" / "history.units.json"));
  EXPECT_EQ(units["units"]["GEES"], "g");
  EXPECT_EQ(units["units"].size(), 59u);
  // Staging leaves nothing else behind.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp.path)) ++entries;
  EXPECT_EQ(entries, 4) << "s.yaml, out, and the captured stdout/stderr only";
}

TEST(CliRun, TwoRunsAreByteIdentical) {
  TempDir tmp("determinism");
  tmp.write("s.yaml", kGood);
  for (const char* d : {"a", "b"})
    ASSERT_EQ(run_tres("run -q " + (tmp / "s.yaml").string() + " -o " + (tmp / d).string(), tmp).exit_code, 0);
  for (const char* f : {"history.csv", "summary.json", "scenario.resolved.yaml", "history.units.json"}) {
    std::string a = slurp(tmp / "a" / f), b = slurp(tmp / "b" / f);
    EXPECT_EQ(tres::hash_hex(a), tres::hash_hex(b)) << f;
  }
}

TEST(CliRun, SetOverridesAndMarksTheChange) {
  TempDir tmp("set");
  tmp.write("s.yaml", kGood);
  const auto r = run_tres(
      "run -q " + (tmp / "s.yaml").string() + " -o " + (tmp / "out").string() + " --set THARV=63deg --set 'WTM=90 kg'",
      tmp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string resolved = slurp(tmp / "out" / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("THARV: {value: 63, unit: deg, default: 77, changed: true"), std::string::npos);
  EXPECT_NE(resolved.find("WTM: {value: 198.4"), std::string::npos);
}

struct CliBad {
  const char* name;
  std::string file_text;   // written as bad.yaml
  std::string extra_args;  // after the file
  std::string expected;    // part of stderr
};
void PrintTo(const CliBad& c, std::ostream* os) { *os << c.name; }

class CliBadInput : public ::testing::TestWithParam<CliBad> {};

TEST_P(CliBadInput, ExitTwoWithTheMessageAndNoOutput) {
  TempDir tmp(GetParam().name);
  tmp.write("bad.yaml", GetParam().file_text);
  const auto r = run_tres(
      "run " + (tmp / "bad.yaml").string() + " -o " + (tmp / "out").string() + " " + GetParam().extra_args, tmp);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().expected), std::string::npos) << "stderr: " << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out")) << "no output directory on bad input";
}

INSTANTIATE_TEST_SUITE_P(
    Errors, CliBadInput,
    ::testing::Values(
        CliBad{"syntax", replace(kGood, "  PA2: 10000 ft", "  PA2: [10000"), "", "bad.yaml:6: YAML syntax error"},
        CliBad{"empty", "", "", "bad.yaml:1: the file is empty"},
        CliBad{"unknown_key", replace(kGood, "  THAR: 0 deg", "  Thar: 0 deg"), "",
               "bad.yaml:10: aircraft.Thar: unknown key; did you mean 'THAR'?"},
        CliBad{"unknown_unit", replace(kGood, "110 kt", "110 knots"), "",
               "bad.yaml:6: aircraft.airspeed: unknown unit 'knots'"},
        CliBad{"wrong_dimension", replace(kGood, "THAV: 4 deg", "THAV: 4 ft"), "",
               "bad.yaml:8: aircraft.THAV: unit 'ft' is a length"},
        CliBad{"wrong_type", replace(kGood, "THAV: 4 deg", "THAV: {a: 1}"), "",
               "bad.yaml:8: aircraft.THAV: expected a number"},
        CliBad{"nan", replace(kGood, "THAV: 4 deg", "THAV: nan"), "",
               "bad.yaml:8: aircraft.THAV: 'nan' is not a finite number"},
        CliBad{"inf", replace(kGood, "THAV: 4 deg", "THAV: inf deg"), "",
               "bad.yaml:8: aircraft.THAV: 'inf deg' is not a finite number"},
        CliBad{"out_of_range", replace(kGood, "10000 ft", "-5 ft"), "",
               "bad.yaml:5: aircraft.PA2: -5 ft is out of range"},
        CliBad{"negative_mass", replace(kGood, "output:", "parameters:\n  WTM: -200 lb\noutput:"), "",
               "bad.yaml:15: parameters.WTM: -200 lb is out of range; expected above 0 lb"},
        CliBad{"altitude_too_high", replace(kGood, "10000 ft", "70000 ft"), "",
               "bad.yaml:5: aircraft.PA2: 70000 ft is out of range; expected above 0 ft and at most 60000 ft"},
        CliBad{"rate", replace(kGood, "[0.0, 0, 0, 0, 0, 0, 0]", "[0.0, 0, 0, 0, 12000, 0, 0]"), "",
               "bad.yaml:13: table row 1 WA1: 12000 deg/s is out of range"},
        CliBad{"table_times",
               replace(kGood, "    - [0.0, 0, 0, 0, 0, 0, 0]",
                       "    - [0.0, 0, 0, 0, 0, 0, 0]\n    - [0.0, 0, 0, 0, 0, 0, 0]"),
               "", "bad.yaml:14: table row 2 T: T = 0 s does not increase"},
        CliBad{"row_length", replace(kGood, "[0.0, 0, 0, 0, 0, 0, 0]", "[0.0, 0, 0]"), "",
               "bad.yaml:13: table row 1: has 3 values; expected 7"},
        CliBad{"missing_field", replace(kGood, "  PA2: 10000 ft\n", ""), "", "aircraft.PA2: missing required field"},
        CliBad{"missing_csv",
               replace(replace(kGood, "  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n", "  table_csv: gone.csv\n"),
                       "  table:\n    - [0.0, 0, 0, 0, 0, 0, 0]\n", ""),
               "", "bad.yaml:11: aircraft.table_csv: file"},
        CliBad{"short_line", kGood, "--set TL=1ft",
               "--set: parameters.TL: 1 ft is not greater than the initial distance"},
        CliBad{"set_unknown", kGood, "--set THARW=3", "--set: THARW: unknown parameter; did you mean 'THARV'?"},
        CliBad{"set_form", kGood, "--set THARV", "--set: THARV: expected NAME=VALUE"},
        CliBad{"rtol", kGood, "--rtol 0.5", "--rtol: 0.5 is out of range"}));

TEST(CliRun, MissingScenarioFile) {
  TempDir tmp("missing");
  const auto r = run_tres("run " + (tmp / "nope.yaml").string() + " -o " + (tmp / "out").string(), tmp);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nope.yaml: file not found"), std::string::npos) << r.err;
}

TEST(CliValidate, ChecksWithoutRunning) {
  TempDir tmp("validate");
  tmp.write("good.yaml", kGood);
  tmp.write("bad.yaml", replace(kGood, "110 kt", "110 parsecs"));
  auto r = run_tres("validate " + (tmp / "good.yaml").string(), tmp);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("good.yaml: ok"), std::string::npos);
  r = run_tres("validate " + (tmp / "good.yaml").string() + " " + (tmp / "bad.yaml").string(), tmp);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:6: aircraft.airspeed: unknown unit 'parsecs'"), std::string::npos) << r.err;
}

TEST(CliParams, ListsEveryParameterWithChoiceMarks) {
  TempDir tmp("params");
  const auto r = run_tres("params", tmp);
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("TL"), std::string::npos);
  EXPECT_NE(r.out.find("THARV"), std::string::npos);
  EXPECT_NE(r.out.find("towline length"), std::string::npos);
  EXPECT_NE(r.out.find("[choice]"), std::string::npos);
  EXPECT_NE(r.out.find("CLEAR_MARGIN"), std::string::npos);
}

TEST(CliVersion, PrintsTheVersion) {
  TempDir tmp("version");
  const auto r = run_tres("--version", tmp);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("0.1.0"), std::string::npos) << r.out;
}

TEST(CliUsage, UnknownCommandIsBadInput) {
  TempDir tmp("usage");
  const auto r = run_tres("fly", tmp);
  EXPECT_EQ(r.exit_code, 2);
}
