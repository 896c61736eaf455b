// tres::model (model/): the frames, the body points at the documented defaults, and the history
// schema against what the simulation writes. Tolerances are stated beside each bound.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tres/model/body.hpp"
#include "tres/model/constants.hpp"
#include "tres/model/frames.hpp"
#include "tres/model/history_schema.hpp"
#include "tres/sim/crewman.hpp"
#include "tres/sim/history.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sim/simulation.hpp"
#include "tres/sim/towline.hpp"

namespace tres::model {
namespace {

// A rotation matrix's entries are sums of three products of numbers in [-1, 1]: rounding leaves
// a few ulps (measured: below 4.5e-16 for the angles below).
constexpr double kRound = 2e-15;

TEST(Frames, REaIsOrthonormalAndRightHanded) {
  for (const double h : {0.0, 0.3, -2.0, 3.1}) {
    for (const double p : {0.0, 0.7, -1.2, 1.5707963267948966}) {
      for (const double b : {0.0, -0.4, 2.5}) {
        const Mat3 R = R_EA_from_angles(h, p, b);
        EXPECT_LT((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff(), kRound);
        EXPECT_NEAR(R.determinant(), 1.0, kRound);
        // The renderer's quaternion form is the same rotation to rounding.
        EXPECT_LT((q_EA_from_angles(h, p, b).toRotationMatrix() - R).cwiseAbs().maxCoeff(), kRound);
      }
    }
  }
}

TEST(Frames, REaMatchesTheHandComputedForwardAxisAndBank) {
  // docs/model.md §2: the forward axis in E is (cos th cos psi, sin th, cos th sin psi).
  const double psi = 0.6, th = 0.25, phi = 0.4;
  const Mat3 R = R_EA_from_angles(psi, th, phi);
  const Vec3 x_E(std::cos(th) * std::cos(psi), std::sin(th), std::cos(th) * std::sin(psi));
  EXPECT_LT((R.col(0) - x_E).norm(), kRound);
  // Heading 90 deg east, level: forward is east (E3); up stays up.
  const Mat3 east = R_EA_from_angles(kPi / 2.0, 0.0, 0.0);
  EXPECT_LT((east.col(0) - Vec3::UnitZ()).norm(), kRound);
  EXPECT_LT((east.col(1) - Vec3::UnitY()).norm(), kRound);
  // Bank 30 deg, right wing down: the right wing a3 = (0, -sin 30, cos 30).
  const Mat3 bank = R_EA_from_angles(0.0, 0.0, 30.0 * kDegToRad);
  EXPECT_LT((bank.col(2) - Vec3(0.0, -0.5, std::sqrt(3.0) / 2.0)).norm(), kRound);
}

TEST(Body, DefaultsAreTheParameterDefaults) {
  // model must not depend on sim, so its defaults are copies: this is where they are held equal.
  const sim::Parameters p;
  const BodySizes s;
  EXPECT_EQ(s.head_ft, p.HMH);
  EXPECT_EQ(s.feet_ft, p.HMF);
  EXPECT_EQ(s.crew_radius_ft, p.CREW_RADIUS);
  EXPECT_EQ(s.harness_m1_ft, p.XLM1);
  EXPECT_EQ(s.harness_m2_ft, p.XLM2);
  EXPECT_EQ(s.rocket_length_ft, p.RL);
  EXPECT_EQ(s.rocket_tie_ft, p.XLR);
  EXPECT_EQ(s.structure_ft, p.HTSTR);
  EXPECT_EQ(s.rail_aft_rad, p.GAMM);
  EXPECT_EQ(s.rocket_radius_ft, 0.2);  // docs/model.md §10
}

TEST(Body, PointsAtTheDocumentedDefaults) {
  // docs/model.md §9: HMH 2.5, HMF 3.5, XLM1 0, XLM2 1.5, RL 2.36, XLR 1.2, GAMM 7 deg. Exact:
  // the points are the sizes themselves.
  const BodySizes s;
  EXPECT_EQ(head_M(s), Vec3(0.0, 2.5, 0.0));
  EXPECT_EQ(feet_M(s), Vec3(0.0, -3.5, 0.0));
  EXPECT_EQ(harness_M(s), Vec3(0.0, 1.5, 0.0));
  EXPECT_EQ(tie_point_R(s), Vec3(-1.2, 0.0, 0.0));
  EXPECT_NEAR(nose_R(s).x(), 1.16, 1e-15);  // 2.36 - 1.2 in doubles
  const Vec3 u_A = rail_axis_A(s);
  EXPECT_NEAR(u_A.x(), -0.12186934340514748, 1e-16);  // -sin 7 deg
  EXPECT_NEAR(u_A.y(), 0.99254615164132198, 1e-16);   // cos 7 deg
  EXPECT_EQ(u_A.z(), 0.0);
  const Mat3 R = R_AM_seated(s.rail_aft_rad);
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff(), kRound);
  EXPECT_NEAR(R.determinant(), 1.0, kRound);
  EXPECT_EQ(R.col(1), u_A);
  // Placed points: a rocket along a1 at (10, 0, 0) has its tie point at 8.8 ft and its nose at 11.16.
  EXPECT_NEAR(tie_point(Vec3(10.0, 0.0, 0.0), Vec3::UnitX(), s).x(), 8.8, 1e-14);
  EXPECT_EQ(tie_point(Vec3(10.0, 0.0, 0.0), Vec3::UnitX(), s), Vec3(10.0, 0.0, 0.0) + tie_offset(Vec3::UnitX(), s));
  EXPECT_NEAR(nose_point(Vec3(10.0, 0.0, 0.0), Vec3::UnitX(), s).x(), 11.16, 1e-14);
  EXPECT_EQ(head_point(Vec3::Zero(), Vec3::UnitY(), s), head_M(s));
  EXPECT_EQ(feet_point(Vec3::Zero(), Vec3::UnitY(), s), feet_M(s));
  // The two harness forms agree to rounding for a turned crewman.
  const Quat q(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()));
  const Vec3 p(3.0, -1.0, 2.0);
  EXPECT_LT((harness_point(p, q, s) - harness_point(p, q.toRotationMatrix(), s)).norm(), 1e-14);
}

TEST(Body, SimulationUsesTheseDefinitions) {
  const sim::Parameters p;
  EXPECT_EQ(sim::rail_axis_A(p), rail_axis_A(p.GAMM));
  EXPECT_EQ(sim::R_AM_seated(p), R_AM_seated(p.GAMM));
  const BodySizes s = sim::body_sizes(p);
  EXPECT_EQ(s.head_ft, p.HMH);
  EXPECT_EQ(s.rail_aft_rad, p.GAMM);
}

TEST(Body, FallbackBoxIsTheAircraftLayout) {
  const Eigen::AlignedBox3d box = fallback_aircraft_box_A();
  EXPECT_EQ(box.min(), Vec3(-24.85, -7.25, -25.0));
  EXPECT_EQ(box.max(), Vec3(14.0, 6.5, 25.0));
  EXPECT_EQ(sim::RunOptions{}.aircraft_box_A.min(), box.min());
  EXPECT_EQ(sim::RunOptions{}.aircraft_box_A.max(), box.max());
}

TEST(HistorySchema, NamesRoundTripAndMatchTheSimulationsHeader) {
  ASSERT_EQ(kColumnCount, 59U);
  ASSERT_EQ(sim::kHistoryColumns.size(), kColumnCount);
  for (std::size_t i = 0; i < kColumnCount; ++i) {
    const auto c = static_cast<Column>(i);
    EXPECT_EQ(column_named(name(c)), c) << name(c);
    EXPECT_EQ(sim::kHistoryColumns[i], name(c));
    EXPECT_EQ(sim::kHistoryUnits[i], unit(c));
  }
  EXPECT_FALSE(column_named("NOPE"));
  EXPECT_EQ(name(Column::T), "T");
  EXPECT_EQ(name(Column::QM3), "QM3");
  EXPECT_EQ(unit(Column::TENSION), "lbf");
  EXPECT_EQ(unit(Column::GEES), "g");
  // The header the simulation writes (run_directory.cpp) is these names joined by commas.
  std::string header;
  for (const auto n : kColumnNames) {
    if (!header.empty()) header += ',';
    header += n;
  }
  EXPECT_EQ(header.substr(0, 23), "T,PA1,PA2,PA3,DPA1,DPA2");
  // A row is indexed by the schema.
  sim::HistoryRow row{};
  row[Column::GEES] = 3.0;
  EXPECT_EQ(row[index(Column::GEES)], 3.0);
}

TEST(HistorySchema, CodesAreTheSimulationsModes) {
  EXPECT_EQ(code_value(LineCode::payout), static_cast<int>(sim::LineMode::payout));
  EXPECT_EQ(code_value(LineCode::deployed), static_cast<int>(sim::LineMode::deployed));
  EXPECT_EQ(code_value(LineCode::released), static_cast<int>(sim::LineMode::released));
  EXPECT_EQ(code_value(CrewCode::seated), static_cast<int>(sim::CrewMode::seated));
  EXPECT_EQ(code_value(CrewCode::rail), static_cast<int>(sim::CrewMode::rail));
  EXPECT_EQ(code_value(CrewCode::free), static_cast<int>(sim::CrewMode::free));
  EXPECT_EQ(meaning(LineCode::payout), "paying out");
  EXPECT_EQ(meaning(CrewCode::rail), "on the rail");
}

TEST(Constants, Gravity) { EXPECT_EQ(kG0_ft_s2, 32.174); }

}  // namespace
}  // namespace tres::model
