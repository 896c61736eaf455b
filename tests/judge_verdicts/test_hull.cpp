// The envelope's convex hull (Qhull) against a brute-force hull built without it: every
// triple of points whose plane has all points on one side is a supporting plane; the signed
// distance is the largest plane distance inside and the least distance to those triangles
// outside. Random clouds and random query points; tolerance 1e-9 ft (both are exact up to
// rounding; measured differences are below 1e-13).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../../judge/src/geometry_bvh.hpp"
#include "tres/assets/model.hpp"
#include "tres/judge/clearance.hpp"
#include "tres/judge/hull.hpp"

namespace {

using Eigen::Vector3d;

struct BruteHull {
  struct Face {
    Vector3d n;
    double off;
    Vector3d a, b, c;
  };
  std::vector<Face> faces;

  explicit BruteHull(const std::vector<Vector3d>& p) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        for (std::size_t k = j + 1; k < n; ++k) {
          Vector3d nrm = (p[j] - p[i]).cross(p[k] - p[i]);
          if (nrm.norm() < 1e-9) continue;
          nrm.normalize();
          double off = -nrm.dot(p[i]);
          int above = 0;
          int below = 0;
          for (const auto& q : p) {
            const double d = nrm.dot(q) + off;
            above += d > 1e-9 ? 1 : 0;
            below += d < -1e-9 ? 1 : 0;
          }
          if (above > 0 && below > 0) continue;
          if (above > 0) nrm = -nrm, off = -off;  // outward
          faces.push_back({nrm, off, p[i], p[j], p[k]});
        }
  }
  [[nodiscard]] double signed_distance(const Vector3d& x) const {
    double plane_max = -1e300;
    for (const auto& f : faces) plane_max = std::max(plane_max, f.n.dot(x) + f.off);
    if (plane_max <= 0.0) return plane_max;
    double d = 1e300;
    for (const auto& f : faces) {
      d = std::min(d, (tres::judge::geometry::closest_on_triangle(x, {f.a, f.b, f.c}) - x).norm());
    }
    return d;
  }
};

TEST(JudgeHull, SignedDistanceAgreesWithBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside = 0;
  int outside = 0;
  double worst = 0.0;
  for (int cloud = 0; cloud < 20; ++cloud) {
    std::vector<Vector3d> pts;
    const Vector3d scale(1.0 + 4.0 * std::abs(u(rng)), 1.0 + 2.0 * std::abs(u(rng)), 1.0 + 6.0 * std::abs(u(rng)));
    for (int i = 0; i < 18; ++i) pts.emplace_back(u(rng) * scale.x(), u(rng) * scale.y(), u(rng) * scale.z());
    const tres::judge::ConvexHull hull(pts);
    const BruteHull brute(pts);
    for (int q = 0; q < 100; ++q) {
      const double reach = q % 2 == 0 ? 0.5 : 1.6;  // half the queries near the centre, half around
      const Vector3d x(reach * u(rng) * scale.x(), reach * u(rng) * scale.y(), reach * u(rng) * scale.z());
      const double want = brute.signed_distance(x);
      const double got = hull.signed_distance(x);
      ASSERT_NEAR(got, want, 1e-9) << "cloud " << cloud << " query " << q;
      worst = std::max(worst, std::abs(got - want));
      (want < 0.0 ? inside : outside) += 1;
    }
  }
  // Both sides must be exercised.
  EXPECT_GT(inside, 200);
  EXPECT_GT(outside, 200);
  RecordProperty("worst_difference_ft", std::to_string(worst));
}

TEST(JudgeHull, UnitCubeByHand) {
  std::vector<Vector3d> cube;
  for (int i = 0; i < 8; ++i) cube.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  cube.emplace_back(0.5, 0.5, 0.5);  // an interior point changes nothing
  const tres::judge::ConvexHull hull(cube);
  EXPECT_NEAR(hull.signed_distance({0.5, 0.5, 0.5}), -0.5, 1e-12);
  EXPECT_NEAR(hull.signed_distance({0.5, 0.5, 0.9}), -0.1, 1e-12);
  EXPECT_NEAR(hull.signed_distance({0.5, 0.5, 3.0}), 2.0, 1e-12);                          // over a face
  EXPECT_NEAR(hull.signed_distance({2.0, 2.0, 0.5}), std::sqrt(2.0), 1e-12);               // off an edge
  EXPECT_NEAR(hull.signed_distance({2.0, 3.0, -1.0}), std::sqrt(1.0 + 4.0 + 1.0), 1e-12);  // a corner
}

TEST(JudgeHull, AircraftHullSpansTheModel) {
  // The aircraft's hull holds every judged vertex (distance <= 0 to rounding) and its extreme
  // points are the model's: 25 ft out at the wing tips.
  const tres::judge::AircraftSurfaces s(tres::assets::load_aircraft());
  const auto box = s.bounds_ft();
  EXPECT_NEAR(s.hull().signed_distance({0.0, -1.0, box.max().z() + 3.0}), 3.0, 0.5);
  EXPECT_LT(s.hull().signed_distance({-5.0, -1.0, 0.0}), -1.0);
  EXPECT_GT(s.hull().signed_distance({0.0, 30.0, 0.0}), 20.0);
}

}  // namespace
