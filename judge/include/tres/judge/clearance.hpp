#pragma once
// Clearance of the crewman (a capsule), the rocket (a capsule) and the line (a segment) from the
// aircraft's surfaces (MODEL.md §10 item 2), against the same model the renderer draws.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tres/assets/model.hpp"
#include "tres/judge/track.hpp"

namespace tres::judge {

/// The nearest approach of one primitive to the aircraft.
struct Proximity {
  double distance_ft = 0.0;      ///< surface gap minus the radius; negative = penetration
  std::string part;              ///< the node: fin, tailplane_left/_right, wing_left/_right, fuselage, propeller
  Eigen::Vector3d on_body_A = Eigen::Vector3d::Zero();     ///< nearest point on the segment axis
  Eigen::Vector3d on_aircraft_A = Eigen::Vector3d::Zero(); ///< nearest point on the aircraft
};

/// The aircraft's judged surfaces (every part but the canopy) in A axes, with a bounding-volume
/// tree over their triangles. Closed parts (fuselage, wing and tailplane halves, fin) count a segment
/// inside them as penetration; the propeller is a disc of zero thickness.
class AircraftSurfaces {
 public:
  explicit AircraftSurfaces(const assets::Model& aircraft);
  ~AircraftSurfaces();
  AircraftSurfaces(AircraftSurfaces&&) noexcept;
  AircraftSurfaces& operator=(AircraftSurfaces&&) noexcept;

  /// Capsule from p0 to p1 (A axes, ft) of the given radius.
  [[nodiscard]] Proximity capsule(const Eigen::Vector3d& p0_A, const Eigen::Vector3d& p1_A,
                                  double radius_ft) const;
  /// The same by testing every triangle (the reference for tests).
  [[nodiscard]] Proximity capsule_brute_force(const Eigen::Vector3d& p0_A, const Eigen::Vector3d& p1_A,
                                              double radius_ft) const;
  /// Bounding box of the judged parts, A axes, ft.
  [[nodiscard]] Eigen::AlignedBox3d bounds_ft() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The clearance figures of a whole run.
struct ClearanceResult {
  std::optional<Proximity> crewman;  ///< minimum from emergence on while inside the grown box
  std::optional<double> crewman_t_s;
  std::optional<Proximity> rocket;   ///< information only
  std::optional<double> rocket_t_s;
  std::optional<Proximity> line;     ///< information only (radius 0)
  std::optional<double> line_t_s;
  bool clear = false;                ///< crewman minimum above CLEAR_MARGIN (true if never inside)
};

/// Evaluates the track from emergence on, interpolating poses between samples (slerp) finely
/// enough that no part thinner than 1 ft is skipped.
[[nodiscard]] ClearanceResult judge_clearance(const AircraftSurfaces& aircraft, const Track& track,
                                              const BodySizes& sizes);

}  // namespace tres::judge
