#pragma once
// The crewman (docs/model.md §6): seat-back rail geometry, exposure, emergence, rail friction.
#include "tres/sim/parameters.hpp"
#include "tres/sim/rotation.hpp"

namespace tres::sim {

enum class CrewMode { seated = 0, rail = 1, free = 2 };

/// Rail direction u_A = (-sin GAMM, cos GAMM, 0).
[[nodiscard]] Vec3 rail_axis_A(const Parameters& p);
/// Seated attitude R_AM: m1 = (cos GAMM, sin GAMM, 0), m2 = u_A, m3 = (0, 0, 1).
[[nodiscard]] Mat3 R_AM_seated(const Parameters& p);
/// Harness point of the seated crewman relative to the aircraft reference point, A axes.
[[nodiscard]] Vec3 seated_harness_A(const Parameters& p);
/// Rail travel at which his feet clear the structure: HMF + HTSTR / cos GAMM.
[[nodiscard]] double emergence_travel_ft(const Parameters& p);
/// Fraction of his feet-to-head length above the structure height HTSTR at travel s, measured
/// along his body; scales all three drag areas while he is on the rail [choice].
[[nodiscard]] double exposed_fraction(const Parameters& p, double s_ft);

/// The rail's split of the effective force F_eff = F - m a_frame (docs/model.md §6.1).
struct RailForces {
  double along_lbf;    ///< F_t = F_eff . u
  double friction_lbf; ///< f = CFR1C |F_eff - F_t u|
  Vec3 normal_E;       ///< F_eff - F_t u, taken by the rail
};
[[nodiscard]] RailForces rail_forces(const Parameters& p, const Vec3& F_eff_E, const Vec3& u_E);

}  // namespace tres::sim
