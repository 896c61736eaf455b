// The coupled system at one instant (docs/model.md §3-§6), in the order the forces build up:
// aircraft kinematics, rocket, crewman kinematics, line, aerodynamics, then each body's motion.
// evaluate() is the integrator's right-hand side: its steps are private members defined here,
// in the one translation unit, so that the compiler inlines them into it.
#include "escape_system.hpp"

#include "tres/model/constants.hpp"
#include "tres/sim/atmosphere.hpp"

namespace tres::sim {
namespace {
const Vec3 kGravity_E(0.0, -model::kG0_ft_s2, 0.0);  // E axis 2 is up

// The history's LINE column is the line mode (simulation.cpp writes it); the schema names the codes.
static_assert(static_cast<int>(LineMode::payout) == static_cast<int>(model::LineCode::payout));
static_assert(static_cast<int>(LineMode::deployed) == static_cast<int>(model::LineCode::deployed));
static_assert(static_cast<int>(LineMode::released) == static_cast<int>(model::LineCode::released));
}  // namespace

/// Step 3's results that the later steps share.
struct EscapeSystem::CrewFrame {
  bool free = false;
  BodyView M;                 // the crewman as a free body; set only when he is free
  Vec3 rho_E = Vec3::Zero();  // on the rail: his CG from the aircraft point, E
  Vec3 u_E;                   // the rail axis in E
};
/// The line's force on each body (docs/model.md §5), E.
struct EscapeSystem::LineForces {
  Vec3 F_R_E;  // at the tie point
  Vec3 F_M_E;  // at the harness
};
/// Drag and its moment about each CG (docs/model.md §4, §6), body axes.
struct EscapeSystem::AeroLoads {
  Vec3 drag_R_B, moment_R_B = Vec3::Zero();
  Vec3 drag_M_B, moment_M_B = Vec3::Zero();  // the crewman's moment is used when he is free
};

EscapeSystem::EscapeSystem(const Parameters& p, const AircraftMotion& aircraft)
    : p_(p),
      ac_(aircraft),
      sizes_(body_sizes(p)),
      u_A_(model::rail_axis_A(sizes_)),
      R_AM0_(model::R_AM_seated(sizes_.rail_aft_rad)),
      q_AM0_(R_AM0_),
      harness_M_(model::harness_M(sizes_)),
      tie_R_(model::tie_point_R(sizes_)),
      rocket_areas_(p.ACDR1, p.ACDR2, p.ACDR3),
      crew_areas_(p.ACDM1, p.ACDM2, p.ACDM3),
      J_R_(p.XJR1, p.XJR2, p.XJR3),
      J_M_(p.XJM1, p.XJM2, p.XJM3),
      s_emerge_(emergence_travel_ft(p)) {}

State EscapeSystem::initial_state() const {
  State y = State::Zero();
  // Entered at aircraft.start > 0, the attitude is the one carried there (docs/model.md §3).
  const Mat3 R_EA = ac_.launch_R_EA ? *ac_.launch_R_EA : R_EA_from_angles(ac_.heading_rad, ac_.pitch_rad, ac_.bank_rad);
  const Quat q_EA(R_EA);
  const Vec3 w_EA_E = R_EA * ac_.w_EA_A(0, 0.0);
  y.segment<3>(kAircraft + 3) = ac_.v_EA_E;
  y.segment<4>(kAircraft + 6) = to_vec4(q_EA);

  // Rocket leaving the catapult (docs/model.md §4): at DR, moving with the aircraft point it
  // occupies plus VRL along the launcher; spinning with the aircraft plus WRO about r1.
  const Vec3 DR_E = R_EA * rocket_launch_cg_A(p_);
  const Vec3 v_R_E = ac_.v_EA_E + w_EA_E.cross(DR_E) + p_.VRL * (R_EA * launcher_axis_A(p_));
  const Mat3 R_ER = R_EA * R_AR_launch(p_);
  const Vec3 w_R_B = R_ER.transpose() * w_EA_E + Vec3(p_.WRO, 0.0, 0.0);
  y.segment<13>(kRocket) = pack_body(DR_E, v_R_E, Quat(R_ER), w_R_B);
  // Crewman seated: s = 0, sdot = 0 (the rest of his slots stay zero until he emerges).
  return y;
}

void EscapeSystem::derivative(double t, const State& y, const Phase& phase, State& dy) const {
  Snapshot snap;
  evaluate(t, y, phase, snap);
  dy = snap.dy;
}

// 1. Aircraft, prescribed (docs/model.md §3): Rdot = R [w]x, vdot = R a_A, pdot = v.
inline Quat EscapeSystem::aircraft_kinematics(double t, const State& y, const Phase& ph, const Vec3& launch_E,
                                              Snapshot& o) const {
  AircraftState& A = o.aircraft;
  const Quat q_EA = to_quat(y.segment<4>(kAircraft + 6));
  A.R_EA = q_EA.toRotationMatrix();
  A.p_EA_E = y.segment<3>(kAircraft) + launch_E;
  A.v_EA_E = y.segment<3>(kAircraft + 3);
  A.w_EA_A = ac_.w_EA_A(ph.segment, t);
  A.w_EA_E = A.R_EA * A.w_EA_A;
  A.a_EA_E = A.R_EA * ac_.DVA_A(ph.segment, t);
  A.alpha_EA_E = A.R_EA * ac_.dw_EA_A(ph.segment);  // d/dt(R w_A) = R [w]x w + R wdot = R wdot
  o.dy.setZero();
  o.dy.segment<3>(kAircraft) = A.v_EA_E;
  o.dy.segment<3>(kAircraft + 3) = A.a_EA_E;
  o.dy.segment<4>(kAircraft + 6) = quaternion_rate(to_vec4(q_EA), A.w_EA_A);
  return q_EA;
}

// 2. Rocket state, mass and thrust (docs/model.md §4).
inline BodyView EscapeSystem::rocket_kinematics(double t, const State& y, const Phase& ph, const Vec3& launch_E,
                                                double half_line_mass, Snapshot& o) const {
  const BodyView R = view_body(y.segment<13>(kRocket));
  o.p_R_E = R.p_E + launch_E;
  o.v_R_E = R.v_E;
  o.R_ER = R.R_EB;
  o.q_ER = R.q_EB;
  o.w_R_B = R.w_B;
  o.thrust_lbf = thrust_lbf(p_, ph.burn, t);
  o.mass_R_slug = rocket_mass_slug(p_, ph.burn, t) + half_line_mass;
  return R;
}

// 3. Crewman kinematics: on the rail he is carried by the aircraft (docs/model.md §6.1).
inline EscapeSystem::CrewFrame EscapeSystem::crew_kinematics(const State& y, const Phase& ph, const Quat& q_EA,
                                                             const Vec3& launch_E, double half_line_mass,
                                                             Snapshot& o) const {
  const AircraftState& A = o.aircraft;
  CrewFrame c;
  c.u_E = A.R_EA * u_A_;
  c.free = ph.crew == CrewMode::free;
  if (c.free) {
    c.M = view_body(y.segment<13>(kCrew));
    o.p_M_E = c.M.p_E + launch_E;
    o.v_M_E = c.M.v_E;
    o.R_EM = c.M.R_EB;
    o.q_EM = c.M.q_EB;
    o.w_M_E = o.R_EM * c.M.w_B;
    o.s_ft = o.sdot_ft_s = 0.0;
  } else {
    o.s_ft = y(kCrew);
    o.sdot_ft_s = y(kCrew + 1);
    c.rho_E = o.s_ft * c.u_E;
    o.p_M_E = A.p_EA_E + c.rho_E;
    o.v_M_E = A.v_EA_E + A.w_EA_E.cross(c.rho_E) + o.sdot_ft_s * c.u_E;
    o.q_EM = q_EA * q_AM0_;
    o.R_EM = o.q_EM.toRotationMatrix();
    o.w_M_E = A.w_EA_E;
  }
  o.mass_M_slug = p_.WTM / model::kG0_ft_s2 + half_line_mass;
  return c;
}

// 4. Towline between the rocket tie point and the harness (docs/model.md §5).
inline EscapeSystem::LineForces EscapeSystem::line_forces(const Phase& ph, bool attached, Snapshot& o) const {
  const Vec3 w_R_E = o.R_ER * o.w_R_B;
  const Vec3 r_tie_E = model::tie_offset(o.R_ER.col(0), sizes_);
  const Vec3 r_harness_E = o.R_EM * harness_M_;
  o.line = line_geometry(o.p_R_E + r_tie_E, o.v_R_E + w_R_E.cross(r_tie_E), o.p_M_E + r_harness_E,
                         o.v_M_E + o.w_M_E.cross(r_harness_E));
  o.tension_lbf = line_tension_lbf(p_, ph.line, ph.taut, o.line);
  Vec3 F_wind_E = Vec3::Zero();
  if (attached) {
    const double rho_mid = air_density_slug_ft3(0.5 * (o.line.p_R_E.y() + o.line.p_M_E.y()));
    F_wind_E = line_crosswind_E(p_, rho_mid, o.line, ac_.wind_E);
  }
  return {o.tension_lbf * o.line.u_E + 0.5 * F_wind_E, -o.tension_lbf * o.line.u_E + 0.5 * F_wind_E};
}

// 5. Aerodynamic drag on the CG's air-relative velocity (docs/model.md §4, §6). With ROCKET_AERO /
// CREW_AERO `distributed`, the lateral (rocket) or frontal and lateral (crewman) drag is taken at
// four stations along the body, which also makes a moment.
inline EscapeSystem::AeroLoads EscapeSystem::aero_loads(const CrewFrame& c, Snapshot& o) const {
  AeroLoads a;
  o.rho_R = air_density_slug_ft3(o.p_R_E.y());
  o.rho_M = air_density_slug_ft3(o.p_M_E.y());
  const Vec3 v_air_R_B = o.R_ER.transpose() * (o.v_R_E - ac_.wind_E);
  if (p_.ROCKET_AERO == AeroLaw::cg) {
    a.drag_R_B = body_drag_B(o.rho_R, rocket_areas_, v_air_R_B);
  } else {
    const AeroLoad load = distributed_drag_B(o.rho_R, rocket_areas_, v_air_R_B, o.w_R_B, 0, 0.0, p_.RL);
    a.drag_R_B = load.F_B;
    a.moment_R_B = load.M_B;
  }
  const double exposure = c.free ? 1.0 : exposed_fraction(p_, o.s_ft);
  const Vec3 v_air_M_B = o.R_EM.transpose() * (o.v_M_E - ac_.wind_E);
  if (p_.CREW_AERO == AeroLaw::cg) {
    a.drag_M_B = exposure * body_drag_B(o.rho_M, crew_areas_, v_air_M_B);
  } else {
    const AeroLoad load =
        distributed_drag_B(o.rho_M, crew_areas_, v_air_M_B, c.free ? c.M.w_B : Vec3(o.R_EM.transpose() * o.w_M_E), 1,
                           -p_.HMA, p_.HMH + p_.HMF);
    a.drag_M_B = exposure * load.F_B;
    a.moment_M_B = exposure * load.M_B;
  }
  return a;
}

// 6. Rocket: free 6-DOF; thrust along r1 through the CG; line force at the tie point.
inline void EscapeSystem::rocket_motion(const BodyView& R, const LineForces& line, const AeroLoads& aero,
                                        Snapshot& o) const {
  Wrench WR;
  WR.F_E = o.mass_R_slug * kGravity_E + o.thrust_lbf * o.R_ER.col(0) + o.R_ER * aero.drag_R_B + line.F_R_E;
  WR.M_B = tie_R_.cross(o.R_ER.transpose() * line.F_R_E);
  if (p_.ROCKET_AERO == AeroLaw::distributed) WR.M_B += aero.moment_R_B;
  o.dy.segment<13>(kRocket) = free_body_rate(R, o.mass_R_slug, J_R_, WR);
}

// 7. Crewman: on the rail (effective force, friction, stick/slip) or free 6-DOF.
inline void EscapeSystem::crew_motion(const Phase& ph, const CrewFrame& c, const LineForces& line,
                                      const AeroLoads& aero, Snapshot& o) const {
  const Vec3 F_M_E = o.mass_M_slug * kGravity_E + line.F_M_E + o.R_EM * aero.drag_M_B;
  if (c.free) {
    Wrench WM;
    WM.F_E = F_M_E;
    if (p_.CREW_AERO == AeroLaw::cg)
      WM.M_B = harness_M_.cross(o.R_EM.transpose() * line.F_M_E) + Vec3(0.0, -p_.HMA, 0.0).cross(aero.drag_M_B);
    else
      WM.M_B = harness_M_.cross(o.R_EM.transpose() * line.F_M_E) + aero.moment_M_B;
    o.dy.segment<13>(kCrew) = free_body_rate(c.M, o.mass_M_slug, J_M_, WM);
    o.a_M_E = F_M_E / o.mass_M_slug;
    o.sddot_ft_s2 = 0.0;
    o.rail = {0.0, 0.0, Vec3::Zero()};
    return;
  }
  const AircraftState& A = o.aircraft;
  const Vec3& w = A.w_EA_E;
  const Vec3 a_frame =
      A.a_EA_E + A.alpha_EA_E.cross(c.rho_E) + w.cross(w.cross(c.rho_E)) + 2.0 * w.cross(o.sdot_ft_s * c.u_E);
  o.rail = rail_forces(p_, F_M_E - o.mass_M_slug * a_frame, c.u_E);
  switch (ph.rail) {
    case RailMotion::stopped:
      o.sddot_ft_s2 = 0.0;
      break;
    case RailMotion::up:
      o.sddot_ft_s2 = (o.rail.along_lbf - o.rail.friction_lbf) / o.mass_M_slug;
      break;
    case RailMotion::down:
      o.sddot_ft_s2 = (o.rail.along_lbf + o.rail.friction_lbf) / o.mass_M_slug;
      break;
  }
  o.dy(kCrew) = o.sdot_ft_s;
  o.dy(kCrew + 1) = o.sddot_ft_s2;
  o.a_M_E = a_frame + o.sddot_ft_s2 * c.u_E;
}

void EscapeSystem::evaluate(double t, const State& y, const Phase& ph, Snapshot& o) const {
  const Vec3 launch_E(0.0, ac_.altitude_ft, 0.0);
  const bool attached = ph.line != LineMode::released;
  const double half_line_mass = attached ? 0.5 * p_.WROPE / model::kG0_ft_s2 : 0.0;  // [choice] docs/model.md §5

  const Quat q_EA = aircraft_kinematics(t, y, ph, launch_E, o);                      // 1.
  const BodyView R = rocket_kinematics(t, y, ph, launch_E, half_line_mass, o);       // 2.
  const CrewFrame crew = crew_kinematics(y, ph, q_EA, launch_E, half_line_mass, o);  // 3.
  const LineForces line = line_forces(ph, attached, o);                              // 4.
  const AeroLoads aero = aero_loads(crew, o);                                        // 5.
  rocket_motion(R, line, aero, o);                                                   // 6.
  crew_motion(ph, crew, line, aero, o);                                              // 7.
}

State EscapeSystem::emerge(double t, const State& y, const Phase& phase) const {
  Snapshot s;
  evaluate(t, y, phase, s);
  State out = y;
  out.segment<13>(kCrew) =
      pack_body(s.p_M_E - Vec3(0.0, ac_.altitude_ft, 0.0), s.v_M_E, s.q_EM, s.R_EM.transpose() * s.aircraft.w_EA_E);
  return out;
}

}  // namespace tres::sim
