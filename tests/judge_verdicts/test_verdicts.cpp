// The verdicts of docs/model.md §10 item 2 on synthetic tracks against the committed aircraft: each
// track is built so that its answer follows from docs/aircraft.md's layout (or from an independent
// brute-force evaluation at the instant where the minimum must fall), with the tolerance and
// the reason beside each bound.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tres/assets/model.hpp"
#include "tres/judge/clearance.hpp"
#include "tres/test_support/brute_force.hpp"

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using tres::judge::AircraftSurfaces;
using tres::judge::BodySizes;
using tres::judge::ClearanceResult;
using tres::judge::Horizon;
using tres::judge::kFuselage;
using tres::judge::kJudgedParts;
using tres::judge::PoseSample;
using tres::judge::Rules;
using tres::judge::Track;

const AircraftSurfaces& surfaces() {
  static const AircraftSurfaces s(tres::assets::load_aircraft());
  return s;
}

// The model's positions are float32 rounded to 1e-6 ft (assets/README.md).
constexpr double kModelTol = 2e-6;
// The conservative advancement's stated accuracy: a minimum at most 0.05 ft above the true one.
constexpr double kSweepTol = 0.05;
constexpr double kDt = 0.005;  // the history's output interval

/// A path through waypoints (time, CG in A), upright (m2 = A's y), sampled every kDt and at
/// every waypoint; the rocket 11.7 ft above him, the line between.
struct Waypoint {
  double t_s;
  Vector3d p_AM_A;
};
Track path_track(const std::vector<Waypoint>& w, double emergence_s) {
  Track track;
  const auto add = [&](double t, const Vector3d& p) {
    PoseSample s;
    s.t_s = t;
    s.p_AM_A = p;
    s.q_AR = Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Vector3d::UnitZ()));
    s.p_AR_A = p + Vector3d(0.0, 1.5 + 10.0 + 1.2, 0.0);
    track.samples.push_back(s);
  };
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const double t0 = w[k].t_s;
    const double t1 = w[k + 1].t_s;
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / kDt - 1e-9)));
    for (int i = 0; i < n; ++i) {
      const double f = static_cast<double>(i) / n;
      add(t0 + f * (t1 - t0), w[k].p_AM_A + f * (w[k + 1].p_AM_A - w[k].p_AM_A));
    }
  }
  add(w.back().t_s, w.back().p_AM_A);
  track.emergence_s = emergence_s;
  // The box exit, as the simulation would locate it: the CG's first crossing of the grown
  // box's face after emergence, on the straight stretches between samples.
  Eigen::AlignedBox3d box = surfaces().bounds_ft();
  box.min().array() -= BodySizes{}.box_margin_ft;
  box.max().array() += BodySizes{}.box_margin_ft;
  for (std::size_t i = 0; i + 1 < track.samples.size(); ++i) {
    const auto& a = track.samples[i];
    const auto& b = track.samples[i + 1];
    if (b.t_s < emergence_s || !box.contains(a.p_AM_A) || box.contains(b.p_AM_A)) continue;
    double lo = 0.0;
    double hi = 1.0;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (box.contains(Vector3d(a.p_AM_A + mid * (b.p_AM_A - a.p_AM_A))) ? lo : hi) = mid;
    }
    track.box_exit_s = a.t_s + hi * (b.t_s - a.t_s);
    break;
  }
  return track;
}

/// The crewman's capsule axis (feet, head) for an upright CG at p.
std::pair<Vector3d, Vector3d> upright(const Vector3d& p) {
  const BodySizes b;
  return {p - b.feet_ft * Vector3d::UnitY(), p + b.head_ft * Vector3d::UnitY()};
}

std::size_t part_index(std::string_view name) {
  for (std::size_t i = 0; i < kJudgedParts.size(); ++i) {
    if (kJudgedParts[i] == name) return i;
  }
  return kJudgedParts.size();
}

// At emergence his feet are at the rim, HTSTR = 0.5 ft: the CG HMF = 3.5 ft above it.
constexpr double kCgAtRim = 4.0;
constexpr double kEmergence = 0.26;

