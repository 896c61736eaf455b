#pragma once
// The judge's reference for its tree queries: every triangle visited, with the per-triangle
// functions the tree uses, run through the same clearance logic (AircraftSurfaces::capsule_with),
// so that tree and brute force agree exactly on distances. Test-only: the product has none of it.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry_bvh.hpp"  // judge/src: internal to tres::judge, on this library's include path
#include "tres/judge/clearance.hpp"

namespace tres::test_support {

/// TriangleBvh's queries by brute force (the cutoff of nearest_to_segment is ignored: all are visited).
[[nodiscard]] judge::geometry::Closest nearest_to_segment_brute(const judge::geometry::TriangleBvh& bvh,
                                                                const Eigen::Vector3d& p0, const Eigen::Vector3d& p1);
[[nodiscard]] judge::geometry::Closest nearest_to_point_brute(const judge::geometry::TriangleBvh& bvh,
                                                              const Eigen::Vector3d& p);
void crossings_brute(const judge::geometry::TriangleBvh& bvh, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                     std::vector<double>& t_out);
[[nodiscard]] std::optional<bool> ray_parity_brute(const judge::geometry::TriangleBvh& bvh,
                                                   const Eigen::Vector3d& origin, const Eigen::Vector3d& dir);

/// The four above as a walk, and no pruning of parts by their boxes.
[[nodiscard]] const judge::geometry::PartWalk& brute_force_walk();

/// AircraftSurfaces::capsule() by testing every triangle of every part (the reference for tests).
[[nodiscard]] judge::Proximity capsule_brute_force(const judge::AircraftSurfaces& surfaces, const Eigen::Vector3d& p0_A,
                                                   const Eigen::Vector3d& p1_A, double radius_ft,
                                                   judge::PartMask parts = judge::kAllParts);

}  // namespace tres::test_support
