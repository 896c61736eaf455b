// tres sweep, tres sweep merge, and tres plot sweep (docs/sweeps.md).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "tres/common/error.hpp"
#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sweep/runner.hpp"
#include "tres/sweep/sweep.hpp"
#ifdef TRES_HAVE_RENDER
#include "tres/image/image.hpp"
#include "tres/render/sweep_plot.hpp"
#endif

namespace tres::cli {
namespace {

struct SweepArgs {
  std::string file, out, shard = "1/1";
  int jobs = 1;
  bool histories = false, quiet = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  std::string plot_dir, plot_out, x, y, panels;
  double dpi = 200.0;
};

std::string duration_text(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(s, 60));
  return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600), std::fmod(std::floor(s / 60), 60));
}

}  // namespace

void add_sweep_commands(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SweepArgs>();
  auto* sweep =
      app.add_subcommand("sweep", "Envelope sweeps, Monte Carlo and sensitivity: run a sweep file (docs/sweeps.md)");
  sweep->add_option("SWEEP", args->file,
                    "Sweep file (YAML): base scenario and grid, latin_hypercube, monte_carlo or one_at_a_time");
  sweep->add_option("-o,--out", args->out, "Results folder (a rerun into it resumes)");
  sweep->add_option("-j,--jobs", args->jobs, "Worker threads")->check(CLI::Range(1, 1024));
  sweep->add_option("--shard", args->shard, "Run only the I-th of N deterministic slices (I/N, 1 <= I <= N)");
  sweep->add_flag("--histories", args->histories, "Also write each run's directory under OUT/runs/");
  sweep->add_flag("-q,--quiet", args->quiet, "No progress line");

  auto* merge = sweep->add_subcommand("merge", "Join shard folders into one result, identical to an unsharded run");
  merge->add_option("DIR", args->merge_dirs, "Shard folders")->required();
  merge->add_option("-o,--out", args->merge_out, "Merged results folder")->required();
  merge->callback([args, &exit_code] {
    std::vector<std::filesystem::path> dirs(args->merge_dirs.begin(), args->merge_dirs.end());
    sweep::merge_shards(dirs, args->merge_out);
    fmt::print("{}\n", (std::filesystem::path(args->merge_out) / "results.csv").string());
    exit_code = kExitOk;
  });

  sweep->callback([args, merge, &exit_code] {
    if (merge->parsed()) return;
    if (args->file.empty())
      throw InputError("sweep", "SWEEP", "missing: the sweep file (or `tres sweep merge DIR... --out DIR`)");
    if (args->out.empty()) throw InputError("sweep", "--out", "missing: the results folder");
    const sweep::Shard shard = sweep::parse_shard(args->shard);
    const sweep::Sweep sw = sweep::load_sweep(args->file);
    const pipeline::Judge judge;
    sweep::RunOptions o;
    o.jobs = args->jobs;
    o.shard = shard;
    o.histories = args->histories;
    const bool tty = !args->quiet && isatty(fileno(stderr)) != 0;
    if (tty) {
      o.progress = [](const sweep::Progress& p) {
        const double rate = p.elapsed_s > 0 ? static_cast<double>(p.done - p.resumed) / p.elapsed_s : 0.0;
        const double left =
            rate > 0 ? static_cast<double>(p.total - p.done) / rate : std::numeric_limits<double>::quiet_NaN();
        fmt::print(stderr, "\r{}/{} runs{}, {:.1f} runs/s, {} left   ", p.done, p.total,
                   p.resumed ? fmt::format(" ({} resumed)", p.resumed) : "", rate, duration_text(left));
        std::fflush(stderr);
      };
    }
    const sweep::RunReport rep = sweep::run_sweep(sw, args->out, judge, o);
    for (const auto& why : rep.redone) fmt::print(stderr, "note: {}/{}\n", args->out, why);
    if (tty) fmt::print(stderr, "\n");
    fmt::print("{}: {} runs ({} resumed, {} run now) in {:.1f} s\n",
               (std::filesystem::path(args->out) / "results.csv").string(), rep.runs, rep.resumed, rep.computed,
               rep.elapsed_s);
    exit_code = rep.complete ? kExitOk : kExitInternal;
  });

#ifdef TRES_HAVE_RENDER
  CLI::App* plot = nullptr;
  try {
    plot = app.get_subcommand("plot");
  } catch (const CLI::OptionNotFound&) {
    plot = nullptr;
  }
  if (plot) {
    auto* ps = plot->add_subcommand(
        "sweep", "A sweep's figure: success maps (grid), the tornado page (one_at_a_time) or the Monte Carlo page");
    ps->add_option("DIR", args->plot_dir, "Sweep results folder (sweep.json, results.csv)")->required();
    ps->add_option("-o,--out", args->plot_out, "Output PNG file")->required();
    ps->add_option("--x", args->x, "Map: variable along x (default: the sweep file's plot: x, else the first)");
    ps->add_option("--y", args->y, "Map: variable along y (default: plot: y, else the second)");
    ps->add_option("--panels", args->panels,
                   "Map: one panel per value of this variable (default: plot: panels, else the third)");
    ps->add_option("--dpi", args->dpi, "Resolution; the page is 8.5 in wide (200 dpi: 1700 px)");
    ps->callback([args, &exit_code] {
      const std::filesystem::path out(args->plot_out);
      if (out.extension() != ".png")
        throw InputError("--out", "", fmt::format("'{}' must end in .png", args->plot_out));
      if (!out.parent_path().empty() && !std::filesystem::is_directory(out.parent_path()))
        throw InputError("--out", "", fmt::format("folder '{}' does not exist", out.parent_path().string()));
      render::SweepPlotOptions o;
      o.dpi = args->dpi;
      o.x = args->x;
      o.y = args->y;
      o.panels = args->panels;
      const render::SweepData data = render::read_sweep_results(args->plot_dir);
      render::FigureMaker maker;
      const render::Figure fig = render::sweep_figure(maker, data, o);
      image::write_png(out, fig.image, fig.metadata,
                       {.compression_level = 1, .filter = image::PngFilter::kSub, .dpi = args->dpi});
      fmt::print("{}\n", out.string());
      exit_code = kExitOk;
    });
  }
#endif
}

}  // namespace tres::cli
