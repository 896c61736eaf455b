// The clearance judgement (docs/model.md §10 item 2) against the committed aircraft model: the exact
// primitives against sampling, hand-placed capsules whose distances are known by construction
// from docs/aircraft.md's layout, the tree against brute force, and whole synthetic tracks.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "../../judge/src/geometry_bvh.hpp"
#include "tres/assets/model.hpp"
#include "tres/judge/clearance.hpp"
#include "tres/test_support/brute_force.hpp"

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using tres::judge::AircraftSurfaces;
using tres::judge::Proximity;

// The model's positions are float32 rounded to 1e-6 ft (assets/README.md): distances built
// from docs/aircraft.md's round numbers hold to this.
constexpr double kModelTol = 2e-6;
constexpr double kRadius = 0.75;  // CREW_RADIUS

const AircraftSurfaces& surfaces() {
  static const AircraftSurfaces s(tres::assets::load_aircraft());
  return s;
}

double wing_tip_y() { return -3.5 + 19.0 * std::tan(6.0 * M_PI / 180.0); }

// ---------------------------------------------------------------------------------------------
// Primitives

TEST(ClearancePrimitives, SegmentTriangleDistanceMatchesSampling) {
  namespace g = tres::judge::geometry;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto rnd = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  double worst_gap = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const g::Triangle t{rnd(), rnd(), rnd()};
    const Vector3d p0 = 1.5 * rnd();
    const Vector3d p1 = (trial % 5 == 0) ? p0 : Vector3d(1.5 * rnd());  // some degenerate segments
    const g::Closest exact = g::segment_triangle(p0, p1, t);
    // The closest points realise the distance.
    EXPECT_NEAR((exact.on_seg - exact.on_tri).norm(), exact.dist, 1e-12);
    // Sampling gives an upper bound; the exact value can be below it by at most the sampling
    // resolution (half the segment step plus the triangle grid's step).
    constexpr int kSeg = 200;
    constexpr int kTri = 60;
    double sampled = 1e300;
    for (int i = 0; i <= kSeg; ++i) {
      const Vector3d p = p0 + (p1 - p0) * (static_cast<double>(i) / kSeg);
      for (int a = 0; a <= kTri; ++a) {
        for (int b = 0; a + b <= kTri; ++b) {
          const Vector3d q =
              t.a + (t.b - t.a) * (static_cast<double>(a) / kTri) + (t.c - t.a) * (static_cast<double>(b) / kTri);
          sampled = std::min(sampled, (p - q).norm());
        }
      }
    }
    const double resolution =
        0.5 * (p1 - p0).norm() / kSeg + std::max({(t.b - t.a).norm(), (t.c - t.a).norm(), (t.c - t.b).norm()}) / kTri;
    EXPECT_LE(exact.dist, sampled + 1e-12) << trial;
    EXPECT_GE(exact.dist, sampled - resolution) << trial;
    worst_gap = std::max(worst_gap, sampled - exact.dist);
  }
  RecordProperty("worst_sampling_gap_ft", std::to_string(worst_gap));
}

// ---------------------------------------------------------------------------------------------
// Hand-placed capsules, distances by construction (docs/aircraft.md positions)

TEST(ClearanceHandPlaced, WingTipClearTouchingAndPenetrating) {
  const double y = wing_tip_y();  // the tip section's chord plane; the tip cap is the plane z = 25
  Proximity p = surfaces().capsule({-1.0, y, 27.0}, {1.0, y, 27.0}, kRadius);
  EXPECT_EQ(p.part, "wing_right");
  EXPECT_NEAR(p.distance_ft, 2.0 - kRadius, kModelTol);
  p = surfaces().capsule({-1.0, y, 25.0 + kRadius}, {1.0, y, 25.0 + kRadius}, kRadius);
  EXPECT_NEAR(p.distance_ft, 0.0, kModelTol);  // touching
  // Axis 0.1 ft into the tip (thinner than the tip's half-thickness, ~0.2 ft there): depth 0.1.
  p = surfaces().capsule({0.0, y, 26.0}, {0.0, y, 24.9}, kRadius);
  EXPECT_EQ(p.part, "wing_right");
  EXPECT_NEAR(p.distance_ft, -0.1 - kRadius, kModelTol);
  EXPECT_NEAR(p.on_body_A.z(), 24.9, 1e-6);  // the deepest point is the inner end
  // The left half is the right one's mirror image: the same distances beyond z = -25.
  p = surfaces().capsule({-1.0, y, -27.0}, {1.0, y, -27.0}, kRadius);
  EXPECT_EQ(p.part, "wing_left");
  EXPECT_NEAR(p.distance_ft, 2.0 - kRadius, kModelTol);
  p = surfaces().capsule({0.0, y, -26.0}, {0.0, y, -24.9}, kRadius);
  EXPECT_EQ(p.part, "wing_left");
  EXPECT_NEAR(p.distance_ft, -0.1 - kRadius, kModelTol);
}

