// docs/model.md §10 item 2: clearance of the crewman, the rocket and the line from the aircraft's
// surfaces, on the assets' aircraft model (docs/judging-clearance.md gives the method and its
// [choice]s).
#include "tres/judge/clearance.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <set>

#include "geometry_bvh.hpp"
#include "tres/common/byte_io.hpp"
#include "tres/common/error.hpp"

// The disc is seven doubles (the model's copy keeps it as bytes: tres::ByteWriter).
template <>
inline constexpr bool tres::kByteCopyable<tres::judge::Disc> = true;

namespace tres::judge {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using geometry::Closest;
using geometry::Triangle;
using geometry::TriangleBvh;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// A segment this near a surface is taken to reach it, ft: below it the crossing logic decides
/// whether the segment enters a closed part (rounding at shared edges can leave ~1e-16 ft).
constexpr double kTouch_ft = 1e-9;
/// Spacing of the first search for the deepest point of a segment inside a solid, ft; a
/// golden-section search then refines the best sample (docs/judging-clearance.md).
constexpr double kDepthSample_ft = 0.05;
constexpr double kDepthTol_ft = 1e-7;
/// [choice] The largest motion of any point of a primitive between two evaluations where
/// the clearance is near its running minimum, ft. A part thinner than 1 ft cannot slip
/// between evaluations of a 0.75 ft-radius capsule moving this much (docs/model.md §10).
constexpr double kSubstepMotion_ft = 0.1;

/// Fixed directions for the ray-parity inside test, chosen away from the axes and from each
/// other so that no grid of the generated meshes lines up with them; the next is tried when a
/// ray grazes an edge.
const std::array<Vector3d, 4>& ray_directions() {
  static const std::array<Vector3d, 4> dirs = {
      Vector3d(0.3179, 0.9104, 0.2648).normalized(), Vector3d(-0.5921, 0.7187, -0.3641).normalized(),
      Vector3d(0.1329, -0.9706, 0.2007).normalized(), Vector3d(-0.8011, -0.1234, 0.5857).normalized()};
  return dirs;
}

enum class Kind { closed, disc };

struct Part {
  std::string name;  ///< as reported: one of kJudgedParts
  Kind kind;
  TriangleBvh bvh;
};

struct PartResult {
  bool valid = false;  ///< false: provably no nearer than the caller's cutoff
  double sd = kInf;    ///< signed distance of the segment axis: negative inside a closed part
  Vector3d on_seg = Vector3d::Zero();
  Vector3d on_part = Vector3d::Zero();
};

/// The tree's primitive queries: the product's walk.
const geometry::PartWalk kTreeWalk{
    [](const TriangleBvh& b, const Vector3d& p0, const Vector3d& p1, double cutoff) {
      return b.nearest_to_segment(p0, p1, cutoff);
    },
    [](const TriangleBvh& b, const Vector3d& p) { return b.nearest_to_point(p); },
    [](const TriangleBvh& b, const Vector3d& p0, const Vector3d& p1, std::vector<double>& t) {
      b.crossings(p0, p1, t);
    },
    [](const TriangleBvh& b, const Vector3d& o, const Vector3d& d) { return b.ray_parity(o, d); }, true};

/// The tree's and the tests' brute-force queries (tests/support) share every line of the logic
/// below; only the per-part primitive queries, the walk, differ.
class PartQuery {
 public:
  PartQuery(const Part& part, const geometry::PartWalk& walk) : part_(part), walk_(walk) {}

  [[nodiscard]] Closest nearest(const Vector3d& p0, const Vector3d& p1, double cutoff) const {
    return walk_.nearest_to_segment(part_.bvh, p0, p1, cutoff);
  }
  [[nodiscard]] Closest nearest(const Vector3d& p) const { return walk_.nearest_to_point(part_.bvh, p); }
  [[nodiscard]] bool inside(const Vector3d& p) const {
    if (!part_.bvh.bounds().contains(p)) return false;
    std::optional<bool> parity;
    for (const Vector3d& d : ray_directions()) {
      parity = walk_.ray_parity(part_.bvh, p, d);
      if (parity) return *parity;
    }
    return false;  // every ray grazed an edge: not met in practice; taken as outside
  }
  void crossings(const Vector3d& p0, const Vector3d& p1, std::vector<double>& t) const {
    walk_.crossings(part_.bvh, p0, p1, t);
  }

