// Closest-point primitives and the AABB tree of geometry_bvh.hpp.
#include "geometry_bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "tres/common/byte_io.hpp"

// A triangle is nine doubles and a node six and two integers, without padding (the model's
// copy keeps them as bytes: tres::ByteWriter).
template <>
inline constexpr bool tres::kByteCopyable<tres::judge::geometry::Triangle> = true;
template <>
inline constexpr bool tres::kByteCopyable<tres::judge::geometry::TriangleBvh::Node> = true;

namespace tres::judge::geometry {
namespace {

using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Barycentric slack for piercing tests: a segment through a shared edge then counts for both
// triangles rather than for neither (a double count is harmless, clearance.cpp tests the
// intervals between crossings one by one).
constexpr double kBaryEps = 1e-10;
// Rays closer than this (barycentric) to an edge are ambiguous for the parity count.
constexpr double kRayEdgeEps = 1e-9;
// Padding of node boxes in the crossing and ray walks, so that no triangle the per-triangle
// test would report is skipped by rounding in the slab test, ft.
constexpr double kBoxPad = 1e-9;
// A safety margin on the tree's lower bounds, ft: bounds are exact in real arithmetic, this
// keeps rounding from pruning a triangle that ties with the best.
constexpr double kBoundSlack = 1e-12;

/// Lower bounds on the distance from one segment p0-p1 to anything in a box, for the nearest
/// walk: gap(), the box-to-box gap, is cheap; full() is the larger of it and the distance to the
/// box's centre less its half-diagonal, less kBoundSlack, the bound that also orders the walk.
/// full()'s distance from the centre to the segment is the plain point-to-segment formula with
/// the segment's share done once per query (the same bits); full() >= gap() - kBoundSlack.
struct SegmentBounds {
  SegmentBounds(const Vector3d& p0, const Vector3d& p1)
      : a(p0), lo(p0.cwiseMin(p1)), hi(p0.cwiseMax(p1)), ab(p1 - p0), len2(ab.squaredNorm()) {}