TEST(JudgeVerdicts, StraightUpAt100FtPerSecond) {
  // Egress when his feet reach HTSTR + CHIMNEY_HEIGHT = 6.5 ft: 6 ft at 100 ft/s after
  // emergence. The nearest part but the fuselage is met at egress (every part lies below
  // y = 6.5 and he only rises), so the miss distance is the brute-force distance of the
  // capsule there (within the sweep's 0.05 ft).
  const Track track =
      path_track({{kEmergence, {0, kCgAtRim, 0}}, {kEmergence + 0.3, {0, kCgAtRim + 30.0, 0}}}, kEmergence);
  const ClearanceResult r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, Rules{});
  ASSERT_TRUE(r.egress_s);
  EXPECT_NEAR(*r.egress_s, kEmergence + 6.0 / 100.0, 1e-3);
  const auto [feet, head] = upright({0, kCgAtRim + 6.0, 0});
  const auto expected = tres::test_support::capsule_brute_force(
      surfaces(), feet, head, 0.75, tres::judge::kAllParts & ~tres::judge::part_bit(kFuselage));
  ASSERT_TRUE(r.miss);
  EXPECT_NEAR(r.miss->at.distance_ft, expected.distance_ft, kSweepTol);
  EXPECT_GE(r.miss->at.distance_ft, expected.distance_ft - 1e-9);       // never below the true minimum
  EXPECT_EQ(r.miss->at.part.rfind("wing_", 0), 0U) << r.miss->at.part;  // the wing roots, below him
  EXPECT_NEAR(r.miss->t_s, *r.egress_s, 2e-3);
  ASSERT_TRUE(r.envelope_ft);
  EXPECT_GT(*r.envelope_ft, 0.0);
  EXPECT_TRUE(r.clear);
  // Before egress, the cockpit: the opening's half-width 1.25 ft less the radius at emergence.
  ASSERT_TRUE(r.egress_clearance_ft);
  EXPECT_NEAR(*r.egress_clearance_ft, 0.5, 1e-3);
  // Every part has its minimum after egress; none is a strike.
  for (std::size_t i = 0; i < kJudgedParts.size(); ++i) {
    ASSERT_TRUE(r.parts[i]) << kJudgedParts[i];
    EXPECT_GT(r.parts[i]->at.distance_ft, 0.0) << kJudgedParts[i];
  }
  EXPECT_FALSE(r.recontact);
}

TEST(JudgeVerdicts, OverTheFinAtAKnownHeight) {
  // Up out of the cockpit, then carried straight aft with his feet h = 2 ft above the fin tip
  // (y = 6.5): the tail clearance is h − r at the instant his CG passes x = −22.5, and the
  // miss distance is the same, on the fin (its top is flat at y = 6.5 over the tip chord).
  constexpr double h = 2.0;
  const double y_cg = 6.5 + h + 3.5;
  const Track track = path_track(
      {{kEmergence, {0, kCgAtRim, 0}}, {kEmergence + 0.1, {0, y_cg, 0}}, {kEmergence + 1.1, {-50.0, y_cg, 0}}},
      kEmergence);
  const ClearanceResult r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, Rules{});
  ASSERT_TRUE(r.tail_clearance_ft);
  EXPECT_NEAR(*r.tail_clearance_ft, h - 0.75, kModelTol);
  ASSERT_TRUE(r.miss);
  EXPECT_EQ(r.miss->at.part, "fin");
  EXPECT_NEAR(r.miss->at.distance_ft, h - 0.75, kSweepTol);
  EXPECT_TRUE(r.clear);
  ASSERT_TRUE(r.parts[part_index("fin")]);
  EXPECT_DOUBLE_EQ(r.parts[part_index("fin")]->at.distance_ft, r.miss->at.distance_ft);
}

TEST(JudgeVerdicts, DescentOutboardOfTheLeftTipIsAMissOnTheLeftWing) {
  // Straight down through the wing's plane 5 ft outboard of the left tip (z = −25): the miss
  // is 5 ft less the radius, to the tip's face, and his CG stays outside the hull.
  const double z = -30.0;
  const Track track = path_track({{0.0, {0, 8, z}}, {1.0, {0, -22, z}}}, 0.0);
  const ClearanceResult r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, Rules{});
  ASSERT_TRUE(r.miss);
  EXPECT_EQ(r.miss->at.part, "wing_left");
  EXPECT_NEAR(r.miss->at.distance_ft, 5.0 - 0.75, kSweepTol + kModelTol);
  ASSERT_TRUE(r.envelope_ft);
  EXPECT_GT(*r.envelope_ft, 4.0);  // at least 5 ft outboard of every hull point at |z| <= 25
  EXPECT_FALSE(*r.envelope_ft < 0.0);
  EXPECT_TRUE(r.clear);
}

