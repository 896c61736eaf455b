// The ejection instant (docs/model.md §3, aircraft.start): the aircraft carried from table time 0 to
// T0 against closed forms (a constant-rate roll with an acceleration; a roll rate rising
// linearly under `linear` interpolation) and against the simulation's own aircraft integration
// of the same table run from 0; a start at, and within 1e-9 s of, a row boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "cases.hpp"
#include "integrate.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/run_directory.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace tres::verification {
namespace {

using sim::kDegToRad;
using sim::kG0_ft_s2;
using sim::Mat3;
using sim::Vec3;

// Nothing happens to the escape system (a long line, no payout force): only the aircraft matters.
sim::Parameters quiet_escape_system(double tmax_s) {
  sim::Parameters p;
  p.TL = 1000.0;
  p.TBYO = 0.0;
  p.TMAX = tmax_s;
  return p;
}

double relative(const Vec3& got, const Vec3& want) { return (got - want).norm() / want.norm(); }

TEST(Start, HoldCarryMatchesConstantRateRollClosedForm) {
  // Heading 0, pitch 0, rolling at w with DVA = (0, a, 0) (test_aircraft_motion.cpp's closed form):
  //   R_EA = Rx(w t), v(t) = v0 + (a/w) (0, sin wt, 1 - cos wt), p(t) = p0 + v0 t + (a/w) (0, (1 - cos wt)/w, t - sin(wt)/w).
  const double w = 90.0 * kDegToRad, a = 2.0 * kG0_ft_s2;
  sim::AircraftMotion ac = level_flight();
  ac.pitch_rad = 0.0;
  ac.table = constant_table(Vec3(0.0, a, 0.0), Vec3(w, 0.0, 0.0), 3.0);
  const Vec3 v0 = ac.v_EA_E, p0(0.0, ac.altitude_ft, 0.0);
  double worst_R = 0.0, worst_v = 0.0, worst_p = 0.0;
  for (const double T0 : {0.05, 1.234, 2.95}) {
    const sim::CarriedAircraft c = sim::carry_aircraft(ac, T0);
    const double s = std::sin(w * T0), co = std::cos(w * T0);
    const Vec3 v = v0 + a / w * Vec3(0.0, s, 1.0 - co);
    const Vec3 p = p0 + v0 * T0 + a / w * Vec3(0.0, (1.0 - co) / w, T0 - s / w);
    EXPECT_FALSE(c.ground_t_s);
    worst_R = std::max(worst_R, (c.R_EA - sim::rot1(w * T0)).norm());
    worst_v = std::max(worst_v, relative(c.v_EA_E, v));
    worst_p = std::max(worst_p, relative(c.p_EA_E, p));
  }
  // docs/model.md §3 asks for 1e-9 relative; measured 1.2e-14 (R), 1.8e-15 (v), 5.5e-16 (p): closed form per row.
  EXPECT_LT(worst_R, 1e-9);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_p, 1e-9);
  measured("hold carry, constant-rate roll: attitude |dR|", worst_R);
  measured("hold carry, constant-rate roll: velocity, relative", worst_v);
  measured("hold carry, constant-rate roll: position, relative", worst_p);

  // The same table under `linear` (constant, so the same motion) goes through the Runge-Kutta
  // carry: measured 2.7e-14 (R).
  ac.interpolation = sim::Interpolation::linear;
  const double T0 = 1.234;
  const sim::CarriedAircraft c = sim::carry_aircraft(ac, T0);
  const double s = std::sin(w * T0), co = std::cos(w * T0);
  EXPECT_LT((c.R_EA - sim::rot1(w * T0)).norm(), 1e-9);
  EXPECT_LT(relative(c.v_EA_E, v0 + a / w * Vec3(0.0, s, 1.0 - co)), 1e-9);
  EXPECT_LT(relative(c.p_EA_E, p0 + v0 * T0 + a / w * Vec3(0.0, (1.0 - co) / w, T0 - s / w)), 1e-9);
  measured("linear carry, constant-rate roll: attitude |dR|", (c.R_EA - sim::rot1(w * T0)).norm());
}