TEST(ClearanceHandPlaced, FinTop) {
  // Above the fin's flat top (y = 6.5, chord x -22.5 to -24.85), 1.5 ft up.
  Proximity p = surfaces().capsule({-23.0, 8.0, 0.0}, {-24.0, 8.0, 0.0}, kRadius);
  EXPECT_EQ(p.part, "fin");
  EXPECT_NEAR(p.distance_ft, 1.5 - kRadius, kModelTol);
  p = surfaces().capsule({-23.0, 6.5 + kRadius, 0.0}, {-24.0, 6.5 + kRadius, 0.0}, kRadius);
  EXPECT_NEAR(p.distance_ft, 0.0, kModelTol);
  // Down through the top by 0.05 ft (less than the fin's half-thickness there): depth 0.05.
  p = surfaces().capsule({-23.5, 8.0, 0.0}, {-23.5, 6.45, 0.0}, kRadius);
  EXPECT_EQ(p.part, "fin");
  EXPECT_NEAR(p.distance_ft, -0.05 - kRadius, kModelTol);
}

TEST(ClearanceHandPlaced, TailplaneTip) {
  // Beyond the right tip (z = 8.5, chord x -22.0 to -24.5, y = -0.5), 1 ft out.
  const Proximity p = surfaces().capsule({-23.0, -0.5, 9.5}, {-24.0, -0.5, 9.5}, kRadius);
  EXPECT_EQ(p.part, "tailplane_right");
  EXPECT_NEAR(p.distance_ft, 1.0 - kRadius, kModelTol);
}

TEST(ClearanceHandPlaced, PropellerDiscHasNoThickness) {
  // 1 ft ahead of the disc (plane x = 12.5), 4 ft above its centre (12.5, -0.5, 0).
  Proximity p = surfaces().capsule({13.5, 3.5, -1.0}, {13.5, 3.5, 1.0}, kRadius);
  EXPECT_EQ(p.part, "propeller");
  EXPECT_NEAR(p.distance_ft, 1.0 - kRadius, kModelTol);
  // Through the disc: the axis meets it, no depth: distance = -radius.
  p = surfaces().capsule({12.0, 3.5, 0.3}, {13.0, 3.5, 0.3}, kRadius);
  EXPECT_EQ(p.part, "propeller");
  EXPECT_NEAR(p.distance_ft, -kRadius, 1e-9);
  EXPECT_NEAR(p.on_aircraft_A.x(), 12.5, kModelTol);
}

TEST(ClearanceHandPlaced, FuselageTailEnd) {
  // 1 ft behind the flat tail end (x = -24.85), at its lower half.
  const Proximity p = surfaces().capsule({-25.85, -1.0, -0.2}, {-25.85, -1.0, 0.2}, kRadius);
  EXPECT_EQ(p.part, "fuselage");
  EXPECT_NEAR(p.distance_ft, 1.0 - kRadius, kModelTol);
}

TEST(ClearanceHandPlaced, CockpitWellFloorPenetration) {
  // Down the open cockpit into its floor (y = -2.5) by 0.1 ft.
  const Proximity p = surfaces().capsule({-1.0, -1.0, 0.0}, {-1.0, -2.6, 0.0}, kRadius);
  EXPECT_EQ(p.part, "fuselage");
  EXPECT_NEAR(p.distance_ft, -0.1 - kRadius, kModelTol);
}

