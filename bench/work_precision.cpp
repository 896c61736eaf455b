// The work-precision study of docs/integrator.md (issue 18, item 3): condition 1
// (report/conditions/condition-01.yaml) integrated by DOPRI5, by Bogacki-Shampine 3(2) and by
// Dormand-Prince 8(5,3) at rtol 1e-5 to 1e-10 (atol = rtol / 10, the default's ratio), each
// against a tight DOPRI5 solution (rtol 1e-12, atol 1e-13). For each: the largest event-time
// error (every named event and every rail and line event), the largest track error (the
// crewman's and the rocket's CG in E, ft, over the output rows both runs have), derivative
// evaluations (with the output rows), accepted and rejected steps, and the fastest of N runs
// without output (the benchmark's measure). Prints a Markdown table; with a file argument also
// writes it as CSV (bench/work_precision_svg.py draws the diagram from that).
//
// Then the head-to-head: DOPRI5 at rtol 1e-8 (the default until issue 18) against the default,
// DOP853 at rtol 5e-9, timed alternately, run for run, so that a shared machine's changing load
// falls on both alike.
//
//   build/bin/work_precision [CSV] [N]      (N repetitions for the time, default 20)
//   build/bin/work_precision --all-conditions
//                       every report condition, DOPRI5 at 1e-8, the default (DOP853 at 5e-9) and
//                       DOP853 at 1e-8 and 1e-7 against its own tight DOPRI5 solution
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace {

using namespace tres::sim;

struct Point {
  const char* method;
  double rtol;
  long evaluations;
  long steps;
  long rejected;
  double event_error_s;
  double track_error_ft;
  double time_ms;
  bool events_match;
};

std::vector<std::optional<double>> named_events(const Events& e) {
  return {e.deploy, e.ignition, e.emergence, e.burnout, e.release, e.apogee, e.box_exit};
}

/// The largest |t - t_ref| over the named events both have and the rail and line events in order;
/// `match` false when the two runs do not have the same events.
double event_error(const Events& e, const Events& ref, bool& match) {
  match = true;
  double worst = std::abs(e.end_s - ref.end_s);
  const auto a = named_events(e), b = named_events(ref);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].has_value() != b[i].has_value()) match = false;
    if (a[i] && b[i]) worst = std::max(worst, std::abs(*a[i] - *b[i]));
  }
  const auto list = [&](const std::vector<TimedEvent>& x, const std::vector<TimedEvent>& y) {
    if (x.size() != y.size()) match = false;
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
      if (x[i].event != y[i].event) match = false;
      worst = std::max(worst, std::abs(x[i].t_s - y[i].t_s));
    }
  };
  list(e.rail, ref.rail);
  list(e.line, ref.line);
  return worst;
}

/// The largest distance between the crewman's (PM) and the rocket's (PR) CG positions at the
/// output instants both histories have (rows at the same T; event rows differ between runs).
double track_error(const History& h, const History& ref) {
  std::map<double, const HistoryRow*> at;
  for (const auto& row : ref.rows) at[row[T]] = &row;
  double worst = 0.0;
  for (const auto& row : h.rows) {
    const auto it = at.find(row[T]);
    if (it == at.end()) continue;
    const HistoryRow& r = *it->second;
    for (const Column c : {PM1, PR1}) {
      const double d = std::hypot(row[c] - r[c], row[c + 1] - r[c + 1], row[c + 2] - r[c + 2]);
      worst = std::max(worst, d);
    }
  }
  return worst;
}

/// The study's options: `method` at `rtol`, atol = rtol / 10 (the default's ratio), the scenario's
/// output interval.
RunOptions options_for(const Scenario& s, Integrator method, double rtol) {
  RunOptions o;
  o.integrator = method;
  o.rtol = rtol;
  o.atol = rtol / 10.0;
  o.output_dt_s = s.output_dt_s;
  return o;
}

/// The tight solution every row is compared with: DOPRI5 at rtol 1e-12, atol 1e-13.
RunResult tight_reference(const Scenario& s) {
  return simulate(s.params, s.motion(), options_for(s, Integrator::dopri5, 1e-12));
}

