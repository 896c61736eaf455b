#pragma once
// A rigid body free in six degrees of freedom (docs/model.md §6.2): m vdot = F, J wdot = M - w x J w
// in body axes, attitude by a unit quaternion. Forces, moments and gravity come from the
// caller, so the same propagation serves the rocket, the crewman and the NASA check cases.
#include <Eigen/Core>

#include "tres/sim/rotation.hpp"

namespace tres::sim {

/// The 13 numbers of a free body: position and velocity of the CG in E, q_EB (scalar first),
/// body rates w_EB_B.
using BodyVector = Eigen::Matrix<double, 13, 1>;

struct BodyView {
  Vec3 p_E, v_E;
  Quat q_EB;  ///< normalised
  Mat3 R_EB;
  Vec3 w_B;
};
/// The body's numbers with its attitude as a normalised quaternion and matrix. Inline, as
/// free_body_rate: both run for every body in every derivative evaluation.
[[nodiscard]] inline BodyView view_body(const BodyVector& x) {
  BodyView b;
  b.p_E = x.segment<3>(0);
  b.v_E = x.segment<3>(3);
  b.q_EB = to_quat(x.segment<4>(6));
  b.R_EB = b.q_EB.toRotationMatrix();
  b.w_B = x.segment<3>(10);
  return b;
}
[[nodiscard]] BodyVector pack_body(const Vec3& p_E, const Vec3& v_E, const Quat& q_EB, const Vec3& w_B);

/// What acts on the body: total force in E (gravity included) and moment about the CG in B.
struct Wrench {
  Vec3 F_E = Vec3::Zero();
  Vec3 M_B = Vec3::Zero();
};

/// d/dt of the 13 numbers (diagonal inertia J in body axes).
[[nodiscard]] inline BodyVector free_body_rate(const BodyView& b, double mass_slug, const Vec3& J_diag,
                                               const Wrench& w) {
  BodyVector dx;
  dx.segment<3>(0) = b.v_E;
  dx.segment<3>(3) = w.F_E / mass_slug;
  dx.segment<4>(6) = quaternion_rate(to_vec4(b.q_EB), b.w_B);
  // Euler's equations: J wdot = M - w x (J w)
  const Vec3 Jw = J_diag.cwiseProduct(b.w_B);
  dx.segment<3>(10) = (w.M_B - b.w_B.cross(Jw)).cwiseQuotient(J_diag);
  return dx;
}

}  // namespace tres::sim
