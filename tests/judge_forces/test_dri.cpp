// The Dynamic Response Index of docs/model.md §10 item 3 against closed forms.
// Each bound states its tolerance and the error measured when it was written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "tres/judge/forces.hpp"

namespace {

using tres::judge::dynamic_response_index;
using tres::judge::kDriOmega_rad_per_s;
using tres::judge::kDriZeta;

constexpr double kOmega = kDriOmega_rad_per_s;
constexpr double kSigma = kDriZeta * kDriOmega_rad_per_s;
const double kOmegaD = kDriOmega_rad_per_s * std::sqrt(1.0 - kDriZeta * kDriZeta);

/// Half-sine pulse u(t) = A sin(πt/Tp) on [0, Tp], zero after, in closed form: the steady
/// sinusoidal solution plus the free oscillation that starts the system at rest, then the free
/// oscillation from the state at Tp. y = ω² x / g, so DRI = max |y|.
struct HalfSine {
  double amplitude_g;
  double duration_s;

  [[nodiscard]] double y(double t_s) const {
    const double big_omega = std::numbers::pi / duration_s;
    const double w2 = kOmega * kOmega;
    const double det = (w2 - big_omega * big_omega) * (w2 - big_omega * big_omega) +
                       (2.0 * kSigma * big_omega) * (2.0 * kSigma * big_omega);
    const double c = w2 * amplitude_g * (w2 - big_omega * big_omega) / det;  // sin coefficient
    const double d = -w2 * amplitude_g * 2.0 * kSigma * big_omega / det;     // cos coefficient
    // Free part e = y − y_p with e(0) = −d, e'(0) = −c Ω (y(0) = y'(0) = 0).
    const auto free = [](double e0, double de0, double tau) {
      return std::exp(-kSigma * tau) *
             (e0 * std::cos(kOmegaD * tau) + (de0 + kSigma * e0) / kOmegaD * std::sin(kOmegaD * tau));
    };
    const auto free_rate = [](double e0, double de0, double tau) {
      return std::exp(-kSigma * tau) * (de0 * std::cos(kOmegaD * tau) -
                                        (kOmega * kOmega * e0 + kSigma * de0) / kOmegaD * std::sin(kOmegaD * tau));
    };
    const auto forced = [&](double t) {
      return c * std::sin(big_omega * t) + d * std::cos(big_omega * t) + free(-d, -c * big_omega, t);
    };
    if (t_s <= duration_s) return forced(t_s);
    const double tp = duration_s;
    const double y_tp = forced(tp);
    const double v_tp = c * big_omega * std::cos(big_omega * tp) - d * big_omega * std::sin(big_omega * tp) +
                        free_rate(-d, -c * big_omega, tp);
    return free(y_tp, v_tp, t_s - tp);
  }

  /// max |y| on [0, end]: a 1 µs grid, then a golden-section refinement around the best point.
  [[nodiscard]] double max_abs_y(double end_s) const {
    const double step_s = 1e-6;
    double best_t = 0.0;
    double best = 0.0;
    for (double t = 0.0; t <= end_s; t += step_s) {
      if (std::abs(y(t)) > best) {
        best = std::abs(y(t));
        best_t = t;
      }
    }
    double lo = best_t - step_s;
    double hi = best_t + step_s;
    const double r = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int it = 0; it < 100; ++it) {
      const double m1 = hi - r * (hi - lo);
      const double m2 = lo + r * (hi - lo);
      if (std::abs(y(m1)) > std::abs(y(m2)))
        hi = m2;
      else
        lo = m1;
    }
    return std::max(best, std::abs(y(0.5 * (lo + hi))));
  }
};

/// Samples of the half-sine at spacing h up to end_s (Tp a multiple of h).
void sample_half_sine(const HalfSine& pulse, double h_s, double end_s, std::vector<double>& t, std::vector<double>& u) {
  t.clear();
  u.clear();
  const int n = static_cast<int>(std::lround(end_s / h_s));
  for (int k = 0; k <= n; ++k) {
    const double tk = k * h_s;
    t.push_back(tk);
    u.push_back(tk <= pulse.duration_s ? pulse.amplitude_g * std::sin(std::numbers::pi * tk / pulse.duration_s) : 0.0);
  }
}

TEST(Dri, ConstantOneGIsExactlyOne) {
  // Equilibrium start with a constant input: the particular solution is the start, the free
  // part is exactly zero. Tolerance 1e-12; measured error 0 (exactly 1).
  const std::vector<double> t = {0.0, 0.003, 0.005, 0.005, 0.0121, 0.5, 2.0};
  const std::vector<double> u(t.size(), 1.0);
  const auto r = dynamic_response_index(t, u);
  EXPECT_NEAR(r.dri, 1.0, 1e-12);
  EXPECT_EQ(r.t_s, 0.0);
}