TEST(Start, LinearStartInsideARowRampedRoll) {
  // `linear`: the roll rate rises from 0 at T = 0 to 2 rad/s at 1 s, then to 5 rad/s at 2 s, so
  // the bank at T0 in (0, 1) is T0^2 (rad), at T0 in (1, 2) it is 1 + 2 (T0 - 1) + 1.5 (T0 - 1)^2.
  // No acceleration: the velocity stays, the position moves by v0 T0.
  sim::AircraftMotion ac = level_flight();
  ac.pitch_rad = 0.0;
  ac.interpolation = sim::Interpolation::linear;
  ac.table = {{0.0, Vec3::Zero(), Vec3::Zero()},
              {1.0, Vec3::Zero(), Vec3(2.0, 0.0, 0.0)},
              {2.0, Vec3::Zero(), Vec3(5.0, 0.0, 0.0)}};
  double worst_R = 0.0;
  for (const double T0 : {0.73, 1.37}) {
    SCOPED_TRACE(T0);
    const double bank = T0 < 1.0 ? T0 * T0 : 1.0 + 2.0 * (T0 - 1.0) + 1.5 * (T0 - 1.0) * (T0 - 1.0);
    const sim::CarriedAircraft c = sim::carry_aircraft(ac, T0);
    worst_R = std::max(worst_R, (c.R_EA - sim::rot1(bank)).norm());
    EXPECT_LT(relative(c.v_EA_E, ac.v_EA_E), 1e-15);
    EXPECT_LT(relative(c.p_EA_E, Vec3(ac.v_EA_E.x() * T0, ac.altitude_ft, 0.0)), 1e-15);
    // The launch row: the rate interpolated at T0, then the rows after T0, their times less T0.
    const sim::AircraftMotion m = sim::enter_at(ac, T0);
    const double rate = T0 < 1.0 ? 2.0 * T0 : 2.0 + 3.0 * (T0 - 1.0);
    ASSERT_EQ(m.table.size(), T0 < 1.0 ? 3u : 2u);
    EXPECT_EQ(m.table[0].t_s, 0.0);
    EXPECT_NEAR(m.table[0].w_EA_A.x(), rate, 1e-14);  // measured 0 to 4e-16
    EXPECT_NEAR(m.table[1].t_s, (T0 < 1.0 ? 1.0 : 2.0) - T0, 1e-15);
    EXPECT_NEAR(m.altitude_ft, ac.altitude_ft, 1e-9);
    EXPECT_NEAR(m.bank_rad, bank, 1e-9);
  }
  // Tolerance 1e-9 (docs/model.md §3); measured 2.5e-15: RK4 with 1 ms / 1 mrad steps.
  EXPECT_LT(worst_R, 1e-9);
  measured("linear carry, ramped roll: attitude |dR|", worst_R);
}

