#include "tres/sim/rotation.hpp"

#include <cmath>

#include "tres/sim/constants.hpp"

namespace tres::sim {

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

double elevation_rad(const Vec3& dir_E) { return std::atan2(dir_E.y(), std::hypot(dir_E.x(), dir_E.z())); }
double heading_rad(const Vec3& dir_E) { return wrap_pi(std::atan2(dir_E.z(), dir_E.x())); }

AttitudeAngles angles_from_R_EA(const Mat3& R_EA) {
  const Vec3 x = R_EA.col(0);
  const double pitch = elevation_rad(x);
  // Near the vertical the heading is undefined; take it from the up axis so the set still
  // reproduces R_EA.
  double heading =
      std::hypot(x.x(), x.z()) > 1e-12 ? heading_rad(x) : heading_rad(-R_EA.col(1) * std::copysign(1.0, x.y()));
  const Mat3 R_roll = rot3(pitch).transpose() * rot2(heading) * R_EA;  // = Rx(phi)
  const double bank = wrap_pi(std::atan2(R_roll(2, 1), R_roll(1, 1)));
  return {heading, pitch, bank};
}

Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

}  // namespace tres::sim
