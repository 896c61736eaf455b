#pragma once
// Exact closest-point primitives (Ericson, "Real-Time Collision Detection", ch. 5) and an AABB
// tree over one part's triangles. Internal to tres::judge (clearance.cpp); tests include it by path,
// and the brute-force twin of every tree query, their reference, is test-only code
// (tests/support/src/brute_force.cpp).
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tres {
struct ByteWriter;
struct ByteReader;
}  // namespace tres

namespace tres::judge::geometry {

struct Triangle {
  Eigen::Vector3d a, b, c;
};

/// Closest point of triangle abc to p (Ericson 5.1.5, Voronoi regions).
[[nodiscard]] Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Triangle& t);

/// Closest points of segments p1-q1 and p2-q2 (Ericson 5.1.9): s, t their parameters.
struct SegSeg {
  double dist2;
  double s, t;
  Eigen::Vector3d c1, c2;
};
[[nodiscard]] SegSeg closest_segment_segment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                             const Eigen::Vector3d& p2, const Eigen::Vector3d& q2);

/// Where segment p0-p1 crosses the triangle's plane inside it (Möller–Trumbore), as the segment
/// parameter in [0, 1]; none when it misses or lies parallel (the distance formulas then cover it).
[[nodiscard]] std::optional<double> segment_hits_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                          const Triangle& t);

/// The distance between segment p0-p1 and a triangle, with the closest points: 0 where the
/// segment pierces it, otherwise the least of the endpoints against the face and the segment
/// against the three edges (the minimum of a segment and a triangle that do not meet is always
/// one of these).
struct Closest {
  double dist = std::numeric_limits<double>::infinity();
  double t_seg = 0.0;  ///< parameter of on_seg along p0-p1
  Eigen::Vector3d on_seg = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_tri = Eigen::Vector3d::Zero();
};
[[nodiscard]] Closest segment_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Triangle& t);

/// A ray crossing for the parity test: `ambiguous` when the ray passes within a hair of an edge
/// or runs along the plane, where counting it once would be a guess.
struct RayHit {
  bool hit = false;
  bool ambiguous = false;
};
[[nodiscard]] RayHit ray_hits_triangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Triangle& t);

/// The per-triangle gate of the crossing and ray walks: whether the ray origin + s dir, 0 <= s <=
/// s_max, meets the triangle's box. Applied alike by the tree and by the brute-force twins, so
/// that both look at exactly the same triangles.
[[nodiscard]] bool ray_meets_triangle_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double s_max,
                                          const Triangle& t);

/// An axis-aligned bounding-volume tree over one part's triangles (median split on the longest
/// axis of the centroids, leaves of up to 4). Every query has a brute-force twin in the tests'
/// support library that visits all triangles with the same per-triangle function, so the two
/// agree exactly on distances.
class TriangleBvh {
 public:
  explicit TriangleBvh(std::vector<Triangle> triangles);

  [[nodiscard]] const Eigen::AlignedBox3d& bounds() const noexcept { return nodes_.front().box; }
  [[nodiscard]] const std::vector<Triangle>& triangles() const noexcept { return tris_; }

  /// Nearest triangle to segment p0-p1 among those nearer than `cutoff`; dist = inf if none.
  /// Stops early at a piercing (distance 0).
  [[nodiscard]] Closest nearest_to_segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                           double cutoff = std::numeric_limits<double>::infinity()) const;

  /// Distance from p to the surface (and the nearest surface point in on_tri).
  [[nodiscard]] Closest nearest_to_point(const Eigen::Vector3d& p) const;

  /// Segment parameters in [0, 1] where p0-p1 crosses the surface (unsorted).
  void crossings(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, std::vector<double>& t_out) const;

  /// Number of crossings of the ray origin + s dir (s > 0) mod 2; none if any was ambiguous.
  [[nodiscard]] std::optional<bool> ray_parity(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) const;

  /// The walks' stacks: a depth-first walk that pushes both children holds at most the depth
  /// plus one; median splits of the aircraft's parts are about 10 deep.
  static constexpr int kWalkStack = 64;
  static constexpr int kMaxDepth = kWalkStack - 2;
  /// A node of the tree (public only so that the model's copy may name it as plain bytes).
  struct Node {
    Eigen::AlignedBox3d box;
    std::int32_t first = 0;  ///< leaf: first triangle; inner: index of the right child
    std::int32_t count = 0;  ///< leaf: triangles; inner: 0 (the left child follows the node)
  };
  /// The tree as bytes and back, bit for bit (the model's copy, cli/model_cache.cpp); none from
  /// bytes whose nodes do not index a tree over their triangles.
  void write(ByteWriter& w) const;
  [[nodiscard]] static std::optional<TriangleBvh> read(ByteReader& r);

 private:
  TriangleBvh() = default;
  /// Scratch space of build(), allocated once for the whole tree.
  struct BuildScratch {
    std::vector<std::int32_t> order;
    std::vector<Triangle> tris;
    std::vector<Eigen::Vector3d> centroids;
  };
  std::int32_t build(std::int32_t first, std::int32_t count, std::vector<Eigen::Vector3d>& centroids,
                     BuildScratch& scratch);
  /// One past the subtree at node i when it is laid out as build() lays it out, else -1.
  [[nodiscard]] std::int64_t subtree_end(std::int64_t i, int depth) const;

  /// Each node box's centre and half-diagonal, for the nearest walk's sphere bound, and the
  /// piercing slack: derived from the nodes and triangles on building or reading (not part of
  /// the bytes).
  struct Sphere {
    Eigen::Vector3d centre;
    double half_diagonal;
  };
  void derive_spheres();

  std::vector<Triangle> tris_;
  std::vector<Node> nodes_;
  std::vector<Sphere> spheres_;
  double pierce_slack_ = 0.0;  ///< how far below a bound a piercing's distance 0 may lie, ft
};

/// The per-part primitive queries the clearance logic stands on (clearance.cpp's PartQuery): the
/// tree's in the product; the brute-force twins in tests/support, run through the same logic
/// (AircraftSurfaces::capsule_with) as the reference the tree is tested against.
struct PartWalk {
  using Point = Eigen::Vector3d;
  Closest (*nearest_to_segment)(const TriangleBvh&, const Point& p0, const Point& p1, double cutoff);
  Closest (*nearest_to_point)(const TriangleBvh&, const Point& p);
  void (*crossings)(const TriangleBvh&, const Point& p0, const Point& p1, std::vector<double>& t_out);
  std::optional<bool> (*ray_parity)(const TriangleBvh&, const Point& origin, const Point& dir);
  bool prune_parts;  ///< skip a part whose box is farther than the best distance so far (the tree's shortcut)
};

}  // namespace tres::judge::geometry
