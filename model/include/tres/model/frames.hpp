#pragma once
// The frames of docs/model.md §2, stated once. Every frame is right-handed; R_XY turns Y-axis
// components into X-axis ones, p_XY_Z is Y relative to X in Z axes.
//   E  earth: axis 1 north, 2 up, 3 east (flat, inertial)
//   A  aircraft: 1 forward, 2 up toward the canopy, 3 along the right wing; origin at the
//      seated crewman's CG (the aircraft's reference point)
//   R  rocket: 1 toward the nose (the thrust line); origin at its CG
//   M  crewman: 1 out of his chest, 2 from his feet to his head, 3 to his right; origin at his CG
// The aircraft's attitude from heading psi (THAB), pitch theta (THAV), bank phi (THAR):
//   R_EA = Ry(-psi) Rz(theta) Rx(phi)
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tres::model {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Right-handed rotations about E's axes 1 (north), 2 (up), 3 (east), as matrices.
[[nodiscard]] Mat3 rot1(double a);
[[nodiscard]] Mat3 rot2(double a);
[[nodiscard]] Mat3 rot3(double a);

/// R_EA = Ry(-psi) Rz(theta) Rx(phi) as the product of the three matrices: the simulation's and
/// the judgement's form (heading psi east of north, pitch theta, bank phi right wing down).
[[nodiscard]] Mat3 R_EA_from_angles(double heading_rad, double pitch_rad, double bank_rad);

/// The same rotation as the product of three quaternions (Eigen's AngleAxis): the renderer's
/// form. It agrees with R_EA_from_angles to rounding (~1e-16, tests/model), not bit for bit;
/// the figures' baselines were drawn with it, so the renderer keeps it.
[[nodiscard]] Quat q_EA_from_angles(double heading_rad, double pitch_rad, double bank_rad);

}  // namespace tres::model
