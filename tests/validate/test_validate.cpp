// validate() and simulate()'s refusal (sim/include/tres/sim/validate.hpp): a library caller's
// mistake is an InputError naming the field, by the same rules and texts as a scenario file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "tres/common/error.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"
#include "tres/sim/validate.hpp"

namespace {

namespace fs = std::filesystem;
using tres::InputError;
using tres::sim::AircraftMotion;
using tres::sim::AircraftRow;
using tres::sim::Parameters;
using tres::sim::Problem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A level aircraft with a two-row table: what a caller might build in code.
AircraftMotion level_motion() {
  AircraftMotion m;
  m.altitude_ft = 10000.0;
  m.v_EA_E = {185.0, 0.0, 0.0};
  m.table = {AircraftRow{}, AircraftRow{}};
  m.table[1].t_s = 1.0;
  return m;
}

std::vector<std::string> fields(const std::vector<Problem>& problems) {
  std::vector<std::string> out;
  for (const Problem& p : problems) out.push_back(p.field);
  return out;
}

const Problem* find(const std::vector<Problem>& problems, const std::string& field) {
  const auto it = std::find_if(problems.begin(), problems.end(), [&](const Problem& p) { return p.field == field; });
  return it == problems.end() ? nullptr : &*it;
}

TEST(Validate, DefaultsAndALevelMotionHaveNoProblem) {
  EXPECT_TRUE(tres::sim::validate(Parameters{}, level_motion()).empty());
  AircraftMotion one_row;
  one_row.table = {AircraftRow{}};
  EXPECT_TRUE(tres::sim::validate(Parameters{}, one_row).empty());
}

TEST(Validate, EveryCommittedConditionHasNoProblem) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(TRES_SOURCE_DIR "/report/conditions")) {
    if (entry.path().extension() != ".yaml") continue;
    const tres::sim::Scenario s = tres::sim::load_scenario(entry.path());
    EXPECT_EQ(fields(tres::sim::validate(s.params, s.motion())), std::vector<std::string>{}) << entry.path();
    EXPECT_TRUE(tres::sim::validate_start(s.motion_at_table_zero(), s.aircraft.start_s).empty()) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 31);  // conditions 1 to 23 and their variants
}

TEST(Validate, NanParameterIsNotFinite) {
  Parameters p;
  p.TKL = kNaN;
  const auto problems = tres::sim::validate_parameters(p);
  ASSERT_EQ(fields(problems), std::vector<std::string>{"TKL"});
  EXPECT_EQ(problems[0].message, "not a finite number; expected above 0 lbf/ft and at most 1e+07 lbf/ft");
}

TEST(Validate, NegativeWeightIsOutOfRangeWithTheFileText) {
  Parameters p;
  p.WTM = -3.0;
  const auto problems = tres::sim::validate_parameters(p);
  ASSERT_EQ(fields(problems), std::vector<std::string>{"WTM"});
  // The same text as a file's or a --set's (tests/sim/test_scenario.cpp).
  EXPECT_EQ(problems[0].message, "-3 lb is out of range; expected above 0 lb and at most 2000 lb");
  tres::sim::Scenario s = tres::sim::parse_scenario(
      "aircraft:\n  PA2: 10000 ft\n  airspeed: 110 kt\n  columns: [T]\n  table:\n    - [0]\n", "s.yaml", ".");
  try {
    tres::sim::apply_setting(s, "WTM", "-3", "here");
    FAIL() << "WTM = -3 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), problems[0].message);
  }
}

TEST(Validate, OutOfRangeAngleAndTimerIgnition) {
  Parameters p;
  p.GAMM = 85.0 * tres::sim::kDegToRad;  // the table allows -80 to 80 deg
  p.TRF = 700.0;
  const auto problems = tres::sim::validate_parameters(p);
  EXPECT_EQ(fields(problems), (std::vector<std::string>{"GAMM", "TRF"}));
  ASSERT_NE(find(problems, "GAMM"), nullptr);
  EXPECT_NE(find(problems, "GAMM")->message.find("is out of range; expected at least -80 deg and at most 80 deg"),
            std::string::npos)
      << find(problems, "GAMM")->message;
  EXPECT_EQ(find(problems, "TRF")->message, "700 s is out of range; expected 0 to 600 s");
}

TEST(Validate, InconsistentPairsAreEachNamed) {
  Parameters p;
  p.DWTR = 50.0;  // 50 lb/s for 0.5 s burns 25 lb of a 21 lb rocket
  p.TL = 1.0;     // shorter than the 1.8 ft between the tie points at launch
  const auto problems = tres::sim::validate_parameters(p);
  EXPECT_EQ(fields(problems), (std::vector<std::string>{"DWTR", "TL"}));
  EXPECT_NE(problems[0].message.find("consumes the whole rocket weight"), std::string::npos) << problems[0].message;
  // check_consistency still gives the first as the scenario reader reports it.
  EXPECT_EQ(tres::sim::check_consistency(p), "DWTR: " + problems[0].message);
  Parameters timer;
  timer.ignition = tres::sim::Ignition::timer;
  EXPECT_EQ(fields(tres::sim::validate_parameters(timer)), std::vector<std::string>{"TRF"});
}

TEST(Validate, ConsistencyWaitsForFiniteFields) {
  // A NaN weight would make "DWTR * TBR >= WTR" say nothing useful: only the field is named.
  Parameters p;
  p.WTR = kNaN;
  EXPECT_EQ(fields(tres::sim::validate_parameters(p)), std::vector<std::string>{"WTR"});
}

