#pragma once
// The aircraft: prescribed motion (docs/model.md §3). Not acted on by the escape system. Its state
// is integrated with the rest so that one tolerance governs everything; within a table
// interval the derivative is smooth, and table rows are integrator breakpoints.
#include <optional>
#include <vector>

#include "tres/sim/rotation.hpp"

namespace tres::sim {

enum class Interpolation { hold, linear };

/// One table row: time, kinematic acceleration of the reference point (A axes, ft/s^2,
/// gravity not included) and angular velocity (A axes, rad/s).
struct AircraftRow {
  double t_s = 0.0;
  Vec3 DVA_A = Vec3::Zero();
  Vec3 w_EA_A = Vec3::Zero();
};

/// A flight condition as the model uses it (already converted from the scenario file).
struct AircraftMotion {
  double altitude_ft = 10000.0;  ///< PA2 at t = 0
  Vec3 v_EA_E = Vec3::Zero();    ///< ground velocity of the reference point at t = 0, E
  double heading_rad = 0.0;      ///< THAB
  double pitch_rad = 0.0;        ///< THAV
  double bank_rad = 0.0;         ///< THAR
  Interpolation interpolation = Interpolation::hold;
  std::vector<AircraftRow> table;  ///< increasing times, first at 0
  Vec3 wind_E = Vec3::Zero();      ///< constant wind, E axes, ft/s
  /// The attitude at t = 0 when it was carried there (enter_at); the angles above then only
  /// describe it. Without it the attitude is R_EA_from_angles(heading, pitch, bank).
  std::optional<Mat3> launch_R_EA;

  /// Index of the table interval containing t: rows[k].t <= t < rows[k+1].t (last row holds).
  [[nodiscard]] std::size_t segment_at(double t_s) const;
  /// Acceleration and angular velocity at t within segment k (the interval is fixed so that
  /// the integrator sees the left side of a hold step up to its end).
  [[nodiscard]] Vec3 DVA_A(std::size_t k, double t_s) const;
  [[nodiscard]] Vec3 w_EA_A(std::size_t k, double t_s) const;
  /// Angular acceleration of A in E, expressed in A (zero for hold).
  [[nodiscard]] Vec3 dw_EA_A(std::size_t k) const;
};

/// The aircraft's integrated state: reference point position and velocity (E) and attitude.
struct AircraftState {
  Vec3 p_EA_E;  ///< ft
  Vec3 v_EA_E;  ///< ft/s
  Mat3 R_EA;
  Vec3 w_EA_A;      ///< rad/s
  Vec3 w_EA_E;      ///< rad/s
  Vec3 a_EA_E;      ///< kinematic acceleration, ft/s^2
  Vec3 alpha_EA_E;  ///< angular acceleration, rad/s^2
};

/// The aircraft carried along its table from table time 0 (docs/model.md §3, `aircraft.start`).
struct CarriedAircraft {
  Vec3 p_EA_E;  ///< ft, position; table time 0 at (0, PA2, 0)
  Vec3 v_EA_E;  ///< ft/s, ground velocity
  Mat3 R_EA;
  std::optional<double> ground_t_s;  ///< the first table time at which the altitude reached 0, if it did
};

/// A row within this of the start counts as at the start (docs/model.md §3).
inline constexpr double kStartRowTolerance_s = 1e-9;

/// Carries the aircraft from table time 0 to T0 by Rdot = R [w]x, vdot = R a_A, pdot = v with
/// the table's interpolation: under `hold` in closed form (constant w_A and a_A per interval),
/// under `linear` by classical Runge-Kutta with steps of at most 1 ms and 1 mrad, to about 1e-13
/// relative. Stops where the altitude first reaches 0 (ground_t_s).
[[nodiscard]] CarriedAircraft carry_aircraft(const AircraftMotion& m, double T0_s);
/// How many pieces (closed forms or Runge-Kutta steps) carry_aircraft takes to T0: its work.
[[nodiscard]] double carry_pieces(const AircraftMotion& m, double T0_s);
/// At most this many (README "Limits"): about a second of carry.
inline constexpr double kMaxCarryPieces = 10'000'000;

/// The motion entered at T0 (0 < T0 < the last row's time): the carried state as the launch
/// state (horizontal position re-zeroed) and the table read at T0 + T: its first row is the row
/// in effect just after T0 (interpolated at T0 under `linear`), the rows after T0 follow with
/// their times less T0. Throws InputError (field aircraft.start) if the aircraft reaches the
/// ground first.
[[nodiscard]] AircraftMotion enter_at(const AircraftMotion& m, double T0_s);

}  // namespace tres::sim