TEST(JudgeVerdicts, DescentInboardOfTheLeftTipStrikesTheLeftWing) {
  const double z = -22.0;
  const Track track = path_track({{0.0, {0, 8, z}}, {1.0, {0, -22, z}}}, 0.0);
  const ClearanceResult r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, Rules{});
  EXPECT_FALSE(r.clear);
  ASSERT_TRUE(r.strike);
  EXPECT_EQ(r.strike->at.part, "wing_left");
  EXPECT_LT(r.strike->at.distance_ft, -0.75);  // the axis passes through the wing
  ASSERT_TRUE(r.miss);
  EXPECT_EQ(r.miss->at.part, "wing_left");
}

TEST(JudgeVerdicts, ADipInsideTheEnvelopeThatTouchesNothing) {
  // Down between the wing's trailing edge and the tailplane, outboard of the tailplane's tip,
  // and back up: nothing is near (the miss distance is large), yet his CG passes inside the
  // aircraft's convex outline. The envelope figure is checked against the hull's own distance
  // at the dip's lowest point, where the CG is deepest inside.
  const Vector3d low(-13.0, -1.0, -10.0);
  const Track track = path_track({{0.0, {-13.0, 9.0, -10.0}}, {0.5, low}, {1.0, {-13.0, 30.0, -10.0}}}, 0.0);
  const ClearanceResult r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, Rules{});
  ASSERT_TRUE(r.envelope_ft);
  ASSERT_TRUE(r.miss);
  const double depth = surfaces().hull().signed_distance(low);
  ASSERT_LT(depth, -0.5) << "the dip must go inside the hull for this test to mean anything";
  EXPECT_LT(*r.envelope_ft, 0.0);
  EXPECT_LE(*r.envelope_ft, depth + 1e-9);
  EXPECT_GT(r.miss->at.distance_ft, 2.0);
  EXPECT_TRUE(r.clear);
}

TEST(JudgeVerdicts, SweptSidewaysAtRimHeightLeavesByTheSideAndStrikes) {
  // Carried sideways at 40 ft/s with his feet at the rim: the capsule ploughs into the
  // fuselage's top (a strike), and he leaves the chimney by its side when his axis passes
  // z = 1.25 + r = 2.0 ft, 0.05 s after emergence.
  const Track track = path_track({{kEmergence, {0, kCgAtRim, 0}}, {kEmergence + 0.5, {0, kCgAtRim, 20.0}}}, kEmergence);
  const ClearanceResult r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, Rules{});
  ASSERT_TRUE(r.egress_s);
  EXPECT_NEAR(*r.egress_s, kEmergence + 2.0 / 40.0, 1e-6);
  EXPECT_FALSE(r.clear);
  ASSERT_TRUE(r.strike);
  EXPECT_LT(r.strike->at.distance_ft, 0.0);
}

TEST(JudgeVerdicts, FallingBackIntoTheCockpitIsNoEgress) {
  // Up 2 ft (his feet still below the chimney's top) and back down the rail's line: the chimney
  // has no floor, so he never leaves it; miss, per-part minima and envelope stay null.
  const Track track = path_track(
      {{kEmergence, {0, kCgAtRim, 0}}, {kEmergence + 0.2, {0, kCgAtRim + 2.0, 0}}, {kEmergence + 0.5, {0, 1.0, 0}}},
      kEmergence);
  const ClearanceResult r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, Rules{});
  EXPECT_FALSE(r.egress_s);
  EXPECT_FALSE(r.miss);
  EXPECT_FALSE(r.envelope_ft);
  for (const auto& p : r.parts) EXPECT_FALSE(p);
  ASSERT_TRUE(r.strike);                            // the strike test alone speaks, over the whole window
  EXPECT_LE(r.strike->at.distance_ft, 0.5 + 1e-3);  // no better than the rim at emergence
}