  /// The deepest point of p0-p1 over [ta, tb], a stretch inside the solid: the largest
  /// distance to the surface, sampled every kDepthSample_ft and refined by golden section
  /// about the best sample.
  [[nodiscard]] PartResult deepest(const Vector3d& p0, const Vector3d& p1, double ta, double tb) const {
    const double len = (p1 - p0).norm();
    const auto at = [&](double t) { return Vector3d(p0 + t * (p1 - p0)); };
    const int n = std::max(1, static_cast<int>(std::ceil(len * (tb - ta) / kDepthSample_ft)));
    double best_t = ta;
    Closest best = nearest(at(ta));
    for (int k = 1; k <= n; ++k) {
      const double t = ta + (tb - ta) * k / n;
      const Closest c = nearest(at(t));
      if (c.dist > best.dist) {
        best = c;
        best_t = t;
      }
    }
    double lo = std::max(ta, best_t - (tb - ta) / n);
    double hi = std::min(tb, best_t + (tb - ta) / n);
    constexpr double kGolden = 0.6180339887498949;
    double x1 = hi - kGolden * (hi - lo);
    double x2 = lo + kGolden * (hi - lo);
    Closest f1 = nearest(at(x1));
    Closest f2 = nearest(at(x2));
    for (int it = 0; it < 80 && (hi - lo) * len > kDepthTol_ft; ++it) {
      if (f1.dist < f2.dist) {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + kGolden * (hi - lo);
        f2 = nearest(at(x2));
      } else {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - kGolden * (hi - lo);
        f1 = nearest(at(x1));
      }
    }
    for (const Closest* c : {&f1, &f2}) {
      if (c->dist > best.dist) best = *c;
    }
    return {true, -best.dist, best.on_seg, best.on_tri};
  }

  /// Signed distance of segment p0-p1 to this part; `cutoff` the best found so far on other
  /// parts (results that cannot beat it may come back invalid).
  [[nodiscard]] PartResult signed_distance(const Vector3d& p0, const Vector3d& p1, double cutoff) const {
    const bool closed = part_.kind == Kind::closed;
    const auto& box = part_.bvh.bounds();
    // A segment can lie wholly inside a closed part, without meeting its surface, only if both
    // its ends are inside the part's box; only then is the nearest needed without a cutoff.
    const bool may_be_inside = closed && box.contains(p0) && box.contains(p1);
    const Closest near = nearest(p0, p1, may_be_inside ? kInf : std::max(cutoff, 2.0 * kTouch_ft));
    if (near.dist > kTouch_ft) {
      if (may_be_inside && inside(p0)) return deepest(p0, p1, 0.0, 1.0);
      if (near.dist == kInf) return {};
      return {true, near.dist, near.on_seg, near.on_tri};
    }
    if (!closed) return {true, near.dist, near.on_seg, near.on_tri};
    // The segment reaches the surface: split it at its crossings and test each stretch's
    // midpoint, so that a crossing counted twice at a shared edge does no harm.
    std::vector<double> ts;
    crossings(p0, p1, ts);
    ts.push_back(0.0);
    ts.push_back(1.0);
    std::sort(ts.begin(), ts.end());
    const double len = (p1 - p0).norm();
    PartResult best{true, near.dist, near.on_seg, near.on_tri};
    bool any_stretch = false;
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
      const double ta = std::clamp(ts[k], 0.0, 1.0);
      const double tb = std::clamp(ts[k + 1], 0.0, 1.0);
      if ((tb - ta) * len <= kTouch_ft) continue;
      any_stretch = true;
      if (!inside(p0 + 0.5 * (ta + tb) * (p1 - p0))) continue;
      const PartResult d = deepest(p0, p1, ta, tb);
      if (d.sd < best.sd) best = d;
    }
    if (!any_stretch && inside(0.5 * (p0 + p1))) {  // a segment shorter than kTouch_ft
      const Closest c = nearest(Vector3d(0.5 * (p0 + p1)));
      best = {true, -c.dist, c.on_seg, c.on_tri};
    }
    return best;
  }

 private:
  const Part& part_;
  const geometry::PartWalk& walk_;
};

double segment_box_gap(const Vector3d& p0, const Vector3d& p1, const Eigen::AlignedBox3d& box) {
  return (box.min() - p0.cwiseMax(p1)).cwiseMax(p0.cwiseMin(p1) - box.max()).cwiseMax(0.0).norm();
}

}  // namespace

struct AircraftSurfaces::Impl {
  std::vector<Part> parts;  ///< in the order of kJudgedParts
  Eigen::AlignedBox3d bounds;
  std::optional<ConvexHull> hull;
  Disc disc;
  Eigen::Vector2d fin_tip = Eigen::Vector2d::Zero();