TEST(Dri, StepMatchesClosedFormOvershoot) {
  // Step 0 → A at t0, as two samples at the same time (a discontinuity, the later value drives).
  // Closed form: peak A (1 + exp(−ζπ/√(1−ζ²))) at t0 + π/ω_d. Tolerance 1e-10 relative on the
  // peak, 1e-9 s on its time; measured 1.1e-16 relative and 0 s (the bisection ends on the
  // closed-form time to rounding).
  for (const double amplitude_g : {10.0, -7.5}) {
    const double t0 = 0.1;
    const std::vector<double> t = {0.0, t0, t0, 1.0};
    const std::vector<double> u = {0.0, 0.0, amplitude_g, amplitude_g};
    const auto r = dynamic_response_index(t, u);
    const double expected =
        std::abs(amplitude_g) * (1.0 + std::exp(-kDriZeta * std::numbers::pi / std::sqrt(1.0 - kDriZeta * kDriZeta)));
    EXPECT_NEAR(r.dri / expected - 1.0, 0.0, 1e-10) << "A = " << amplitude_g;
    EXPECT_NEAR(r.t_s, t0 + std::numbers::pi / kOmegaD, 1e-9);
    std::printf("step A=%g: DRI %.17g expected %.17g rel err %.3g, t err %.3g s\n", amplitude_g, r.dri, expected,
                r.dri / expected - 1.0, r.t_s - (t0 + std::numbers::pi / kOmegaD));
  }
}

TEST(Dri, StepDoesNotDependOnSampling) {
  // The same piecewise-linear input sampled every 5 ms after the step (as a history file would)
  // gives the same DRI as one long interval: exact per interval. Tolerance 1e-12 relative;
  // measured 2.2e-16.
  const double amplitude_g = 12.0;
  std::vector<double> t = {0.0, 0.1, 0.1};
  std::vector<double> u = {0.0, 0.0, amplitude_g};
  for (int k = 1; k <= 180; ++k) {
    t.push_back(0.1 + 0.005 * k);
    u.push_back(amplitude_g);
  }
  const auto fine = dynamic_response_index(t, u);
  const std::vector<double> t_coarse = {0.0, 0.1, 0.1, t.back()};
  const std::vector<double> u_coarse = {0.0, 0.0, amplitude_g, amplitude_g};
  const auto coarse = dynamic_response_index(t_coarse, u_coarse);
  EXPECT_NEAR(fine.dri / coarse.dri - 1.0, 0.0, 1e-12);
  std::printf("step sampled 5 ms vs one interval: rel diff %.3g\n", fine.dri / coarse.dri - 1.0);
}

TEST(Dri, HalfSineMatchesClosedFormToInterpolationError) {
  // Reference: the closed-form response to the exact half-sine (not to its samples), maximised on
  // a 1 µs grid and refined by golden section (grid error alone < (ω·1e-6)²/2 ≈ 1.4e-9).
  // The judged input is the pulse linear between samples, so the DRI differs from the reference
  // only by the linear-interpolation error of the input, O(h²): it must shrink by ~4 per halving
  // of h. Pulse 10 g, 0.1 s (Ω/ω ≈ 0.59).
  // Tolerances: relative error at h = 5 ms below (Ωh)²/8 = 3.1e-3 (measured 2.1e-3), and the
  // ratio of successive errors within [3.7, 4.3] (measured 3.998, 3.999, 4.000). The
  // Richardson extrapolation of the two finest runs matches the reference to 1e-7 relative
  // (measured 3.9e-9): what is left beyond the interpolation error is below that.
  const HalfSine pulse{10.0, 0.1};
  const double end_s = 0.5;
  const double reference = pulse.max_abs_y(end_s);
  std::printf("half-sine reference DRI %.15g\n", reference);
  std::vector<double> errors;
  std::vector<double> dris;
  std::vector<double> t, u;
  for (const double h_s : {0.005, 0.0025, 0.00125, 0.000625}) {
    sample_half_sine(pulse, h_s, end_s, t, u);
    const double dri = dynamic_response_index(t, u).dri;
    dris.push_back(dri);
    errors.push_back(std::abs(dri / reference - 1.0));
    std::printf("  h = %.6f s: DRI %.15g rel err %.4g\n", h_s, dri, errors.back());
  }
  const double big_omega = std::numbers::pi / pulse.duration_s;
  EXPECT_LT(errors[0], big_omega * big_omega * 0.005 * 0.005 / 8.0);
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double ratio = errors[k - 1] / errors[k];
    std::printf("  ratio %.4f\n", ratio);
    EXPECT_GT(ratio, 3.7);
    EXPECT_LT(ratio, 4.3);
  }
  const double richardson = dris[3] + (dris[3] - dris[2]) / 3.0;
  std::printf("  Richardson %.15g rel err %.3g\n", richardson, richardson / reference - 1.0);
  EXPECT_NEAR(richardson / reference - 1.0, 0.0, 1e-7);
}