double run_ms(const Scenario& s, const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r = simulate(s.params, s.motion(), o);
  const auto t1 = std::chrono::steady_clock::now();
  if (r.events.end_s <= 0.0) std::abort();  // keeps the run
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

double fastest_ms(const Scenario& s, RunOptions o, int n) {
  o.recording = Recording::none;
  double best = 1e300;
  for (int i = 0; i < n; ++i) best = std::min(best, run_ms(s, o));
  return best;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// Each report condition at the default and DOP853's candidates, against its own tight solution.
int all_conditions() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(TRES_SOURCE_DIR "/report/conditions"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  struct Candidate {
    const char* method;
    Integrator integrator;
    double rtol;
  };
  const Candidate candidates[] = {{"DOPRI5 (the default until issue 18)", Integrator::dopri5, 1e-8},
                                  {"DOP853 (the default)", Integrator::dop853, RunOptions{}.rtol},
                                  {"DOP853", Integrator::dop853, 1e-8},
                                  {"DOP853", Integrator::dop853, 1e-7}};
  fmt::print("| condition | method | rtol | evaluations | event error (s) | track error (ft) | time (ms) |\n");
  fmt::print("|---|---|---:|---:|---:|---:|---:|\n");
  struct Tally {
    double worst_event_s = 0.0, worst_track_ft = 0.0, total_ms = 0.0;
    bool all_match = true;
  };
  std::vector<Tally> tally(std::size(candidates));
  for (const auto& file : files) {
    const Scenario s = load_scenario(file);
    const RunResult ref = tight_reference(s);
    for (std::size_t k = 0; k < std::size(candidates); ++k) {
      const RunOptions o = options_for(s, candidates[k].integrator, candidates[k].rtol);
      const RunResult r = simulate(s.params, s.motion(), o);
      bool match = true;
      const double ev = event_error(r.events, ref.events, match), tr = track_error(r.history, ref.history);
      const double ms = fastest_ms(s, o, 5);
      tally[k].worst_event_s = std::max(tally[k].worst_event_s, ev);
      tally[k].worst_track_ft = std::max(tally[k].worst_track_ft, tr);
      tally[k].total_ms += ms;
      tally[k].all_match = tally[k].all_match && match;
      fmt::print("| {} | {} | {:.0e} | {} | {:.1e}{} | {:.1e} | {:.3f} |\n", file.stem().string(), candidates[k].method,
                 candidates[k].rtol, r.derivative_evaluations, ev, match ? "" : " (events differ)", tr, ms);
    }
  }
  for (std::size_t k = 0; k < std::size(candidates); ++k) {
    fmt::print("{} at {:.0e}: worst event error {:.1e} s, worst track error {:.1e} ft{}, {:.1f} ms for all {}\n",
               candidates[k].method, candidates[k].rtol, tally[k].worst_event_s, tally[k].worst_track_ft,
               tally[k].all_match ? "" : ", some events differ", tally[k].total_ms, files.size());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--all-conditions") return all_conditions();
  const std::string csv = argc > 1 ? argv[1] : "";
  const int n = argc > 2 ? std::max(1, std::atoi(argv[2])) : 20;
  const Scenario s = load_scenario(TRES_SOURCE_DIR "/report/conditions/condition-01.yaml");
  const RunResult ref = tight_reference(s);

  std::vector<Point> points;
  for (const auto& [name, method] : {std::pair{"DOPRI5", Integrator::dopri5}, std::pair{"BS23", Integrator::bs23},
                                     std::pair{"DOP853", Integrator::dop853}}) {
    for (const double rtol : {1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
      const RunOptions o = options_for(s, method, rtol);
      const RunResult r = simulate(s.params, s.motion(), o);
      Point p{name, rtol, r.derivative_evaluations, r.steps_accepted, r.steps_rejected, 0.0, 0.0, 0.0, true};
      p.event_error_s = event_error(r.events, ref.events, p.events_match);
      p.track_error_ft = track_error(r.history, ref.history);
      p.time_ms = fastest_ms(s, o, n);
      points.push_back(p);
    }
  }

  fmt::print("Condition 1 against DOPRI5 at rtol 1e-12 ({} evaluations); atol = rtol / 10; time: fastest of {}\n\n",
             ref.derivative_evaluations, n);
  fmt::print("| method | rtol | evaluations | steps | rejected | event error (s) | track error (ft) | time (ms) |\n");
  fmt::print("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Point& p : points) {
    fmt::print("| {} | {:.0e} | {} | {} | {} | {:.1e}{} | {:.1e} | {:.3f} |\n", p.method, p.rtol, p.evaluations,
               p.steps, p.rejected, p.event_error_s, p.events_match ? "" : " (events differ)", p.track_error_ft,
               p.time_ms);
  }

  // The head-to-head, alternately, 10 n times: the default until issue 18 (DOPRI5 at rtol 1e-8,
  // atol 1e-9) and today's (RunOptions{}: DOP853 at 5e-9), without output rows, as timed.
  RunOptions a = options_for(s, Integrator::dopri5, 1e-8), b;
  b.output_dt_s = s.output_dt_s;
  a.recording = b.recording = Recording::none;
  std::vector<double> ta, tb;
  for (int i = 0; i < 10 * n; ++i) {
    ta.push_back(run_ms(s, a));
    tb.push_back(run_ms(s, b));
  }
  const long ea = simulate(s.params, s.motion(), a).derivative_evaluations;
  const long eb = simulate(s.params, s.motion(), b).derivative_evaluations;
  fmt::print(
      "\nAlternately, {} runs each without output: DOPRI5 at rtol 1e-08 ({} evaluations) fastest {:.3f} ms, "
      "median {:.3f} ms; the default, DOP853 at rtol {:.0e} ({} evaluations), fastest {:.3f} ms, median {:.3f} ms\n",
      ta.size(), ea, *std::min_element(ta.begin(), ta.end()), median(ta), b.rtol, eb,
      *std::min_element(tb.begin(), tb.end()), median(tb));

  if (!csv.empty()) {
    std::ofstream out(csv);
    out << "method,rtol,evaluations,steps,rejected,event_error_s,track_error_ft,time_ms,events_match\n";
    for (const Point& p : points) {
      out << fmt::format("{},{:g},{},{},{},{:.6e},{:.6e},{:.6f},{}\n", p.method, p.rtol, p.evaluations, p.steps,
                         p.rejected, p.event_error_s, p.track_error_ft, p.time_ms, p.events_match ? 1 : 0);
    }
    if (!out) {
      std::fprintf(stderr, "work_precision: cannot write %s\n", csv.c_str());
      return 4;
    }
  }
  return 0;
}