  [[nodiscard]] Proximity capsule(const Vector3d& p0, const Vector3d& p1, double radius, const geometry::PartWalk& walk,
                                  PartMask mask) const {
    // Parts in order of their boxes' gap to the segment, so that the nearest is usually found
    // first and the others are pruned by it.
    std::array<std::pair<double, std::size_t>, kJudgedParts.size()> order{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if ((mask & part_bit(i)) != 0U) order[n++] = {segment_box_gap(p0, p1, parts[i].bvh.bounds()), i};
    }
    std::stable_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n),
                     [](const auto& l, const auto& r) { return l.first < r.first; });
    PartResult best;
    std::size_t best_part = n > 0 ? order[0].second : 0;
    for (std::size_t k = 0; k < n; ++k) {
      const auto [gap, i] = order[k];
      // A segment clear of a part's box is outside the part: its distance is at least the gap.
      if (walk.prune_parts && gap > kTouch_ft && gap >= best.sd) break;
      const PartResult r = PartQuery(parts[i], walk).signed_distance(p0, p1, best.sd);
      if (r.valid && r.sd < best.sd) {
        best = r;
        best_part = i;
      }
    }
    Proximity out;
    out.distance_ft = best.sd - radius;
    out.part = parts[best_part].name;
    out.on_body_A = best.on_seg;
    out.on_aircraft_A = best.on_part;
    return out;
  }
};

AircraftSurfaces::AircraftSurfaces(const assets::Model& aircraft) : impl_(std::make_unique<Impl>()) {
  // The judged parts and how each counts (docs/model.md §10): the canopy and any decorative part
  // (the drawn propeller blades) are left out.
  std::vector<Vector3d> all_vertices;
  std::set<std::array<std::uint64_t, 3>> seen;  // bit patterns: -0 and 0 stay apart, as Qhull saw them
  for (std::size_t i = 0; i < kJudgedParts.size(); ++i) {
    const std::string node(kJudgedParts[i]);
    const assets::MeshPart* part = aircraft.find(node);
    if (part == nullptr || part->triangles.empty()) {
      throw InputError(aircraft.name, node, "the aircraft model has no such part with triangles");
    }
    std::vector<Triangle> tris;
    tris.reserve(part->triangles.size());
    for (const auto& t : part->triangles) {
      tris.push_back({part->positions_ft[t[0]], part->positions_ft[t[1]], part->positions_ft[t[2]]});
    }
    const Kind kind = i == kPropeller ? Kind::disc : Kind::closed;
    impl_->parts.push_back(Part{node, kind, TriangleBvh(std::move(tris))});
    impl_->bounds.extend(impl_->parts.back().bvh.bounds());
    for (const Vector3d& v : part->positions_ft) {
      // Each point once, in the order first met: the model repeats a vertex for every face
      // normal and every part that shares it (6,473 points, 1,252 distinct), and Qhull's work
      // grows with the points it repartitions. The hull is the same to the bit (its facets and
      // normals: tests/judge_verdicts/test_hull_points.cpp), for a fifth of the work.
      if (seen.insert({std::bit_cast<std::uint64_t>(v.x()), std::bit_cast<std::uint64_t>(v.y()),
                       std::bit_cast<std::uint64_t>(v.z())})
              .second)
        all_vertices.push_back(v);
    }
  }
  impl_->hull.emplace(all_vertices);

  // The disc: the propeller part is flat across A's x; its centre and radius from its box.
  const Eigen::AlignedBox3d prop = impl_->parts[kPropeller].bvh.bounds();
  impl_->disc.centre_A = prop.center();
  impl_->disc.radius_ft = 0.5 * std::max(prop.sizes().y(), prop.sizes().z());

  // The fin tip's leading edge: the most forward vertex among those at the fin's top.
  const assets::MeshPart* fin = aircraft.find("fin");
  const double top = impl_->parts[0].bvh.bounds().max().y();
  double x_lead = -kInf;
  for (const Vector3d& v : fin->positions_ft) {
    if (v.y() >= top - 1e-6) x_lead = std::max(x_lead, v.x());
  }
  impl_->fin_tip = {x_lead, top};
}

AircraftSurfaces::AircraftSurfaces() : impl_(std::make_unique<Impl>()) {}
AircraftSurfaces::~AircraftSurfaces() = default;
AircraftSurfaces::AircraftSurfaces(AircraftSurfaces&&) noexcept = default;
AircraftSurfaces& AircraftSurfaces::operator=(AircraftSurfaces&&) noexcept = default;