TEST(Start, RowBoundaryAndWithinOneNanosecond) {
  // Rows every 0.1 s with different rates; T0 at the row at 1.0 s, and 0.4 ns either side of it:
  // the row at 1.0 s starts the launch each time (docs/model.md §3: within 1e-9 s counts as at).
  sim::AircraftMotion ac = level_flight();
  for (int k = 0; k <= 30; ++k)
    ac.table.push_back({0.1 * k, Vec3(0.0, 0.5 * k, 0.0), Vec3(0.02 * k, -0.01 * k, 0.03 * k)});
  ac.table.erase(ac.table.begin());  // level_flight's own zero row
  ac.table[10].t_s = 1.0;            // exactly
  const sim::AircraftMotion at = sim::enter_at(ac, 1.0);
  for (const double T0 : {1.0 - 4e-10, 1.0, 1.0 + 4e-10}) {
    SCOPED_TRACE(T0);
    const sim::AircraftMotion m = sim::enter_at(ac, T0);
    ASSERT_EQ(m.table.size(), 21u);
    EXPECT_EQ(m.table[0].w_EA_A, ac.table[10].w_EA_A);
    EXPECT_EQ(m.table[0].DVA_A, ac.table[10].DVA_A);
    EXPECT_NEAR(m.table[1].t_s, 0.1, 1e-9);
    // 0.4 ns of carry more or less: measured 7e-8 ft/s and 7e-11 rad at most (|a| < 15 ft/s^2 + g-free).
    EXPECT_NEAR((m.v_EA_E - at.v_EA_E).norm(), 0.0, 1e-7);
    EXPECT_NEAR((*m.launch_R_EA - *at.launch_R_EA).norm(), 0.0, 1e-9);
  }
  // Just over 1e-9 s before the next row (1.1 s) it is not yet in effect: a row 2 ns after T0.
  const sim::AircraftMotion before = sim::enter_at(ac, 1.1 - 2e-9);
  EXPECT_EQ(before.table[0].w_EA_A, ac.table[10].w_EA_A);
  EXPECT_NEAR(before.table[1].t_s, 2e-9, 1e-15);
}

// The history's rows by time, to the nanosecond.
std::map<long long, sim::HistoryRow> by_time(const sim::History& h) {
  std::map<long long, sim::HistoryRow> out;
  for (const auto& r : h.rows) out[std::llround(r[sim::T] * 1e9)] = r;
  return out;
}

TEST(Start, EnteredRunMatchesTheRunFromZero) {
  // Condition 9 (a developed spin, hold; rates up to 125 deg/s) entered at 1.3 s, against the
  // same table run from 0 at a tight tolerance (the simulation's own aircraft integration): the
  // aircraft at T matches the run from 0 at 1.3 + T, horizontal position less its value at 1.3.
  const std::string file = std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-09.yaml";
  const std::vector<std::string> sets{"start=1.3s"};
  const sim::Scenario from0 = sim::load_scenario(file);
  const sim::Scenario entered = sim::load_scenario(file, sets);
  EXPECT_EQ(entered.aircraft.start_s, 1.3);
  sim::RunOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-12;
  const sim::RunResult ref = sim::simulate(quiet_escape_system(2.5), from0.motion(), tight);
  const sim::RunResult got = sim::simulate(quiet_escape_system(1.2), entered.motion(), tight);
  const auto ref_rows = by_time(ref.history);
  const sim::HistoryRow& at_T0 = ref_rows.at(1'300'000'000);
  double worst_p = 0.0, worst_v = 0.0, worst_angle = 0.0, worst_w = 0.0, worst_launch = 0.0;
  std::size_t compared = 0;
  for (const auto& row : got.history.rows) {
    const auto it = ref_rows.find(std::llround((row[sim::T] + 1.3) * 1e9));
    if (it == ref_rows.end()) continue;
    const sim::HistoryRow& r = it->second;
    const Vec3 p_got(row[sim::PA1], row[sim::PA2], row[sim::PA3]);
    const Vec3 p_ref(r[sim::PA1] - at_T0[sim::PA1], r[sim::PA2], r[sim::PA3] - at_T0[sim::PA3]);
    const Vec3 v_got(row[sim::DPA1], row[sim::DPA2], row[sim::DPA3]), v_ref(r[sim::DPA1], r[sim::DPA2], r[sim::DPA3]);
    const Vec3 w_got(row[sim::WA1], row[sim::WA2], row[sim::WA3]), w_ref(r[sim::WA1], r[sim::WA2], r[sim::WA3]);
    const Mat3 R_got =
        sim::R_EA_from_angles(row[sim::THAB] * kDegToRad, row[sim::THAV] * kDegToRad, row[sim::THAR] * kDegToRad);
    const Mat3 R_ref =
        sim::R_EA_from_angles(r[sim::THAB] * kDegToRad, r[sim::THAV] * kDegToRad, r[sim::THAR] * kDegToRad);
    worst_p = std::max(worst_p, (p_got - p_ref).norm() / p_ref.norm());
    worst_v = std::max(worst_v, relative(v_got, v_ref));
    worst_angle = std::max(worst_angle, (R_got - R_ref).norm());
    worst_w = std::max(worst_w, (w_got - w_ref).norm());
    if (row[sim::T] == 0.0)
      worst_launch =
          std::max({relative(v_got, v_ref), (R_got - R_ref).norm(), std::abs(p_got.y() - p_ref.y()) / p_ref.y()});
    ++compared;
  }
  EXPECT_GT(compared, 200u);                           // 1.2 s at 0.005 s
  EXPECT_EQ(got.history.rows.front()[sim::PA1], 0.0);  // re-zeroed
  EXPECT_EQ(got.history.rows.front()[sim::PA3], 0.0);
  // At launch, 1e-9 relative (docs/model.md §3); measured 8.3e-15. Over the next 1.2 s both are the
  // integrator's at rtol 1e-12: measured 1.4e-15 (p), 0 (v: DVA = 0 here), 1.1e-14 (R); WA exact
  // (the same rows).
  EXPECT_LT(worst_launch, 1e-9);
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_angle, 1e-9);
  EXPECT_EQ(worst_w, 0.0);
  measured("start 1.3 s on condition 9: launch state vs run from 0, relative", worst_launch);
  measured("start 1.3 s on condition 9: position over 1.2 s, relative", worst_p);
  measured("start 1.3 s on condition 9: velocity over 1.2 s, relative", worst_v);
  measured("start 1.3 s on condition 9: attitude over 1.2 s, |dR|", worst_angle);
}

