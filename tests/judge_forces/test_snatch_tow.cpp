// The snatch, the steady pull, |GMM2| above thresholds, the DRI on the rail and the
// misalignment angles (docs/model.md §10 item 3) on synthetic tracks with closed-form answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tres/judge/forces.hpp"

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using tres::judge::BodySizes;
using tres::judge::ForceResult;
using tres::judge::judge_forces;
using tres::judge::PoseSample;
using tres::judge::Rules;
using tres::judge::Track;

constexpr double kG = 32.174;

/// A crewman of weight W lb at rest, upright at the aircraft point, the rocket's tie point
/// straight above his harness; from t_s a constant line tension T pulls him up along the line:
/// a = T g / W, so over the window his velocity changes by a·window along the line.
Track step_in_tension(double t_s, double tension_lbf, double weight_lb) {
  Track track;
  const double a = tension_lbf * kG / weight_lb;
  // Samples every 2 ms plus the step's own instant twice (the value before, then the right limit).
  std::vector<double> times;
  for (int k = 0; k <= 100; ++k) times.push_back(0.002 * k);
  times.push_back(t_s);
  std::sort(times.begin(), times.end());
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    PoseSample s;
    s.t_s = t;
    s.p_AR_A = Vector3d(0.0, 1.5 + 10.0 + 1.2, 0.0);                         // tie point 10 ft above the harness
    s.q_AR = Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Vector3d::UnitZ()));  // rocket axis up
    const bool pulled = t > t_s || (t == t_s && k + 1 < times.size() && times[k + 1] > t_s);
    s.v_EM_E = Vector3d(0.0, pulled ? a * (t - t_s) : 0.0, 0.0);
    s.tension_lbf = pulled ? tension_lbf : 0.0;
    s.gees_g = pulled ? tension_lbf / weight_lb : 1.0;
    s.gmm_g = Vector3d(0.0, s.gees_g, 0.0);
    s.gmm2_g = s.gees_g;
    track.samples.push_back(s);
  }
  track.deploy_s = t_s;
  return track;
}

TEST(ForceSnatch, StepInTensionAgainstItsClosedForm) {
  // T = 4000 lbf on 200 lb from t_s = 0.09 s: 20 g, Δv over the 0.06 s window = 20 g0 × 0.06 s
  // = 38.6088 ft/s along the line toward the rocket. Tolerance 1e-9 (all linear between samples).
  const Track track = step_in_tension(0.09, 4000.0, 200.0);
  const ForceResult r = judge_forces(track, BodySizes{}, Rules{});
  ASSERT_TRUE(r.snatch);
  EXPECT_DOUBLE_EQ(r.snatch->t_s, 0.09);
  EXPECT_NEAR(r.snatch->peak_tension_lbf, 4000.0, 1e-9);
  EXPECT_NEAR(r.snatch->peak_g, 20.0, 1e-9);
  EXPECT_NEAR(r.snatch->dv_ft_s, 20.0 * kG * 0.06, 1e-9);
  // The line straight up the aircraft's y axis, the rail 7° aft of it: misaligned by GAMM.
  ASSERT_TRUE(r.misalignment.at_taut_deg);
  EXPECT_NEAR(*r.misalignment.at_taut_deg, 7.0, 1e-9);
  EXPECT_FALSE(r.misalignment.at_emergence_deg);
  // A shorter window sees the same peak and proportionally less Δv.
  Rules short_window;
  short_window.snatch_window_s = 0.02;
  const ForceResult s = judge_forces(track, BodySizes{}, short_window);
  EXPECT_NEAR(s.snatch->dv_ft_s, 20.0 * kG * 0.02, 1e-9);
  // No taut instant: no snatch.
  Track slack = track;
  slack.deploy_s.reset();
  EXPECT_FALSE(judge_forces(slack).snatch);
}

