#pragma once
// The rocket (docs/model.md §4): launch geometry, thrust, burning mass, drag.
#include <optional>

#include "tres/sim/parameters.hpp"
#include "tres/sim/rotation.hpp"

namespace tres::sim {

/// Launcher direction l in A: elevation THARV above the 1-3 plane, bearing THARB to the right.
[[nodiscard]] Vec3 launcher_axis_A(const Parameters& p);
/// R axes in A at launch: r1 = l, r3 = (-sin THARB, 0, cos THARB), r2 = r3 x r1.
[[nodiscard]] Mat3 R_AR_launch(const Parameters& p);
/// Rocket CG at launch relative to the aircraft reference point, A axes (= DR).
[[nodiscard]] Vec3 rocket_launch_cg_A(const Parameters& p);

/// The burn schedule once the ignition time is known.
struct Burn {
  double t_ignition_s;
  double t_burnout_s;  ///< t_ignition + TBR
  double t_release_s;  ///< when the tail-off falls to RELEASE_FRACTION * LJTMAX
};
[[nodiscard]] Burn burn_schedule(const Parameters& p, double t_ignition_s);

/// Thrust, lbf (docs/model.md §4): exponential build-up to LJTMAX, then exponential tail-off.
[[nodiscard]] double thrust_lbf(const Parameters& p, const std::optional<Burn>& burn, double t_s);
/// Rocket mass, slug: (WTR - DWTR clamp(t - t_ign, 0, TBR)) / g.
[[nodiscard]] double rocket_mass_slug(const Parameters& p, const std::optional<Burn>& burn, double t_s);

/// Drag by docs/model.md §4: F_i = -1/2 rho ACD_i |v_b| v_b,i in body axes (v_b air-relative).
/// Inline: twice in every derivative evaluation.
[[nodiscard]] inline Vec3 body_drag_B(double rho_slug_ft3, const Vec3& drag_areas_ft2, const Vec3& v_air_B) {
  return -0.5 * rho_slug_ft3 * v_air_B.norm() * drag_areas_ft2.cwiseProduct(v_air_B);
}

/// An aerodynamic force and its moment about the body's CG, both in body axes.
struct AeroLoad {
  Vec3 F_B;
  Vec3 M_B;
};

/// Drag by the `distributed` law (docs/model.md §4 `ROCKET_AERO`, §6 `CREW_AERO`): the part along
/// body axis `axis` from the CG's air-relative velocity v_air_B, applied at `centre_ft` along
/// that axis; the two other parts at four stations centre + (k - 5/2) length/4 (k = 1..4), each
/// with a quarter of their drag areas and its own velocity v_k = v + w x (x_k e_axis). With w = 0
/// every station sees v and the result is the one-point law's, computed as it is (so exactly).
[[nodiscard]] AeroLoad distributed_drag_B(double rho_slug_ft3, const Vec3& drag_areas_ft2, const Vec3& v_air_B,
                                          const Vec3& w_B, int axis, double centre_ft, double length_ft);

}  // namespace tres::sim
