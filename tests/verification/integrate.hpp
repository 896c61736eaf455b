#pragma once
// Drives tres::sim::Dopri5 (the integrator the simulation uses) over an interval for the
// verification tests: adaptive steps with the class's own controller, landing exactly on the
// end time, with a hook on every accepted step for sampling the dense output or stopping at
// an event located on it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <vector>

#include "tres/sim/dopri5.hpp"

namespace tres::verification {

template <int N>
using Rk = sim::Dopri5<N>;

struct DriveResult {
  double t_end;    ///< where it stopped: t1, or the event time the hook returned
  long steps = 0;  ///< accepted steps
  long evaluations = 0;
};

/// Integrates dy/dt = f(t, y) (f(t, y, dy)) from t0 to t1, updating y. After every accepted step
/// [ta, tb] it calls on_step(rk, ta, tb), which may read rk.dense(t) for t in [ta, tb] and return
/// a time in it to stop there (y becomes rk.dense(that time)).
template <int N, class F, class OnStep>
DriveResult drive(F&& f, double t0, Eigen::Matrix<double, N, 1>& y, double t1, const typename Rk<N>::Tolerance& tol,
                  OnStep&& on_step, double h0 = 1e-6) {
  using Vec = Eigen::Matrix<double, N, 1>;
  Rk<N> rk;
  Vec k1;
  f(t0, y, k1);
  rk.count_evaluation();
  double t = t0, h = h0;
  DriveResult res{t1};
  while (t < t1) {
    const bool last = t + h >= t1 - 1e-14 * std::max(1.0, std::abs(t1));
    const double hs = last ? t1 - t : h;
    const double err = rk.step(f, t, y, k1, hs, tol);
    if (err > 1.0) {
      h = Rk<N>::next_h(hs, err);
      if (h < 1e-15) throw std::runtime_error("step size underflow");
      continue;
    }
    ++res.steps;
    const double tb = last ? t1 : t + hs;
    if (const std::optional<double> stop = on_step(rk, t, tb)) {
      y = rk.dense(*stop);
      res.t_end = *stop;
      res.evaluations = rk.evaluations();
      return res;
    }
    y = rk.y1();
    k1 = rk.k7();
    t = tb;
    h = Rk<N>::next_h(hs, err);
  }
  res.evaluations = rk.evaluations();
  return res;
}

/// drive() without a hook.
template <int N, class F>
DriveResult drive(F&& f, double t0, Eigen::Matrix<double, N, 1>& y, double t1, const typename Rk<N>::Tolerance& tol) {
  return drive<N>(f, t0, y, t1, tol, [](const Rk<N>&, double, double) { return std::optional<double>{}; });
}

/// Prints a measured figure so that `ctest --output-on-failure -V` shows what the bounds are
/// compared with (docs/verification.md quotes these lines).
inline void measured(const char* what, double value) { std::printf("[measured] %s = %.3e\n", what, value); }

}  // namespace tres::verification
