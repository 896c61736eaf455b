#pragma once
// Dormand-Prince 5(4) with Shampine's dense output (Hairer, Norsett & Wanner, "Solving ODEs I",
// DOPRI5), and the Illinois variant of regula falsi (bisection when a trial falls at an end of
// the bracket) for locating events on the dense output (locate_root below).
//
// Why our own and not SUNDIALS ARKODE: the coupled model changes its equations at every event
// (payout -> deployed, seated -> rail -> free), and restarts are cheapest and clearest with an
// explicit one-step method whose step, dense output and error estimate sit in one small class;
// the test suite checks its order and dense output against closed forms (docs/integrator.md).
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace tres::sim {

template <int N>
class Dopri5 {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  struct Tolerance {
    double rtol = 1e-9;
    double atol = 1e-9;
  };

  /// One step of size h from (t, y) with k1 = f(t, y) given. Fills y1, k7 = f(t+h, y1) (FSAL)
  /// and the dense-output coefficients; returns the scaled error norm (accept when <= 1).
  template <class F>
  double step(F&& f, double t, const Vec& y, const Vec& k1, double h, const Tolerance& tol) {
    // Butcher tableau of Dormand & Prince (1980).
    constexpr double a21 = 1.0 / 5.0;
    constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
    constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
    constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0, a54 = -212.0 / 729.0;
    constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                     a65 = -5103.0 / 18656.0;
    constexpr double a71 = 35.0 / 384.0, a73 = 500.0 / 1113.0, a74 = 125.0 / 192.0, a75 = -2187.0 / 6784.0,
                     a76 = 11.0 / 84.0;
    constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                     e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;

    t0_ = t;
    h_ = h;
    y0_ = y;
    f(t + h / 5.0, Vec(y + h * (a21 * k1)), k2_);
    f(t + 0.3 * h, Vec(y + h * (a31 * k1 + a32 * k2_)), k3_);
    f(t + 0.8 * h, Vec(y + h * (a41 * k1 + a42 * k2_ + a43 * k3_)), k4_);
    f(t + 8.0 / 9.0 * h, Vec(y + h * (a51 * k1 + a52 * k2_ + a53 * k3_ + a54 * k4_)), k5_);
    f(t + h, Vec(y + h * (a61 * k1 + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_)), k6_);
    y1_ = y + h * (a71 * k1 + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
    f(t + h, y1_, k7_);
    evaluations_ += 6;

    const Vec err = h * (e1 * k1 + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    const Vec scale = (tol.atol + tol.rtol * y.cwiseAbs().cwiseMax(y1_.cwiseAbs()).array()).matrix();
    const double norm = std::sqrt((err.cwiseQuotient(scale)).squaredNorm() / N);

    // The dense-output coefficients are formed on the first dense() call of this step: most
    // steps have no event or output inside and never need them (docs/performance.md).
    k1_ = k1;
    dense_ready_ = false;
    return std::isfinite(norm) ? norm : std::numeric_limits<double>::infinity();
  }

  /// The state at t within the last step (4th-order continuous extension).
  [[nodiscard]] Vec dense(double t) const {
    if (!dense_ready_) prepare_dense();
    const double s = (t - t0_) / h_;
    const double s1 = 1.0 - s;
    return y0_ + s * (r2_ + s1 * (r3_ + s * (r4_ + s1 * r5_)));
  }

  /// Step size for the next try after an error norm `err` (5th-order controller with safety).
  [[nodiscard]] static double next_h(double h, double err) {
    if (err == 0.0) return 5.0 * h;
    const double fac = 0.9 * std::pow(err, -0.2);
    return h * std::clamp(fac, 0.2, 5.0);
  }

  /// After an accepted step: the PI controller of Hairer's DOPRI5 (beta = 0.04), which damps
  /// the step-size oscillation that causes rejections. `err_prev` is the previous accepted
  /// step's error norm (1e-4 at a start).
  [[nodiscard]] static double next_h_accepted(double h, double err, double err_prev) {
    constexpr double beta = 0.04, alpha = 0.2 - 0.75 * beta;
    const double e = std::max(err, 1e-10);
    const double fac = 0.9 * std::pow(e, -alpha) * std::pow(std::max(err_prev, 1e-4), beta);
    return h * std::clamp(fac, 0.2, 5.0);
  }

  [[nodiscard]] const Vec& y1() const noexcept { return y1_; }
  [[nodiscard]] const Vec& k7() const noexcept { return k7_; }
  [[nodiscard]] double t0() const noexcept { return t0_; }
  [[nodiscard]] double h() const noexcept { return h_; }
  [[nodiscard]] long evaluations() const noexcept { return evaluations_; }
  void count_evaluation(long n = 1) noexcept { evaluations_ += n; }

 private:
  // Dense output coefficients of the last step (contd5 of Hairer's DOPRI5).
  void prepare_dense() const {
    constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                     d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                     d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    const double h = h_;
    const Vec dy = y1_ - y0_;
    const Vec bspl = h * k1_ - dy;
    r2_ = dy;
    r3_ = bspl;
    r4_ = dy - h * k7_ - bspl;
    r5_ = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
    dense_ready_ = true;
  }

  double t0_ = 0.0, h_ = 0.0;
  Vec y0_, y1_, k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  mutable Vec r2_, r3_, r4_, r5_;  // dense output, formed on demand
  mutable bool dense_ready_ = false;
  long evaluations_ = 0;
};

/// Locates a sign change of g between t_before (value g_before) and t_after (g_after) by the
/// Illinois variant of regula falsi. Returns a time on the "after" side of the root (g there has
/// the sign of g_after, or is zero) within tol_t of the root, so that a phase switched there
/// does not see its own event again.
template <class G>
double locate_root(G&& g, double t_before, double t_after, double g_before, double g_after, double tol_t) {
  double a = t_before, b = t_after, ga = g_before, gb = g_after;
  int side = 0;
  const bool after_positive = g_before < 0.0;  // the after side has the opposite sign
  for (int iter = 0; iter < 200 && (b - a) > tol_t; ++iter) {
    double t = (a * gb - b * ga) / (gb - ga);
    // Keep the trial strictly inside and away from the ends so the bracket always shrinks.
    const double margin = 0.25 * tol_t;
    if (!(t > a + margin && t < b - margin)) t = 0.5 * (a + b);
    const double gt = g(t);
    if (after_positive ? gt >= 0.0 : gt <= 0.0) {
      b = t;
      gb = gt;
      if (side == +1) ga *= 0.5;
      side = +1;
    } else {
      a = t;
      ga = gt;
      if (side == -1) gb *= 0.5;
      side = -1;
    }
  }
  return b;
}

}  // namespace tres::sim