TEST(ClearanceHandPlaced, RisingStraightUpThroughTheCockpitIsClear) {
  // A vertical capsule on the centre line: the nearest structure is the opening's side walls at
  // |z| = 1.25 while its lower end is below the rim (y = 0.5), so the clearance is 0.5 ft.
  for (double y_low = -1.0; y_low <= 8.0; y_low += 0.25) {
    const Proximity p = surfaces().capsule({-1.0, y_low, 0.0}, {-1.0, y_low + 6.0, 0.0}, kRadius);
    if (y_low <= 0.5) {
      EXPECT_EQ(p.part, "fuselage") << y_low;
      EXPECT_NEAR(p.distance_ft, 1.25 - kRadius, kModelTol) << y_low;
    } else {
      EXPECT_GT(p.distance_ft, 1.25 - kRadius) << y_low;
    }
  }
}

TEST(ClearanceHandPlaced, SegmentWhollyInsideTheCowl) {
  // A segment inside the engine cowl, meeting no surface: penetration all the same, as deep as
  // its deepest point. Reference: the depths of 1001 points along it (each a zero-length
  // query), good to half their 0.001 ft spacing since depth is 1-Lipschitz.
  const Vector3d a(8.0, -0.5, -0.5);
  const Vector3d b(8.0, -0.5, 0.5);
  const Proximity seg = surfaces().capsule(a, b, kRadius);
  EXPECT_EQ(seg.part, "fuselage");
  double deepest = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const Vector3d p = a + (b - a) * (k / 1000.0);
    deepest = std::min(deepest, surfaces().capsule(p, p, 0.0).distance_ft);
  }
  EXPECT_LT(deepest, -2.0);  // the cowl's radius is 2.5 ft, less the polygon's sag
  EXPECT_LE(seg.distance_ft, deepest - kRadius + 1e-9);
  EXPECT_GE(seg.distance_ft, deepest - kRadius - 0.0005);
}

TEST(ClearanceHandPlaced, CanopyIsNotJudged) {
  // Where the canopy would be (x -1, y 2.5 is inside its bubble), only the open cockpit counts.
  const Proximity p = surfaces().capsule({-1.0, 2.0, 0.0}, {-1.0, 2.6, 0.0}, 0.0);
  EXPECT_GT(p.distance_ft, 1.0);
}

// ---------------------------------------------------------------------------------------------
// Tree against brute force

TEST(ClearanceBvh, AgreesWithBruteForceOnRandomPoses) {
  std::mt19937_64 rng(2024);
  Eigen::AlignedBox3d box = surfaces().bounds_ft();
  box.min().array() -= 2.0;
  box.max().array() += 2.0;
  std::uniform_real_distribution<double> ux(box.min().x(), box.max().x());
  std::uniform_real_distribution<double> uy(box.min().y(), box.max().y());
  std::uniform_real_distribution<double> uz(box.min().z(), box.max().z());
  std::normal_distribution<double> n01;
  int penetrating = 0;
  int inside_segment = 0;
  double worst = 0.0;
  constexpr int kPoses = 2500;
  for (int i = 0; i < kPoses; ++i) {
    // Crewman capsules mostly; every fourth a rocket, every fourth a line (radius 0, longer).
    const double length = i % 4 == 1 ? 2.36 : (i % 4 == 3 ? 12.0 : 6.0);
    const double radius = i % 4 == 1 ? 0.2 : (i % 4 == 3 ? 0.0 : kRadius);
    Vector3d c(ux(rng), uy(rng), uz(rng));
    if (i % 3 == 0) c.z() *= 0.15;  // a third near the centre line, where the parts crowd
    const Vector3d d = Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    const Vector3d p0 = c - 0.5 * length * d;
    const Vector3d p1 = c + 0.5 * length * d;
    const Proximity fast = surfaces().capsule(p0, p1, radius);
    const Proximity slow = tres::test_support::capsule_brute_force(surfaces(), p0, p1, radius);
    ASSERT_NEAR(fast.distance_ft, slow.distance_ft, 1e-9) << i << " at " << c.transpose();
    EXPECT_EQ(fast.part, slow.part) << i;
    worst = std::max(worst, std::abs(fast.distance_ft - slow.distance_ft));
    if (slow.distance_ft < -radius - 1e-9) ++penetrating;
    if (slow.distance_ft < -radius - 0.5) ++inside_segment;
  }
  // The sample must exercise the inside logic, not only clear poses.
  EXPECT_GT(penetrating, 100);
  EXPECT_GT(inside_segment, 10);
  std::ostringstream msg;
  msg << std::scientific << worst;
  RecordProperty("worst_difference_ft", msg.str());
}

