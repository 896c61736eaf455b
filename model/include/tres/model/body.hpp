#pragma once
// The bodies' geometry (docs/model.md §4, §5, §6, §10), stated once for the simulation, the
// judgement and the pictures: the sizes, the points they place on each body (in that body's own
// axes, frames.hpp), the seat-back rail, and the aircraft's box when no model is loaded.
//
// BodySizes holds plain numbers with the defaults of the docs/model.md §9 parameter table, so
// that this layer does not depend on the simulation: sim builds it from its Parameters
// (sim::body_sizes), the judge and the renderer from the run's resolved scenario.
#include <cmath>

#include <Eigen/Geometry>

#include "tres/model/frames.hpp"

namespace tres::model {

/// The sizes of the rocket and the crewman (parameter names of docs/model.md §9 in comments).
struct BodySizes {
  double head_ft = 2.5;                              ///< HMH, crewman CG to head along m2
  double feet_ft = 3.5;                              ///< HMF, crewman CG to feet along -m2
  double crew_radius_ft = 0.75;                      ///< CREW_RADIUS, the crewman's capsule (§10)
  double harness_m1_ft = 0.0;                        ///< XLM1, harness forward of his CG (along m1)
  double harness_m2_ft = 1.5;                        ///< XLM2, harness above his CG (along m2)
  double rocket_length_ft = 2.36;                    ///< RL
  double rocket_radius_ft = 0.2;                     ///< the rocket's capsule, fixed by docs/model.md §10
  double rocket_tie_ft = 1.2;                        ///< XLR, tie point aft of the rocket CG along -r1 (also its tail)
  double structure_ft = 0.5;                         ///< HTSTR, fuselage structure above the seated CG
  double rail_aft_rad = 7.0 * 0.017453292519943295;  ///< GAMM, the rail aft of the aircraft's up axis (7 deg)
};

// Points on each body, in its own axes (R for the rocket, M for the crewman), ft.

/// The rocket's tie point (the towline's end, docs/model.md §5), XLR behind its CG: (-XLR, 0, 0).
[[nodiscard]] inline Vec3 tie_point_R(const BodySizes& s) { return {-s.rocket_tie_ft, 0.0, 0.0}; }
/// The rocket's nose, the rest of its length RL ahead of the CG: (RL - XLR, 0, 0).
[[nodiscard]] inline Vec3 nose_R(const BodySizes& s) { return {s.rocket_length_ft - s.rocket_tie_ft, 0.0, 0.0}; }
/// The harness (the towline's other end), XLM1 forward of and XLM2 above his CG: (XLM1, XLM2, 0).
[[nodiscard]] inline Vec3 harness_M(const BodySizes& s) { return {s.harness_m1_ft, s.harness_m2_ft, 0.0}; }
/// His head and feet, HMH above and HMF below his CG along m2.
[[nodiscard]] inline Vec3 head_M(const BodySizes& s) { return {0.0, s.head_ft, 0.0}; }
[[nodiscard]] inline Vec3 feet_M(const BodySizes& s) { return {0.0, -s.feet_ft, 0.0}; }

// The same points placed in another frame X, given the body's CG p_X and its axis (r1 or m2) in X
// axes. Written as p +/- size * axis: every consumer uses exactly this arithmetic, so the
// simulation, the judgement and the pictures agree to the bit.

/// The tie point's offset from the rocket CG, X axes: -XLR r1.
[[nodiscard]] inline Vec3 tie_offset(const Vec3& r1_X, const BodySizes& s) { return -s.rocket_tie_ft * r1_X; }
/// The tie point, X axes: p_R - XLR r1 (= p_R + tie_offset).
[[nodiscard]] inline Vec3 tie_point(const Vec3& p_R_X, const Vec3& r1_X, const BodySizes& s) {
  return p_R_X - s.rocket_tie_ft * r1_X;
}
/// The nose, X axes: p_R + (RL - XLR) r1.
[[nodiscard]] inline Vec3 nose_point(const Vec3& p_R_X, const Vec3& r1_X, const BodySizes& s) {
  return p_R_X + (s.rocket_length_ft - s.rocket_tie_ft) * r1_X;
}
/// Head and feet, X axes: p_M + HMH m2 and p_M - HMF m2.
[[nodiscard]] inline Vec3 head_point(const Vec3& p_M_X, const Vec3& m2_X, const BodySizes& s) {
  return p_M_X + s.head_ft * m2_X;
}
[[nodiscard]] inline Vec3 feet_point(const Vec3& p_M_X, const Vec3& m2_X, const BodySizes& s) {
  return p_M_X - s.feet_ft * m2_X;
}
/// The harness, X axes, from his attitude q_XM: p_M + q_XM harness_M (the judgement's form).
[[nodiscard]] inline Vec3 harness_point(const Vec3& p_M_X, const Quat& q_XM, const BodySizes& s) {
  return p_M_X + q_XM * harness_M(s);
}
/// The harness, X axes, from his axes m1 and m2 in X: p_M + XLM1 m1 + XLM2 m2. The renderer's
/// form, summed in that order; it agrees with harness_point to rounding, not bit for bit, and
/// the figures' baselines were drawn with it.
[[nodiscard]] inline Vec3 harness_point(const Vec3& p_M_X, const Mat3& R_XM, const BodySizes& s) {
  return p_M_X + s.harness_m1_ft * R_XM.col(0) + s.harness_m2_ft * R_XM.col(1);
}

// The seat-back rail (docs/model.md §6.1).

/// The rail's upward direction u_A = (-sin GAMM, cos GAMM, 0): GAMM aft of the aircraft's up
/// axis a2, in its plane of symmetry (x forward, so aft is -x).
[[nodiscard]] inline Vec3 rail_axis_A(double rail_aft_rad) {
  return {-std::sin(rail_aft_rad), std::cos(rail_aft_rad), 0.0};
}
[[nodiscard]] inline Vec3 rail_axis_A(const BodySizes& s) { return rail_axis_A(s.rail_aft_rad); }
/// The seated crewman's attitude R_AM: m1 = (cos GAMM, sin GAMM, 0), m2 = u_A, m3 = a3.
[[nodiscard]] inline Mat3 R_AM_seated(double rail_aft_rad) {
  Mat3 R;
  R.col(0) = Vec3(std::cos(rail_aft_rad), std::sin(rail_aft_rad), 0.0);
  R.col(1) = rail_axis_A(rail_aft_rad);
  R.col(2) = Vec3(0.0, 0.0, 1.0);
  return R;
}

/// The aircraft's bounding box in A axes (ft) when no model is loaded: the overall dimensions of
/// the docs/aircraft.md layout (the box_exit event's default, the sheets' window without a model).
[[nodiscard]] inline Eigen::AlignedBox3d fallback_aircraft_box_A() {
  return {Vec3(-24.85, -7.25, -25.0), Vec3(14.0, 6.5, 25.0)};
}

}  // namespace tres::model
