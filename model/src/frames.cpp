#include "tres/model/frames.hpp"

#include <cmath>

namespace tres::model {

Mat3 rot1(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}
Mat3 rot2(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}
Mat3 rot3(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Mat3 R_EA_from_angles(double heading_rad, double pitch_rad, double bank_rad) {
  return rot2(-heading_rad) * rot3(pitch_rad) * rot1(bank_rad);
}

Quat q_EA_from_angles(double heading_rad, double pitch_rad, double bank_rad) {
  return Quat(Eigen::AngleAxisd(-heading_rad, Vec3::UnitY()) * Eigen::AngleAxisd(pitch_rad, Vec3::UnitZ()) *
              Eigen::AngleAxisd(bank_rad, Vec3::UnitX()));
}

}  // namespace tres::model