TEST(ClearanceBvh, NearestDistanceIsTheBruteForceMinimumToTheBit) {
  // The walk prunes by lower bounds (node boxes and spheres, each triangle's box, the hinted
  // triangle of the last query) and never changes a distance: the least of the per-triangle
  // distances is the same double whichever triangles the bounds let it skip. Short moving
  // sequences make the hint matter; a cutoff must give the same answer when the answer is below
  // it and none when it is not.
  namespace g = tres::judge::geometry;
  const tres::assets::Model model = tres::assets::load_aircraft();
  std::mt19937_64 rng(77);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int queries = 0;
  int cut = 0;
  for (const std::string_view name : tres::judge::kJudgedParts) {
    const tres::assets::MeshPart* part = model.find(std::string(name));
    ASSERT_NE(part, nullptr) << name;
    std::vector<g::Triangle> tris;
    for (const auto& t : part->triangles)
      tris.push_back({part->positions_ft[t[0]], part->positions_ft[t[1]], part->positions_ft[t[2]]});
    const g::TriangleBvh tree(std::move(tris));
    Eigen::AlignedBox3d box = tree.bounds();
    box.min().array() -= 1.5;
    box.max().array() += 1.5;
    for (int run = 0; run < 40; ++run) {
      const Vector3d lo = box.min();
      const Vector3d size = box.sizes();
      Vector3d c = lo + Vector3d(u01(rng), u01(rng), u01(rng)).cwiseProduct(size);
      Vector3d d = Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
      const double length = std::array{0.0, 2.36, 6.0, 12.0}[static_cast<std::size_t>(run % 4)];
      const Vector3d drift = 0.05 * Vector3d(n01(rng), n01(rng), n01(rng));
      for (int step = 0; step < 12; ++step, ++queries) {
        c += drift;
        d = (d + 0.02 * Vector3d(n01(rng), n01(rng), n01(rng))).normalized();
        const Vector3d p0 = c - 0.5 * length * d;
        const Vector3d p1 = c + 0.5 * length * d;
        const g::Closest slow = tres::test_support::nearest_to_segment_brute(tree, p0, p1);
        const g::Closest fast = tree.nearest_to_segment(p0, p1);
        ASSERT_EQ(fast.dist, slow.dist) << name << " run " << run << " step " << step;
        // A cutoff just above the answer, and at it (nothing is strictly nearer).
        const double above = slow.dist + 1e-6;
        EXPECT_EQ(tree.nearest_to_segment(p0, p1, above).dist, slow.dist) << name << " run " << run;
        if (slow.dist > 0.0) {
          ++cut;
          EXPECT_EQ(tree.nearest_to_segment(p0, p1, slow.dist).dist, std::numeric_limits<double>::infinity())
              << name << " run " << run;
        }
      }
    }
  }
  EXPECT_EQ(queries, 7 * 40 * 12);
  EXPECT_GT(cut, 1000);  // most segments miss the surface
}

TEST(ClearanceBvh, APiercingJustOutsideAnEdgeIsFoundAtEveryQuery) {
  // segment_hits_triangle takes a crossing up to kBaryEps outside the edges as a piercing, at
  // distance 0, although the segment passes 1e-11 ft outside the triangle and its box. The
  // second query starts from that triangle as its hint (distance 0): no bound of the box may
  // then prune it (the walk once returned none). The second triangle makes the leaf's box loose.
  namespace g = tres::judge::geometry;
  const g::TriangleBvh tree(
      {{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}, {{-1.0, 0.0, 5.0}, {0.0, 0.0, 5.0}, {0.0, 1.0, 5.0}}});
  const Vector3d p0(-1e-11, 0.5, -1.0);
  const Vector3d p1(-1e-11, 0.5, 1.0);
  ASSERT_EQ(tres::test_support::nearest_to_segment_brute(tree, p0, p1).dist, 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(tree.nearest_to_segment(p0, p1).dist, 0.0) << "query " << k;
}

// ---------------------------------------------------------------------------------------------
// Whole tracks

constexpr double kGamm = 7.0 * M_PI / 180.0;

tres::judge::PoseSample sample_at(double t, const Vector3d& p_AM, const Quaterniond& q_AM) {
  tres::judge::PoseSample s;
  s.t_s = t;
  s.p_AM_A = p_AM;
  s.q_AM = q_AM;
  // The rocket 10 ft above him along m2, its nose up; the line between.
  s.q_AR = q_AM * Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Vector3d::UnitZ()));
  s.p_AR_A = p_AM + q_AM * Vector3d(0.0, 1.5 + 10.0 + 1.2, 0.0);
  return s;
}