TEST(Dri, HalfSineOnIrregularTimesStaysWithinInterpolationError) {
  // Samples at irregular times (spacing 1–5 ms, as when event rows are inserted) and a repeated
  // time: the error stays within the bound of the largest spacing, (Ω·5 ms)²/8 = 3.1e-3
  // (measured 1.2e-3), because the integration is on time, not on the sample index.
  const HalfSine pulse{10.0, 0.1};
  const double reference = pulse.max_abs_y(0.5);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> spacing(0.001, 0.005);
  std::vector<double> t = {0.0};
  while (t.back() < 0.5) {
    t.push_back(std::min(0.5, t.back() + spacing(rng)));
    if (t.size() == 40) t.push_back(t.back());  // a repeated time: no jump in a continuous input
  }
  std::vector<double> u;
  for (const double tk : t)
    u.push_back(tk <= pulse.duration_s ? pulse.amplitude_g * std::sin(std::numbers::pi * tk / pulse.duration_s) : 0.0);
  const double err = std::abs(dynamic_response_index(t, u).dri / reference - 1.0);
  std::printf("irregular sampling: rel err %.4g\n", err);
  const double big_omega = std::numbers::pi / pulse.duration_s;
  EXPECT_LT(err, big_omega * big_omega * 0.005 * 0.005 / 8.0);
}

/// Classical RK4 on y'' + 2σy' + ω²y = ω²u(t), u linear between the samples.
double rk4_max_abs_y(const std::vector<double>& t, const std::vector<double>& u, double step_s) {
  const auto input = [&](double tau) {
    const auto it = std::upper_bound(t.begin(), t.end(), tau);
    if (it == t.end()) return u.back();
    const auto i = static_cast<std::size_t>(it - t.begin());
    return u[i - 1] + (tau - t[i - 1]) / (t[i] - t[i - 1]) * (u[i] - u[i - 1]);
  };
  const auto accel = [&](double tau, double y, double v) {
    return kOmega * kOmega * (input(tau) - y) - 2.0 * kSigma * v;
  };
  double y = u[0], v = 0.0, best = std::abs(y);
  const int n = static_cast<int>(std::lround((t.back() - t.front()) / step_s));
  for (int k = 0; k < n; ++k) {
    const double tk = t.front() + k * step_s;
    const double k1y = v, k1v = accel(tk, y, v);
    const double k2y = v + 0.5 * step_s * k1v,
                 k2v = accel(tk + 0.5 * step_s, y + 0.5 * step_s * k1y, v + 0.5 * step_s * k1v);
    const double k3y = v + 0.5 * step_s * k2v,
                 k3v = accel(tk + 0.5 * step_s, y + 0.5 * step_s * k2y, v + 0.5 * step_s * k2v);
    const double k4y = v + step_s * k3v, k4v = accel(tk + step_s, y + step_s * k3y, v + step_s * k3v);
    y += step_s / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
    v += step_s / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    best = std::max(best, std::abs(y));
  }
  return best;
}

TEST(Dri, RandomPiecewiseLinearInputMatchesFineRk4) {
  // An independent check of the per-interval closed form on arbitrary ramps: random input on a
  // 5 ms grid (the steps of the RK4 land on the samples, so its input is smooth within a step),
  // against RK4 at 1 µs (global error ~ (ωh)⁴, max taken on its grid: < 1.4e-9 relative).
  // Tolerance 1e-8 relative; measured 1.5e-10.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> level(-5.0, 15.0);
  std::vector<double> t, u;
  for (int k = 0; k <= 60; ++k) {
    t.push_back(0.005 * k);
    u.push_back(k == 0 ? 1.0 : level(rng));
  }
  const double exact = dynamic_response_index(t, u).dri;
  const double rk4 = rk4_max_abs_y(t, u, 1e-6);
  std::printf("random ramps: closed form %.15g, RK4 %.15g, rel diff %.3g\n", exact, rk4, exact / rk4 - 1.0);
  EXPECT_NEAR(exact / rk4 - 1.0, 0.0, 1e-8);
}

TEST(Dri, EquilibriumStartAndEdgeCases) {
  // A single sample is its own equilibrium; an empty input gives 0; an input that starts at
  // 1 g and stays there after an extra repeated time stays at 1 (tolerance 1e-12, measured 0).
  EXPECT_DOUBLE_EQ(dynamic_response_index(std::vector<double>{0.0}, std::vector<double>{-3.0}).dri, 3.0);
  EXPECT_EQ(dynamic_response_index(std::vector<double>{}, std::vector<double>{}).dri, 0.0);
  const std::vector<double> t = {0.0, 0.0, 0.2};
  const std::vector<double> u = {1.0, 1.0, 1.0};
  EXPECT_NEAR(dynamic_response_index(t, u).dri, 1.0, 1e-12);
  // Decreasing times are a bug upstream.
  EXPECT_THROW((void)dynamic_response_index(std::vector<double>{0.0, 0.2, 0.1}, std::vector<double>{1, 1, 1}),
               std::runtime_error);
}

}  // namespace
