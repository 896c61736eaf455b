#pragma once
// Clearance of the crewman (a capsule), the rocket (a capsule) and the line (a segment) from the
// aircraft's parts (docs/model.md §10 item 2), against the same model the renderer draws: the strike
// test over the window, egress from the cockpit's chimney, the miss distance and the per-part
// minima after it, the tail clearance, the envelope, and a recontact after the box exit.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tres/assets/model.hpp"
#include "tres/judge/hull.hpp"
#include "tres/judge/track.hpp"

namespace tres {
struct ByteWriter;
struct ByteReader;
}  // namespace tres

namespace tres::judge {

namespace geometry {
struct PartWalk;  // judge/src/geometry_bvh.hpp: the per-part primitive queries
}

/// The judged parts, by their node names in the aircraft model, in the order of summary.json's
/// `parts` (docs/model.md §10). Each is a closed solid but the propeller, a disc of zero thickness.
inline constexpr std::array<std::string_view, 7> kJudgedParts = {
    "fin", "tailplane_left", "tailplane_right", "wing_left", "wing_right", "fuselage", "propeller"};
inline constexpr std::size_t kFuselage = 5;
inline constexpr std::size_t kPropeller = 6;

/// A set of judged parts, bit i for kJudgedParts[i].
using PartMask = std::uint32_t;
inline constexpr PartMask kAllParts = (1U << kJudgedParts.size()) - 1U;
inline constexpr PartMask part_bit(std::size_t i) { return 1U << i; }

/// The nearest approach of one primitive to the aircraft.
struct Proximity {
  double distance_ft = 0.0;                                 ///< surface gap minus the radius; negative = penetration
  std::string part;                                         ///< one of kJudgedParts
  Eigen::Vector3d on_body_A = Eigen::Vector3d::Zero();      ///< nearest point on the segment axis
  Eigen::Vector3d on_aircraft_A = Eigen::Vector3d::Zero();  ///< nearest point on the aircraft
};

/// The propeller's disc: centre, unit normal (along A's x) and radius, from the model.
struct Disc {
  Eigen::Vector3d centre_A = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_A = Eigen::Vector3d::UnitX();
  double radius_ft = 0.0;
};

/// The aircraft's judged surfaces (every part but the canopy) in A axes, with a bounding-volume
/// tree over each part's triangles and the convex hull of them all.
class AircraftSurfaces {
 public:
  explicit AircraftSurfaces(const assets::Model& aircraft);
  ~AircraftSurfaces();
  AircraftSurfaces(AircraftSurfaces&&) noexcept;
  AircraftSurfaces& operator=(AircraftSurfaces&&) noexcept;

  /// Capsule from p0 to p1 (A axes, ft) of the given radius, against the parts in `parts`.
  [[nodiscard]] Proximity capsule(const Eigen::Vector3d& p0_A, const Eigen::Vector3d& p1_A, double radius_ft,
                                  PartMask parts = kAllParts) const;
  /// The same logic on other per-part primitive queries: the tests' brute-force twins
  /// (tests/support, tres::test_support::capsule_brute_force), the reference for capsule().
  [[nodiscard]] Proximity capsule_with(const geometry::PartWalk& walk, const Eigen::Vector3d& p0_A,
                                       const Eigen::Vector3d& p1_A, double radius_ft, PartMask parts = kAllParts) const;
  /// Bounding box of the judged parts, A axes, ft.
  [[nodiscard]] Eigen::AlignedBox3d bounds_ft() const;
  /// Bounding box of one judged part.
  [[nodiscard]] Eigen::AlignedBox3d part_bounds_ft(std::size_t part) const;
  /// The convex hull of every judged part's vertices (the envelope).
  [[nodiscard]] const ConvexHull& hull() const;
  [[nodiscard]] const Disc& propeller_disc() const;
  /// The fin tip's leading edge: the most forward point of the fin at its top (x, y in A).
  [[nodiscard]] Eigen::Vector2d fin_tip_leading_edge_A() const;

  /// The surfaces as bytes and back, bit for bit, so that the model's copy (cli/model_cache.cpp)
  /// spares `tres run` building the trees and the hull (1.5-2 ms of a 12 ms command); none from
  /// bytes that do not hold them.
  void write(ByteWriter& w) const;
  [[nodiscard]] static std::optional<AircraftSurfaces> read(ByteReader& r);

 private:
  AircraftSurfaces();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A least distance over a stretch of the run and when it was reached.
struct Approach {
  Proximity at;
  double t_s = 0.0;
};

/// A later entry into the grown box after the first box exit (docs/model.md §10 "Recontact").
struct Recontact {
  double t_s = 0.0;          ///< the first re-entry
  Approach least;            ///< the least distance from then to the end of the run
  bool late_strike = false;  ///< least.at.distance_ft <= CLEAR_MARGIN
};

/// The clearance figures of a whole run (docs/model.md §10 item 2). Optional members are null in
/// summary.json where docs/model.md says so.
struct ClearanceResult {
  Horizon horizon = Horizon::exit;
  std::optional<double> window_end_s;         ///< end of W (none when he never emerged)
  std::optional<Approach> strike;             ///< least d(C, S) over W: the strike test
  bool clear = false;                         ///< strike above CLEAR_MARGIN (only meaningful when emerged)
  std::optional<double> egress_s;             ///< t_x: he leaves the chimney
  std::optional<double> egress_clearance_ft;  ///< least d(C, S) over [emergence, min(t_x, end of W))
  std::optional<Approach> miss;               ///< least over [t_x, end of W] of the parts but the fuselage
  std::optional<double> tail_clearance_ft;
  std::array<std::optional<Approach>, kJudgedParts.size()> parts;  ///< per part over [t_x, end of W]
  std::optional<double> envelope_ft, envelope_t_s;                 ///< CG to the hull, over [t_x, end of W]
  std::optional<Recontact> recontact;
  std::optional<Approach> rocket;  ///< information: from launch
  std::optional<Approach> line;    ///< information: from the first taut instant, while attached
  bool line_fouled = false;        ///< the line touches a part other than the fuselage
};

/// Evaluates the track, interpolating poses between samples (slerp) finely enough that no part
/// thinner than 1 ft is skipped.
[[nodiscard]] ClearanceResult judge_clearance(const AircraftSurfaces& aircraft, const Track& track,
                                              const BodySizes& sizes, const Rules& rules = {});

/// The chimney Q of docs/model.md §10 (the cockpit opening grown by the capsule radius, up to
/// HTSTR + CHIMNEY_HEIGHT, no floor): whether any point of segment p0-p1 lies in it.
[[nodiscard]] bool segment_in_chimney(const Eigen::Vector3d& p0_A, const Eigen::Vector3d& p1_A, const BodySizes& sizes,
                                      const Rules& rules);

}  // namespace tres::judge