/// Straight up the rail (GAMM aft of vertical) and on along it: emergence at 0.26 s.
tres::judge::Track straight_up() {
  tres::judge::Track track;
  const Vector3d u_A(-std::sin(kGamm), std::cos(kGamm), 0.0);
  const Quaterniond q(Eigen::AngleAxisd(kGamm, Vector3d::UnitZ()));  // m2 = u_A
  const double t_e = 0.26;
  const double a = 2.0 * 4.0 / (t_e * t_e);
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.005 * k;
    const double s = t <= t_e ? 0.5 * a * t * t : 4.0 + a * t_e * (t - t_e);
    track.samples.push_back(sample_at(t, s * u_A, q));
  }
  track.emergence_s = t_e;
  track.release_s = 0.8;
  track.deploy_s = 0.09;
  return track;
}

TEST(ClearanceTrack, StraightUpOutOfTheCockpitIsClear) {
  const tres::judge::Track track = straight_up();
  const auto r = tres::judge::judge_clearance(surfaces(), track, tres::judge::BodySizes{});
  EXPECT_TRUE(r.clear);
  ASSERT_TRUE(r.strike.has_value());
  // At emergence his feet are at the rim's height on the centre line: 1.25 ft from the
  // opening's side walls, less the radius.
  EXPECT_EQ(r.strike->at.part, "fuselage");
  EXPECT_NEAR(r.strike->at.distance_ft, 0.5, kModelTol);
  EXPECT_NEAR(r.strike->t_s, 0.26, 1e-9);
  ASSERT_TRUE(r.rocket.has_value());
  ASSERT_TRUE(r.line.has_value());
  EXPECT_GT(r.rocket->at.distance_ft, 5.0);
  EXPECT_GT(r.line->at.distance_ft, 1.0);
  EXPECT_LE(r.line->t_s, 0.8 + 1e-12);
}

/// Upright, carried straight aft at height y and span station z, 40 ft/s.
tres::judge::Track swept_aft(double y, double z, double x0, double dt) {
  tres::judge::Track track;
  for (int k = 0; x0 - 40.0 * dt * k > -45.0; ++k) {
    track.samples.push_back(sample_at(dt * k, {x0 - 40.0 * dt * k, y, z}, Quaterniond::Identity()));
  }
  track.emergence_s = 0.0;
  return track;
}

TEST(ClearanceTrack, SweptAftIntoTheFinIsNotClear) {
  // CG 6 ft up on the centre line: his capsule (y 2.5 to 8.5) clears the fuselage's top
  // (<= 1.3 ft) and passes through the fin (top at 6.5).
  const auto r = tres::judge::judge_clearance(surfaces(), swept_aft(6.0, 0.0, -6.0, 0.005), tres::judge::BodySizes{});
  EXPECT_FALSE(r.clear);
  ASSERT_TRUE(r.strike.has_value());
  EXPECT_EQ(r.strike->at.part, "fin");
  EXPECT_LT(r.strike->at.distance_ft, -kRadius);  // the axis itself inside the fin
  EXPECT_GT(r.strike->at.on_aircraft_A.x(), -24.85 - kModelTol);
  EXPECT_LT(r.strike->at.on_aircraft_A.x(), -19.0);
}

TEST(ClearanceTrack, SweptAftIntoTheTailplaneIsNotClear) {
  // At the tailplane's height, 5 ft out on the right: behind the wing, into the right tailplane.
  const auto r = tres::judge::judge_clearance(surfaces(), swept_aft(-0.5, 5.0, -8.0, 0.005), tres::judge::BodySizes{});
  EXPECT_FALSE(r.clear);
  ASSERT_TRUE(r.strike.has_value());
  EXPECT_EQ(r.strike->at.part, "tailplane_right");
  EXPECT_LT(r.strike->at.distance_ft, -kRadius);
}