Proximity AircraftSurfaces::capsule(const Vector3d& p0_A, const Vector3d& p1_A, double radius_ft,
                                    PartMask parts) const {
  return impl_->capsule(p0_A, p1_A, radius_ft, kTreeWalk, parts);
}

Proximity AircraftSurfaces::capsule_with(const geometry::PartWalk& walk, const Vector3d& p0_A, const Vector3d& p1_A,
                                         double radius_ft, PartMask parts) const {
  return impl_->capsule(p0_A, p1_A, radius_ft, walk, parts);
}

Eigen::AlignedBox3d AircraftSurfaces::bounds_ft() const { return impl_->bounds; }
Eigen::AlignedBox3d AircraftSurfaces::part_bounds_ft(std::size_t part) const {
  return impl_->parts.at(part).bvh.bounds();
}
const ConvexHull& AircraftSurfaces::hull() const { return *impl_->hull; }
const Disc& AircraftSurfaces::propeller_disc() const { return impl_->disc; }
Eigen::Vector2d AircraftSurfaces::fin_tip_leading_edge_A() const { return impl_->fin_tip; }

void AircraftSurfaces::write(ByteWriter& w) const {
  w.raw(static_cast<std::uint64_t>(impl_->parts.size()));
  for (const Part& part : impl_->parts) {
    w.text(part.name);
    w.raw(part.kind);
    part.bvh.write(w);
  }
  w.raw(impl_->bounds);
  impl_->hull->write(w);
  w.raw(impl_->disc);
  w.raw(impl_->fin_tip);
}

std::optional<AircraftSurfaces> AircraftSurfaces::read(ByteReader& r) {
  AircraftSurfaces s;
  std::uint64_t parts = 0;
  r.raw(parts);
  if (!r.ok || parts != kJudgedParts.size()) return std::nullopt;
  for (std::size_t i = 0; i < kJudgedParts.size(); ++i) {
    std::string name;
    Kind kind = Kind::closed;
    r.text(name);
    r.raw(kind);
    auto bvh = TriangleBvh::read(r);
    const Kind expected = i == kPropeller ? Kind::disc : Kind::closed;
    if (!r.ok || !bvh || name != kJudgedParts[i] || kind != expected) return std::nullopt;
    s.impl_->parts.push_back(Part{std::move(name), kind, std::move(*bvh)});
  }
  r.raw(s.impl_->bounds);
  s.impl_->hull = ConvexHull::read(r);
  r.raw(s.impl_->disc);
  r.raw(s.impl_->fin_tip);
  if (!r.ok || !s.impl_->hull) return std::nullopt;
  return s;
}

// ---------------------------------------------------------------------------------------------
// The chimney (docs/model.md §10 "Egress"): docs/aircraft.md's cockpit opening, x from +2.0 to -4.0 and
// |z| <= 1.25 ft, grown by the capsule radius, from below up to HTSTR + CHIMNEY_HEIGHT.

namespace {
constexpr double kCockpitFore_ft = 2.0;
constexpr double kCockpitAft_ft = -4.0;
constexpr double kCockpitHalfWidth_ft = 1.25;
}  // namespace

bool segment_in_chimney(const Vector3d& p0_A, const Vector3d& p1_A, const BodySizes& sizes, const Rules& rules) {
  const double r = sizes.crew_radius_ft;
  const Vector3d lo(kCockpitAft_ft - r, -kInf, -kCockpitHalfWidth_ft - r);
  const Vector3d hi(kCockpitFore_ft + r, sizes.structure_ft + rules.chimney_height_ft, kCockpitHalfWidth_ft + r);
  // Slab clipping of the segment's parameter against the box.
  double a = 0.0;
  double b = 1.0;
  const Vector3d d = p1_A - p0_A;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-300) {
      if (p0_A[k] < lo[k] || p0_A[k] > hi[k]) return false;
      continue;
    }
    double e0 = (lo[k] - p0_A[k]) / d[k];
    double e1 = (hi[k] - p0_A[k]) / d[k];
    if (e0 > e1) std::swap(e0, e1);
    a = std::max(a, e0);
    b = std::min(b, e1);
    if (a > b) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// The whole run. Poses are interpolated in a sample-index parameter u (sample i at u = i,
// linear positions and slerp attitudes in between), so that two samples at one instant (an
// event row) are handled like any other interval.

