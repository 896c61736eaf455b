#include "tres/sim/validate.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "input_checks.hpp"
#include "tres/common/numfmt.hpp"
#include "tres/sim/constants.hpp"

namespace tres::sim {

namespace checks {

std::string range_problem(double v, double lo, double hi, bool lo_exclusive, std::string_view unit) {
  const std::string expected =
      fmt::format("expected {} {:g} {} and at most {:g} {}", lo_exclusive ? "above" : "at least", lo, unit, hi, unit);
  if (!std::isfinite(v)) return "not a finite number; " + expected;
  const bool ok = (lo_exclusive ? v > lo : v >= lo) && v <= hi;
  return ok ? std::string() : fmt::format("{} {} is out of range; {}", shortest(v), unit, expected);
}

std::string table_value_problem(std::string_view column, double v) {
  if (!std::isfinite(v)) return "not a finite number";
  if (column.starts_with("DVA") && std::abs(v) > kMaxDVA_ft_s2)
    return fmt::format("{} ft/s^2 is out of range; expected at most {} ft/s^2 (100 g) in magnitude", shortest(v),
                       shortest(kMaxDVA_ft_s2));
  // 10 digits: the rate was read in deg/s and is held in rad/s, so 1e6 deg/s comes back as
  // 999999.9999999999.
  if (column.starts_with("WA") && std::abs(v) * kRadToDeg > kMaxRate_deg_s)
    return fmt::format("{:.10g} deg/s is out of range; expected at most {} deg/s in magnitude", v * kRadToDeg,
                       kMaxRate_deg_s);
  return {};
}

std::string table_time_problem(std::size_t row, double t_s, double t_before_s) {
  if (row == 0 && t_s != 0.0) return fmt::format("the first row is at T = {} s; expected T = 0", shortest(t_s));
  if (row > 0 && !(t_s > t_before_s))
    return fmt::format("T = {} s does not increase (the row before is at {} s); table times must increase",
                       shortest(t_s), shortest(t_before_s));
  return {};
}

std::string timer_problem(double TRF_s) {
  if (TRF_s >= 0.0 && TRF_s <= 600.0) return {};
  return fmt::format("{} s is out of range; expected 0 to 600 s", shortest(TRF_s));
}

}  // namespace checks

namespace {

void add(std::vector<Problem>& out, std::string field, std::string message) {
  if (!message.empty()) out.push_back({std::move(field), std::move(message)});
}

// The first bad row of the table: a table of 100,000 rows could otherwise give as many problems.
void check_table(const std::vector<AircraftRow>& table, std::vector<Problem>& out) {
  if (table.empty()) return add(out, "aircraft.table", "the table has no rows; expected at least the row at T = 0");
  if (table.size() > checks::kMaxTableRows)
    return add(out, "aircraft.table",
               fmt::format("{} rows is more than the limit of {}", table.size(), checks::kMaxTableRows));
  static constexpr const char* kColumns[] = {"DVA1", "DVA2", "DVA3", "WA1", "WA2", "WA3"};
  for (std::size_t k = 0; k < table.size(); ++k) {
    const std::size_t before = out.size();
    const AircraftRow& row = table[k];
    const std::string at = fmt::format("aircraft.table[{}].", k);
    std::string time = checks::table_value_problem("T", row.t_s);
    if (time.empty()) time = checks::table_time_problem(k, row.t_s, k > 0 ? table[k - 1].t_s : 0.0);
    add(out, at + "T", time);
    for (int i = 0; i < 6; ++i) {
      const double v = i < 3 ? row.DVA_A(i) : row.w_EA_A(i - 3);
      add(out, at + kColumns[i], checks::table_value_problem(kColumns[i], v));
    }
    if (out.size() > before) return;
  }
}

std::string finite_vector_problem(const Vec3& v, std::string_view unit) {
  if (v.allFinite()) return {};
  return fmt::format("[{}, {}, {}] is not finite; expected three finite numbers in {}", v.x(), v.y(), v.z(), unit);
}

std::string rotation_problem(const Mat3& R) {
  if (!R.allFinite()) return "not finite; expected a rotation matrix";
  const double off = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (off > 1e-9 || R.determinant() < 0.0)
    return fmt::format(
        "not a rotation (R^T R differs from I by {:.3g}, det {:.6g}); expected an orthonormal matrix of "
        "determinant 1",
        off, R.determinant());
  return {};
}

}  // namespace

std::vector<Problem> validate_parameters(const Parameters& p) {
  std::vector<Problem> out;
  for (const ParameterInfo& info : parameter_table())
    add(out, std::string(info.name), parameter_problem(info, p.*(info.field)));
  if (p.TRF) add(out, "TRF", checks::timer_problem(*p.TRF));
  if (p.ignition != Ignition::deploy && p.ignition != Ignition::timer)
    add(out, "ignition", "not an ignition mode; expected deploy or timer");
  if (p.JUDGE_HORIZON != JudgeHorizon::exit && p.JUDGE_HORIZON != JudgeHorizon::end)
    add(out, "JUDGE_HORIZON", "not a judging horizon; expected exit or end");
  for (const auto& [name, law] : {std::pair{"ROCKET_AERO", p.ROCKET_AERO}, std::pair{"CREW_AERO", p.CREW_AERO}})
    if (law != AeroLaw::cg && law != AeroLaw::distributed) add(out, name, "not a drag law; expected cg or distributed");
  if (out.empty()) out = consistency_problems(p);
  return out;
}

std::vector<Problem> validate_motion(const AircraftMotion& m) {
  std::vector<Problem> out;
  add(out, "aircraft.altitude_ft", checks::range_problem(m.altitude_ft, 0.0, checks::kMaxAltitude_ft, true, "ft"));
  add(out, "aircraft.v_EA_E", finite_vector_problem(m.v_EA_E, "ft/s"));
  add(out, "aircraft.wind_E", finite_vector_problem(m.wind_E, "ft/s"));
  // With launch_R_EA the angles only describe it (enter_at): finite is all they must be.
  const double any = std::numeric_limits<double>::infinity();
  auto angle = [&](const char* field, double v_rad, double limit_deg) {
    const double limit = m.launch_R_EA ? any : limit_deg;
    add(out, field, checks::range_problem(v_rad * kRadToDeg, -limit, limit, false, "deg"));
  };
  angle("aircraft.pitch_rad", m.pitch_rad, 90.0);
  angle("aircraft.heading_rad", m.heading_rad, 360.0);
  angle("aircraft.bank_rad", m.bank_rad, 360.0);
  if (m.launch_R_EA) add(out, "aircraft.launch_R_EA", rotation_problem(*m.launch_R_EA));
  if (m.interpolation != Interpolation::hold && m.interpolation != Interpolation::linear)
    add(out, "aircraft.interpolation", "not an interpolation; expected hold or linear");
  check_table(m.table, out);
  return out;
}

std::vector<Problem> validate(const Parameters& params, const AircraftMotion& aircraft) {
  std::vector<Problem> out = validate_parameters(params);
  std::vector<Problem> motion = validate_motion(aircraft);
  out.insert(out.end(), std::make_move_iterator(motion.begin()), std::make_move_iterator(motion.end()));
  return out;
}

std::vector<Problem> validate_start(const AircraftMotion& m, double T0) {
  if (std::vector<Problem> problems = validate_motion(m); !problems.empty()) return problems;
  const std::string field = "aircraft.start";
  auto one = [&](std::string message) { return std::vector<Problem>{{field, std::move(message)}}; };
  if (!std::isfinite(T0)) return one("not a finite time; expected a time in s");
  if (T0 < 0.0) return one(fmt::format("{} s is negative; expected a start at or after table time 0", shortest(T0)));
  if (T0 == 0.0) return {};
  if (m.table.size() < 2)
    return one(fmt::format("a start of {} s on a one-row table; a one-row table admits only start 0 s", shortest(T0)));
  const double last = m.table.back().t_s;
  if (T0 >= last - kStartRowTolerance_s)
    return one(fmt::format("{} s is at or beyond the table's last row ({} s); expected a start before it", shortest(T0),
                           shortest(last)));
  if (const double pieces = carry_pieces(m, T0); pieces > kMaxCarryPieces)
    return one(
        fmt::format("carrying the aircraft to {} s takes {:.3g} steps (10 ms each under hold; 1 ms or 1 mrad "
                    "of turn under linear); expected at most {:.0f} (an earlier start; README \"Limits\")",
                    shortest(T0), pieces, kMaxCarryPieces));
  const CarriedAircraft c = carry_aircraft(m, T0);
  if (c.ground_t_s)
    return one(
        fmt::format("the aircraft reaches the ground (altitude 0) at table time {:.4g} s, before the "
                    "start {} s; expected a start before it reaches the ground",
                    *c.ground_t_s, shortest(T0)));
  if (c.p_EA_E.y() > checks::kMaxAltitude_ft)
    return one(
        fmt::format("the aircraft is {:.1f} ft up at the start {} s; expected at most 60000 ft (the atmosphere "
                    "model's range)",
                    c.p_EA_E.y(), shortest(T0)));
  return {};
}

}  // namespace tres::sim
