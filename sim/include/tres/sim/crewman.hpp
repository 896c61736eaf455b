#pragma once
// The crewman (docs/model.md §6): seat-back rail geometry, exposure, emergence, rail friction.
#include "tres/model/body.hpp"
#include "tres/model/history_schema.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sim/rotation.hpp"

namespace tres::sim {

/// Where the crewman is: the history's CREW code (tres/model/history_schema.hpp).
using CrewMode = model::CrewCode;

/// The bodies' sizes from the parameters (HMH, HMF, CREW_RADIUS, XLM1, XLM2, RL, XLR, HTSTR, GAMM).
[[nodiscard]] model::BodySizes body_sizes(const Parameters& p);

/// Rail direction u_A = (-sin GAMM, cos GAMM, 0) (model::rail_axis_A).
[[nodiscard]] Vec3 rail_axis_A(const Parameters& p);
/// Seated attitude R_AM: m1 = (cos GAMM, sin GAMM, 0), m2 = u_A, m3 = (0, 0, 1) (model::R_AM_seated).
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
  double along_lbf;     ///< F_t = F_eff . u
  double friction_lbf;  ///< f = CFR1C |F_eff - F_t u|
  Vec3 normal_E;        ///< F_eff - F_t u, taken by the rail
};
[[nodiscard]] RailForces rail_forces(const Parameters& p, const Vec3& F_eff_E, const Vec3& u_E);

}  // namespace tres::sim
