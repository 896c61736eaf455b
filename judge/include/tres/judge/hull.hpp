#pragma once
// The convex hull of the aircraft's judged parts, for the envelope figure of docs/model.md §10:
// the signed distance from the crewman's CG to the hull (negative inside). The hull itself
// comes from Qhull (its reentrant library, qhull_r): a well-kept implementation rather than
// one of ours. Facets are triangulated ('Qt'), each with Qhull's outward unit normal.
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace tres {
struct ByteWriter;
struct ByteReader;
}  // namespace tres

namespace tres::judge {

class ConvexHull {
 public:
  /// The hull of the points (A axes, ft). Throws InternalError when Qhull fails (fewer than four
  /// points, or all of them in a plane: not a solid).
  explicit ConvexHull(std::span<const Eigen::Vector3d> points_A);

  /// Signed distance from p to the hull's surface, ft: the Euclidean distance outside, minus
  /// the depth (the distance to the nearest facet plane) inside.
  [[nodiscard]] double signed_distance(const Eigen::Vector3d& p_A) const;

  struct Facet {
    Eigen::Vector3d normal;   ///< outward unit normal
    double offset;            ///< normal·x + offset = 0 on the plane, < 0 inside
    Eigen::Vector3d a, b, c;  ///< the triangle
  };
  [[nodiscard]] const std::vector<Facet>& facets() const noexcept { return facets_; }

  /// The facets as bytes and back, bit for bit (the model's copy, cli/model_cache.cpp); none
  /// from bytes that do not hold a hull.
  void write(ByteWriter& w) const;
  [[nodiscard]] static std::optional<ConvexHull> read(ByteReader& r);

 private:
  ConvexHull() = default;
  std::vector<Facet> facets_;
};

}  // namespace tres::judge