namespace {

struct Window {
  double u0, u1;
};

class TrackPath {
 public:
  TrackPath(const Track& track, const BodySizes& sizes) : s_(track.samples) {
    const std::size_t n = s_.size();
    q_M_.reserve(n);
    q_R_.reserve(n);
    for (const PoseSample& p : s_) {
      q_M_.push_back(p.q_AM.normalized());
      q_R_.push_back(p.q_AR.normalized());
    }
    const double r_crew = std::max(sizes.head_ft, sizes.feet_ft);
    const double r_harness = Eigen::Vector2d(sizes.harness_m1_ft, sizes.harness_m2_ft).norm();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      // Bounds on the motion of any point of each primitive over the whole interval: the CG's
      // displacement plus the radius times the rotation angle (an arc bounds its chord).
      const double dM = (s_[i + 1].p_AM_A - s_[i].p_AM_A).norm();
      const double dR = (s_[i + 1].p_AR_A - s_[i].p_AR_A).norm();
      const double aM = angle(q_M_[i], q_M_[i + 1]);
      const double aR = angle(q_R_[i], q_R_[i + 1]);
      crew_rate_.push_back(dM + r_crew * aM);
      rocket_rate_.push_back(dR + 0.5 * sizes.rocket_length_ft * aR);
      line_rate_.push_back(std::max(dM + r_harness * aM, dR + sizes.rocket_tie_ft * aR));
    }
  }

  [[nodiscard]] std::size_t size() const noexcept { return s_.size(); }
  [[nodiscard]] double u_last() const noexcept { return static_cast<double>(s_.size() - 1); }

  /// The first u at which the time reaches t_s (kInf when the track ends before).
  [[nodiscard]] double u_of_time(double t_s) const {
    if (t_s <= s_.front().t_s) return 0.0;
    for (std::size_t i = 0; i + 1 < s_.size(); ++i) {
      const double t0 = s_[i].t_s;
      const double t1 = s_[i + 1].t_s;
      if (t_s <= t1 && t1 > t0) return static_cast<double>(i) + std::clamp((t_s - t0) / (t1 - t0), 0.0, 1.0);
    }
    return kInf;
  }
  [[nodiscard]] double time(double u) const {
    const auto [i, f] = split(u);
    return s_[i].t_s + f * (s_[std::min(i + 1, s_.size() - 1)].t_s - s_[i].t_s);
  }

  struct Pose {
    Vector3d p_AM_A, p_AR_A;
    Quaterniond q_AM, q_AR;
  };
  [[nodiscard]] Pose pose(double u) const {
    const auto [i, f] = split(u);
    const std::size_t j = std::min(i + 1, s_.size() - 1);
    return {s_[i].p_AM_A + f * (s_[j].p_AM_A - s_[i].p_AM_A), s_[i].p_AR_A + f * (s_[j].p_AR_A - s_[i].p_AR_A),
            q_M_[i].slerp(f, q_M_[j]), q_R_[i].slerp(f, q_R_[j])};
  }
  [[nodiscard]] const PoseSample& sample(std::size_t i) const { return s_[i]; }

  /// The intervals of u from u_from on in which the linearly interpolated crewman CG is inside
  /// `box` (one stretch per sample interval, the CG path being straight there), merged.
  [[nodiscard]] std::vector<Window> inside_box(const Eigen::AlignedBox3d& box, double u_from) const {
    std::vector<Window> out;
    const auto add = [&](double a, double b) {
      if (!out.empty() && a <= out.back().u1 + 1e-12) {
        out.back().u1 = std::max(out.back().u1, b);
      } else {
        out.push_back({a, b});
      }
    };
    if (s_.size() == 1) {
      if (u_from <= 0.0 && box.contains(s_[0].p_AM_A)) add(0.0, 0.0);
      return out;
    }
    for (std::size_t i = static_cast<std::size_t>(std::floor(u_from)); i + 1 < s_.size(); ++i) {
      double a = std::max(0.0, u_from - static_cast<double>(i));
      double b = 1.0;
      const Vector3d p = s_[i].p_AM_A;
      const Vector3d d = s_[i + 1].p_AM_A - p;
      for (int k = 0; k < 3 && a <= b; ++k) {
        if (std::abs(d[k]) < 1e-300) {
          if (p[k] < box.min()[k] || p[k] > box.max()[k]) b = -1.0;
          continue;
        }
        double e0 = (box.min()[k] - p[k]) / d[k];
        double e1 = (box.max()[k] - p[k]) / d[k];
        if (e0 > e1) std::swap(e0, e1);
        a = std::max(a, e0);
        b = std::min(b, e1);
      }
      if (a <= b) add(static_cast<double>(i) + a, static_cast<double>(i) + b);
    }
    return out;
  }