  [[nodiscard]] double gap(const Eigen::AlignedBox3d& box) const {
    return (box.min() - hi).cwiseMax(lo - box.max()).cwiseMax(0.0).norm();
  }
  [[nodiscard]] double full(double gap, const Vector3d& centre, double half_diagonal) const {
    const double t = len2 > 0.0 ? std::clamp((centre - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double by_sphere = (a + t * ab - centre).norm() - half_diagonal;
    return std::max(gap, by_sphere) - kBoundSlack;
  }

  Vector3d a, lo, hi, ab;
  double len2;
};

double point_box_distance(const Vector3d& p, const Eigen::AlignedBox3d& box) {
  return (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.0).norm();
}

/// Slab test of origin + s dir, s in [0, s_max], against the padded box.
bool ray_meets_box(const Vector3d& origin, const Vector3d& dir, double s_max, const Eigen::AlignedBox3d& box) {
  double s0 = 0.0;
  double s1 = s_max;
  for (int k = 0; k < 3; ++k) {
    const double lo = box.min()[k] - kBoxPad;
    const double hi = box.max()[k] + kBoxPad;
    if (std::abs(dir[k]) < 1e-300) {
      if (origin[k] < lo || origin[k] > hi) return false;
      continue;
    }
    double a = (lo - origin[k]) / dir[k];
    double b = (hi - origin[k]) / dir[k];
    if (a > b) std::swap(a, b);
    s0 = std::max(s0, a);
    s1 = std::min(s1, b);
    if (s0 > s1) return false;
  }
  return true;
}

}  // namespace

bool ray_meets_triangle_box(const Vector3d& origin, const Vector3d& dir, double s_max, const Triangle& t) {
  Eigen::AlignedBox3d box(t.a);
  box.extend(t.b).extend(t.c);
  return ray_meets_box(origin, dir, s_max, box);
}

Vector3d closest_on_triangle(const Vector3d& p, const Triangle& t) {
  const Vector3d ab = t.b - t.a;
  const Vector3d ac = t.c - t.a;
  const Vector3d ap = p - t.a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return t.a;
  const Vector3d bp = p - t.b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return t.b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return t.a + (d1 / (d1 - d3)) * ab;
  const Vector3d cp = p - t.c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return t.c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return t.a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return t.b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (t.c - t.b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return t.a + ab * (vb * denom) + ac * (vc * denom);
}

SegSeg closest_segment_segment(const Vector3d& p1, const Vector3d& q1, const Vector3d& p2, const Vector3d& q2) {
  constexpr double kEps = 1e-24;  // ft²: a segment shorter than 1e-12 ft is a point
  const Vector3d d1 = q1 - p1;
  const Vector3d d2 = q2 - p2;
  const Vector3d r = p1 - p2;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  if (a <= kEps && e <= kEps) {
    // both points
  } else if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Vector3d c1 = p1 + d1 * s;
  const Vector3d c2 = p2 + d2 * t;
  return {(c1 - c2).squaredNorm(), s, t, c1, c2};
}

std::optional<double> segment_hits_triangle(const Vector3d& p0, const Vector3d& p1, const Triangle& t) {
  const Vector3d dir = p1 - p0;
  const Vector3d e1 = t.b - t.a;
  const Vector3d e2 = t.c - t.a;
  const Vector3d pv = dir.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) <= 1e-14 * e1.norm() * e2.norm() * dir.norm() || det == 0.0) return std::nullopt;
  const double inv = 1.0 / det;
  const Vector3d tv = p0 - t.a;
  const double u = tv.dot(pv) * inv;
  if (u < -kBaryEps || u > 1.0 + kBaryEps) return std::nullopt;
  const Vector3d qv = tv.cross(e1);
  const double v = dir.dot(qv) * inv;
  if (v < -kBaryEps || u + v > 1.0 + kBaryEps) return std::nullopt;
  const double s = e2.dot(qv) * inv;
  if (s < 0.0 || s > 1.0) return std::nullopt;
  return s;
}

Closest segment_triangle(const Vector3d& p0, const Vector3d& p1, const Triangle& t) {
  Closest best;
  if (const auto s = segment_hits_triangle(p0, p1, t)) {
    best.dist = 0.0;
    best.t_seg = *s;
    best.on_seg = p0 + *s * (p1 - p0);
    best.on_tri = best.on_seg;
    return best;
  }
  double best2 = kInf;
  const auto consider = [&](double d2, double ts, const Vector3d& on_seg, const Vector3d& on_tri) {
    if (d2 < best2) {
      best2 = d2;
      best.t_seg = ts;
      best.on_seg = on_seg;
      best.on_tri = on_tri;
    }
  };
  const Vector3d c0 = closest_on_triangle(p0, t);
  consider((c0 - p0).squaredNorm(), 0.0, p0, c0);
  const Vector3d c1 = closest_on_triangle(p1, t);
  consider((c1 - p1).squaredNorm(), 1.0, p1, c1);
  const std::array<std::array<const Vector3d*, 2>, 3> edges = {{{&t.a, &t.b}, {&t.b, &t.c}, {&t.c, &t.a}}};
  for (const auto& e : edges) {
    const SegSeg ss = closest_segment_segment(p0, p1, *e[0], *e[1]);
    consider(ss.dist2, ss.s, ss.c1, ss.c2);
  }
  best.dist = std::sqrt(best2);
  return best;
}

RayHit ray_hits_triangle(const Vector3d& origin, const Vector3d& dir, const Triangle& t) {
  const Vector3d e1 = t.b - t.a;
  const Vector3d e2 = t.c - t.a;
  const Vector3d pv = dir.cross(e2);
  const double det = e1.dot(pv);
  const Vector3d tv = origin - t.a;
  if (std::abs(det) <= 1e-12 * e1.norm() * e2.norm()) {
    // Along the plane: ambiguous if the ray lies in it (the caller has checked that the ray
    // meets the triangle's box).
    const Vector3d n = e1.cross(e2);
    const double off = std::abs(tv.dot(n)) / std::max(n.norm(), 1e-300);
    return {false, off < 1e-9};
  }
  const double inv = 1.0 / det;
  const double u = tv.dot(pv) * inv;
  const Vector3d qv = tv.cross(e1);
  const double v = dir.dot(qv) * inv;
  const double s = e2.dot(qv) * inv;
  const double w = 1.0 - u - v;
  if (s <= 0.0 || u < -kRayEdgeEps || v < -kRayEdgeEps || w < -kRayEdgeEps) return {};
  const bool near_edge = u < kRayEdgeEps || v < kRayEdgeEps || w < kRayEdgeEps;
  return {true, near_edge};
}

TriangleBvh::TriangleBvh(std::vector<Triangle> triangles) : tris_(std::move(triangles)) {
  std::vector<Vector3d> centroids;
  centroids.reserve(tris_.size());
  for (const Triangle& t : tris_) centroids.emplace_back((t.a + t.b + t.c) / 3.0);
  nodes_.reserve(2 * tris_.size() + 1);
  BuildScratch scratch;
  scratch.order.reserve(tris_.size());
  scratch.tris.reserve(tris_.size());
  scratch.centroids.reserve(tris_.size());
  build(0, static_cast<std::int32_t>(tris_.size()), centroids, scratch);
  derive_spheres();
}

void TriangleBvh::derive_spheres() {
  spheres_.clear();
  spheres_.reserve(nodes_.size());
  for (const Node& n : nodes_) spheres_.push_back({n.box.center(), 0.5 * n.box.diagonal().norm()});
  double longest = 0.0;
  for (const Triangle& t : tris_)
    longest = std::max({longest, (t.b - t.a).norm(), (t.c - t.b).norm(), (t.a - t.c).norm()});
  // A piercing is taken up to kBaryEps outside a triangle's edges (segment_hits_triangle), at
  // distance 0 although the segment may pass that far times an edge's length outside the
  // triangle, and its box; a bound must be lowered by as much before it may prune.
  pierce_slack_ = 3.0 * kBaryEps * longest;
}

void TriangleBvh::write(ByteWriter& w) const {
  w.array(tris_);
  w.array(nodes_);
}

std::optional<TriangleBvh> TriangleBvh::read(ByteReader& r) {
  TriangleBvh t;
  r.array(t.tris_);
  r.array(t.nodes_);
  if (!r.ok || t.nodes_.empty()) return std::nullopt;
  if (t.subtree_end(0, 0) != static_cast<std::int64_t>(t.nodes_.size())) return std::nullopt;
  t.derive_spheres();
  return t;
}

std::int64_t TriangleBvh::subtree_end(std::int64_t i, int depth) const {
  // The walks trust the layout build() writes: a leaf's triangles within the list, an inner
  // node's left child right after it and its right child just past the left subtree, so that
  // every node is reached once; and no deeper than their stacks hold (kWalkStack).
  if (depth > kMaxDepth || i < 0 || i >= static_cast<std::int64_t>(nodes_.size())) return -1;
  const Node& node = nodes_[static_cast<std::size_t>(i)];
  if (node.count > 0) {
    const bool fits =
        node.first >= 0 && std::int64_t{node.first} + node.count <= static_cast<std::int64_t>(tris_.size());
    return fits ? i + 1 : -1;
  }
  if (node.count != 0) return -1;
  const std::int64_t left_end = subtree_end(i + 1, depth + 1);
  if (left_end < 0 || node.first != left_end) return -1;
  return subtree_end(node.first, depth + 1);
}

std::int32_t TriangleBvh::build(std::int32_t first, std::int32_t count, std::vector<Vector3d>& centroids,
                                BuildScratch& scratch) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d cbox;
  for (std::int32_t i = first; i < first + count; ++i) {
    box.extend(tris_[i].a).extend(tris_[i].b).extend(tris_[i].c);
    cbox.extend(centroids[i]);
  }
  nodes_[index].box = box;
  constexpr std::int32_t kLeafSize = 4;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  cbox.diagonal().maxCoeff(&axis);
  // Median split by centroid along the longest axis; nth_element on an index order keeps
  // triangles and centroids together. Ties broken by index so that the tree is deterministic.
  // The scratch vectors are reused down the tree (each level is done with them before it
  // recurses): the same steps on the same values as with vectors of its own, so the same tree.
  std::vector<std::int32_t>& order = scratch.order;
  order.resize(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), first);
  const std::int32_t half = count / 2;
  std::nth_element(order.begin(), order.begin() + half, order.end(), [&](std::int32_t l, std::int32_t r) {
    return centroids[l][axis] < centroids[r][axis] || (centroids[l][axis] == centroids[r][axis] && l < r);
  });
  std::vector<Triangle>& t_sorted = scratch.tris;
  std::vector<Vector3d>& c_sorted = scratch.centroids;
  t_sorted.clear();
  c_sorted.clear();
  for (std::int32_t i : order) {
    t_sorted.push_back(tris_[i]);
    c_sorted.push_back(centroids[i]);
  }
  std::copy(t_sorted.begin(), t_sorted.end(), tris_.begin() + first);
  std::copy(c_sorted.begin(), c_sorted.end(), centroids.begin() + first);
  build(first, half, centroids, scratch);
  const std::int32_t right = build(first + half, count - half, centroids, scratch);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

namespace {
/// The triangle nearest to the last segment query of a tree on this thread: a direct-mapped
/// cache of a few trees. A clearance sweep asks one part about one primitive at closely spaced
/// instants, so last time's nearest triangle is nearly always near this time's too.
struct NearestHint {
  const void* tree = nullptr;
  std::int32_t triangle = -1;
};
NearestHint& nearest_hint(const void* tree) {
  thread_local std::array<NearestHint, 16> hints{};
  return hints[(reinterpret_cast<std::uintptr_t>(tree) >> 4) % hints.size()];
}
}  // namespace

Closest TriangleBvh::nearest_to_segment(const Vector3d& p0, const Vector3d& p1, double cutoff) const {
  Closest best;
  best.dist = cutoff;
  std::int32_t best_i = -1;  // the answer's triangle; -1 while none is nearer than the cutoff
  // The hinted triangle's distance d_w is at least the answer's d*, so a node whose bound
  // exceeds d_w holds nothing as near as d* and is skipped. Nodes whose bound is at most d_w
  // are visited in the same order as without the hint, and a triangle is taken only on the
  // same strict improvement, so the answer (the first nearest triangle in that order, its
  // point and distance) is the one the plain walk finds, bit for bit; the hint only saves
  // boxes and triangles. The bounds are below every contained triangle's true distance by
  // kBoundSlack, and a computed distance is at most pierce_slack_ below the true one (a
  // piercing taken just outside an edge is 0), so a node or triangle at d* = d_w is never
  // skipped when its bound less pierce_slack_ is what is compared.
  NearestHint& hint = nearest_hint(this);
  double warm = kInf;
  if (hint.tree == this && hint.triangle >= 0 && static_cast<std::size_t>(hint.triangle) < tris_.size())
    warm = segment_triangle(p0, p1, tris_[static_cast<std::size_t>(hint.triangle)]).dist;
  const SegmentBounds seg(p0, p1);
  // Whether a box whose bound is at least b can hold nothing the walk would take: at push time a
  // node so bounded is dropped at once (it would be dropped when popped, best.dist only falls),
  // which leaves the others' order as it was; at a leaf, a triangle so bounded would fail the
  // strict improvement below anyway. Either way only work is saved, not an answer changed.
  const auto beyond = [&](double b) {
    const double lower = b - pierce_slack_;
    return lower >= best.dist || lower > warm;
  };
  const auto node_bound = [&](std::size_t i, double gap) {
    return seg.full(gap, spheres_[i].centre, spheres_[i].half_diagonal);
  };
  std::array<std::pair<std::int32_t, double>, kWalkStack> stack{};
  int top = 0;
  stack[top++] = {0, node_bound(0, seg.gap(nodes_[0].box))};
  while (top > 0) {
    const auto [n, bound] = stack[--top];
    if (beyond(bound)) continue;
    const Node& node = nodes_[static_cast<std::size_t>(n)];
    if (node.count > 0) {
      for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
        const Triangle& t = tris_[static_cast<std::size_t>(i)];
        // The gap to the triangle's own box first: a leaf's box is loose about any one of its
        // triangles, and the exact test costs ten times the gap (half of a leaf's triangles
        // are skipped so; the sphere or the plane of a triangle skip few more).
        Eigen::AlignedBox3d box(t.a);
        box.extend(t.b).extend(t.c);
        if (beyond(seg.gap(box) - kBoundSlack)) continue;
        const Closest c = segment_triangle(p0, p1, t);
        if (c.dist < best.dist) {
          best = c;
          best_i = i;
          if (best.dist == 0.0) {
            hint = {this, i};
            return best;
          }
        }
      }
      continue;
    }
    const auto l = static_cast<std::size_t>(n + 1);
    const auto r = static_cast<std::size_t>(node.first);
    const double gl = seg.gap(nodes_[l].box);
    const double gr = seg.gap(nodes_[r].box);
    const bool keep_l = !beyond(gl - kBoundSlack);
    const bool keep_r = !beyond(gr - kBoundSlack);
    const double bl = keep_l ? node_bound(l, gl) : kInf;
    const double br = keep_r ? node_bound(r, gr) : kInf;
    // Nearer child on top of the stack, visited first (a dropped child is simply not pushed).
    const std::pair<std::int32_t, double> left{static_cast<std::int32_t>(l), bl};
    const std::pair<std::int32_t, double> right{static_cast<std::int32_t>(r), br};
    if (bl < br) {
      if (keep_r) stack[top++] = right;
      stack[top++] = left;
    } else {
      if (keep_l) stack[top++] = left;
      if (keep_r) stack[top++] = right;
    }
  }
  if (best_i >= 0)
    hint = {this, best_i};
  else
    best.dist = kInf;
  return best;
}