TEST(ForceTow, MeanOfARampAndItsWindow) {
  // GMM2 rising linearly from 2 g at 0 s to 12 g at 1 s; ignition at 0.1 s, TTB 0.03 s, burnout
  // at 0.6 s: the pull is averaged over [0.19, 0.6], where the ramp's mean is its value at the
  // midpoint 0.395 s: 5.95 g; the maxima are at 0.6 s: 8 g. Tolerance 1e-12.
  Track track;
  for (int k = 0; k <= 50; ++k) {
    PoseSample s;
    s.t_s = 0.02 * k;
    s.gmm2_g = 2.0 + 10.0 * s.t_s;
    s.gmm_g = Vector3d(0.0, s.gmm2_g, 0.0);
    s.gees_g = s.gmm2_g;
    track.samples.push_back(s);
  }
  track.ignition_s = 0.1;
  track.burnout_s = 0.6;
  const ForceResult r = judge_forces(track, BodySizes{}, Rules{});
  ASSERT_TRUE(r.tow);
  EXPECT_NEAR(r.tow->from_s, 0.19, 1e-15);
  EXPECT_NEAR(r.tow->to_s, 0.6, 1e-15);
  EXPECT_NEAR(r.tow->mean_gmm2_g, 2.0 + 10.0 * 0.395, 1e-12);
  EXPECT_NEAR(r.tow->max_gmm2_g, 8.0, 1e-12);
  EXPECT_NEAR(r.tow->max_gees, 8.0, 1e-12);
  // Burnout before the pull starts: an empty interval, no tow.
  track.burnout_s = 0.15;
  EXPECT_FALSE(judge_forces(track).tow);
  track.ignition_s.reset();
  EXPECT_FALSE(judge_forces(track).tow);
}

TEST(ForceTimeAbove, AbsoluteGmm2CountsBothSigns) {
  // GMM2 from −30 g to +30 g over 2 s (linear): |GMM2| > X for 2 (1 − X/30) s in all, the two
  // ends of the ramp. Tolerance 1e-12 s.
  Track track;
  for (const double t : {0.0, 0.7, 2.0}) {
    PoseSample s;
    s.t_s = t;
    s.gmm2_g = -30.0 + 30.0 * t;
    s.gmm_g = Vector3d(0.0, s.gmm2_g, 0.0);
    s.gees_g = std::abs(s.gmm2_g);
    track.samples.push_back(s);
  }
  const ForceResult r = judge_forces(track);
  EXPECT_NEAR(r.time_above_gmm2_s[0], 2.0 * (1.0 - 10.0 / 30.0), 1e-12);
  EXPECT_NEAR(r.time_above_gmm2_s[1], 2.0 * (1.0 - 15.0 / 30.0), 1e-12);
  EXPECT_NEAR(r.time_above_gmm2_s[2], 2.0 * (1.0 - 20.0 / 30.0), 1e-12);
}

TEST(ForceDri, OnTheRailStopsAtEmergence) {
  // 1 g until 0.3 s, then a 15 g step: the whole run's DRI sees the overshoot, the rail's
  // (emergence at 0.2 s, before the step) only the steady 1 g. Tolerance 1e-12.
  Track track;
  for (const auto& [t, g] :
       std::vector<std::pair<double, double>>{{0.0, 1.0}, {0.2, 1.0}, {0.3, 1.0}, {0.3, 15.0}, {0.8, 15.0}}) {
    PoseSample s;
    s.t_s = t;
    s.gmm2_g = g;
    s.gmm_g = Vector3d(0.0, g, 0.0);
    s.gees_g = g;
    track.samples.push_back(s);
  }
  track.emergence_s = 0.2;
  const ForceResult r = judge_forces(track);
  EXPECT_GT(r.dri, 18.0);
  EXPECT_NEAR(r.dri_rail.dri, 1.0, 1e-12);
  track.emergence_s.reset();
  EXPECT_DOUBLE_EQ(judge_forces(track).dri_rail.dri, judge_forces(track).dri);
}

TEST(ForceMisalignment, AircraftRotationBetweenLaunchAndEmergence) {
  // The aircraft yaws 90° about its up axis by emergence: the rotation angle is 90°. The line
  // from the harness to the tie point along the rail's axis: 0° at emergence. Tolerance 1e-9°.
  Track track;
  const double gamm = 7.0 * M_PI / 180.0;
  for (int k = 0; k <= 10; ++k) {
    PoseSample s;
    s.t_s = 0.05 * k;
    s.q_EA = Quaterniond(Eigen::AngleAxisd(M_PI / 2.0 * k / 10.0, Vector3d::UnitY()));
    const Vector3d u_A(-std::sin(gamm), std::cos(gamm), 0.0);
    s.q_AR = Quaterniond::FromTwoVectors(Vector3d::UnitX(), u_A);
    s.p_AR_A = Vector3d(0.0, 1.5, 0.0) + (10.0 + 1.2) * u_A;  // tie 10 ft along u from the harness
    track.samples.push_back(s);
  }
  track.emergence_s = 0.5;
  const ForceResult r = judge_forces(track);
  ASSERT_TRUE(r.misalignment.aircraft_rotation_deg);
  EXPECT_NEAR(*r.misalignment.aircraft_rotation_deg, 90.0, 1e-9);
  ASSERT_TRUE(r.misalignment.at_emergence_deg);
  EXPECT_NEAR(*r.misalignment.at_emergence_deg, 0.0, 1e-6);
}

}  // namespace