  /// The u reached from u when the motion bound `rate` has accumulated `motion_ft`, capped
  /// at u_end: the bound grows linearly in u within each interval.
  [[nodiscard]] double advance(double u, double motion_ft, double u_end, const std::vector<double>& rate) const {
    while (u < u_end) {
      const auto [i, f] = split(u);
      const double seg_end = std::min(static_cast<double>(i) + 1.0, u_end);
      if (seg_end <= u) return u_end;  // u at the last sample
      const double available = (seg_end - u) * rate[i];
      if (available >= motion_ft) return std::min(u_end, u + motion_ft / rate[i]);
      motion_ft -= available;
      u = seg_end;
    }
    return u_end;
  }

  const std::vector<double>& crew_rate() const { return crew_rate_; }
  const std::vector<double>& rocket_rate() const { return rocket_rate_; }
  const std::vector<double>& line_rate() const { return line_rate_; }

 private:
  static double angle(const Quaterniond& a, const Quaterniond& b) {
    const Quaterniond d = a.conjugate() * b;  // slerp goes the short way: |w|
    return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
  }
  /// Interval index i (at most n - 2) and fraction f in [0, 1] of u.
  [[nodiscard]] std::pair<std::size_t, double> split(double u) const {
    if (s_.size() < 2) return {0, 0.0};
    const double last = static_cast<double>(s_.size() - 2);
    const double i = std::clamp(std::floor(u), 0.0, last);
    return {static_cast<std::size_t>(i), std::clamp(u - i, 0.0, 1.0)};
  }

  const std::vector<PoseSample>& s_;
  std::vector<Quaterniond> q_M_, q_R_;
  std::vector<double> crew_rate_, rocket_rate_, line_rate_;
};

using Endpoints = std::function<std::pair<Vector3d, Vector3d>(const TrackPath::Pose&)>;

/// One primitive and how it moves: its end points in a pose, its radius and its motion bound.
struct Primitive {
  Endpoints ends;
  double radius_ft;
  const std::vector<double>* rate;
};

/// The least clearance of one primitive over [u0, u1] against the parts in `mask`, by
/// conservative advancement: after an evaluation giving f with the running minimum m, no point
/// of the primitive can come nearer than m before it has moved f - m (the clearance is
/// 1-Lipschitz in the motion of its points), so the next evaluation is that far on, and never
/// less than kSubstepMotion_ft. `each` sees every pair of consecutive evaluations.
template <class Each>
std::optional<Approach> sweep(const AircraftSurfaces& aircraft, const TrackPath& path, Window w, const Primitive& prim,
                              PartMask mask, const Each& each) {
  std::optional<Approach> out;
  if (!(w.u0 <= w.u1) || mask == 0U) return out;
  double m = kInf;
  double u = w.u0;
  std::optional<std::pair<Vector3d, Vector3d>> previous;
  for (;;) {
    const auto ends = prim.ends(path.pose(u));
    if (previous) each(*previous, ends);
    previous = ends;
    const Proximity prox = aircraft.capsule(ends.first, ends.second, prim.radius_ft, mask);
    if (prox.distance_ft < m) {
      m = prox.distance_ft;
      out = Approach{prox, path.time(u)};
    }
    if (u >= w.u1) break;
    const double step = std::max(kSubstepMotion_ft, prox.distance_ft - m);
    const double next = path.advance(u, step, w.u1, *prim.rate);
    u = next > u ? next : w.u1;
  }
  return out;
}

std::optional<Approach> sweep(const AircraftSurfaces& aircraft, const TrackPath& path, Window w, const Primitive& prim,
                              PartMask mask) {
  return sweep(aircraft, path, w, prim, mask, [](const auto&, const auto&) {});
}

void keep_least(std::optional<Approach>& best, const std::optional<Approach>& a) {
  if (a && (!best || a->at.distance_ft < best->at.distance_ft)) best = a;
}

/// t_x: the first u in [u0, u1] at which the crewman's axis segment is out of the chimney,
/// scanned at steps of at most kEgressScan_ft of motion and bisected to kEgressTol_s.
constexpr double kEgressScan_ft = 0.05;
constexpr double kEgressTol_s = 1e-7;
std::optional<double> egress_u(const TrackPath& path, Window w, const Primitive& crew, const BodySizes& sizes,
                               const Rules& rules) {
  const auto inside = [&](double u) {
    const auto [p0, p1] = crew.ends(path.pose(u));
    return segment_in_chimney(p0, p1, sizes, rules);
  };
  if (!inside(w.u0)) return w.u0;
  double u = w.u0;
  while (u < w.u1) {
    const double next = path.advance(u, kEgressScan_ft, w.u1, *crew.rate);
    const double v = next > u ? next : w.u1;
    if (!inside(v)) {
      double lo = u;  // inside
      double hi = v;  // out
      while (path.time(hi) - path.time(lo) > kEgressTol_s && hi - lo > 1e-15) {
        const double mid = 0.5 * (lo + hi);
        (inside(mid) ? lo : hi) = mid;
      }
      return hi;
    }
    u = v;
  }
  return std::nullopt;
}

