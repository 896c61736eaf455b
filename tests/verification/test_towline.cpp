// Two point masses on the deployed line (line_geometry + line_tension_lbf, docs/model.md §5): the
// separation is a damped oscillator of natural frequency sqrt(k/mu) and damping ratio
// c / (2 sqrt(k mu)), mu the reduced mass, and the line never pushes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "integrate.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sim/towline.hpp"

namespace tres::verification {
namespace {

using sim::Vec3;
using State = Eigen::Matrix<double, 12, 1>;  // rocket end p, v; crewman end p, v (E, ft, ft/s)

const Vec3 kLine = Vec3(1.0, 2.0, -2.0) / 3.0;  // unit, from the rocket end to the crewman end
const Vec3 kDrift(150.0, -20.0, 35.0);          // a common velocity: nothing may depend on it

struct TwoMasses {
  sim::Parameters p;
  double m_R, m_M;      // slug
  double F_pull = 0.0;  // lbf on the rocket end, away from the crewman (along -kLine)

  sim::LineGeometry geometry(const State& y) const {
    return sim::line_geometry(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6), y.segment<3>(9));
  }
  double tension(const State& y) const { return sim::line_tension_lbf(p, sim::LineMode::deployed, true, geometry(y)); }
  void operator()(double, const State& y, State& dy) const {
    const sim::LineGeometry g = geometry(y);
    const double T = sim::line_tension_lbf(p, sim::LineMode::deployed, true, g);
    dy.segment<3>(0) = y.segment<3>(3);
    dy.segment<3>(3) = (T * g.u_E - F_pull * kLine) / m_R;  // +T u on the rocket (docs/model.md §5)
    dy.segment<3>(6) = y.segment<3>(9);
    dy.segment<3>(9) = -T * g.u_E / m_M;  // -T u on the crewman
  }
  double mu() const { return m_R * m_M / (m_R + m_M); }
  // Start with separation TL + delta0 and relative speed ddot0 along the line.
  State start(double delta0, double ddot0) const {
    State y;
    const Vec3 p_R(3.0, 10000.0, -2.0);
    const Vec3 v_rel = ddot0 * kLine;  // v_M - v_R; the centre of mass moves with kDrift
    y << p_R, kDrift - m_M / (m_R + m_M) * v_rel, p_R + (p.TL + delta0) * kLine, kDrift + m_R / (m_R + m_M) * v_rel;
    return y;
  }
};

TwoMasses default_line() {
  TwoMasses s;
  s.m_R = s.p.WTR / sim::kG0_ft_s2;
  s.m_M = s.p.WTM / sim::kG0_ft_s2;
  return s;
}

TEST(TowlineSpringDamper, PretensionedOscillationHasTheClosedFormFrequencyAndDamping) {
  // A steady pull F on the rocket end holds the line at T_eq = mu F / m_R; about it the
  // separation x = delta - delta_eq obeys x'' + 2 zeta wn x' + wn^2 x = 0 and the line stays
  // taut (x0 = 0.1 ft: k x0 = 280 lbf < T_eq = 1810 lbf). Light damping (TVL = 4) to see cycles.
  TwoMasses s = default_line();
  s.p.TVL = 4.0;
  s.F_pull = 2000.0;
  const double k = s.p.TKL, c = s.p.TVL, mu = s.mu();
  const double wn = std::sqrt(k / mu), zeta = c / (2.0 * std::sqrt(k * mu));
  const double sigma = zeta * wn, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double delta_eq = mu * s.F_pull / (s.m_R * k), x0 = 0.1;
  const auto x_closed = [&](double t) {
    return x0 * std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
  };

  State y = s.start(delta_eq + x0, 0.0);
  double err_x = 0.0, min_T = 1e300;
  std::vector<double> t_ext, x_ext;  // extrema of the separation (ddot = 0)
  double ddot_prev = 0.0;
  const double t_end = 0.5;  // about 5 periods
  (void)drive<12>(s, 0.0, y, t_end, {1e-12, 1e-12}, [&](const Rk<12>& rk, double ta, double tb) {
    for (int i = 1; i <= 8; ++i) {
      const double t = ta + (tb - ta) * i / 8.0;
      const State yt = rk.dense(t);
      err_x = std::max(err_x, std::abs(s.geometry(yt).d_ft - s.p.TL - delta_eq - x_closed(t)));
      min_T = std::min(min_T, s.tension(yt));
    }
    const double ddot = s.geometry(rk.y1()).ddot_ft_s;
    if (ta > 0.0 && ((ddot_prev < 0.0 && ddot >= 0.0) || (ddot_prev > 0.0 && ddot <= 0.0))) {
      const double te =
          sim::locate_root([&](double t) { return s.geometry(rk.dense(t)).ddot_ft_s; }, ta, tb, ddot_prev, ddot, 1e-13);
      t_ext.push_back(te);
      x_ext.push_back(s.geometry(rk.dense(te)).d_ft - s.p.TL - delta_eq);
    }
    ddot_prev = ddot;
    return std::optional<double>{};
  });
  // The separation against the closed form: tolerance 1e-9 ft over 5 periods; measured 4.6e-11 ft.
  EXPECT_LT(err_x, 1e-9);
  measured("pretensioned line, separation vs closed form, ft", err_x);
  EXPECT_GT(min_T, 0.0);  // it never went slack

  // Frequency from the spacing of the extrema (half a damped period each) and the damping
  // ratio from the logarithmic decrement over a full period, both against the formulas.
  ASSERT_GE(t_ext.size(), 6u);
  const double n = static_cast<double>(t_ext.size() - 1);
  const double wd_measured = sim::kPi * n / (t_ext.back() - t_ext.front());
  const double decrement = std::log(x_ext[0] / x_ext[2]);
  const double zeta_measured = decrement / std::sqrt(4.0 * sim::kPi * sim::kPi + decrement * decrement);
  const double wn_measured = wd_measured / std::sqrt(1.0 - zeta_measured * zeta_measured);
  // Tolerances 1e-8 relative; measured 1.8e-11 (wn) and 5.3e-10 (zeta); the extrema are
  // located to 1e-13 s.
  EXPECT_NEAR(wn_measured / wn, 1.0, 1e-8);
  measured("line natural frequency sqrt(k/mu), relative error", std::abs(wn_measured / wn - 1.0));
  EXPECT_NEAR(zeta_measured / zeta, 1.0, 1e-8);
  measured("line damping ratio c/(2 sqrt(k mu)), relative error", std::abs(zeta_measured / zeta - 1.0));
  std::printf("  wn = %.6f rad/s, zeta = %.6f (TKL %g, TVL %g, mu %.6f slug)\n", wn, zeta, k, c, mu);
}

TEST(TowlineSpringDamper, SnatchFromSlackNeverPushesAndReleasesAtTheClosedFormVelocity) {
  // The line becomes taut with the ends separating at v0 (a deployment snatch), default TKL and
  // TVL (zeta = 0.55). delta = v0/wd exp(-sigma t) sin(wd t) while T = k delta + c delta' > 0;
  // T reaches 0 at t* with delta > 0, delta' < 0, and from then on the line is a free
  // pair: no tension, delta' constant at its closed-form value at t*.
  const TwoMasses s = default_line();
  const double k = s.p.TKL, c = s.p.TVL, mu = s.mu();
  const double wn = std::sqrt(k / mu), zeta = c / (2.0 * std::sqrt(k * mu));
  const double sigma = zeta * wn, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double v0 = 30.0;
  const auto delta = [&](double t) { return v0 / wd * std::exp(-sigma * t) * std::sin(wd * t); };
  const auto delta_dot = [&](double t) {
    return v0 * std::exp(-sigma * t) * (std::cos(wd * t) - sigma / wd * std::sin(wd * t));
  };
  const auto T_closed = [&](double t) { return k * delta(t) + c * delta_dot(t); };
  // t*: the first zero of T after 0 (T(0) = c v0 > 0), by bisection on the closed form; it lies
  // before delta returns to zero at pi/wd.
  double lo = 1e-6, hi = sim::kPi / wd;
  for (int i = 0; i < 200; ++i) (T_closed(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const double t_star = 0.5 * (lo + hi);

  State y = s.start(0.0, v0);
  double err_delta = 0.0, err_T = 0.0, min_T = 1e300;
  // Taut part: integrate until the spring-damper force k delta + c delta' crosses zero.
  const auto linear_force = [&](const State& yt) {
    const sim::LineGeometry g = s.geometry(yt);
    return k * (g.d_ft - s.p.TL) + c * g.ddot_ft_s;
  };
  const DriveResult taut = drive<12>(
      s, 0.0, y, 1.0, {1e-12, 1e-12},
      [&](const Rk<12>& rk, double ta, double tb) -> std::optional<double> {
        for (int i = 1; i <= 8; ++i) {
          const double t = ta + (tb - ta) * i / 8.0;
          const State yt = rk.dense(t);
          if (linear_force(yt) < 0.0) break;
          err_delta = std::max(err_delta, std::abs(s.geometry(yt).d_ft - s.p.TL - delta(t)));
          err_T = std::max(err_T, std::abs(s.tension(yt) - T_closed(t)));
        }
        const double g0 = linear_force(rk.dense(ta)), g1 = linear_force(rk.y1());
        if (g0 > 0.0 && g1 <= 0.0)
          return sim::locate_root([&](double t) { return linear_force(rk.dense(t)); }, ta, tb, g0, g1, 1e-13);
        return std::nullopt;
      },
      1e-7);
  // t* located on the dense output vs the closed form: tolerance 1e-9 s; measured 1.9e-12 s.
  EXPECT_NEAR(taut.t_end, t_star, 1e-9);
  measured("snatch: time the tension reaches 0, s, error", std::abs(taut.t_end - t_star));
  EXPECT_LT(err_delta, 1e-9);  // ft; measured 5.4e-12 ft
  measured("snatch: stretch vs closed form, ft", err_delta);
  EXPECT_LT(err_T, 1e-5);  // lbf, on a peak of c v0 = 1350 lbf; measured 1.5e-8 lbf
  measured("snatch: tension vs k delta + c delta', lbf", err_T);

  // Released part: the tension is zero (never negative) and the ends separate at the
  // closed-form delta'(t*) < 0 (the line shortens: they are closing), through delta = 0 and on.
  const double ddot_star = delta_dot(t_star);
  ASSERT_LT(ddot_star, 0.0);
  ASSERT_GT(delta(t_star), 0.0);
  double err_v = 0.0, max_T = 0.0;
  (void)drive<12>(s, taut.t_end, y, taut.t_end + 0.2, {1e-12, 1e-12}, [&](const Rk<12>& rk, double ta, double tb) {
    for (int i = 0; i <= 8; ++i) {
      const State yt = rk.dense(ta + (tb - ta) * i / 8.0);
      const double T = s.tension(yt);
      min_T = std::min(min_T, T);
      max_T = std::max(max_T, T);
      err_v = std::max(err_v, std::abs(s.geometry(yt).ddot_ft_s - ddot_star));
    }
    return std::optional<double>{};
  });
  EXPECT_GE(min_T, 0.0);                  // the line never pushes: exact
  EXPECT_EQ(max_T, 0.0);                  // and after t* it does not pull either: exact
  EXPECT_LT(s.geometry(y).d_ft, s.p.TL);  // it went slack (delta < 0) with no push
  // Tolerance 1e-8 ft/s on 8.1 ft/s; measured 8.6e-10 ft/s.
  EXPECT_LT(err_v, 1e-8);
  measured("snatch: closing speed after release vs closed-form delta'(t*), ft/s", err_v);
  std::printf("  t* = %.9f s, delta'(t*) = %.6f ft/s, wn = %.4f rad/s, zeta = %.4f\n", t_star, ddot_star, wn, zeta);
}

}  // namespace
}  // namespace tres::verification