Closest TriangleBvh::nearest_to_point(const Vector3d& p) const {
  Closest best;
  std::array<std::pair<std::int32_t, double>, kWalkStack> stack{};
  int top = 0;
  stack[top++] = {0, point_box_distance(p, nodes_[0].box)};
  while (top > 0) {
    const auto [n, bound] = stack[--top];
    if (bound - kBoundSlack >= best.dist) continue;
    const Node& node = nodes_[static_cast<std::size_t>(n)];
    if (node.count > 0) {
      for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
        const Vector3d c = closest_on_triangle(p, tris_[static_cast<std::size_t>(i)]);
        const double d = (c - p).norm();
        if (d < best.dist) {
          best.dist = d;
          best.on_tri = c;
        }
      }
      continue;
    }
    const std::int32_t l = n + 1;
    const std::int32_t r = node.first;
    const double bl = point_box_distance(p, nodes_[static_cast<std::size_t>(l)].box);
    const double br = point_box_distance(p, nodes_[static_cast<std::size_t>(r)].box);
    if (bl < br) {
      stack[top++] = {r, br};
      stack[top++] = {l, bl};
    } else {
      stack[top++] = {l, bl};
      stack[top++] = {r, br};
    }
  }
  best.on_seg = p;
  return best;
}

void TriangleBvh::crossings(const Vector3d& p0, const Vector3d& p1, std::vector<double>& t_out) const {
  const Vector3d dir = p1 - p0;
  std::array<std::int32_t, kWalkStack> stack{};
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!ray_meets_box(p0, dir, 1.0, node.box)) continue;
    if (node.count > 0) {
      for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
        const Triangle& t = tris_[static_cast<std::size_t>(i)];
        if (!ray_meets_triangle_box(p0, dir, 1.0, t)) continue;
        if (const auto s = segment_hits_triangle(p0, p1, t)) t_out.push_back(*s);
      }
      continue;
    }
    const auto self = static_cast<std::int32_t>(&node - nodes_.data());
    stack[top++] = node.first;
    stack[top++] = self + 1;
  }
}

std::optional<bool> TriangleBvh::ray_parity(const Vector3d& origin, const Vector3d& dir) const {
  bool odd = false;
  std::array<std::int32_t, kWalkStack> stack{};
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!ray_meets_box(origin, dir, kInf, node.box)) continue;
    if (node.count > 0) {
      for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
        const Triangle& t = tris_[static_cast<std::size_t>(i)];
        if (!ray_meets_triangle_box(origin, dir, kInf, t)) continue;
        const RayHit h = ray_hits_triangle(origin, dir, t);
        if (h.ambiguous) return std::nullopt;
        if (h.hit) odd = !odd;
      }
      continue;
    }
    const auto self = static_cast<std::int32_t>(&node - nodes_.data());
    stack[top++] = node.first;
    stack[top++] = self + 1;
  }
  return odd;
}

}  // namespace tres::judge::geometry
