// tres_consumer SCENARIO.yaml: simulates and judges one scenario through the installed
// libraries (tres::sim, tres::pipeline) and prints what tres run's summary.json says of it, for
// tests/install/test_install.sh to compare. The judgement reads the aircraft model from
// $TRES_ASSETS_DIR (the installed share/tres; a program outside the tree does not find it alone).
#include <cstdio>
#include <exception>

#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tres_consumer SCENARIO.yaml\n");
    return 2;
  }
  try {
    const tres::sim::Scenario scenario = tres::sim::load_scenario(argv[1]);
    tres::sim::RunOptions options;
    options.output_dt_s = scenario.output_dt_s;
    const tres::pipeline::Judge judge;
    const tres::pipeline::JudgedRun run = tres::pipeline::run_and_judge(judge, scenario, options);
    if (!run.result.events.emergence) {
      std::fprintf(stderr, "%s: no emergence\n", argv[1]);
      return 1;
    }
    std::printf("emergence %.17g\nsuccess %s\n", *run.result.events.emergence, run.outcome.success ? "true" : "false");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