TEST(Validate, DecreasingTableTimes) {
  AircraftMotion m = level_motion();
  m.table.push_back(AircraftRow{});
  m.table[2].t_s = 0.5;  // before the row at 1 s
  const auto problems = tres::sim::validate_motion(m);
  ASSERT_EQ(fields(problems), std::vector<std::string>{"aircraft.table[2].T"});
  EXPECT_EQ(problems[0].message, "T = 0.5 s does not increase (the row before is at 1 s); table times must increase");
}

TEST(Validate, TableMustStartAtZeroAndHoldFiniteValuesInRange) {
  AircraftMotion m = level_motion();
  m.table[0].t_s = 0.1;
  EXPECT_EQ(fields(tres::sim::validate_motion(m)), std::vector<std::string>{"aircraft.table[0].T"});
  m = level_motion();
  m.table[1].w_EA_A.y() = kNaN;
  m.table[1].DVA_A.x() = 1e6;
  const auto problems = tres::sim::validate_motion(m);
  EXPECT_EQ(fields(problems), (std::vector<std::string>{"aircraft.table[1].DVA1", "aircraft.table[1].WA2"}));
  EXPECT_EQ(problems[0].message, "1e+06 ft/s^2 is out of range; expected at most 3217.4 ft/s^2 (100 g) in magnitude");
  EXPECT_EQ(fields(tres::sim::validate_motion(AircraftMotion{})), std::vector<std::string>{"aircraft.table"});
}

TEST(Validate, AltitudeVelocityAndAttitude) {
  AircraftMotion m = level_motion();
  m.altitude_ft = 0.0;
  m.v_EA_E.z() = kNaN;
  m.pitch_rad = 2.0;  // 115 deg
  m.launch_R_EA = tres::sim::Mat3::Identity() * 2.0;
  const auto problems = tres::sim::validate_motion(m);
  // With launch_R_EA given, the angles only describe it: 115 deg pitch is then not a problem.
  EXPECT_EQ(fields(problems),
            (std::vector<std::string>{"aircraft.altitude_ft", "aircraft.v_EA_E", "aircraft.launch_R_EA"}));
  EXPECT_EQ(problems[0].message, "0 ft is out of range; expected above 0 ft and at most 60000 ft");
  m.launch_R_EA.reset();
  EXPECT_NE(find(tres::sim::validate_motion(m), "aircraft.pitch_rad"), nullptr);
}

TEST(Validate, StartBeyondTheTable) {
  const AircraftMotion m = level_motion();
  EXPECT_TRUE(tres::sim::validate_start(m, 0.5).empty());
  const auto beyond = tres::sim::validate_start(m, 2.0);
  ASSERT_EQ(fields(beyond), std::vector<std::string>{"aircraft.start"});
  // The scenario reader's text (tests/sim/test_scenario.cpp), from the same code.
  EXPECT_EQ(beyond[0].message, "2 s is at or beyond the table's last row (1 s); expected a start before it");
  EXPECT_EQ(fields(tres::sim::validate_start(m, -1.0)), std::vector<std::string>{"aircraft.start"});
  EXPECT_EQ(fields(tres::sim::validate_start(m, kNaN)), std::vector<std::string>{"aircraft.start"});
  AircraftMotion diving = level_motion();
  diving.altitude_ft = 5.0;
  diving.v_EA_E = {0.0, -100.0, 0.0};
  const auto ground = tres::sim::validate_start(diving, 0.5);
  ASSERT_EQ(fields(ground), std::vector<std::string>{"aircraft.start"});
  EXPECT_NE(ground[0].message.find("reaches the ground"), std::string::npos) << ground[0].message;
}

TEST(Validate, SimulateThrowsEveryProblem) {
  Parameters p;
  p.WTM = -3.0;
  p.TKL = kNaN;
  AircraftMotion m = level_motion();
  m.table[1].t_s = 0.0;
  try {
    (void)tres::sim::simulate(p, m, tres::sim::RunOptions{});
    FAIL() << "simulate() ran";
  } catch (const InputError& e) {
    EXPECT_EQ(fields(e.problems()), (std::vector<std::string>{"TKL", "WTM", "aircraft.table[1].T"}));
    EXPECT_EQ(e.where(), "");
    EXPECT_EQ(e.field(), "TKL");
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("TKL: not a finite number", 0), 0U) << what;
    EXPECT_NE(what.find("; WTM: -3 lb is out of range"), std::string::npos) << what;
    EXPECT_NE(what.find("; aircraft.table[1].T: T = 0 s does not increase"), std::string::npos) << what;
  }
}

TEST(Validate, SimulateRunsAValidMotion) {
  tres::sim::RunOptions options;
  options.recording = tres::sim::Recording::none;
  const auto r = tres::sim::simulate(Parameters{}, level_motion(), options);
  EXPECT_TRUE(r.events.deploy.has_value());
}

TEST(InputErrorProblems, OneFieldErrorHasOneProblem) {
  const InputError e("s.yaml:3", "aircraft.PA2", "missing");
  ASSERT_EQ(e.problems().size(), 1U);
  EXPECT_EQ(e.problems()[0].field, "aircraft.PA2");
  EXPECT_STREQ(e.what(), "s.yaml:3: aircraft.PA2: missing");
  const InputError bare("just text");
  EXPECT_STREQ(bare.what(), "just text");
  EXPECT_EQ(bare.field(), "");
  const InputError many("", std::vector<Problem>{{"A", "one"}, {"", "two"}});
  EXPECT_STREQ(many.what(), "A: one; two");
}

}  // namespace
