// The rocket's thrust and mass (docs/model.md §4) against their closed forms, and the rocket alone
// in vacuum, propagated by free_body_rate + Dopri5, against the rocket equation and against a
// quadrature of F(t)/m(t).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "integrate.hpp"
#include "tres/sim/constants.hpp"
#include "tres/sim/free_body.hpp"
#include "tres/sim/rocket.hpp"

namespace tres::verification {
namespace {

using sim::kG0_ft_s2;
using sim::Parameters;

TEST(ThrustProfile, ClosedFormsAtChosenInstants) {
  const Parameters p;  // LJTMAX 2000 lbf, TTB = TTD = 0.03 s, TBR 0.5 s, WTR 21 lb, DWTR 15.5 lb/s
  const double t_ign = 0.0913;
  const std::optional<sim::Burn> burn = sim::burn_schedule(p, t_ign);
  ASSERT_TRUE(burn);
  EXPECT_EQ(burn->t_ignition_s, t_ign);
  EXPECT_NEAR(burn->t_burnout_s, t_ign + p.TBR, 1e-15);  // exact up to rounding; measured 0

  // Before ignition, and without a burn at all: no thrust, full mass.
  EXPECT_EQ(sim::thrust_lbf(p, burn, 0.05), 0.0);
  EXPECT_EQ(sim::thrust_lbf(p, std::nullopt, 0.3), 0.0);
  EXPECT_NEAR(sim::rocket_mass_slug(p, burn, 0.05), p.WTR / kG0_ft_s2, 1e-15);

  // Build-up: F = LJTMAX (1 - exp(-(t - t_ign)/TTB)). Tolerance 1e-12 relative; measured 1.1e-16.
  double worst = 0.0;
  for (const double dt : {0.0, 0.001, 0.01, 0.03, 0.09, 0.25, 0.4999}) {
    const double expected = p.LJTMAX * (1.0 - std::exp(-dt / p.TTB));
    const double got = sim::thrust_lbf(p, burn, t_ign + dt);
    EXPECT_NEAR(got, expected, 1e-12 * p.LJTMAX) << "dt = " << dt;
    worst = std::max(worst, std::abs(got - expected) / p.LJTMAX);
    // Mass during the burn: (WTR - DWTR (t - t_ign)) / g. Tolerance 1e-14 slug; measured ~1e-16.
    EXPECT_NEAR(sim::rocket_mass_slug(p, burn, t_ign + dt), (p.WTR - p.DWTR * dt) / kG0_ft_s2, 1e-14);
  }
  measured("thrust build-up, relative error", worst);

  // At one time constant the thrust is 1 - 1/e of LJTMAX (the definition of TTB).
  EXPECT_NEAR(sim::thrust_lbf(p, burn, t_ign + p.TTB) / p.LJTMAX, 1.0 - std::exp(-1.0), 1e-14);

  // Burnout: the thrust is continuous (the tail-off starts from F(t_bo-)); the mass stops
  // falling at WTR - DWTR TBR. Tolerance 1e-9 lbf across a 1e-12 s gap; measured 0 lbf.
  const double t_bo = burn->t_burnout_s;
  const double F_bo = p.LJTMAX * (1.0 - std::exp(-p.TBR / p.TTB));
  const double jump = sim::thrust_lbf(p, burn, t_bo) - sim::thrust_lbf(p, burn, t_bo - 1e-12);
  EXPECT_NEAR(jump, 0.0, 1e-9);
  measured("thrust jump across burnout, lbf", std::abs(jump));
  EXPECT_NEAR(sim::thrust_lbf(p, burn, t_bo), F_bo, 1e-12 * p.LJTMAX);
  const double m_bo = (p.WTR - p.DWTR * p.TBR) / kG0_ft_s2;
  EXPECT_NEAR(sim::rocket_mass_slug(p, burn, t_bo), m_bo, 1e-15);
  EXPECT_NEAR(sim::rocket_mass_slug(p, burn, t_bo + 0.2), m_bo, 1e-15);
  EXPECT_NEAR(sim::rocket_mass_slug(p, burn, t_bo + 10.0), m_bo, 1e-15);

  // Tail-off: F = F(t_bo) exp(-(t - t_bo)/TTD). Tolerance 1e-12 relative; measured 1.6e-15.
  worst = 0.0;
  for (const double dt : {1e-6, 0.01, 0.03, 0.1, 0.2}) {
    const double expected = F_bo * std::exp(-dt / p.TTD);
    const double got = sim::thrust_lbf(p, burn, t_bo + dt);
    EXPECT_NEAR(got, expected, 1e-12 * expected) << "dt = " << dt;
    worst = std::max(worst, std::abs(got - expected) / expected);
  }
  measured("thrust tail-off, relative error", worst);
}

TEST(ThrustProfile, ReleaseTimeIsWhereTheTailOffReachesTheFraction) {
  // Defaults, and a slower tail-off with a larger fraction: thrust(t_rel) = RELEASE_FRACTION
  // LJTMAX. Tolerance 1e-10 relative; measured 6.7e-16.
  Parameters slow;
  slow.TTD = 0.08;
  slow.RELEASE_FRACTION = 0.2;
  slow.TBR = 0.35;
  for (const Parameters& p : {Parameters{}, slow}) {
    const sim::Burn burn = sim::burn_schedule(p, 0.087);
    const double F_rel = p.RELEASE_FRACTION * p.LJTMAX;
    const double got = sim::thrust_lbf(p, burn, burn.t_release_s);
    EXPECT_NEAR(got / F_rel, 1.0, 1e-10);
    measured("thrust(t_rel) / (RELEASE_FRACTION LJTMAX) - 1", std::abs(got / F_rel - 1.0));
    EXPECT_GT(burn.t_release_s, burn.t_burnout_s);
    // It is the first such instant: just before it the thrust is still above the fraction.
    EXPECT_GT(sim::thrust_lbf(p, burn, burn.t_release_s - 1e-6), F_rel);
  }
  // With the default time constants, t_rel - t_bo = TTD ln(F_bo / (0.01 LJTMAX)) = 0.13816 s.
  const Parameters p;
  const sim::Burn b = sim::burn_schedule(p, 0.0);
  EXPECT_NEAR(b.t_release_s - b.t_burnout_s, p.TTD * std::log((1.0 - std::exp(-p.TBR / p.TTB)) / 0.01), 1e-14);
}

// ---- the rocket alone in vacuum --------------------------------------------------------------

// Thrust along the body axis r1, burning mass, no gravity, no drag, no moment.
struct VacuumRocket {
  const Parameters& p;
  std::optional<sim::Burn> burn;
  void operator()(double t, const sim::BodyVector& x, sim::BodyVector& dx) const {
    const sim::BodyView b = sim::view_body(x);
    sim::Wrench w;
    w.F_E = sim::thrust_lbf(p, burn, t) * b.R_EB.col(0);
    dx = sim::free_body_rate(b, sim::rocket_mass_slug(p, burn, t), sim::Vec3(p.XJR1, p.XJR2, p.XJR3), w);
  }
};

// An arbitrary attitude, so that the test also sees the thrust go along the body axis in E.
const sim::Quat kAttitude(sim::R_EA_from_angles(0.7, 1.1, -0.4));
const sim::Vec3 kV0(12.0, -3.0, 40.0);

TEST(RocketInVacuum, RocketEquationWithNearConstantThrust) {
  // TTB = 1e-9 s: the thrust is LJTMAX from the start but for a deficit of LJTMAX TTB over
  // the launch mass, which the expected value carries to first order.
  Parameters p;
  p.TTB = 1e-9;
  const VacuumRocket f{p, sim::burn_schedule(p, 0.0)};
  sim::BodyVector x = sim::pack_body(sim::Vec3::Zero(), kV0, kAttitude, sim::Vec3::Zero());
  const sim::Vec3 axis_E = kAttitude.toRotationMatrix().col(0);
  const double F = p.LJTMAX;
  const double deficit = F * p.TTB * kG0_ft_s2 / p.WTR;  // 3.1e-6 ft/s
  double worst = 0.0, worst_lateral = 0.0;
  double t = 0.0;
  for (const double t_next : {0.1, 0.2, 0.3, 0.4, 0.5}) {  // up to burnout (TBR = 0.5 s)
    (void)drive<13>(
        f, t, x, t_next, {1e-12, 1e-12}, [](const Rk<13>&, double, double) { return std::optional<double>{}; },
        t == 0.0 ? 1e-12 : 1e-4);
    t = t_next;
    const double dv_expected = F * kG0_ft_s2 / p.DWTR * std::log(p.WTR / (p.WTR - p.DWTR * t)) - deficit;
    const sim::Vec3 dv = sim::view_body(x).v_E - kV0;
    const double along = dv.dot(axis_E);
    worst = std::max(worst, std::abs(along - dv_expected) / dv_expected);
    worst_lateral = std::max(worst_lateral, (dv - along * axis_E).norm());
  }
  // Tolerance 1e-10 relative on a 1911 ft/s gain; measured 2.2e-14 (the build-up
  // correction's own second-order term is ~1e-15).
  EXPECT_LT(worst, 1e-10);
  measured("vacuum rocket dv vs (F g0/DWTR) ln(WTR/(WTR - DWTR t)), relative", worst);
  // Tolerance 1e-9 ft/s off the axis; measured 5.4e-13.
  EXPECT_LT(worst_lateral, 1e-9);
  measured("vacuum rocket dv off the thrust axis, ft/s", worst_lateral);
}

// Composite 5-point Gauss-Legendre of F(t)/m(t) over [a, b] (the integrand is smooth inside).
double quadrature(const VacuumRocket& r, double a, double b, int panels) {
  static constexpr std::array<double, 5> x{0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                           0.9061798459386640};
  static constexpr std::array<double, 5> w{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                           0.2369268850561891, 0.2369268850561891};
  double sum = 0.0;
  const double h = (b - a) / panels;
  for (int i = 0; i < panels; ++i) {
    const double mid = a + (i + 0.5) * h;
    for (std::size_t k = 0; k < 5; ++k) {
      const double t = mid + 0.5 * h * x[k];
      sum += w[k] * 0.5 * h * sim::thrust_lbf(r.p, r.burn, t) / sim::rocket_mass_slug(r.p, r.burn, t);
    }
  }
  return sum;
}

TEST(RocketInVacuum, FullProfileMatchesQuadratureOfThrustOverMass) {
  // Default build-up and tail-off; ignition at 0.05 s; to the release and beyond. The
  // integration stops at ignition and burnout as the simulation's breakpoints do.
  const Parameters p;
  const VacuumRocket f{p, sim::burn_schedule(p, 0.05)};
  const sim::Burn& b = *f.burn;
  const double t_end = b.t_release_s + 0.1;
  sim::BodyVector x = sim::pack_body(sim::Vec3::Zero(), kV0, kAttitude, sim::Vec3::Zero());
  const sim::Vec3 axis_E = kAttitude.toRotationMatrix().col(0);

  double worst = 0.0, t = 0.0;
  for (const double t_next : {b.t_ignition_s, b.t_ignition_s + 0.02, b.t_ignition_s + 0.2, b.t_burnout_s,
                              b.t_burnout_s + 0.05, b.t_release_s, t_end}) {
    (void)drive<13>(f, t, x, t_next, {1e-12, 1e-12});
    t = t_next;
    // The quadrature, split where the integrand has a kink (ignition, burnout): exact to ~1e-13.
    double expected = 0.0;
    if (t > b.t_ignition_s) expected += quadrature(f, b.t_ignition_s, std::min(t, b.t_burnout_s), 400);
    if (t > b.t_burnout_s) expected += quadrature(f, b.t_burnout_s, t, 400);
    const double dv = (sim::view_body(x).v_E - kV0).dot(axis_E);
    worst = std::max(worst, std::abs(dv - expected));
  }
  // Tolerance 1e-8 ft/s on a gain of about 1700 ft/s; measured 1.6e-9 ft/s (integrator
  // at rtol 1e-12; the quadrature is exact to ~1e-13).
  EXPECT_LT(worst, 1e-8);
  measured("vacuum rocket full profile vs quadrature of F/m, ft/s", worst);
  // The velocity at the end: the whole impulse over the mass history.
  EXPECT_GT((sim::view_body(x).v_E - kV0).dot(axis_E), 1000.0);
}

}  // namespace
}  // namespace tres::verification
