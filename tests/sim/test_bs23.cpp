// The work-precision study's alternative integrator (bs23.hpp) against closed forms: its order,
// its dense output and its error estimate, each with the measured figure beside the bound.
#include <gtest/gtest.h>

#include <cmath>

#include "oscillator.hpp"
#include "tres/sim/bs23.hpp"

using tres::sim::Bs23;
using tres::sim::test::Oscillator;
using tres::sim::test::Vec2;

namespace {
double error_at_2s(int steps) {
  Bs23<2> rk;
  Vec2 y(1.0, 0.0);
  (void)tres::sim::test::fixed_steps(rk, y, 2.0 / steps, steps, Bs23<2>::Tolerance{1e-300, 1e-300});
  return std::abs(y(0) - std::cos(3.0 * 2.0));
}
}  // namespace

TEST(Bs23, ThirdOrderConvergence) {
  // Fixed steps h and h/2: the error ratio approaches 2^3 = 8.
  const double order = std::log2(error_at_2s(200) / error_at_2s(400));
  EXPECT_NEAR(order, 3.0, 0.1);  // measured: 3.00
}

TEST(Bs23, DenseOutputIsThirdOrderAndMeetsTheEnds) {
  Oscillator f;
  Bs23<2> rk;
  Vec2 y(1.0, 0.0), k1;
  f(0.0, y, k1);
  const double h = 0.05;
  (void)rk.step(f, 0.0, y, k1, h, {1e-12, 1e-12});
  double worst = 0.0;
  for (int i = 0; i <= 20; ++i) {
    const double t = h * i / 20.0;
    worst = std::max(worst, std::abs(rk.dense(t)(0) - std::cos(3.0 * t)));
  }
  EXPECT_LT(worst, 5e-5);  // measured 2.1e-5 at h = 0.05 (|wh|^4 = 5.1e-4; the step itself is third order)
  EXPECT_DOUBLE_EQ(rk.dense(0.0)(0), 1.0);
  EXPECT_DOUBLE_EQ(rk.dense(h)(0), rk.y1()(0));
  EXPECT_EQ(rk.evaluations(), 3);  // k1 was given; k4 is the next step's first (FSAL)
}

TEST(Bs23, ErrorEstimateControlsTheStep) {
  Oscillator f;
  Bs23<2> rk;
  Vec2 y(1.0, 0.0), k1;
  f(0.0, y, k1);
  const double small = rk.step(f, 0.0, y, k1, 0.001, {1e-8, 1e-8});
  const double large = rk.step(f, 0.0, y, k1, 0.1, {1e-8, 1e-8});
  EXPECT_LT(small, 1.0);
  EXPECT_GT(large, 1.0);
  EXPECT_LT(Bs23<2>::next_h(0.1, large), 0.1);
}
