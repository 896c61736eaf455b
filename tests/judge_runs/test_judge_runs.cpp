// Whole runs judged (docs/model.md §10): the level case is a success; violent rotations are not,
// and the judgement names why with numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sim/scenario.hpp"

using namespace tres;

namespace {
const pipeline::Judge& shared_judge() {
  static const pipeline::Judge j;  // the committed aircraft model, loaded once
  return j;
}
pipeline::JudgedRun run(const std::vector<std::string>& sets) {
  const sim::Scenario s =
      sim::load_scenario(std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-01.yaml", sets);
  return pipeline::run_and_judge(shared_judge(), s, sim::RunOptions{});
}
}  // namespace

TEST(JudgeRuns, LevelFlightAt110KtIsExtractedClearAndASuccess) {
  const auto r = run({});
  const auto& o = r.outcome;
  EXPECT_TRUE(o.extracted);
  EXPECT_TRUE(o.clear);
  EXPECT_TRUE(o.success);
  // Straight up the rail through the open cockpit: the strike test's nearest approach is the
  // rim at emergence, the capsule's 0.75 ft radius inside the 1.25 ft half-width (0.5 ft,
  // +-0.01), a figure of the cockpit; the miss distance after egress is the one that ranks.
  ASSERT_TRUE(o.clearance.strike);
  EXPECT_NEAR(o.clearance.strike->at.distance_ft, 0.5, 0.01);
  EXPECT_EQ(o.clearance.strike->at.part, "fuselage");
  EXPECT_NEAR(o.clearance.strike->t_s, *r.result.events.emergence, 1e-6);
  ASSERT_TRUE(o.clearance.egress_s);
  EXPECT_GT(*o.clearance.egress_s, *r.result.events.emergence);
  ASSERT_TRUE(o.clearance.miss);
  EXPECT_GE(o.clearance.miss->at.distance_ft, 2.0);  // issue 13: condition 1 misses by at least 2 ft
  // The line's snatch at deployment is the peak (about 25 g), reported apart from the pull.
  EXPECT_NEAR(o.forces.gees.t_s, *r.result.events.deploy, 1e-6);
  EXPECT_GT(o.forces.gees.value, 15.0);
  EXPECT_GT(o.forces.onset[0].value, 1000.0);
  ASSERT_TRUE(o.forces.snatch);
  EXPECT_EQ(o.forces.snatch->peak_g, o.forces.gees.value);
  ASSERT_TRUE(o.forces.tow);
  EXPECT_LT(o.forces.tow->mean_gmm2_g, o.forces.snatch->peak_g);
  EXPECT_GT(o.forces.dri, 5.0);
  EXPECT_LT(o.forces.dri, 30.0);
  EXPECT_EQ(o.json["success"], true);
  EXPECT_EQ(o.json["clearance_part"], "fuselage");
  EXPECT_EQ(o.json["miss_part"], o.clearance.miss->at.part);
  EXPECT_EQ(o.json["parts"].size(), 7U);
  EXPECT_NE(o.text.find("Extracted at 0.26 s; egress "), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("; miss "), std::string::npos) << o.text;
}

TEST(JudgeRuns, AViolentRollCarriesHimIntoTheWing) {
  // 300 deg/s of roll from launch: emerged, but swept into the wing (measured: -1.3 ft at 0.58 s).
  const auto r = run({"WA1=300"});
  const auto& o = r.outcome;
  EXPECT_TRUE(o.extracted);
  EXPECT_FALSE(o.clear);
  EXPECT_FALSE(o.success);
  ASSERT_TRUE(o.clearance.strike);
  EXPECT_EQ(o.clearance.strike->at.part, "wing_left");  // rolling right wing down: the left wing comes up to him
  EXPECT_LT(o.clearance.strike->at.distance_ft, 0.0);
  EXPECT_NE(o.text.find("STRIKE wing_left"), std::string::npos) << o.text;
}

TEST(JudgeRuns, RollingBothWaysIsMirrorSymmetric) {
  // The aircraft and launcher are symmetric about the A 1-2 plane: rolling left or right gives
  // mirrored tracks and the same forces (1e-6 g). The clearance agrees to the sweep's stated
  // accuracy, 0.05 ft (docs/judging-clearance.md; measured 1.4e-4 ft: the sample instants
  // and the model's float32 vertices are not exactly mirrored).
  const auto right = run({"WA1=300"}), left = run({"WA1=-300"});
  EXPECT_NEAR(right.outcome.clearance.strike->at.distance_ft, left.outcome.clearance.strike->at.distance_ft, 0.05);
  EXPECT_EQ(left.outcome.clearance.strike->at.part, "wing_right");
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
  // docs/model.md §7's box comes from the same model the clearance uses (docs/aircraft.md extents).
  const auto box = shared_judge().box_A();
  EXPECT_NEAR(box.min().x(), -24.85, 1e-4);
  EXPECT_NEAR(box.max().x(), 14.0, 1e-4);
  EXPECT_NEAR(box.max().z() - box.min().z(), 50.0, 1e-4);
}

namespace {
/// Every run of the report: the scenarios listed in report/conditions (conditions.csv's order).
std::vector<std::string> report_runs() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TRES_SOURCE_DIR) + "/report/conditions")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(JudgeRuns, TheReportsSuccessesAreRankedByTheirMissDistances) {
  // Issue 13: the miss distance must rank the successes (the old clearance read 0.5 ft for
  // every one of them). At least 8 distinct values at 0.1 ft among the report's successes.
  std::set<long> distinct;
  int successes = 0;
  for (const auto& file : report_runs()) {
    const sim::Scenario s = sim::load_scenario(file, std::vector<std::string>{});
    const auto r = pipeline::run_and_judge(shared_judge(), s, sim::RunOptions{});
    if (!r.outcome.success) continue;
    ++successes;
    ASSERT_TRUE(r.outcome.clearance.miss) << file;
    distinct.insert(std::lround(r.outcome.clearance.miss->at.distance_ft * 10.0));
  }
  EXPECT_GT(successes, 15);
  EXPECT_GE(distinct.size(), 8U);
}