TEST(JudgeVerdicts, AReEntryAfterTheBoxExitIsARecontact) {
  // Straight up out of the grown box (its top is the fin's 6.5 ft + 10 ft), across above the
  // tail, and down onto the fin (his feet stop 1.75 ft above the fuselage's tail): with the default horizon the first window is clean and the
  // fin strike is a late-strike recontact at the instant his CG re-enters the box; with
  // JUDGE_HORIZON end the same strike fails the run.
  const double top = surfaces().bounds_ft().max().y() + 10.0;
  const Track track =
      path_track({{0.0, {0, kCgAtRim, 0}}, {0.3, {0, 30.0, 0}}, {0.8, {-23.6, 30.0, 0}}, {1.3, {-23.6, 6.0, 0}}}, 0.0);
  ASSERT_TRUE(track.box_exit_s);
  ClearanceResult r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, Rules{});
  EXPECT_TRUE(r.clear);
  ASSERT_TRUE(r.recontact);
  // The CG crosses y = top on the last straight stretch, linear in time between its samples.
  EXPECT_NEAR(r.recontact->t_s, 0.8 + 0.5 * (30.0 - top) / 24.0, 1e-9);
  EXPECT_TRUE(r.recontact->late_strike);
  EXPECT_EQ(r.recontact->least.at.part, "fin");
  EXPECT_NEAR(*r.window_end_s, *track.box_exit_s, 1e-12);
  Rules to_end;
  to_end.horizon = Horizon::end;
  r = tres::judge::judge_clearance(surfaces(), track, BodySizes{}, to_end);
  EXPECT_FALSE(r.clear);
  ASSERT_TRUE(r.strike);
  EXPECT_EQ(r.strike->at.part, "fin");
  EXPECT_NEAR(*r.window_end_s, track.samples.back().t_s, 1e-12);
}

TEST(JudgeVerdicts, ALineThroughThePropellerDiscIsFouled) {
  // The rocket ahead of the propeller disc and the crewman behind it: the line pierces the disc.
  // The same line beside the disc is not fouled.
  const auto make = [](double z) {
    Track track;
    for (int k = 0; k <= 20; ++k) {
      PoseSample s;
      s.t_s = 0.01 * k;
      s.p_AM_A = {0.0, 30.0, z};
      s.p_AR_A = {20.0, 0.0, z};
      s.q_AR = Quaterniond(Eigen::AngleAxisd(0.0, Vector3d::UnitZ()));
      track.samples.push_back(s);
    }
    track.deploy_s = 0.0;
    return track;
  };
  // Tie point (18.8, 0, z), harness (0, 31.5, z): at z = 30 the line passes outboard of
  // everything.
  EXPECT_FALSE(tres::judge::judge_clearance(surfaces(), make(30.0), BodySizes{}, Rules{}).line_fouled);
  // With the harness at (0, −1.5, 0) the line crosses the disc's plane x = 12.5 at y ≈ −0.5,
  // its centre.
  Track low = make(0.0);
  for (auto& s : low.samples) s.p_AM_A = {0.0, -3.0, 0.0};
  EXPECT_TRUE(tres::judge::judge_clearance(surfaces(), low, BodySizes{}, Rules{}).line_fouled);
}

TEST(JudgeVerdicts, ChimneyBounds) {
  const BodySizes b;
  const Rules rules;
  // On the centre line below the top: inside; just above the top: out.
  EXPECT_TRUE(tres::judge::segment_in_chimney({0, 0.5, 0}, {0, 6.5, 0}, b, rules));
  EXPECT_FALSE(tres::judge::segment_in_chimney({0, 6.5 + 1e-9, 0}, {0, 12.5, 0}, b, rules));
  // Far below (no floor): inside.
  EXPECT_TRUE(tres::judge::segment_in_chimney({0, -100, 0}, {0, -94, 0}, b, rules));
  // Beside the opening grown by r: z = 1.25 + 0.75.
  EXPECT_TRUE(tres::judge::segment_in_chimney({0, 1, 2.0}, {0, 7, 2.0}, b, rules));
  EXPECT_FALSE(tres::judge::segment_in_chimney({0, 1, 2.0 + 1e-9}, {0, 7, 2.0 + 1e-9}, b, rules));
  // A segment crossing the chimney diagonally from outside to outside is inside.
  EXPECT_TRUE(tres::judge::segment_in_chimney({-6, 3, 0}, {6, 3, 0}, b, rules));
}

}  // namespace