/// The tail clearance: at the first instant the CG passes aft of the fin tip's leading edge,
/// the height of the capsule's lowest point above the fin tip.
std::optional<double> tail_clearance(const TrackPath& path, const Primitive& crew, const Eigen::Vector2d& fin_tip,
                                     double radius_ft) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double x0 = path.sample(i).p_AM_A.x() - fin_tip.x();
    const double x1 = path.sample(i + 1).p_AM_A.x() - fin_tip.x();
    if (x0 >= 0.0 && x1 < 0.0) {
      const double u = static_cast<double>(i) + x0 / (x0 - x1);
      const auto [p0, p1] = crew.ends(path.pose(u));
      return std::min(p0.y(), p1.y()) - radius_ft - fin_tip.y();
    }
  }
  return std::nullopt;
}

/// The least signed distance of the CG path over [u0, u1] to the convex hull. The signed
/// distance to a convex body is a convex function of the point, so along each straight stretch
/// of the path it is unimodal: golden-section search per stretch, skipped where the
/// 1-Lipschitz bound (f(a) + f(b) - |b - a|) / 2 cannot beat the running minimum.
std::optional<Approach> envelope(const ConvexHull& hull, const TrackPath& path, Window w) {
  std::optional<Approach> best;
  if (!(w.u0 <= w.u1)) return best;
  const auto f = [&](double u) { return hull.signed_distance(path.pose(u).p_AM_A); };
  const auto consider = [&](double u, double v) {
    if (!best || v < best->at.distance_ft) best = Approach{Proximity{v, "hull", path.pose(u).p_AM_A, {}}, path.time(u)};
  };
  for (double a = w.u0; a < w.u1 || (a == w.u1 && !best);) {
    const double b = std::min(w.u1, std::floor(a) + 1.0);
    const double fa = f(a);
    const double fb = f(b);
    consider(a, fa);
    consider(b, fb);
    const double len = (path.pose(b).p_AM_A - path.pose(a).p_AM_A).norm();
    if (0.5 * (fa + fb - len) < best->at.distance_ft) {
      constexpr double kGolden = 0.6180339887498949;
      double lo = a;
      double hi = b;
      double x1 = hi - kGolden * (hi - lo);
      double x2 = lo + kGolden * (hi - lo);
      double f1 = f(x1);
      double f2 = f(x2);
      for (int it = 0; it < 80 && (hi - lo) * len > 1e-7; ++it) {
        if (f1 < f2) {
          hi = x2, x2 = x1, f2 = f1, x1 = hi - kGolden * (hi - lo), f1 = f(x1);
        } else {
          lo = x1, x1 = x2, f1 = f2, x2 = lo + kGolden * (hi - lo), f2 = f(x2);
        }
      }
      consider(x1, f1);
      consider(x2, f2);
    }
    if (b <= a) break;
    a = b;
  }
  return best;
}

/// Whether a line end point crossed the propeller's disc between two evaluations: the crossing
/// of the disc's plane, interpolated, within its radius.
bool crosses_disc(const Disc& disc, const Vector3d& a, const Vector3d& b) {
  const double da = disc.normal_A.dot(a - disc.centre_A);
  const double db = disc.normal_A.dot(b - disc.centre_A);
  if ((da > 0.0) == (db > 0.0) || da == db) return false;
  const Vector3d x = a + da / (da - db) * (b - a);
  return (x - disc.centre_A).norm() <= disc.radius_ft;
}

}  // namespace

