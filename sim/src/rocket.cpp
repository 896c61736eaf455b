#include "tres/sim/rocket.hpp"

#include <algorithm>
#include <cmath>

#include "tres/sim/constants.hpp"

namespace tres::sim {

Vec3 launcher_axis_A(const Parameters& p) {
  return {std::cos(p.THARV) * std::cos(p.THARB), std::sin(p.THARV), std::cos(p.THARV) * std::sin(p.THARB)};
}

Mat3 R_AR_launch(const Parameters& p) {
  const Vec3 r1 = launcher_axis_A(p);
  const Vec3 r3(-std::sin(p.THARB), 0.0, std::cos(p.THARB));
  const Vec3 r2 = r3.cross(r1);
  Mat3 R;
  R.col(0) = r1;
  R.col(1) = r2.normalized();
  R.col(2) = r1.cross(R.col(1));  // completes the right-handed triad exactly
  return R;
}

Vec3 rocket_launch_cg_A(const Parameters& p) { return {p.DR1, p.DR2, p.DR3}; }

Burn burn_schedule(const Parameters& p, double t_ignition_s) {
  const double t_bo = t_ignition_s + p.TBR;
  const double F_bo = p.LJTMAX * (1.0 - std::exp(-p.TBR / p.TTB));
  const double F_rel = p.RELEASE_FRACTION * p.LJTMAX;
  // F_bo exp(-(t - t_bo)/TTD) = F_rel; if the thrust never got above F_rel, release at burnout.
  const double t_rel = F_bo > F_rel ? t_bo + p.TTD * std::log(F_bo / F_rel) : t_bo;
  return {t_ignition_s, t_bo, t_rel};
}

double thrust_lbf(const Parameters& p, const std::optional<Burn>& burn, double t_s) {
  if (!burn || t_s < burn->t_ignition_s) return 0.0;
  if (t_s < burn->t_burnout_s) return p.LJTMAX * (1.0 - std::exp(-(t_s - burn->t_ignition_s) / p.TTB));
  const double F_bo = p.LJTMAX * (1.0 - std::exp(-p.TBR / p.TTB));
  return F_bo * std::exp(-(t_s - burn->t_burnout_s) / p.TTD);
}

double rocket_mass_slug(const Parameters& p, const std::optional<Burn>& burn, double t_s) {
  const double burnt = burn ? std::clamp(t_s - burn->t_ignition_s, 0.0, p.TBR) : 0.0;
  return (p.WTR - p.DWTR * burnt) / kG0_ft_s2;
}

AeroLoad distributed_drag_B(double rho_slug_ft3, const Vec3& drag_areas_ft2, const Vec3& v_air_B, const Vec3& w_B,
                            int axis, double centre_ft, double length_ft) {
  const Vec3 e = Vec3::Unit(axis);
  const Vec3 r_centre_B = centre_ft * e;
  if (w_B.isZero(0.0)) {
    // All four stations see the CG's velocity: the one-point law at the centre.
    const Vec3 F_B = body_drag_B(rho_slug_ft3, drag_areas_ft2, v_air_B);
    return {F_B, r_centre_B.cross(F_B)};
  }
  // The part along the axis, from the CG's velocity, at the centre.
  Vec3 F_axial_B = Vec3::Zero();
  F_axial_B(axis) = -0.5 * rho_slug_ft3 * drag_areas_ft2(axis) * v_air_B.norm() * v_air_B(axis);
  AeroLoad load{F_axial_B, r_centre_B.cross(F_axial_B)};
  Vec3 quarter_areas = 0.25 * drag_areas_ft2;
  quarter_areas(axis) = 0.0;
  for (int k = 1; k <= 4; ++k) {
    const Vec3 r_k_B = (centre_ft + (k - 2.5) * length_ft / 4.0) * e;
    const Vec3 F_k_B = body_drag_B(rho_slug_ft3, quarter_areas, v_air_B + w_B.cross(r_k_B));
    load.F_B += F_k_B;
    load.M_B += r_k_B.cross(F_k_B);
  }
  return load;
}

}  // namespace tres::sim
