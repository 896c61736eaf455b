// The hull from Qhull's reentrant C library; the distance from Ericson's closest point on a
// triangle (geometry_bvh.hpp). A convex body's signed distance is the largest facet-plane
// distance inside (the nearest face is the one whose plane is nearest), and outside the
// distance to the nearest facet triangle.
#include "tres/judge/hull.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "geometry_bvh.hpp"
#include "tres/common/byte_io.hpp"
#include "tres/common/error.hpp"

// A facet is thirteen doubles (tres::ByteWriter copies it as bytes into the model's copy).
template <>
inline constexpr bool tres::kByteCopyable<tres::judge::ConvexHull::Facet> = true;

namespace tres::judge {
namespace {

/// Qhull's state, freed on every path out (it longjmps to its own handler on errors, which
/// qh_new_qhull catches and reports as a non-zero exit code).
class QhullRun {
 public:
  QhullRun() { QHULL_LIB_CHECK qh_zero(&qh_, nullptr); }
  ~QhullRun() {
    qh_freeqhull(&qh_, !qh_ALL);
    int curlong = 0;
    int totlong = 0;
    qh_memfreeshort(&qh_, &curlong, &totlong);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;
  qhT* get() { return &qh_; }

 private:
  qhT qh_{};
};

}  // namespace

ConvexHull::ConvexHull(std::span<const Eigen::Vector3d> points_A) {
  if (points_A.size() < 4)
    throw InternalError("convex hull: needs at least 4 points, got " + std::to_string(points_A.size()));
  std::vector<coordT> coords;
  coords.reserve(points_A.size() * 3);
  for (const auto& p : points_A) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  QhullRun run;
  qhT* qh = run.get();
  // 'Qt' triangulates the output; no 'Qx'/'QJ' options: the default merging keeps the facets
  // convex for these well-separated points. Qhull's messages go nowhere (nullptr files).
  char options[] = "qhull Qt";
  const int exit_code =
      qh_new_qhull(qh, 3, static_cast<int>(points_A.size()), coords.data(), False, options, nullptr, nullptr);
  if (exit_code != 0) throw InternalError("convex hull: Qhull failed with exit code " + std::to_string(exit_code));
  facetT* facet = nullptr;
  FORALLfacets {
    if (facet->upperdelaunay) continue;
    Facet f;
    f.normal = Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]);
    f.offset = facet->offset;
    std::vector<Eigen::Vector3d> v;
    vertexT* vertex = nullptr;
    vertexT** vertexp = nullptr;
    FOREACHvertex_(facet->vertices) { v.emplace_back(vertex->point[0], vertex->point[1], vertex->point[2]); }
    if (v.size() != 3)
      throw InternalError("convex hull: a facet with " + std::to_string(v.size()) + " vertices after triangulation");
    f.a = v[0];
    f.b = v[1];
    f.c = v[2];
    facets_.push_back(f);
  }
  if (facets_.size() < 4) throw InternalError("convex hull: fewer than 4 facets");
}

void ConvexHull::write(ByteWriter& w) const { w.array(facets_); }

std::optional<ConvexHull> ConvexHull::read(ByteReader& r) {
  ConvexHull h;
  r.array(h.facets_);
  if (!r.ok || h.facets_.size() < 4) return std::nullopt;
  return h;
}

double ConvexHull::signed_distance(const Eigen::Vector3d& p_A) const {
  double plane_max = -std::numeric_limits<double>::infinity();
  for (const Facet& f : facets_) plane_max = std::max(plane_max, f.normal.dot(p_A) + f.offset);
  if (plane_max <= 0.0) return plane_max;  // inside (or on): minus the depth
  double d2 = std::numeric_limits<double>::infinity();
  for (const Facet& f : facets_) {
    if (f.normal.dot(p_A) + f.offset <= 0.0) continue;  // the nearest point lies on a facet p is outside of
    d2 = std::min(d2, (geometry::closest_on_triangle(p_A, {f.a, f.b, f.c}) - p_A).squaredNorm());
  }
  return std::sqrt(d2);
}

}  // namespace tres::judge