TEST(Start, SummaryHoldsTheLaunchState) {
  const std::string file = std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-09.yaml";
  for (const std::string start : {"0s", "0.7s"}) {
    SCOPED_TRACE(start);
    const std::vector<std::string> sets{"start=" + start, "TMAX=0.2s"};
    const sim::Scenario s = sim::load_scenario(file, sets);
    const sim::RunResult r = sim::simulate(s.params, s.motion(), sim::RunOptions{});
    const nlohmann::json j = sim::summary_json(s, r);
    const sim::HistoryRow& row = r.history.rows.front();
    EXPECT_EQ(j["start_s"].get<double>(), s.aircraft.start_s);
    const nlohmann::json& a = j["aircraft_at_launch"];
    EXPECT_EQ(a["PA2_ft"].get<double>(), row[sim::PA2]);
    EXPECT_EQ(a["THAV_deg"].get<double>(), row[sim::THAV]);
    EXPECT_EQ(a["THAB_deg"].get<double>(), row[sim::THAB]);
    EXPECT_EQ(a["THAR_deg"].get<double>(), row[sim::THAR]);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(a["DPA_ft_s"][static_cast<std::size_t>(i)].get<double>(), row[static_cast<std::size_t>(sim::DPA1 + i)]);
      EXPECT_EQ(a["WA_deg_s"][static_cast<std::size_t>(i)].get<double>(), row[static_cast<std::size_t>(sim::WA1 + i)]);
    }
    // Without a history (Recording::none) the same numbers come from the motion: 1e-9 relative.
    sim::RunOptions none;
    none.recording = sim::Recording::none;
    const nlohmann::json k = sim::summary_json(s, sim::simulate(s.params, s.motion(), none))["aircraft_at_launch"];
    EXPECT_NEAR(k["PA2_ft"].get<double>(), row[sim::PA2], 1e-9 * row[sim::PA2]);
    EXPECT_NEAR(k["THAR_deg"].get<double>(), row[sim::THAR], 1e-9);
    EXPECT_NEAR(k["WA_deg_s"][0].get<double>(), row[sim::WA1], 1e-9);
  }
}

}  // namespace
}  // namespace tres::verification
