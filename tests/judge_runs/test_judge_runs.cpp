// Whole runs judged (MODEL.md §10): the level case is a success; violent rotations are not,
// and the judgement names why with numbers.
#include <gtest/gtest.h>

#include "tres/report/run_and_judge.hpp"
#include "tres/sim/scenario.hpp"

using namespace tres;

namespace {
const report::Judge& shared_judge() {
  static const report::Judge j;  // the committed aircraft model, loaded once
  return j;
}
report::JudgedRun run(const std::vector<std::string>& sets) {
  const sim::Scenario s = sim::load_scenario(std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-01.yaml", sets);
  return report::run_and_judge(shared_judge(), s, sim::RunOptions{});
}
}  // namespace

TEST(JudgeRuns, LevelFlightAt110KtIsExtractedClearAndASuccess) {
  const auto r = run({});
  const auto& o = r.outcome;
  EXPECT_TRUE(o.extracted);
  EXPECT_TRUE(o.clear);
  EXPECT_TRUE(o.success);
  // Straight up the rail through the open cockpit: the nearest approach is the rim at
  // emergence, the capsule's 0.75 ft radius inside the 1.25 ft half-width (0.5 ft, +-0.01).
  ASSERT_TRUE(o.clearance.crewman);
  EXPECT_NEAR(o.clearance.crewman->distance_ft, 0.5, 0.01);
  EXPECT_EQ(o.clearance.crewman->part, "fuselage");
  EXPECT_NEAR(*o.clearance.crewman_t_s, *r.result.events.emergence, 1e-6);
  // The line's snatch at deployment is the peak (about 25 g), reported, not smoothed away.
  EXPECT_NEAR(o.forces.gees.t_s, *r.result.events.deploy, 1e-6);
  EXPECT_GT(o.forces.gees.value, 15.0);
  EXPECT_GT(o.forces.onset_peak_g_per_s, 1000.0);
  EXPECT_GT(o.forces.dri, 5.0);
  EXPECT_LT(o.forces.dri, 30.0);
  EXPECT_EQ(o.json["success"], true);
  EXPECT_EQ(o.json["clearance_part"], "fuselage");
  EXPECT_NE(o.text.find("Extracted at 0.26 s; clear by 0.5 ft (fuselage at 0.26 s)"), std::string::npos) << o.text;
}

TEST(JudgeRuns, AViolentRollCarriesHimIntoTheWing) {
  // 300 deg/s of roll from launch (right wing down): emerged, but the rising left wing sweeps
  // into him (measured: -1.3 ft at 0.58 s).
  const auto r = run({"WA1=300"});
  const auto& o = r.outcome;
  EXPECT_TRUE(o.extracted);
  EXPECT_FALSE(o.clear);
  EXPECT_FALSE(o.success);
  ASSERT_TRUE(o.clearance.crewman);
  EXPECT_EQ(o.clearance.crewman->part, "wing_left");
  EXPECT_LT(o.clearance.crewman->distance_ft, 0.0);
  EXPECT_NE(o.text.find("NOT clear"), std::string::npos);
}

TEST(JudgeRuns, RollingBothWaysIsMirrorSymmetric) {
  // The aircraft and launcher are symmetric about the A 1-2 plane: rolling left or right gives
  // mirrored tracks and the same forces (1e-6 g). The clearance agrees to the sweep's stated
  // accuracy, 0.05 ft (docs/judging-clearance.md; measured 1.4e-4 ft: the sample instants
  // and the model's float32 vertices are not exactly mirrored).
  const auto right = run({"WA1=300"}), left = run({"WA1=-300"});
  EXPECT_NEAR(right.outcome.clearance.crewman->distance_ft, left.outcome.clearance.crewman->distance_ft, 0.05);
  // ... against the mirrored half: right wing down brings the left wing up into him.
  EXPECT_EQ(right.outcome.clearance.crewman->part, "wing_left");
  EXPECT_EQ(left.outcome.clearance.crewman->part, "wing_right");
  const auto& a = right.result.history.rows.back();
  const auto& b = left.result.history.rows.back();
  EXPECT_NEAR(a[sim::AMA3], -b[sim::AMA3], 1e-6);
  EXPECT_NEAR(a[sim::AMA2], b[sim::AMA2], 1e-6);
  EXPECT_NEAR(right.outcome.forces.gees.value, left.outcome.forces.gees.value, 1e-6);
}

TEST(JudgeRuns, TooFastARollIsNotExtractedAndSaysHowFarHeGot) {
  const auto r = run({"WA1=600"});
  const auto& o = r.outcome;
  EXPECT_FALSE(o.extracted);
  EXPECT_FALSE(o.success);
  EXPECT_FALSE(r.result.events.emergence);
  EXPECT_GT(r.result.rail_travel_max_ft, 0.0);
  EXPECT_LT(r.result.rail_travel_max_ft, 4.0);
  EXPECT_EQ(r.result.end_reason, sim::EndReason::release);
  EXPECT_NE(o.text.find("Not extracted: line released at"), std::string::npos) << o.text;
  EXPECT_NEAR(o.json["rail_travel_ft"].get<double>(), r.result.rail_travel_max_ft, 1e-12);
}

TEST(JudgeRuns, TheBoxUsedForTheRunIsTheModelsBounds) {
  // MODEL.md §7's box comes from the same model the clearance uses (AIRCRAFT.md extents).
  const auto box = shared_judge().box_A();
  EXPECT_NEAR(box.min().x(), -24.85, 1e-4);
  EXPECT_NEAR(box.max().x(), 14.0, 1e-4);
  EXPECT_NEAR(box.max().z() - box.min().z(), 50.0, 1e-4);
}
