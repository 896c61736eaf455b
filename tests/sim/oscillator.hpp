#pragma once
// The closed-form problem the integrators' tests share (test_dopri5, test_bs23, test_dop853):
// the harmonic oscillator x'' = -w^2 x, x(0) = 1, x'(0) = 0, so x = cos wt, and a walk of fixed
// steps through it.
#include <algorithm>

#include <Eigen/Core>

namespace tres::sim::test {

using Vec2 = Eigen::Matrix<double, 2, 1>;

struct Oscillator {
  double w = 3.0;
  void operator()(double, const Vec2& y, Vec2& dy) const { dy << y(1), -w * w * y(0); }
};

/// `steps` fixed steps of size h from t = 0 and y, each step's end derivative (FSAL) the next
/// one's start; `y` ends as the last step's y1. Returns the largest error norm a step reported
/// (the tolerances decide whether a stepper takes it as accepted).
template <class Stepper, class Tolerance>
double fixed_steps(Stepper& rk, Vec2& y, double h, int steps, const Tolerance& tol) {
  const Oscillator f;
  Vec2 k1;
  f(0.0, y, k1);
  double t = 0.0, worst = 0.0;
  for (int i = 0; i < steps; ++i) {
    worst = std::max(worst, rk.step(f, t, y, k1, h, tol));
    y = rk.y1();
    k1 = rk.k7();
    t += h;
  }
  return worst;
}

}  // namespace tres::sim::test
