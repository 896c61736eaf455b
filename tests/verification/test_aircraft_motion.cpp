// The DVA/WA table integration (docs/model.md §3) in a full simulate() run: constant-rate roll and
// constant-rate pitch with a constant acceleration in A axes, read from the History columns
// PA*, DPA*, THAV, THAB, THAR against the closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "cases.hpp"
#include "integrate.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/simulation.hpp"

namespace tres::verification {
namespace {

using sim::kDegToRad;
using sim::kG0_ft_s2;
using sim::Vec3;

// The escape system must not matter here; it runs, but only the aircraft columns are read.
sim::Parameters quiet_escape_system() {
  sim::Parameters p;
  p.TL = 1000.0;
  p.TBYO = 0.0;
  p.TMAX = 2.0;
  return p;
}

double angle_error_deg(double a, double b) { return std::abs(sim::wrap_pi((a - b) * kDegToRad)) / kDegToRad; }

struct Errors {
  double p = 0.0, v = 0.0, angle = 0.0;
  std::size_t rows = 0;
};

template <class Expected>
Errors compare(const sim::History& h, Expected&& expected) {
  Errors e;
  for (const auto& row : h.rows) {
    const double t = row[sim::T];
    Vec3 p, v;
    double pitch, heading, bank;
    expected(t, p, v, pitch, heading, bank);
    e.p = std::max(e.p, (Vec3(row[sim::PA1], row[sim::PA2], row[sim::PA3]) - p).norm());
    e.v = std::max(e.v, (Vec3(row[sim::DPA1], row[sim::DPA2], row[sim::DPA3]) - v).norm());
    e.angle = std::max({e.angle, angle_error_deg(row[sim::THAV], pitch), angle_error_deg(row[sim::THAB], heading),
                        angle_error_deg(row[sim::THAR], bank)});
    ++e.rows;
  }
  return e;
}

TEST(AircraftTable, ConstantRateRoll) {
  // Heading 0, pitch 0: R_EA = Rx(w t), so a_E = Rx(w t) (0, a, 0) = a (0, cos wt, sin wt) and
  //   v(t) = v0 + (a/w) (0, sin wt, 1 - cos wt),
  //   p(t) = p0 + v0 t + (a/w) (0, (1 - cos wt)/w, t - sin(wt)/w),   THAR = w t.
  const double w = 90.0 * kDegToRad, a = 2.0 * kG0_ft_s2;
  sim::AircraftMotion ac = level_flight();
  ac.pitch_rad = 0.0;
  ac.table = constant_table(Vec3(0.0, a, 0.0), Vec3(w, 0.0, 0.0), 2.0);
  const Vec3 v0 = ac.v_EA_E, p0(0.0, ac.altitude_ft, 0.0);
  const sim::RunResult r = sim::simulate(quiet_escape_system(), ac, sim::RunOptions{});
  const Errors e = compare(r.history, [&](double t, Vec3& p, Vec3& v, double& pitch, double& heading, double& bank) {
    const double s = std::sin(w * t), c = std::cos(w * t);
    v = v0 + a / w * Vec3(0.0, s, 1.0 - c);
    p = p0 + v0 * t + a / w * Vec3(0.0, (1.0 - c) / w, t - s / w);
    pitch = heading = 0.0;
    bank = w * t / kDegToRad;
  });
  EXPECT_GT(e.rows, 400u);  // 2 s at 0.005 s
  EXPECT_NEAR(r.history.rows.back()[sim::T], 2.0, 1e-12);
  // Tolerances 1e-8 ft, 1e-9 ft/s, 1e-9 deg over 2 s and half a turn (RunOptions defaults; the
  // step is set by the rocket and crewman, so the aircraft comes out near rounding: PA2 is
  // 1e4 ft, one ulp 1.8e-12 ft); measured 1.9e-12 ft, 1.9e-12 ft/s, 1.7e-13 deg (rtol 1e-8).
  EXPECT_LT(e.p, 1e-8);
  EXPECT_LT(e.v, 1e-9);
  EXPECT_LT(e.angle, 1e-9);
  measured("constant-rate roll: position PA, ft", e.p);
  measured("constant-rate roll: velocity DPA, ft/s", e.v);
  measured("constant-rate roll: THAV/THAB/THAR, deg", e.angle);
}

TEST(AircraftTable, ConstantRatePitch) {
  // Heading 0, bank 0, pitch from 0: R_EA = Rz(w t); DVA = (b, a, 0) in A, so
  //   a_E = (b cos wt - a sin wt, b sin wt + a cos wt, 0),
  //   v(t) = v0 + (1/w) (b sin wt + a (cos wt - 1), b (1 - cos wt) + a sin wt, 0),
  //   p(t) = p0 + v0 t + (1/w) (b (1 - cos wt)/w + a (sin(wt)/w - t), b (t - sin(wt)/w) + a (1 - cos wt)/w, 0),
  //   THAV = w t (to 60 deg).
  const double w = 30.0 * kDegToRad, a = 2.0 * kG0_ft_s2, b = 10.0;
  sim::AircraftMotion ac = level_flight();
  ac.pitch_rad = 0.0;
  ac.table = constant_table(Vec3(b, a, 0.0), Vec3(0.0, 0.0, w), 2.0);
  const Vec3 v0 = ac.v_EA_E, p0(0.0, ac.altitude_ft, 0.0);
  const sim::RunResult r = sim::simulate(quiet_escape_system(), ac, sim::RunOptions{});
  const Errors e = compare(r.history, [&](double t, Vec3& p, Vec3& v, double& pitch, double& heading, double& bank) {
    const double s = std::sin(w * t), c = std::cos(w * t);
    v = v0 + Vec3(b * s + a * (c - 1.0), b * (1.0 - c) + a * s, 0.0) / w;
    p = p0 + v0 * t + Vec3(b * (1.0 - c) / w + a * (s / w - t), b * (t - s / w) + a * (1.0 - c) / w, 0.0) / w;
    pitch = w * t / kDegToRad;
    heading = bank = 0.0;
  });
  EXPECT_GT(e.rows, 400u);
  // Tolerances as for the roll; measured 1.8e-12 ft, 2.0e-13 ft/s, 9.2e-14 deg (rtol 1e-8).
  EXPECT_LT(e.p, 1e-8);
  EXPECT_LT(e.v, 1e-9);
  EXPECT_LT(e.angle, 1e-9);
  measured("constant-rate pitch: position PA, ft", e.p);
  measured("constant-rate pitch: velocity DPA, ft/s", e.v);
  measured("constant-rate pitch: THAV/THAB/THAR, deg", e.angle);
}

}  // namespace
}  // namespace tres::verification