TEST(ClearanceTrack, ThinPartBetweenTwoSamplesIsNotSkipped) {
  // Two samples 25 ft apart on either side of the fin (0.4 ft thick): the interpolated poses
  // between them must find it.
  tres::judge::Track track;
  track.samples.push_back(sample_at(0.0, {-10.0, 5.0, 0.0}, Quaterniond::Identity()));
  track.samples.push_back(sample_at(0.1, {-35.0, 5.0, 0.0}, Quaterniond::Identity()));
  track.emergence_s = 0.0;
  const auto r = tres::judge::judge_clearance(surfaces(), track, tres::judge::BodySizes{});
  EXPECT_FALSE(r.clear);
  ASSERT_TRUE(r.strike.has_value());
  EXPECT_EQ(r.strike->at.part, "fin");
  EXPECT_GT(r.strike->t_s, 0.0);
  EXPECT_LT(r.strike->t_s, 0.1);
}

TEST(ClearanceTrack, FarAboveIsClearAndNeverEmergedHasNoStrikeTest) {
  // Far above the aircraft the strike test still has its minimum (the window runs to the end
  // when no box exit is given), a large one; without emergence there is no window at all.
  tres::judge::Track far;
  far.samples.push_back(sample_at(0.0, {0.0, 100.0, 0.0}, Quaterniond::Identity()));
  far.samples.push_back(sample_at(0.1, {0.0, 110.0, 0.0}, Quaterniond::Identity()));
  far.emergence_s = 0.0;
  auto r = tres::judge::judge_clearance(surfaces(), far, tres::judge::BodySizes{});
  EXPECT_TRUE(r.clear);
  ASSERT_TRUE(r.strike.has_value());
  EXPECT_GT(r.strike->at.distance_ft, 90.0);
  tres::judge::Track stuck = straight_up();
  stuck.emergence_s.reset();
  r = tres::judge::judge_clearance(surfaces(), stuck, tres::judge::BodySizes{});
  EXPECT_FALSE(r.strike.has_value());
  EXPECT_FALSE(r.window_end_s.has_value());
  EXPECT_FALSE(r.egress_s.has_value());
}

TEST(ClearanceTrack, MinimumAgreesWithDenseSampling) {
  // Tumbling head-aft while carried aft just over the fin's top: the conservative advancement's
  // minimum against evaluating every 0.002 ft of motion. The judged value can only be above the
  // dense one by what the 0.1 ft substep leaves between evaluations near the minimum (at most
  // 0.05 ft), and below it by the dense sampling's own resolution (0.001 ft).
  tres::judge::Track track;
  for (int k = 0; k <= 160; ++k) {
    const double t = 0.005 * k;
    const Vector3d p(-12.0 - 30.0 * t, 11.4 - 1.5 * t, 0.3 + 0.5 * t);
    const Quaterniond q(Eigen::AngleAxisd(0.3 - 0.9 * t, Vector3d::UnitZ()));
    track.samples.push_back(sample_at(t, p, q));
  }
  track.emergence_s = 0.0;
  const tres::judge::BodySizes sizes;
  const auto r = tres::judge::judge_clearance(surfaces(), track, sizes);
  ASSERT_TRUE(r.strike.has_value());
  EXPECT_EQ(r.strike->at.part, "fin");
  double dense = 1e300;
  for (std::size_t i = 0; i + 1 < track.samples.size(); ++i) {
    const auto& s0 = track.samples[i];
    const auto& s1 = track.samples[i + 1];
    const int n = 200;  // < 0.002 ft of motion per step: this track moves < 0.2 ft per interval
    for (int k = 0; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      const Vector3d p = s0.p_AM_A + f * (s1.p_AM_A - s0.p_AM_A);
      const Vector3d m2 = s0.q_AM.slerp(f, s1.q_AM) * Vector3d::UnitY();
      dense = std::min(dense, surfaces().capsule(p - 3.5 * m2, p + 2.5 * m2, kRadius).distance_ft);
    }
  }
  EXPECT_GT(dense, 0.0);  // a near miss, not a hit
  EXPECT_LT(dense, 1.0);
  EXPECT_GE(r.strike->at.distance_ft, dense - 1e-3);
  EXPECT_LE(r.strike->at.distance_ft, dense + 0.05);
  std::ostringstream msg;
  msg << std::scientific << r.strike->at.distance_ft - dense;
  RecordProperty("judged_minus_dense_ft", msg.str());
  RecordProperty("judged_ft", std::to_string(r.strike->at.distance_ft));
}

}  // namespace
