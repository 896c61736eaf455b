// The five-panel result sheet at 1700 x 2200 from a synthetic history, including the PNG.
// BM_ResultSheetCold also pays for the GL context, shader compile and glyph atlas (what one
// `tres plot sheet` pays); BM_ResultSheetWarm reuses them (what a batch of sheets pays per page);
// BM_ResultSheetPngOnly is the PNG of a sheet alone.
// Compare with bench/matplotlib_sheet.py on the same run directory (docs/performance.md).
// Set TRES_BENCH_RUN_DIR to keep the run directory (to feed the matplotlib script).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "../tests/render/fixture.hpp"
#include "tres/image/image.hpp"
#include "tres/render/sheets.hpp"

namespace {

std::filesystem::path run_dir() {
  static const std::filesystem::path dir = [] {
    const char* env = std::getenv("TRES_BENCH_RUN_DIR");
    const std::filesystem::path d =
        env != nullptr ? std::filesystem::path(env) : std::filesystem::temp_directory_path() / "tres_bench_sheet_run";
    tres::render::write_synthetic_run(d, {.changed_tharv = true});
    return d;
  }();
  return dir;
}

void draw_one(tres::render::FigureMaker& maker, const tres::render::RunData& run, const tres::assets::Model& model,
              int samples) {
  const auto fig = maker.result_sheet(run, &model, {.samples = samples});
  const std::string png = tres::image::encode_png(fig.image, fig.metadata, {.dpi = 200.0});
  benchmark::DoNotOptimize(png.data());
}

void BM_ResultSheetWarm(benchmark::State& state) {
  tres::render::FigureMaker maker;
  const auto run = tres::render::read_run(run_dir());
  const auto model = tres::render::test_support::box_aircraft();
  draw_one(maker, run, model, static_cast<int>(state.range(0)));  // atlas and framebuffers ready
  for (auto _ : state) draw_one(maker, run, model, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_ResultSheetWarm)->Arg(1)->Arg(4)->ArgName("samples")->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ResultSheetCold(benchmark::State& state) {
  const auto model = tres::render::test_support::box_aircraft();
  for (auto _ : state) {
    tres::render::FigureMaker maker;  // context, program, fonts
    const auto run = tres::render::read_run(run_dir());
    draw_one(maker, run, model, 1);
  }
}
BENCHMARK(BM_ResultSheetCold)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// The PNG alone, as `tres plot sheet` and the report write a sheet (zlib level 1, no filter):
/// its image data deflated in bands on the machine's cores (image/src/png_idat.cpp), so the
/// wall time is what counts.
void BM_ResultSheetPngOnly(benchmark::State& state) {
  tres::render::FigureMaker maker;
  const auto run = tres::render::read_run(run_dir());
  const auto model = tres::render::test_support::box_aircraft();
  const auto fig = maker.result_sheet(run, &model, {});
  for (auto _ : state) {
    const std::string png = tres::image::encode_png(
        fig.image, fig.metadata, {.compression_level = 1, .filter = tres::image::PngFilter::kNone, .dpi = 200.0});
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(BM_ResultSheetPngOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
