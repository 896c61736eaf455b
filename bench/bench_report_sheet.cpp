// One result sheet as `tres report` draws it (report/src/report_figures.cpp): read the run
// directory, draw the 1700 x 2200 sheet with a warm renderer (context, programs and glyph
// atlas made once, as the report makes them once for all its sheets), the caption note, the
// PNG (zlib level 1) and the 212 x 275 thumbnail (level 6), both written to disk. Goal: at
// most 60 ms a sheet (docs/performance.md, "Whole commands"). The run is condition 1, run once
// before timing (TRES_BENCH_RUN_DIR keeps it).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tres/pipeline/run_and_judge.hpp"
#include "tres/report/report.hpp"
#include "tres/sim/run_directory.hpp"
#include "tres/sim/scenario.hpp"

namespace {

namespace fs = std::filesystem;

fs::path run_dir() {
  static const fs::path dir = [] {
    const char* env = std::getenv("TRES_BENCH_RUN_DIR");
    const fs::path d = env != nullptr ? fs::path(env) : fs::temp_directory_path() / "tres_bench_report_sheet_run";
    const auto s = tres::sim::load_scenario(std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-01.yaml", {});
    const tres::pipeline::Judge judge;
    const auto jr = tres::pipeline::run_and_judge(judge, s, {});
    fs::remove_all(d);
    tres::sim::write_run_directory(d, s, jr.result, jr.outcome.json);
    return d;
  }();
  return dir;
}

void BM_ReportSheetWithThumbnail(benchmark::State& state) {
  const fs::path out = fs::temp_directory_path() / "tres_bench_report_sheet_out";
  fs::create_directories(out / "thumbs");
  const auto drawer = tres::report::make_figure_drawer();
  tres::report::PlannedFigure figure;
  figure.figure = 10;
  figure.runs = {"01"};
  const std::vector<fs::path> runs = {run_dir()};
  const std::string note = "Representative reconstruction, not the test data.";
  drawer->draw(figure, runs, out, note, {});  // warm: atlas, framebuffers, shader cache
  drawer->flush();
  // The drawer writes each sheet on its writer thread while the next is drawn, as in the report:
  // the time per iteration is the report's rate of sheets, the last write waited for.
  for (auto _ : state) drawer->draw(figure, runs, out, note, {});
  drawer->flush();
  fs::remove_all(out);
}
BENCHMARK(BM_ReportSheetWithThumbnail)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
