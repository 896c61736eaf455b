// Whole runs of the coupled model (simulate) in the report's static, non-maneuvering case
// (docs/model.md §11): determinism, convergence of the event times with the tolerance, and the
// report's numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cases.hpp"
#include "integrate.hpp"
#include "tres/sim/simulation.hpp"

namespace tres::verification {
namespace {

bool bitwise_equal(const sim::History& a, const sim::History& b) {
  if (a.rows.size() != b.rows.size()) return false;
  for (std::size_t i = 0; i < a.rows.size(); ++i)
    for (std::size_t c = 0; c < a.rows[i].size(); ++c)  // NaN-safe: compare the bits (S is NaN once free)
      if (std::bit_cast<std::uint64_t>(a.rows[i][c]) != std::bit_cast<std::uint64_t>(b.rows[i][c])) return false;
  return true;
}

bool same_events(const sim::Events& a, const sim::Events& b) {
  const auto same_list = [](const std::vector<sim::TimedEvent>& x, const std::vector<sim::TimedEvent>& y) {
    return std::equal(x.begin(), x.end(), y.begin(), y.end(),
                      [](const auto& p, const auto& q) { return p.t_s == q.t_s && p.event == q.event; });
  };
  return a.deploy == b.deploy && a.ignition == b.ignition && a.emergence == b.emergence && a.burnout == b.burnout &&
         a.release == b.release && a.apogee == b.apogee && a.ground == b.ground && a.box_exit == b.box_exit &&
         a.end_s == b.end_s && same_list(a.rail, b.rail) && same_list(a.line, b.line);
}

TEST(FullRun, DeterministicBitForBit) {
  // Two runs of the same input give the same History, bit for bit (exact; no tolerance), also
  // with a different run in between (no hidden state carried from one run to the next).
  const sim::Parameters p;
  const sim::AircraftMotion ac = level_flight();
  const sim::RunResult a = sim::simulate(p, ac, sim::RunOptions{});
  sim::Parameters other;
  other.THARV = 63.0 * sim::kDegToRad;
  sim::AircraftMotion rolling = ac;
  rolling.table = constant_table(sim::Vec3::Zero(), sim::Vec3(60.0 * sim::kDegToRad, 0.0, 0.0), 1.0);
  (void)sim::simulate(other, rolling, sim::RunOptions{});
  const sim::RunResult b = sim::simulate(p, ac, sim::RunOptions{});
  ASSERT_GT(a.history.rows.size(), 500u);
  EXPECT_TRUE(bitwise_equal(a.history, b.history));
  EXPECT_TRUE(same_events(a.events, b.events));
  EXPECT_EQ(a.derivative_evaluations, b.derivative_evaluations);
  EXPECT_EQ(a.steps_accepted, b.steps_accepted);
}

struct EventTimes {
  double deploy, emergence, apogee;
};

EventTimes run_with(sim::RunOptions o) {
  o.recording = sim::Recording::none;
  const sim::RunResult r = sim::simulate(sim::Parameters{}, level_flight(), o);
  EXPECT_TRUE(r.events.deploy && r.events.emergence && r.events.apogee) << "rtol " << o.rtol;
  return {r.events.deploy.value_or(NAN), r.events.emergence.value_or(NAN), r.events.apogee.value_or(NAN)};
}

EventTimes run_at(double rtol, double atol, sim::Integrator integrator) {
  sim::RunOptions o;
  o.integrator = integrator;
  o.rtol = rtol;
  o.atol = atol;
  return run_with(o);
}

EventTimes difference(const EventTimes& a, const EventTimes& b) {
  return {std::abs(a.deploy - b.deploy), std::abs(a.emergence - b.emergence), std::abs(a.apogee - b.apogee)};
}

// The ladder rtol = 1e-6 ... 1e-11 with atol = rtol (fixed_atol < 0) or a fixed atol (what
// `tres run --rtol` does: it sets rtol only); prints the table, returns the runs.
std::vector<EventTimes> ladder(const std::vector<double>& rtols, double fixed_atol,
                               sim::Integrator integrator = sim::RunOptions{}.integrator) {
  std::vector<EventTimes> runs;
  for (const double rtol : rtols) runs.push_back(run_at(rtol, fixed_atol < 0.0 ? rtol : fixed_atol, integrator));
  const char* method = integrator == sim::Integrator::dopri5 ? "DOPRI5" : "DOP853";
  if (fixed_atol < 0.0)
    std::printf("  %s, atol = rtol\n", method);
  else
    std::printf("  %s, atol = %g\n", method, fixed_atol);
  std::printf("  rtol     deploy (s)        |err|      emergence (s)     |err|      apogee (s)        |err|\n");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const EventTimes e = difference(runs[i], runs.back());
    std::printf("  %-7.0e  %.12f  %.1e    %.12f  %.1e    %.12f  %.1e\n", rtols[i], runs[i].deploy, e.deploy,
                runs[i].emergence, e.emergence, runs[i].apogee, e.apogee);
  }
  return runs;
}

TEST(FullRun, EventTimesConvergeAsTheToleranceTightens) {
  // rtol (= atol) from 1e-6 to 1e-11; each run's event times against the 1e-11 run's. The
  // differences shrink with rtol down to the event location's own floor: events are bracketed
  // to 1e-10 s (simulation.cpp kEventTol_s), so below ~2e-10 s they are noise, not trend. The
  // ladder is DOPRI5's (the model's method until issue 18, whose errors fall regularly).
  const std::vector<double> rtols{1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};
  const std::vector<EventTimes> runs = ladder(rtols, -1.0, sim::Integrator::dopri5);
  const EventTimes& ref = runs.back();
  std::vector<EventTimes> err;
  for (const EventTimes& r : runs) err.push_back(difference(r, ref));
  constexpr double kFloor_s = 2e-10;  // twice the event bracket
  for (std::size_t i = 1; i + 1 < runs.size(); ++i) {
    EXPECT_LE(err[i].deploy, std::max(err[i - 1].deploy, kFloor_s)) << "rtol " << rtols[i];
    EXPECT_LE(err[i].emergence, std::max(err[i - 1].emergence, kFloor_s)) << "rtol " << rtols[i];
    EXPECT_LE(err[i].apogee, std::max(err[i - 1].apogee, kFloor_s)) << "rtol " << rtols[i];
  }
  // The default method's ladder: DOP853's errors fall less regularly (docs/integrator.md); below
  // rtol 1e-9 its apogee settles at about 1e-9 s from the 1e-11 run (measured: 9.0e-10 s at
  // 1e-9, 1.0e-9 s at 1e-10), so the apogee's floor there is 2e-9 s.
  {
    const std::vector<EventTimes> d853 = ladder(rtols, -1.0, sim::Integrator::dop853);
    std::vector<EventTimes> e853;
    for (const EventTimes& r : d853) e853.push_back(difference(r, d853.back()));
    for (std::size_t i = 1; i + 1 < d853.size(); ++i) {
      EXPECT_LE(e853[i].deploy, std::max(e853[i - 1].deploy, kFloor_s)) << "DOP853 rtol " << rtols[i];
      EXPECT_LE(e853[i].emergence, std::max(e853[i - 1].emergence, kFloor_s)) << "DOP853 rtol " << rtols[i];
      EXPECT_LE(e853[i].apogee, std::max(e853[i - 1].apogee, 2e-9)) << "DOP853 rtol " << rtols[i];
    }
    EXPECT_GT(e853[0].apogee, 10.0 * e853[3].apogee);
  }
  // A trend, not noise: from 1e-6 to 1e-9 the emergence and apogee errors fall by more than
  // 10x (measured: emergence 7.2e-9 s -> 4.9e-11 s, apogee 1.2e-5 s -> 8.7e-9 s).
  EXPECT_GT(err[0].emergence, 10.0 * err[3].emergence);
  EXPECT_GT(err[0].apogee, 10.0 * err[3].apogee);

  // At the default RunOptions (DOP853, rtol 5e-9, atol 5e-10) the event times are within 1e-6 s
  // of DOPRI5's tightest run (the requirement). Measured: 7.1e-11 s (deploy), 2.0e-11 s
  // (emergence), 9.9e-10 s (apogee); DOPRI5 at rtol 1e-8, atol 1e-9, the default until issue 18:
  // 5.7e-11, 1.3e-10 and 6.0e-8 s.
  const sim::RunOptions defaults;
  const EventTimes d = difference(run_with(defaults), ref);
  std::printf("  default RunOptions (rtol %g, atol %g): |err| deploy %.1e s, emergence %.1e s, apogee %.1e s\n",
              defaults.rtol, defaults.atol, d.deploy, d.emergence, d.apogee);
  EXPECT_LT(d.deploy, 1e-6);
  EXPECT_LT(d.emergence, 1e-6);
  EXPECT_LT(d.apogee, 1e-6);
  measured("deploy time at the default tolerances vs rtol 1e-11, s", d.deploy);
  measured("emergence time at the default tolerances vs rtol 1e-11, s", d.emergence);
  measured("apogee time at the default tolerances vs rtol 1e-11, s", d.apogee);

  // For choosing the default: the same ladder with atol held at 1e-9, as `tres run --rtol`
  // does (information only; below rtol ~1e-9 the fixed atol dominates the error control).
  (void)ladder(rtols, 1e-9, sim::Integrator::dopri5);
}

TEST(FullRun, TheReportsNumbersForTheStaticCase) {
  // docs/model.md §11, with "about" read as within 20 %:
  //   deployment about 0.09 s after launch         -> [0.072, 0.108] s; measured 0.0907 s
  //   emergence about 0.2 s after ignition         -> [0.16, 0.24] s;   measured 0.1686 s
  //   and within about 1/3 s of launch             -> at most 0.4 s;    measured 0.2593 s
  //   peak upward crewman speed above 100 ft/s     -> DPM2 - DPA2 > 100 ft/s (the aircraft is
  //     level, DPA2 = 0);                                   measured 128.5 ft/s at 0.655 s
  const sim::RunResult r = sim::simulate(sim::Parameters{}, level_flight(), sim::RunOptions{});
  ASSERT_TRUE(r.events.deploy && r.events.ignition && r.events.emergence);
  EXPECT_TRUE(r.extracted);
  EXPECT_EQ(*r.events.ignition, *r.events.deploy);  // ignition: deploy, TDB = 0
  const double deploy = *r.events.deploy;
  const double after_ignition = *r.events.emergence - *r.events.ignition;
  EXPECT_GE(deploy, 0.072);
  EXPECT_LE(deploy, 0.108);
  EXPECT_GE(after_ignition, 0.16);
  EXPECT_LE(after_ignition, 0.24);
  EXPECT_LE(*r.events.emergence, 0.4);
  double peak_up = -1e300, peak_t = 0.0;
  for (const auto& row : r.history.rows) {
    const double up = row[sim::DPM2] - row[sim::DPA2];
    if (up > peak_up) {
      peak_up = up;
      peak_t = row[sim::T];
    }
  }
  EXPECT_GT(peak_up, 100.0);
  std::printf(
      "  deploy %.4f s, ignition %.4f s, emergence %.4f s (%.4f s after ignition), peak DPM2 - DPA2 %.1f ft/s at %.3f "
      "s\n",
      deploy, *r.events.ignition, *r.events.emergence, after_ignition, peak_up, peak_t);
}

}  // namespace
}  // namespace tres::verification
