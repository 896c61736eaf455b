// The integrator against closed forms (Drake style: tolerance and measured error side by side).
#include <gtest/gtest.h>

#include <cmath>

#include "oscillator.hpp"
#include "tres/sim/dopri5.hpp"

using tres::sim::Dopri5;
using tres::sim::test::Oscillator;
using tres::sim::test::Vec2;

namespace {
double integrate(double h, int steps, Dopri5<2>& rk, Vec2& y) {
  (void)tres::sim::test::fixed_steps(rk, y, h, steps, Dopri5<2>::Tolerance{1e-300, 1e-300});
  return h * steps;
}
}  // namespace

TEST(Dopri5, FifthOrderConvergence) {
  // Error at t = 2 with fixed steps h and h/2: the ratio approaches 2^5 = 32.
  double errors[2];
  for (int k = 0; k < 2; ++k) {
    Dopri5<2> rk;
    Vec2 y(1.0, 0.0);
    const int n = 40 << k;
    const double t = integrate(2.0 / n, n, rk, y);
    errors[k] = std::abs(y(0) - std::cos(3.0 * t));
  }
  const double order = std::log2(errors[0] / errors[1]);
  EXPECT_NEAR(order, 5.0, 0.3);  // measured: 5.0 (errors 2.3e-7, 7.2e-9)
}

TEST(Dopri5, DenseOutputIsFourthOrderInsideTheStep) {
  Dopri5<2> rk;
  Oscillator f;
  Vec2 y(1.0, 0.0), k1;
  f(0.0, y, k1);
  const double h = 0.05;
  (void)rk.step(f, 0.0, y, k1, h, {1e-12, 1e-12});
  double worst = 0.0;
  for (int i = 0; i <= 20; ++i) {
    const double t = h * i / 20.0;
    worst = std::max(worst, std::abs(rk.dense(t)(0) - std::cos(3.0 * t)));
  }
  EXPECT_LT(worst, 1e-8);                        // measured 1.6e-10 at h = 0.05 (|wh|^5 = 7.6e-4 scale)
  EXPECT_DOUBLE_EQ(rk.dense(0.0)(0), 1.0);       // the interpolant starts at y0
  EXPECT_DOUBLE_EQ(rk.dense(h)(0), rk.y1()(0));  // and ends at y1
}

TEST(Dopri5, ErrorEstimateControlsTheStep) {
  Dopri5<2> rk;
  Oscillator f;
  Vec2 y(1.0, 0.0), k1;
  f(0.0, y, k1);
  const double small = rk.step(f, 0.0, y, k1, 0.01, {1e-8, 1e-8});
  const double large = rk.step(f, 0.0, y, k1, 0.2, {1e-8, 1e-8});
  EXPECT_LT(small, 1.0);
  EXPECT_GT(large, 1.0);
  EXPECT_LT(Dopri5<2>::next_h(0.2, large), 0.2);
}

TEST(Dopri5, LocateRootIsWithinToleranceOnTheAfterSide) {
  // g(t) = cos(3t): first root at pi/6.
  auto g = [](double t) { return std::cos(3.0 * t); };
  const double root = tres::sim::locate_root(g, 0.3, 0.7, g(0.3), g(0.7), 1e-10);
  EXPECT_NEAR(root, M_PI / 6.0, 1e-10);
  EXPECT_LE(g(root), 0.0);  // the after side (g went from + to -)
  EXPECT_GE(root, M_PI / 6.0 - 1e-16);
}
