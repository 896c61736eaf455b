#include "tres/sim/aircraft.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/numfmt.hpp"

namespace tres::sim {

std::size_t AircraftMotion::segment_at(double t_s) const {
  // upper_bound: the first row strictly after t; the segment starts one before it.
  const auto it =
      std::upper_bound(table.begin(), table.end(), t_s, [](double t, const AircraftRow& r) { return t < r.t_s; });
  const auto k = static_cast<std::size_t>(std::distance(table.begin(), it));
  return k == 0 ? 0 : k - 1;
}

namespace {
double fraction(const std::vector<AircraftRow>& table, std::size_t k, double t_s) {
  const double t0 = table[k].t_s, t1 = table[k + 1].t_s;
  return (t_s - t0) / (t1 - t0);
}
}  // namespace

Vec3 AircraftMotion::DVA_A(std::size_t k, double t_s) const {
  if (interpolation == Interpolation::hold || k + 1 >= table.size()) return table[k].DVA_A;
  return table[k].DVA_A + fraction(table, k, t_s) * (table[k + 1].DVA_A - table[k].DVA_A);
}

Vec3 AircraftMotion::w_EA_A(std::size_t k, double t_s) const {
  if (interpolation == Interpolation::hold || k + 1 >= table.size()) return table[k].w_EA_A;
  return table[k].w_EA_A + fraction(table, k, t_s) * (table[k + 1].w_EA_A - table[k].w_EA_A);
}

Vec3 AircraftMotion::dw_EA_A(std::size_t k) const {
  if (interpolation == Interpolation::hold || k + 1 >= table.size()) return Vec3::Zero();
  return (table[k + 1].w_EA_A - table[k].w_EA_A) / (table[k + 1].t_s - table[k].t_s);
}

namespace {

struct Kinematic {
  Vec3 p_E, v_E;
  Mat3 R_EA;
};

// One `hold` piece of length tau with constant w_A and a_A, in closed form. With W = [w]x,
// x = |w| tau and K = W / |w|:  exp(W tau) = I + sin x K + (1 - cos x) K^2,
//   int_0^tau exp(W s) ds          = tau [I + c1 K + c2 K^2],      c1 = (1 - cos x)/x, c2 = (x - sin x)/x
//   int_0^tau int_0^s exp(W u) du ds = tau^2 [I/2 + c3 K + c4 K^2],  c3 = (x - sin x)/x^2, c4 = (x^2/2 - 1 + cos x)/x^2
// so v(tau) = v + R int exp a_A and p(tau) = p + v tau + R int int exp a_A. Below x = 0.05 the
// c's come from their series (the direct forms lose digits to cancellation there).
Kinematic hold_piece(const Kinematic& k, const Vec3& w_A, const Vec3& a_A, double tau) {
  const double theta = w_A.norm();
  const double x = theta * tau;
  Mat3 E = Mat3::Identity(), I1 = tau * Mat3::Identity(), I2 = 0.5 * tau * tau * Mat3::Identity();
  if (theta > 0.0) {
    const Mat3 K = skew(w_A / theta), K2 = K * K;
    double c1, c2, c3, c4;
    if (x < 0.05) {
      const double x2 = x * x;
      c1 = x * (0.5 - x2 / 24.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0)));
      c2 = x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)));
      c3 = x / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)));
      c4 = x2 / 24.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0 * (1.0 - x2 / 90.0)));
    } else {
      const double one_minus_cos = 2.0 * std::sin(0.5 * x) * std::sin(0.5 * x);
      c1 = one_minus_cos / x;
      c2 = (x - std::sin(x)) / x;
      c3 = (x - std::sin(x)) / (x * x);
      c4 = (0.5 * x * x - one_minus_cos) / (x * x);
    }
    E += std::sin(x) * K + 2.0 * std::sin(0.5 * x) * std::sin(0.5 * x) * K2;
    I1 = tau * (Mat3::Identity() + c1 * K + c2 * K2);
    I2 = tau * tau * (0.5 * Mat3::Identity() + c3 * K + c4 * K2);
  }
  return {k.p_E + k.v_E * tau + k.R_EA * (I2 * a_A), k.v_E + k.R_EA * (I1 * a_A), k.R_EA * E};
}

// One classical Runge-Kutta step of Rdot = R [w(t)]x, vdot = R a(t), pdot = v (`linear`).
Kinematic rk4_step(const AircraftMotion& m, std::size_t seg, const Kinematic& k, double t, double h) {
  struct Rate {
    Vec3 dp, dv;
    Mat3 dR;
  };
  auto rate = [&](const Kinematic& y, double ti) {
    return Rate{y.v_E, y.R_EA * m.DVA_A(seg, ti), y.R_EA * skew(m.w_EA_A(seg, ti))};
  };
  auto add = [](const Kinematic& y, const Rate& r, double c) {
    return Kinematic{y.p_E + c * r.dp, y.v_E + c * r.dv, y.R_EA + c * r.dR};
  };
  const Rate r1 = rate(k, t);
  const Rate r2 = rate(add(k, r1, 0.5 * h), t + 0.5 * h);
  const Rate r3 = rate(add(k, r2, 0.5 * h), t + 0.5 * h);
  const Rate r4 = rate(add(k, r3, h), t + h);
  return {k.p_E + h / 6.0 * (r1.dp + 2.0 * r2.dp + 2.0 * r3.dp + r4.dp),
          k.v_E + h / 6.0 * (r1.dv + 2.0 * r2.dv + 2.0 * r3.dv + r4.dv),
          k.R_EA + h / 6.0 * (r1.dR + 2.0 * r2.dR + 2.0 * r3.dR + r4.dR)};
}

