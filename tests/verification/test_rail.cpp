// A block on the rail with friction in a uniformly accelerating frame: the whole simulate()
// with the rocket out of the way, the crewman's S column against 1/2 sddot t^2 and the
// emergence event against sqrt(2 s_emerge / sddot).
//
// Derivation (docs/model.md §6.1). With zero aircraft rates, omega = alpha = 0 and
// a_frame = a_A = R_EA DVA_A. With no line force (TBYO = TBYD = 0 and CROPE = 0: the pack has
// no payout resistance and the line no drag; TL = 1000 ft so it never deploys, the rocket
// never ignites) and no aerodynamic force (ACDM1..3 = 0), F = m g_E, so
//     F_eff = m (g_E - R_EA DVA_A) = m g_eff,  a constant vector.
// Along the rail u: F_t = m g_eff . u; normal: F_eff - F_t u, |.| = m |g_eff - (g_eff . u) u|;
// sliding up, m sddot = F_t - CFR1C |F_eff - F_t u|, so
//     sddot = g_eff . u - CFR1C |g_eff - (g_eff . u) u|,  constant,
// and from rest on the seat (he slides at once when F_t > f) s = 1/2 sddot t^2 up to the
// emergence travel s_e = HMF + HTSTR / cos GAMM, reached at sqrt(2 s_e / sddot).
// Level attitude and DVA = (0, DVA2, 0): g_eff = (0, -g0 - DVA2, 0), u = (-sin G, cos G, 0), so
// g_eff . u = g_eff cos G and the normal part is g_eff sin G:
//     sddot = g_eff (cos GAMM - CFR1C sin GAMM),  g_eff = -DVA2 - g0 (= g0 for DVA2 = -2 g0).
#include <gtest/gtest.h>

#include <cmath>

#include "cases.hpp"
#include "integrate.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/crewman.hpp"
#include "tres/sim/simulation.hpp"

namespace tres::verification {
namespace {

using sim::kG0_ft_s2;
using sim::Vec3;

sim::Parameters rocket_out_of_the_way() {
  sim::Parameters p;
  p.TL = 1000.0;
  p.TBYO = 0.0;
  p.TBYD = 0.0;
  p.CROPE = 0.0;
  p.LJTMAX = 0.0;
  p.ACDM1 = p.ACDM2 = p.ACDM3 = 0.0;
  p.TMAX = 0.8;
  return p;
}

struct RailCheck {
  double err_s = 0.0, err_emerge = 0.0;
  std::size_t rail_rows = 0;
};

RailCheck run_and_compare(const sim::Parameters& p, const sim::AircraftMotion& ac, double sddot) {
  const sim::RunResult r = sim::simulate(p, ac, sim::RunOptions{});
  RailCheck c;
  EXPECT_FALSE(r.events.deploy.has_value());
  EXPECT_FALSE(r.events.ignition.has_value());
  // He slides at t = 0 and never sticks before he emerges.
  EXPECT_GE(r.events.rail.size(), 1u);
  if (!r.events.rail.empty()) {
    EXPECT_EQ(r.events.rail.front().event, "slip");
    EXPECT_EQ(r.events.rail.front().t_s, 0.0);
    EXPECT_EQ(r.events.rail.size(), 1u);
  }
  for (const auto& row : r.history.rows) {
    if (row[sim::CREW] == 2.0) continue;  // free: S is empty
    ++c.rail_rows;
    c.err_s = std::max(c.err_s, std::abs(row[sim::S] - 0.5 * sddot * row[sim::T] * row[sim::T]));
  }
  const double s_e = sim::emergence_travel_ft(p);
  EXPECT_TRUE(r.events.emergence.has_value());
  if (r.events.emergence) c.err_emerge = std::abs(*r.events.emergence - std::sqrt(2.0 * s_e / sddot));
  return c;
}

TEST(BlockOnRail, LevelFrameAcceleratingDownAtTwoG) {
  const sim::Parameters p = rocket_out_of_the_way();  // GAMM 7 deg, CFR1C 0.1
  sim::AircraftMotion ac = level_flight();
  ac.pitch_rad = 0.0;
  ac.table = {sim::AircraftRow{0.0, Vec3(0.0, -2.0 * kG0_ft_s2, 0.0), Vec3::Zero()}};
  const double g_eff = 2.0 * kG0_ft_s2 - kG0_ft_s2;                              // up, 32.174 ft/s^2
  const double sddot = g_eff * (std::cos(p.GAMM) - p.CFR1C * std::sin(p.GAMM));  // 31.543 ft/s^2
  const RailCheck c = run_and_compare(p, ac, sddot);
  EXPECT_GT(c.rail_rows, 90u);  // 0.50 s at 0.005 s
  // S vs 1/2 sddot t^2: tolerance 1e-8 ft (rtol ~1e-9 on 4 ft of travel); measured 8.9e-16 ft
  // (Dopri5 is exact on a quadratic).
  EXPECT_LT(c.err_s, 1e-8);
  measured("block on rail (level, 2 g down), S vs 1/2 sddot t^2, ft", c.err_s);
  // Emergence at 0.50388 s: tolerance 1e-9 s (events are located to 1e-10 s); measured 1.1e-16 s.
  EXPECT_LT(c.err_emerge, 1e-9);
  measured("block on rail (level, 2 g down), emergence time, s", c.err_emerge);
}

TEST(BlockOnRail, PitchedHeadedFrameWithSteeperRailAndMoreFriction) {
  // The general form: heading 40 deg, pitch 10 deg, DVA = (5, -2.5 g0, 1.5) ft/s^2 in A, rail
  // 20 deg aft, CFR1C 0.3. g_eff in A axes = R_AE (0, -g0, 0) - DVA_A.
  sim::Parameters p = rocket_out_of_the_way();
  p.GAMM = 20.0 * sim::kDegToRad;
  p.CFR1C = 0.3;
  sim::AircraftMotion ac = level_flight();
  ac.heading_rad = 40.0 * sim::kDegToRad;
  ac.pitch_rad = 10.0 * sim::kDegToRad;
  const Vec3 DVA_A(5.0, -2.5 * kG0_ft_s2, 1.5);
  ac.table = constant_table(DVA_A, Vec3::Zero(), 1.0);  // rows every 0.1 s: breakpoints
  const sim::Mat3 R_EA = sim::R_EA_from_angles(ac.heading_rad, ac.pitch_rad, 0.0);
  const Vec3 g_eff_A = R_EA.transpose() * Vec3(0.0, -kG0_ft_s2, 0.0) - DVA_A;
  const Vec3 u_A(-std::sin(p.GAMM), std::cos(p.GAMM), 0.0);
  const double along = g_eff_A.dot(u_A);
  const double sddot = along - p.CFR1C * (g_eff_A - along * u_A).norm();
  ASSERT_GT(sddot, 0.0);
  const RailCheck c = run_and_compare(p, ac, sddot);
  // Tolerances as above; measured 1.8e-15 ft and 8.9e-11 s (emergence at 0.41263 s).
  EXPECT_LT(c.err_s, 1e-8);
  measured("block on rail (pitched, headed, 20 deg rail), S vs 1/2 sddot t^2, ft", c.err_s);
  EXPECT_LT(c.err_emerge, 1e-9);
  measured("block on rail (pitched, headed, 20 deg rail), emergence time, s", c.err_emerge);
  std::printf("  sddot = %.6f ft/s^2, emergence at %.6f s\n", sddot,
              std::sqrt(2.0 * sim::emergence_travel_ft(p) / sddot));
}

}  // namespace
}  // namespace tres::verification