ClearanceResult judge_clearance(const AircraftSurfaces& aircraft, const Track& track, const BodySizes& sizes,
                                const Rules& rules) {
  ClearanceResult result;
  result.horizon = rules.horizon;
  if (track.samples.empty()) return result;
  const TrackPath path(track, sizes);

  const Primitive crew{[&](const TrackPath::Pose& p) {
                         const Vector3d m2 = p.q_AM * Vector3d::UnitY();
                         return std::pair<Vector3d, Vector3d>{model::feet_point(p.p_AM_A, m2, sizes),
                                                              model::head_point(p.p_AM_A, m2, sizes)};
                       },
                       sizes.crew_radius_ft, &path.crew_rate()};
  const Primitive rocket{[&](const TrackPath::Pose& p) {
                           const Vector3d r1 = p.q_AR * Vector3d::UnitX();
                           const double half = 0.5 * sizes.rocket_length_ft;
                           return std::pair<Vector3d, Vector3d>{p.p_AR_A - half * r1, p.p_AR_A + half * r1};
                         },
                         sizes.rocket_radius_ft, &path.rocket_rate()};
  const Primitive line{[&](const TrackPath::Pose& p) {
                         return std::pair<Vector3d, Vector3d>{tie_point_A(p.p_AR_A, p.q_AR, sizes),
                                                              harness_point_A(p.p_AM_A, p.q_AM, sizes)};
                       },
                       0.0, &path.line_rate()};

  // The window W: emergence to the first box exit (the simulation's event), or to the end.
  const double u_last = path.u_last();
  const double u_emerge = track.emergence_s ? path.u_of_time(*track.emergence_s) : kInf;
  const bool emerged = u_emerge != kInf;
  double u_exit = kInf;
  if (track.box_exit_s) u_exit = path.u_of_time(*track.box_exit_s);
  const double u_end = emerged ? (rules.horizon == Horizon::end ? u_last : std::min(u_exit, u_last)) : u_last;

  // Rocket from launch, the line from its first taut instant while attached: information.
  result.rocket = sweep(aircraft, path, {0.0, u_end}, rocket, kAllParts);
  double u_release = u_last;
  if (track.release_s) {
    u_release = std::min(u_release, path.u_of_time(*track.release_s));
  } else {
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (!path.sample(i).line_attached) {
        u_release = static_cast<double>(i);
        break;
      }
    }
  }
  if (track.deploy_s) {
    const Window lw{path.u_of_time(*track.deploy_s), std::min(u_end, u_release)};
    result.line = sweep(aircraft, path, lw, line, kAllParts);
    bool crossed = false;
    const Disc& disc = aircraft.propeller_disc();
    const auto outside_fuselage =
        sweep(aircraft, path, lw, line, kAllParts & ~part_bit(kFuselage), [&](const auto& before, const auto& after) {
          crossed = crossed || crosses_disc(disc, before.first, after.first) ||
                    crosses_disc(disc, before.second, after.second);
        });
    result.line_fouled = crossed || (outside_fuselage && outside_fuselage->at.distance_ft <= 0.0);
  }

  result.tail_clearance_ft = tail_clearance(path, crew, aircraft.fin_tip_leading_edge_A(), sizes.crew_radius_ft);
  if (!emerged) return result;
  result.window_end_s = path.time(u_end);

  // Egress, then the strike test as the least of the stretch before it and every part after.
  const std::optional<double> u_x = egress_u(path, {u_emerge, u_end}, crew, sizes, rules);
  const double u_before_end = u_x ? *u_x : u_end;
  std::optional<Approach> before = sweep(aircraft, path, {u_emerge, u_before_end}, crew, kAllParts);
  if (u_x && *u_x <= u_emerge) before.reset();  // out at once: [emergence, t_x) is empty
  if (before) result.egress_clearance_ft = before->at.distance_ft;
  result.strike = before;
  if (u_x) {
    result.egress_s = path.time(*u_x);
    for (std::size_t i = 0; i < kJudgedParts.size(); ++i) {
      result.parts[i] = sweep(aircraft, path, {*u_x, u_end}, crew, part_bit(i));
      keep_least(result.strike, result.parts[i]);
      if (i != kFuselage) keep_least(result.miss, result.parts[i]);
    }
    const auto env = envelope(aircraft.hull(), path, {*u_x, u_end});
    if (env) {
      result.envelope_ft = env->at.distance_ft;
      result.envelope_t_s = env->t_s;
    }
  }
  result.clear = !result.strike || result.strike->at.distance_ft > sizes.clear_margin_ft;

  // A recontact: a later entry of the CG into the grown box after the first exit.
  if (u_exit != kInf) {
    Eigen::AlignedBox3d box = aircraft.bounds_ft();
    box.min().array() -= sizes.box_margin_ft;
    box.max().array() += sizes.box_margin_ft;
    for (const Window& w : path.inside_box(box, u_exit)) {
      if (w.u0 <= u_exit + 1e-9) continue;  // the exit itself, on the box's face
      const auto least = sweep(aircraft, path, {w.u0, u_last}, crew, kAllParts);
      if (least) {
        result.recontact = Recontact{path.time(w.u0), *least, least->at.distance_ft <= sizes.clear_margin_ft};
      }
      break;
    }
  }
  return result;
}

}  // namespace tres::judge
