#include "tres/test_support/brute_force.hpp"

#include <limits>

namespace tres::test_support {

using Eigen::Vector3d;
using judge::geometry::Closest;
using judge::geometry::Triangle;
using judge::geometry::TriangleBvh;

Closest nearest_to_segment_brute(const TriangleBvh& bvh, const Vector3d& p0, const Vector3d& p1) {
  Closest best;
  for (const Triangle& t : bvh.triangles()) {
    const Closest c = judge::geometry::segment_triangle(p0, p1, t);
    if (c.dist < best.dist) best = c;
  }
  return best;
}

Closest nearest_to_point_brute(const TriangleBvh& bvh, const Vector3d& p) {
  Closest best;
  for (const Triangle& t : bvh.triangles()) {
    const Vector3d c = judge::geometry::closest_on_triangle(p, t);
    const double d = (c - p).norm();
    if (d < best.dist) {
      best.dist = d;
      best.on_tri = c;
    }
  }
  best.on_seg = p;
  return best;
}

void crossings_brute(const TriangleBvh& bvh, const Vector3d& p0, const Vector3d& p1, std::vector<double>& t_out) {
  const Vector3d dir = p1 - p0;
  for (const Triangle& t : bvh.triangles()) {
    if (!judge::geometry::ray_meets_triangle_box(p0, dir, 1.0, t)) continue;
    if (const auto s = judge::geometry::segment_hits_triangle(p0, p1, t)) t_out.push_back(*s);
  }
}

std::optional<bool> ray_parity_brute(const TriangleBvh& bvh, const Vector3d& origin, const Vector3d& dir) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  bool odd = false;
  for (const Triangle& t : bvh.triangles()) {
    if (!judge::geometry::ray_meets_triangle_box(origin, dir, kInf, t)) continue;
    const judge::geometry::RayHit h = judge::geometry::ray_hits_triangle(origin, dir, t);
    if (h.ambiguous) return std::nullopt;
    if (h.hit) odd = !odd;
  }
  return odd;
}

const judge::geometry::PartWalk& brute_force_walk() {
  static const judge::geometry::PartWalk walk{[](const TriangleBvh& b, const Vector3d& p0, const Vector3d& p1,
                                                 double /*cutoff*/) { return nearest_to_segment_brute(b, p0, p1); },
                                              nearest_to_point_brute, crossings_brute, ray_parity_brute, false};
  return walk;
}

judge::Proximity capsule_brute_force(const judge::AircraftSurfaces& surfaces, const Vector3d& p0_A,
                                     const Vector3d& p1_A, double radius_ft, judge::PartMask parts) {
  return surfaces.capsule_with(brute_force_walk(), p0_A, p1_A, radius_ft, parts);
}

}  // namespace tres::test_support
