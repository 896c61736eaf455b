// A full condition-1 run (report/conditions/condition-01.yaml) at the default tolerance, as
// the speed goal states it: output off (events only), and with the history recorded. Then a sweep
// run's cost beside the bare simulation of the same run (issue 18, item 4): the run as tres sweep
// makes it without --histories (pipeline::run_and_judge: simulated with the history, judged), the
// judgement alone, and the same simulation with the aircraft model's box, events only.
#include <benchmark/benchmark.h>

#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace {
const tres::sim::Scenario& condition1() {
  static const tres::sim::Scenario s = tres::sim::load_scenario(TRES_SOURCE_DIR "/report/conditions/condition-01.yaml");
  return s;
}

void run(benchmark::State& state, tres::sim::Recording recording) {
  const auto& s = condition1();
  const auto motion = s.motion();
  tres::sim::RunOptions options;
  options.recording = recording;
  long evaluations = 0, steps = 0;
  for (auto _ : state) {
    auto r = tres::sim::simulate(s.params, motion, options);
    benchmark::DoNotOptimize(r.events.end_s);
    evaluations = r.derivative_evaluations;
    steps = r.steps_accepted;
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["steps"] = static_cast<double>(steps);
}

void BM_Condition1_OutputOff(benchmark::State& state) { run(state, tres::sim::Recording::none); }
void BM_Condition1_History(benchmark::State& state) { run(state, tres::sim::Recording::history); }

const tres::pipeline::Judge& judge() {
  static const tres::pipeline::Judge j;
  return j;
}

void BM_SweepRun_BareSimulation(benchmark::State& state) {
  const auto& s = condition1();
  const auto motion = s.motion();
  tres::sim::RunOptions options;
  options.aircraft_box_A = judge().box_A();
  options.output_dt_s = s.output_dt_s;
  options.recording = tres::sim::Recording::none;
  for (auto _ : state) benchmark::DoNotOptimize(tres::sim::simulate(s.params, motion, options).events.end_s);
}

void BM_SweepRun_Judged(benchmark::State& state) {
  const auto& s = condition1();
  for (auto _ : state) benchmark::DoNotOptimize(tres::pipeline::run_and_judge(judge(), s, {}).outcome.success);
}

void BM_SweepRun_JudgementOnly(benchmark::State& state) {
  const auto& s = condition1();
  const tres::pipeline::JudgedRun jr = tres::pipeline::run_and_judge(judge(), s, {});
  for (auto _ : state) benchmark::DoNotOptimize(tres::pipeline::judge_run(judge(), s, jr.result).success);
}
}  // namespace

BENCHMARK(BM_Condition1_OutputOff)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Condition1_History)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepRun_BareSimulation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepRun_Judged)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepRun_JudgementOnly)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
