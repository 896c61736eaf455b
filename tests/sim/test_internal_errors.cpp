// The simulation's own guards (sim/src/simulation.cpp): a state that stops being finite, and
// the bounds on steps and events, end a run with tres::InternalError naming what and when,
// never with a hang or a history of NaNs. Parameters are set here directly; simulate() checks
// them (validate()), so a guard is reached with values inside the ranges that still break the run.
#include <gtest/gtest.h>

#include <string>

#include "tres/common/error.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace {

using tres::sim::RunOptions;

const tres::sim::Scenario& condition1() {
  static const tres::sim::Scenario s = tres::sim::load_scenario(TRES_SOURCE_DIR "/report/conditions/condition-01.yaml");
  return s;
}

std::string internal_error(const tres::sim::Parameters& p, const RunOptions& options) {
  try {
    (void)tres::sim::simulate(p, condition1().motion(), options);
  } catch (const tres::InternalError& e) {
    return e.what();
  }
  return "(no InternalError)";
}

TEST(InternalErrors, ZeroRocketInertiaIsReportedAsANonFiniteRocketState) {
  // J1 = 0 is outside XJR1's range: simulate() refuses it as the caller's mistake.
  tres::sim::Parameters p = condition1().params;
  p.XJR1 = 0.0;
  RunOptions options;
  options.recording = tres::sim::Recording::none;
  try {
    (void)tres::sim::simulate(p, condition1().motion(), options);
    FAIL() << "XJR1 = 0 accepted";
  } catch (const tres::InputError& e) {
    EXPECT_EQ(e.field(), "XJR1") << e.what();
  }
  // Central moments of 1e-300 slug ft^2, in range, overflow Euler's equation in the first
  // stage: every error estimate is then infinite, the step shrinks to nothing, and the run must
  // say where the NaN is.
  p = condition1().params;
  p.XJR2 = p.XJR3 = 1e-300;
  const std::string what = internal_error(p, options);
  EXPECT_NE(what.find("NaN in the rocket"), std::string::npos) << what;
  EXPECT_NE(what.find("at t = 0"), std::string::npos) << what;
}

TEST(InternalErrors, StepBoundStopsTheRun) {
  RunOptions options;
  options.recording = tres::sim::Recording::none;
  options.max_steps = 50;  // condition 1 takes about 1,070
  const std::string what = internal_error(condition1().params, options);
  EXPECT_NE(what.find("more than 50 integration steps"), std::string::npos) << what;
}

TEST(InternalErrors, EventBoundStopsTheRun) {
  RunOptions options;
  options.recording = tres::sim::Recording::none;
  options.max_events = 2;  // condition 1 has deploy, ignition, slip, emergence, ... before apogee
  const std::string what = internal_error(condition1().params, options);
  EXPECT_NE(what.find("more than 2 events"), std::string::npos) << what;
}

}  // namespace
