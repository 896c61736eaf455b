#pragma once
// Rotations and attitude angles (docs/model.md §2). R_XY turns Y-axis components into X-axis ones.
// The frames and R_EA from the angles are stated once, in tres/model/frames.hpp.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tres/model/frames.hpp"

namespace tres::sim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Right-handed rotations about E's axes 1 (north), 2 (up), 3 (east).
using model::rot1;
using model::rot2;
using model::rot3;

/// R_EA = Ry(-psi) Rz(theta) Rx(phi): heading psi east of north, pitch theta, bank phi (right wing down).
using model::R_EA_from_angles;

struct AttitudeAngles {
  double heading_rad, pitch_rad, bank_rad;  ///< THAB, THAV, THAR
};
/// The inverse of R_EA_from_angles; pitch in [-pi/2, pi/2], heading and bank in (-pi, pi].
[[nodiscard]] AttitudeAngles angles_from_R_EA(const Mat3& R_EA);

/// Elevation above the horizontal and heading east of north of a direction in E.
[[nodiscard]] double elevation_rad(const Vec3& dir_E);
[[nodiscard]] double heading_rad(const Vec3& dir_E);

/// [w]x, the cross-product matrix.
[[nodiscard]] Mat3 skew(const Vec3& w);

/// Angle wrapped into (-pi, pi].
[[nodiscard]] double wrap_pi(double a);

// The three below run several times in every derivative evaluation, so they are defined here
// where the compiler can inline them (docs/performance.md, "Simulation").

/// Time derivative of a body's attitude quaternion q_EB for body rates w_B (body axes):
/// qdot = 1/2 q (0, w_B), i.e. (-1/2 qv . w, 1/2 (q0 w + qv x w)) with q = (q0, qv).
[[nodiscard]] inline Eigen::Vector4d quaternion_rate(const Eigen::Vector4d& q_wxyz, const Vec3& w_B) {
  const Vec3 qv = q_wxyz.tail<3>();
  Eigen::Vector4d dq;
  dq(0) = -0.5 * qv.dot(w_B);
  dq.tail<3>() = 0.5 * (q_wxyz(0) * w_B + qv.cross(w_B));
  return dq;
}

/// Quaternion (scalar first: w, x, y, z) stored in a 4-vector, and back. Normalises.
[[nodiscard]] inline Quat to_quat(const Eigen::Vector4d& q_wxyz) {
  return Quat(q_wxyz(0), q_wxyz(1), q_wxyz(2), q_wxyz(3)).normalized();
}
[[nodiscard]] inline Eigen::Vector4d to_vec4(const Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace tres::sim
