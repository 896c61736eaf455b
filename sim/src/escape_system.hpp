#pragma once
// The coupled system: aircraft, rocket, towline and crewman, evaluated at one instant.
// Internal to tres::sim; simulation.cpp drives it through the report's sequence.
#include <optional>

#include <Eigen/Core>

#include "tres/model/body.hpp"
#include "tres/sim/aircraft.hpp"
#include "tres/sim/crewman.hpp"
#include "tres/sim/free_body.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sim/rocket.hpp"
#include "tres/sim/towline.hpp"

namespace tres::sim {

/// The integrated numbers, in one fixed-size vector:
///   [0..9]   aircraft: p (3, E, relative to its launch position), v (3, E), q_EA (4)
///   [10..22] rocket free body: p (relative to the aircraft's launch position), v, q_ER, w_R
///   [23..35] crewman: free body as the rocket; on the rail only [23] = s and [24] = sdot
/// Positions are stored relative to the aircraft's launch position so that the error control
/// sees feet of separation, not ten thousand feet of altitude.
inline constexpr int kStateSize = 36;
using State = Eigen::Matrix<double, kStateSize, 1>;
inline constexpr int kAircraft = 0, kRocket = 10, kCrew = 23;

/// On the rail: stopped (seat or rail), or sliding up or down.
enum class RailMotion { stopped = 0, up = 1, down = -1 };

/// The discrete state: what holds between events.
struct Phase {
  std::size_t segment = 0;  ///< aircraft table interval
  LineMode line = LineMode::payout;
  bool taut = false;  ///< deployed line currently taut
  CrewMode crew = CrewMode::seated;
  RailMotion rail = RailMotion::stopped;
  std::optional<Burn> burn;  ///< known from ignition on
  bool inside_box = true;    ///< crewman CG inside the aircraft's grown box
};

/// Everything derived at one instant: forces, accelerations, outputs.
struct Snapshot {
  AircraftState aircraft;
  double rho_R = 0, rho_M = 0;
  // rocket
  Vec3 p_R_E, v_R_E;  ///< absolute E
  Mat3 R_ER;
  Quat q_ER;
  Vec3 w_R_B;
  double thrust_lbf = 0, mass_R_slug = 0;
  // crewman
  Vec3 p_M_E, v_M_E, a_M_E;
  Mat3 R_EM;
  Quat q_EM;
  Vec3 w_M_E;
  double mass_M_slug = 0;
  double s_ft = 0, sdot_ft_s = 0, sddot_ft_s2 = 0;
  RailForces rail{0, 0, Vec3::Zero()};
  // line
  LineGeometry line;
  double tension_lbf = 0;
  // derivative
  State dy;
};

class EscapeSystem {
 public:
  EscapeSystem(const Parameters& p, const AircraftMotion& aircraft);

  [[nodiscard]] const Parameters& params() const noexcept { return p_; }
  [[nodiscard]] const AircraftMotion& aircraft() const noexcept { return ac_; }
  [[nodiscard]] double launch_altitude_ft() const noexcept { return ac_.altitude_ft; }

  /// The state at t = 0 (docs/model.md §3, §4, §6.1).
  [[nodiscard]] State initial_state() const;
  /// Everything at (t, y) in the given phase.
  void evaluate(double t, const State& y, const Phase& phase, Snapshot& out) const;
  /// Only the derivative (the integrator's right-hand side).
  void derivative(double t, const State& y, const Phase& phase, State& dy) const;

  /// The crewman leaves the rail: rail (s, sdot) -> free body with the rail's position,
  /// velocity, attitude and the aircraft's angular velocity (docs/model.md §6.1).
  [[nodiscard]] State emerge(double t, const State& y, const Phase& phase) const;

  [[nodiscard]] double emergence_travel() const noexcept { return s_emerge_; }

 private:
  // The steps of evaluate(), in its order (escape_system.cpp).
  struct CrewFrame;
  struct LineForces;
  struct AeroLoads;
  Quat aircraft_kinematics(double t, const State& y, const Phase& ph, const Vec3& launch_E, Snapshot& o) const;
  BodyView rocket_kinematics(double t, const State& y, const Phase& ph, const Vec3& launch_E, double half_line_mass,
                             Snapshot& o) const;
  CrewFrame crew_kinematics(const State& y, const Phase& ph, const Quat& q_EA, const Vec3& launch_E,
                            double half_line_mass, Snapshot& o) const;
  LineForces line_forces(const Phase& ph, bool attached, Snapshot& o) const;
  AeroLoads aero_loads(const CrewFrame& c, Snapshot& o) const;
  void rocket_motion(const BodyView& R, const LineForces& line, const AeroLoads& aero, Snapshot& o) const;
  void crew_motion(const Phase& ph, const CrewFrame& c, const LineForces& line, const AeroLoads& aero,
                   Snapshot& o) const;

  Parameters p_;
  AircraftMotion ac_;
  model::BodySizes sizes_;  // the body points' sizes (tres/model/body.hpp)
  Vec3 u_A_;                // rail axis
  Mat3 R_AM0_;              // seated attitude
  Quat q_AM0_;
  Vec3 harness_M_;  // harness point in M axes
  Vec3 tie_R_;      // tie point in R axes
  Vec3 rocket_areas_, crew_areas_, J_R_, J_M_;
  double s_emerge_;
};

}  // namespace tres::sim
