// The work-precision study's higher-order integrator (dop853.hpp) against closed forms: its order,
// its dense output, FSAL and what each step costs; and a whole run of condition 1 with it against
// the model's DOPRI5. Each bound has the measured figure beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "oscillator.hpp"
#include "tres/sim/dop853.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

using tres::sim::Dop853;
using tres::sim::test::Oscillator;
using tres::sim::test::Vec2;

namespace {
// Fixed steps to t = 2 s. The tolerance is loose so that every step counts as accepted and its
// end derivative (FSAL) is formed: a rejected step does not make it.
double error_at_2s(int steps) {
  Dop853<2> rk;
  Vec2 y(1.0, 0.0);
  EXPECT_LE(tres::sim::test::fixed_steps(rk, y, 2.0 / steps, steps, Dop853<2>::Tolerance{1.0, 1.0}), 1.0);
  return std::abs(y(0) - std::cos(3.0 * 2.0));
}

// The largest dense-output error over 20 interior points of one step of size h from t = 0.
double dense_error(double h) {
  Oscillator f;
  Dop853<2> rk;
  Vec2 y(1.0, 0.0), k1;
  f(0.0, y, k1);
  (void)rk.step(f, 0.0, y, k1, h, {1.0, 1.0});
  rk.prepare_dense(f);
  double worst = 0.0;
  for (int i = 1; i < 20; ++i) {
    const double t = h * i / 20.0;
    worst = std::max(worst, std::abs(rk.dense(t)(0) - std::cos(3.0 * t)));
  }
  return worst;
}
}  // namespace

TEST(Dop853, EighthOrderConvergence) {
  // Fixed steps h and h/2 (wh = 0.3 and 0.15): the error ratio approaches 2^8 = 256. At 40 steps
  // the error (3.4e-14) is near rounding, so these are the smallest steps that show the order.
  const double e20 = error_at_2s(20), e40 = error_at_2s(40);
  const double order = std::log2(e20 / e40);
  EXPECT_NEAR(order, 8.0, 0.3);  // measured: 8.16 (8.35 from 10 to 20 steps: from above)
  EXPECT_LT(e20, 2e-11);         // measured: 9.6e-12
}

TEST(Dop853, DenseOutputIsSeventhOrderAndMeetsTheEnds) {
  // A 7th-order interpolant has a local error O(h^8): halving the step divides it by about 256.
  const double order = std::log2(dense_error(0.2) / dense_error(0.1));
  EXPECT_NEAR(order, 8.0, 0.2);        // measured: 8.00 (wh = 0.6 and 0.3)
  EXPECT_LT(dense_error(0.1), 2e-10);  // measured: 7.9e-11

  Oscillator f;
  Dop853<2> rk;
  Vec2 y(1.0, 0.0), k1;
  f(0.0, y, k1);
  const double h = 0.1;
  EXPECT_GT(rk.step(f, 0.0, y, k1, h, {1e-12, 1e-12}), 1.0);
  EXPECT_THROW(rk.prepare_dense(f), std::logic_error);  // a rejected step has no dense output
  ASSERT_LE(rk.step(f, 0.0, y, k1, h, {1e-6, 1e-6}), 1.0);
  EXPECT_THROW((void)rk.dense(0.5 * h), std::logic_error);  // the stages are not formed yet
  rk.prepare_dense(f);
  EXPECT_DOUBLE_EQ(rk.dense(0.0)(0), 1.0);
  EXPECT_DOUBLE_EQ(rk.dense(h)(0), rk.y1()(0));
  EXPECT_DOUBLE_EQ(rk.dense(h)(1), rk.y1()(1));
}

TEST(Dop853, FsalAndEvaluationCount) {
  Oscillator f;
  Dop853<2> rk;
  Vec2 y(1.0, 0.0), k1;
  f(0.0, y, k1);
  const double h = 0.01;
  ASSERT_LE(rk.step(f, 0.0, y, k1, h, {1e-12, 1e-12}), 1.0);  // measured: 1.0e-7
  EXPECT_EQ(rk.evaluations(), 12);                            // stages 2-12 and f at the end; k1 was given
  Vec2 k_end;
  f(h, rk.y1(), k_end);
  EXPECT_EQ(rk.k7(), k_end);  // the next step's first stage, exactly
  rk.prepare_dense(f);
  EXPECT_EQ(rk.evaluations(), 15);  // the dense output's three stages
  rk.prepare_dense(f);
  EXPECT_EQ(rk.evaluations(), 15);  // once a step
  // A rejected step does not form f at its end: 11 evaluations.
  EXPECT_GT(rk.step(f, 0.0, y, k1, 0.2, {1e-12, 1e-12}), 1.0);  // measured: 2.3e3
  EXPECT_EQ(rk.evaluations(), 26);
}

TEST(Dop853, ErrorEstimateControlsTheStep) {
  Oscillator f;
  Dop853<2> rk;
  Vec2 y(1.0, 0.0), k1;
  f(0.0, y, k1);
  const double small = rk.step(f, 0.0, y, k1, 0.01, {1e-10, 1e-10});
  const double large = rk.step(f, 0.0, y, k1, 0.5, {1e-10, 1e-10});
  EXPECT_LT(small, 1.0);
  EXPECT_GT(large, 1.0);
  EXPECT_LT(Dop853<2>::next_h(0.5, large), 0.5);
  EXPECT_GT(Dop853<2>::next_h_accepted(0.01, small, 1e-4), 0.01);
}

namespace {
std::vector<std::optional<double>> named(const tres::sim::Events& e) {
  return {e.deploy, e.ignition, e.emergence, e.burnout, e.release, e.apogee, e.box_exit, e.ground};
}
}  // namespace

TEST(Dop853, TheDefaultAgreesWithDopri5AndIsCheaper) {
  // The whole model with the default (DOP853 at rtol 5e-9, atol 5e-10): the same events, in the
  // same order, as DOPRI5 at rtol 1e-8 (the default until issue 18), each within 1e-7 s (the
  // accuracy docs/integrator.md asks for; both are within 3e-8 s of a tight solution).
  namespace sim = tres::sim;
  const sim::Scenario s = sim::load_scenario(std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-01.yaml");
  sim::RunOptions o;
  o.output_dt_s = s.output_dt_s;
  ASSERT_EQ(o.integrator, sim::Integrator::dop853);
  const sim::RunResult r = sim::simulate(s.params, s.motion(), o);
  o.integrator = sim::Integrator::dopri5;
  o.rtol = 1e-8;
  o.atol = 1e-9;
  const sim::RunResult ref = sim::simulate(s.params, s.motion(), o);

  EXPECT_EQ(r.end_reason, ref.end_reason);
  EXPECT_EQ(r.extracted, ref.extracted);
  double worst = std::abs(r.events.end_s - ref.events.end_s);
  const auto a = named(r.events), b = named(ref.events);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].has_value(), b[i].has_value()) << "named event " << i;
    if (a[i]) worst = std::max(worst, std::abs(*a[i] - *b[i]));
  }
  const auto same_list = [&](const std::vector<sim::TimedEvent>& x, const std::vector<sim::TimedEvent>& y) {
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(x[i].event, y[i].event) << i;
      worst = std::max(worst, std::abs(x[i].t_s - y[i].t_s));
    }
  };
  same_list(r.events.rail, ref.events.rail);
  same_list(r.events.line, ref.events.line);
  EXPECT_LT(worst, 1e-7);
  // And it is cheaper: fewer evaluations than DOPRI5's.
  EXPECT_LT(r.derivative_evaluations, ref.derivative_evaluations);
}
