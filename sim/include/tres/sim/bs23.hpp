#pragma once
// Bogacki-Shampine 3(2) (Bogacki & Shampine 1989; MATLAB's ode23, SciPy's RK23) with the cubic
// Hermite dense output: the alternative the work-precision study (docs/integrator.md) sets beside
// Dormand-Prince 5(4). Three derivatives a step (the fourth is the next step's first, FSAL)
// against DOPRI5's six: cheaper at loose tolerances, more steps at tight ones. The same interface
// as Dopri5, so the simulation's runner takes either.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace tres::sim {

template <int N>
class Bs23 {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  struct Tolerance {
    double rtol = 1e-6;
    double atol = 1e-9;
  };

  /// One step of size h from (t, y) with k1 = f(t, y) given. Fills y1 and k4 = f(t+h, y1) (FSAL,
  /// returned by k7() for the runner's sake); returns the scaled error norm (accept when <= 1).
  template <class F>
  double step(F&& f, double t, const Vec& y, const Vec& k1, double h, const Tolerance& tol) {
    constexpr double a32 = 3.0 / 4.0;
    constexpr double b1 = 2.0 / 9.0, b2 = 1.0 / 3.0, b3 = 4.0 / 9.0;
    // The third-order solution minus the embedded second-order one (b* = 7/24, 1/4, 1/3, 1/8).
    constexpr double e1 = -5.0 / 72.0, e2 = 1.0 / 12.0, e3 = 1.0 / 9.0, e4 = -1.0 / 8.0;
    t0_ = t;
    h_ = h;
    y0_ = y;
    k1_ = k1;
    f(t + 0.5 * h, Vec(y + h * (0.5 * k1)), k2_);
    f(t + 0.75 * h, Vec(y + h * (a32 * k2_)), k3_);
    y1_ = y + h * (b1 * k1 + b2 * k2_ + b3 * k3_);
    f(t + h, y1_, k4_);
    evaluations_ += 3;
    const Vec err = h * (e1 * k1 + e2 * k2_ + e3 * k3_ + e4 * k4_);
    const Vec scale = (tol.atol + tol.rtol * y.cwiseAbs().cwiseMax(y1_.cwiseAbs()).array()).matrix();
    const double norm = std::sqrt((err.cwiseQuotient(scale)).squaredNorm() / N);
    return std::isfinite(norm) ? norm : std::numeric_limits<double>::infinity();
  }

  /// The state at t within the last step: the cubic Hermite interpolant of y0, y1 and their slopes.
  [[nodiscard]] Vec dense(double t) const {
    const double s = (t - t0_) / h_;
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2.0 * s3 - 3.0 * s2 + 1.0, h10 = s3 - 2.0 * s2 + s;
    const double h01 = -2.0 * s3 + 3.0 * s2, h11 = s3 - s2;
    return h00 * y0_ + (h10 * h_) * k1_ + h01 * y1_ + (h11 * h_) * k4_;
  }

  /// Step size for the next try after an error norm `err` (3rd-order controller with safety).
  [[nodiscard]] static double next_h(double h, double err) {
    if (err == 0.0) return 5.0 * h;
    return h * std::clamp(0.9 * std::pow(err, -1.0 / 3.0), 0.2, 5.0);
  }

  /// After an accepted step: the same PI controller as Dopri5's, scaled to order 3.
  [[nodiscard]] static double next_h_accepted(double h, double err, double err_prev) {
    constexpr double beta = 0.04 * 5.0 / 3.0, alpha = 1.0 / 3.0 - 0.75 * beta;
    const double e = std::max(err, 1e-10);
    const double fac = 0.9 * std::pow(e, -alpha) * std::pow(std::max(err_prev, 1e-4), beta);
    return h * std::clamp(fac, 0.2, 5.0);
  }

  [[nodiscard]] const Vec& y1() const noexcept { return y1_; }
  [[nodiscard]] const Vec& k7() const noexcept { return k4_; }  ///< f at the step's end (named as Dopri5's)
  [[nodiscard]] double t0() const noexcept { return t0_; }
  [[nodiscard]] double h() const noexcept { return h_; }
  [[nodiscard]] long evaluations() const noexcept { return evaluations_; }
  void count_evaluation(long n = 1) noexcept { evaluations_ += n; }

 private:
  double t0_ = 0.0, h_ = 0.0;
  Vec y0_, y1_, k1_, k2_, k3_, k4_;
  long evaluations_ = 0;
};

}  // namespace tres::sim
