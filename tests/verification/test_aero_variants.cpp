// The two drag variants (docs/model.md §4 ROCKET_AERO, §6 CREW_AERO: `distributed`): with no rotation
// each is the default (`cg`) law exactly; the rocket turning in still air against the closed form
// M3 = -(7/512) rho ACDR2 RL^3 w|w|; the crewman's four strips by hand; and in a full run (condition
// 1 rolling at 60 deg/s) each variant moves the history, while the defaults move nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "integrate.hpp"
#include "tres/sim/atmosphere.hpp"
#include "tres/sim/rocket.hpp"
#include "tres/sim/run_directory.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace tres::verification {
namespace {

using sim::Vec3;

const sim::Parameters kP;
const double kRho = sim::air_density_slug_ft3(10000.0);

sim::AeroLoad rocket(const Vec3& v_B, const Vec3& w_B) {
  return sim::distributed_drag_B(kRho, Vec3(kP.ACDR1, kP.ACDR2, kP.ACDR3), v_B, w_B, 0, 0.0, kP.RL);
}
sim::AeroLoad crewman(const Vec3& v_B, const Vec3& w_B) {
  return sim::distributed_drag_B(kRho, Vec3(kP.ACDM1, kP.ACDM2, kP.ACDM3), v_B, w_B, 1, -kP.HMA, kP.HMH + kP.HMF);
}

TEST(AeroVariants, WithoutRotationEachIsTheCgLawExactly) {
  // Any incidence, w = 0: the force is the cg law's to the bit; the rocket's moment is zero and
  // the crewman's is the cg law's (-HMA m2) x F (no weathercock stability, docs/model.md §4).
  const Vec3 cases[] = {{185.7, 0.0, 0.0}, {-20.0, 140.0, 3.0}, {10.0, -60.0, -90.0}, {0.0, 0.0, 0.0}};
  for (const Vec3& v : cases) {
    const sim::AeroLoad r = rocket(v, Vec3::Zero());
    EXPECT_EQ(r.F_B, sim::body_drag_B(kRho, Vec3(kP.ACDR1, kP.ACDR2, kP.ACDR3), v));
    EXPECT_EQ(r.M_B, Vec3::Zero());
    const sim::AeroLoad m = crewman(v, Vec3::Zero());
    const Vec3 F_cg = sim::body_drag_B(kRho, Vec3(kP.ACDM1, kP.ACDM2, kP.ACDM3), v);
    EXPECT_EQ(m.F_B, F_cg);
    EXPECT_EQ(m.M_B, Vec3(0.0, -kP.HMA, 0.0).cross(F_cg));
  }
  // And continuously so: at 1e-9 rad/s the four stations give the same to first order in
  // w x r / |v| (1e-9 relative; measured 5.9e-18 for the rocket, whose stations are symmetric
  // about the CG, and 2.4e-11 for the crewman, whose are centred HMA below it): the exact case
  // above is no separate rule.
  const Vec3 v(-20.0, 140.0, 3.0), w(1e-9, -2e-9, 1e-9);
  const Vec3 F_r = sim::body_drag_B(kRho, Vec3(kP.ACDR1, kP.ACDR2, kP.ACDR3), v);
  const Vec3 F_m = sim::body_drag_B(kRho, Vec3(kP.ACDM1, kP.ACDM2, kP.ACDM3), v);
  EXPECT_LT((rocket(v, w).F_B - F_r).norm() / F_r.norm(), 1e-9);
  EXPECT_LT((crewman(v, w).F_B - F_m).norm() / F_m.norm(), 1e-9);
  measured("rocket distributed vs cg at 1e-9 rad/s, relative", (rocket(v, w).F_B - F_r).norm() / F_r.norm());
  measured("crewman distributed vs cg at 1e-9 rad/s, relative", (crewman(v, w).F_B - F_m).norm() / F_m.norm());
}

TEST(AeroVariants, RocketTurningInStillAirClosedForm) {
  // v = 0, w about r3: stations at -3/8, -1/8, 1/8, 3/8 RL, each a quarter of ACDR2 moving at
  // w x_k; M3 = -1/2 rho (ACDR2/4) w|w| sum |x_k|^3 = -(7/512) rho ACDR2 RL^3 w|w|, no net force.
  double worst = 0.0;
  for (const double w : {0.5, -3.0, 12.0}) {
    const sim::AeroLoad r = rocket(Vec3::Zero(), Vec3(0.0, 0.0, w));
    const double M3 = -(7.0 / 512.0) * kRho * kP.ACDR2 * std::pow(kP.RL, 3) * w * std::abs(w);
    worst = std::max(worst, std::abs(r.M_B.z() - M3) / std::abs(M3));
    EXPECT_NEAR(r.M_B.x(), 0.0, 1e-18);
    EXPECT_NEAR(r.M_B.y(), 0.0, 1e-18);
    EXPECT_LT(r.F_B.norm(), 1e-13 * std::abs(M3));  // symmetric stations: 0 up to rounding
  }
  // Tolerance 1e-14 relative; measured 1.4e-16.
  EXPECT_LT(worst, 1e-14);
  measured("rocket turning in still air: M3 vs -(7/512) rho ACDR2 RL^3 w|w|, relative", worst);
  // About r2 the same by symmetry (ACDR3 = ACDR2), with the sign of the right-hand rule.
  const sim::AeroLoad r = rocket(Vec3::Zero(), Vec3(0.0, 2.0, 0.0));
  EXPECT_NEAR(r.M_B.y(), -(7.0 / 512.0) * kRho * kP.ACDR3 * std::pow(kP.RL, 3) * 4.0, 1e-14 * std::abs(r.M_B.y()));
  // Spinning about its own axis: no lateral velocity at any station, no moment.
  EXPECT_EQ(rocket(Vec3::Zero(), Vec3(50.0, 0.0, 0.0)).M_B, Vec3::Zero());
}

TEST(AeroVariants, CrewmanFourStripsByHand) {
  // Defaults: HMA 0.5, L = HMH + HMF = 6 ft, so the strips are at y = -2.75, -1.25, 0.25, 1.75 ft
  // along m2. Still air, pitching at w about m3: strip k moves at w x (y_k m2) = -w y_k m1, so
  //   F1 = sum 1/2 rho (ACDM1/4) w|w| y_k|y_k| = (rho ACDM1 / 8) w|w| (-7.5625 - 1.5625 + 0.0625 + 3.0625)
  //      = -7.5 rho w|w|  (ACDM1 = 10),
  //   M3 = -sum y_k F_k1 = -(rho ACDM1 / 8) w|w| (20.796875 + 1.953125 + 0.015625 + 5.359375)
  //      = -35.15625 rho w|w|.
  const double w = 2.0;
  const sim::AeroLoad m = crewman(Vec3::Zero(), Vec3(0.0, 0.0, w));
  EXPECT_NEAR(m.F_B.x(), -7.5 * kRho * w * w, 1e-15);
  EXPECT_EQ(m.F_B.y(), 0.0);
  EXPECT_EQ(m.F_B.z(), 0.0);
  EXPECT_NEAR(m.M_B.z(), -35.15625 * kRho * w * w, 1e-14);
  EXPECT_NEAR(m.M_B.x(), 0.0, 1e-18);
  EXPECT_NEAR(m.M_B.y(), 0.0, 1e-18);
  measured("crewman strips, pitching: M3 error, lbf ft", std::abs(m.M_B.z() + 35.15625 * kRho * w * w));
  // Rolling about m1 the lateral strips (ACDM3 = 7) do the same: strip k moves at +w y_k m3, so
  //   F3 = -(rho ACDM3 / 8) w|w| sum y|y| = +5.25 rho w|w|,  M1 = sum y_k F_k3 = -24.609375 rho w|w|.
  const sim::AeroLoad roll = crewman(Vec3::Zero(), Vec3(w, 0.0, 0.0));
  EXPECT_NEAR(roll.F_B.z(), 5.25 * kRho * w * w, 1e-15);
  EXPECT_NEAR(roll.M_B.x(), -24.609375 * kRho * w * w, 1e-14);
  // In a flow along m2 (head-on) at 100 ft/s, the head-on part stays at the centre of pressure
  // from the CG velocity: F2 = -1/2 rho ACDM2 100^2 whatever the rotation about m2.
  const sim::AeroLoad head_on = crewman(Vec3(0.0, 100.0, 0.0), Vec3(0.0, 3.0, 0.0));
  EXPECT_NEAR(head_on.F_B.y(), -0.5 * kRho * kP.ACDM2 * 1e4, 1e-12);
  EXPECT_EQ(head_on.M_B, Vec3::Zero());
}

std::string history_of(const std::vector<std::string>& sets) {
  const sim::Scenario s =
      sim::load_scenario(std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-01.yaml", sets);
  sim::RunOptions o;
  o.output_dt_s = s.output_dt_s;
  return sim::history_csv(sim::simulate(s.params, s.motion(), o).history);
}

TEST(AeroVariants, DefaultsMoveNothingAndARollingRunMovesWithEach) {
  // cg given by name is the default, byte for byte; in a 60 deg/s roll each variant changes the
  // history (a rotating body is damped), so the variants are not silently the same law.
  EXPECT_EQ(history_of({"ROCKET_AERO=cg", "CREW_AERO=cg"}), history_of({}));
  const std::string rolling = history_of({"WA1=60"});
  const std::string rocket_d = history_of({"WA1=60", "ROCKET_AERO=distributed"});
  const std::string crew_d = history_of({"WA1=60", "CREW_AERO=distributed"});
  EXPECT_NE(rocket_d, rolling);
  EXPECT_NE(crew_d, rolling);
  EXPECT_NE(rocket_d, crew_d);
}

}  // namespace
}  // namespace tres::verification
