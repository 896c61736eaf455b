#pragma once
// The towline (docs/model.md §5): payout resistance, a tension-only Kelvin-Voigt line once
// deployed, crosswind drag, release.
#include "tres/sim/parameters.hpp"
#include "tres/sim/rotation.hpp"

namespace tres::sim {

enum class LineMode { payout = 0, deployed = 1, released = 2 };

/// Where the line's ends are and how fast they separate.
struct LineGeometry {
  Vec3 p_R_E;  ///< rocket tie point, ft
  Vec3 p_M_E;  ///< harness point, ft
  Vec3 v_R_E;  ///< their velocities, ft/s
  Vec3 v_M_E;
  double d_ft;       ///< |p_M - p_R|
  Vec3 u_E;          ///< unit vector from the rocket tie point to the harness
  double ddot_ft_s;  ///< rate of separation (v_M - v_R) . u
};
/// Inline: once in every derivative evaluation.
[[nodiscard]] inline LineGeometry line_geometry(const Vec3& p_R_E, const Vec3& v_R_E, const Vec3& p_M_E,
                                                const Vec3& v_M_E) {
  LineGeometry g{p_R_E, p_M_E, v_R_E, v_M_E, 0.0, Vec3::UnitY(), 0.0};
  const Vec3 r = p_M_E - p_R_E;
  g.d_ft = r.norm();
  if (g.d_ft > 0.0) g.u_E = r / g.d_ft;
  g.ddot_ft_s = (v_M_E - v_R_E).dot(g.u_E);
  return g;
}

/// Tension, lbf. Payout: TBYO + TBYD d. Deployed and `taut`: max(0, TKL (d - TL) + TVL ddot),
/// evaluated for either sign of d - TL so that the integrator sees a smooth continuation up
/// to the located slack event; deployed and slack, or released: 0.
[[nodiscard]] double line_tension_lbf(const Parameters& p, LineMode mode, bool taut, const LineGeometry& g);

/// Crosswind force on the whole line, E axes, lbf: -1/2 rho CROPE DROPE d |v_perp| v_perp with
/// v_perp the part of the midpoint's air-relative velocity normal to the line. Half goes to
/// each end.
[[nodiscard]] Vec3 line_crosswind_E(const Parameters& p, double rho_slug_ft3, const LineGeometry& g,
                                    const Vec3& wind_E);

}  // namespace tres::sim