// Steps of at most this long (and, under `linear`, of at most kMaxTurn_rad of turn), so that a
// dip to the ground within an interval is seen.
constexpr double kHoldPiece_s = 0.01;
constexpr double kLinearStep_s = 1e-3;
constexpr double kMaxTurn_rad = 1e-3;

}  // namespace

namespace {
// The carry's piece length within table interval `seg` (ending at t_b) and their number.
struct Pieces {
  long n;
  double h;
  bool hold;
};
Pieces pieces_of(const AircraftMotion& m, std::size_t seg, double t_b) {
  const double t_a = m.table[seg].t_s;
  const bool hold = m.interpolation == Interpolation::hold || seg + 1 >= m.table.size();
  double max_rate = 0.0;
  if (!hold) max_rate = std::max(m.table[seg].w_EA_A.norm(), m.table[seg + 1].w_EA_A.norm());
  const double step =
      hold ? kHoldPiece_s : std::min(kLinearStep_s, max_rate > 0.0 ? kMaxTurn_rad / max_rate : kLinearStep_s);
  const double n = std::max(1.0, std::ceil((t_b - t_a) / step));
  const long count = n > 1e15 ? static_cast<long>(1e15) : static_cast<long>(n);
  return {count, (t_b - t_a) / static_cast<double>(count), hold};
}
double interval_end(const AircraftMotion& m, std::size_t seg, double T0_s) {
  return seg + 1 < m.table.size() ? std::min(m.table[seg + 1].t_s, T0_s) : T0_s;
}
}  // namespace

double carry_pieces(const AircraftMotion& m, double T0_s) {
  double total = 0.0;
  for (std::size_t seg = 0; seg < m.table.size() && m.table[seg].t_s < T0_s; ++seg)
    total += static_cast<double>(pieces_of(m, seg, interval_end(m, seg, T0_s)).n);
  return total;
}

CarriedAircraft carry_aircraft(const AircraftMotion& m, double T0_s) {
  Kinematic k{Vec3(0.0, m.altitude_ft, 0.0), m.v_EA_E,
              m.launch_R_EA ? *m.launch_R_EA : R_EA_from_angles(m.heading_rad, m.pitch_rad, m.bank_rad)};
  CarriedAircraft out;
  for (std::size_t seg = 0; seg < m.table.size() && m.table[seg].t_s < T0_s && !out.ground_t_s; ++seg) {
    const double t_a = m.table[seg].t_s;
    const auto [n, h, hold_binding] = pieces_of(m, seg, interval_end(m, seg, T0_s));
    const bool hold = hold_binding;  // a plain copy: clang 14 cannot capture a structured binding
    auto piece = [&](const Kinematic& from, double t, double tau) {
      return hold ? hold_piece(from, m.table[seg].w_EA_A, m.table[seg].DVA_A, tau) : rk4_step(m, seg, from, t, tau);
    };
    for (long i = 0; i < n; ++i) {
      const double t = t_a + static_cast<double>(i) * h;
      const Kinematic next = piece(k, t, h);
      if (next.p_E.y() <= 0.0) {
        // Down within this piece: where, to a microsecond (for the message).
        double lo = 0.0, hi = h;
        while (hi - lo > 1e-6) {
          const double mid = 0.5 * (lo + hi);
          (piece(k, t, mid).p_E.y() <= 0.0 ? hi : lo) = mid;
        }
        out.ground_t_s = t + hi;
        k = next;
        break;
      }
      k = next;
    }
  }
  // Keep the attitude a rotation (rounding over many pieces; under `linear` RK4's drift).
  out.R_EA = Quat(k.R_EA).normalized().toRotationMatrix();
  out.p_EA_E = k.p_E;
  out.v_EA_E = k.v_E;
  return out;
}

AircraftMotion enter_at(const AircraftMotion& m, double T0_s) {
  const CarriedAircraft c = carry_aircraft(m, T0_s);
  if (c.ground_t_s)
    throw InputError(
        "", "aircraft.start",
        fmt::format("the aircraft reaches the ground (altitude 0) at table time {:.4g} s, before the start "
                    "{} s; expected a start before it reaches the ground",
                    *c.ground_t_s, shortest(T0_s)));
  AircraftMotion out = m;
  out.altitude_ft = c.p_EA_E.y();  // the horizontal position is re-zeroed: E's origin stays below him
  out.v_EA_E = c.v_EA_E;
  out.launch_R_EA = c.R_EA;
  const AttitudeAngles a = angles_from_R_EA(c.R_EA);
  out.heading_rad = a.heading_rad;
  out.pitch_rad = a.pitch_rad;
  out.bank_rad = a.bank_rad;
  // The row in effect just after T0 (a row within kStartRowTolerance_s counts as at T0).
  const std::size_t k = m.segment_at(T0_s + kStartRowTolerance_s);
  AircraftRow first = m.table[k];
  if (m.interpolation == Interpolation::linear && std::abs(m.table[k].t_s - T0_s) > kStartRowTolerance_s) {
    first.DVA_A = m.DVA_A(k, T0_s);
    first.w_EA_A = m.w_EA_A(k, T0_s);
  }
  first.t_s = 0.0;
  out.table.clear();
  out.table.push_back(first);
  for (std::size_t j = k + 1; j < m.table.size(); ++j) {
    AircraftRow row = m.table[j];
    row.t_s -= T0_s;
    out.table.push_back(row);
  }
  return out;
}

}  // namespace tres::sim