TEST(JudgeRuns, Run17sTailplaneStrikeIsALateStrikeRecontact) {
  // Condition 17 (a 3 g pull-out held for 6 s): he leaves the grown box, and the tailplane
  // comes up to him seconds later. With the default horizon that is a recontact with a late
  // strike, reported but not deciding the run.
  const sim::Scenario s = sim::load_scenario(std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-17.yaml",
                                             std::vector<std::string>{});
  const auto r = pipeline::run_and_judge(shared_judge(), s, sim::RunOptions{});
  const auto& c = r.outcome.clearance;
  ASSERT_TRUE(r.result.events.box_exit);
  ASSERT_TRUE(c.recontact);
  EXPECT_TRUE(c.recontact->late_strike);
  EXPECT_EQ(c.recontact->least.at.part.rfind("tailplane_", 0), 0U) << c.recontact->least.at.part;
  EXPECT_GT(c.recontact->t_s, *r.result.events.box_exit);
  EXPECT_TRUE(r.outcome.success);
  EXPECT_EQ(r.outcome.json["recontact"]["late_strike"], true);
  EXPECT_NE(r.outcome.text.find("late strike tailplane_"), std::string::npos) << r.outcome.text;
  // Judged to the end of the run, the same strike fails it.
  const sim::Scenario to_end = sim::load_scenario(std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-17.yaml",
                                                  std::vector<std::string>{"JUDGE_HORIZON=end"});
  const auto e = pipeline::run_and_judge(shared_judge(), to_end, sim::RunOptions{});
  EXPECT_FALSE(e.outcome.success);
  EXPECT_EQ(e.outcome.json["horizon"], "end");
}
