// tres plot sheet | conditions | sequence: the report's figures from run directories, as PNG.
// Input problems are tres::InputError (exit 2) and nothing is written; the PNG appears under
// its final name only when complete (tres::image::write_png is atomic).
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "model_cache.hpp"
#include "run_check.hpp"
#include "tres/assets/model.hpp"
#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/sequence.hpp"
#include "tres/render/sheets.hpp"

namespace tres::cli {
namespace {

struct PlotArgs {
  std::vector<std::string> runs;
  std::string out;
  double dpi = 200.0;
  int figure = 0;
  std::string window = "aircraft";
  bool accept_damaged = false;
  std::string size = "1600x900";
};

/// --size WIDTHxHEIGHT in pixels.
void parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  const auto number = [](std::string_view s, int& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  if (x == std::string::npos || !number(std::string_view(text).substr(0, x), width) ||
      !number(std::string_view(text).substr(x + 1), height)) {
    throw InputError("--size", "", fmt::format("'{}' is not WIDTHxHEIGHT in pixels (e.g. 1600x900)", text));
  }
}

void check_output(const std::string& out) {
  const std::filesystem::path p(out);
  if (p.extension() != ".png") throw InputError("--out", "", fmt::format("'{}' must end in .png", out));
  const auto parent = p.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw InputError("--out", "", fmt::format("folder '{}' does not exist", parent.string()));
  }
}

/// Reads a run directory once it has been checked; the check's warnings join the run's own.
render::RunData read_checked_run(const std::string& dir, bool accept_damaged, std::vector<std::string>& stamped) {
  const std::vector<std::string> warnings = check_run_for_use(dir, accept_damaged);
  render::RunData run = render::read_run(dir);
  run.warnings.insert(run.warnings.begin(), warnings.begin(), warnings.end());
  stamped.insert(stamped.end(), warnings.begin(), warnings.end());
  return run;
}

void write_figure(render::FigureMaker& maker, render::Figure fig, const std::vector<std::string>& stamped,
                  const std::string& out, double dpi) {
  for (const auto& w : fig.warnings) fmt::print(stderr, "warning: {}\n", w);
  maker.stamp_warning(fig, stamped);
  image::write_png(out, fig.image, fig.metadata,
                   {.compression_level = 1, .filter = image::PngFilter::kNone, .dpi = dpi});
  fmt::print("{}\n", out);
}

/// The aircraft model, or null with a warning when its file is absent (the sheet still draws).
std::unique_ptr<assets::Model> try_load_aircraft() {
  const auto file = assets::assets_dir() / "models" / "aircraft.gltf";
  if (!std::filesystem::exists(file)) {
    fmt::print(stderr, "warning: {} not found: the views are drawn without the aircraft's silhouettes\n",
               file.string());
    return nullptr;
  }
  return std::make_unique<assets::Model>(aircraft_model());  // the binary copy when there is one
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  auto* plot = app.add_subcommand("plot", "Draw the report's figures from run directories as PNG");
  plot->require_subcommand(1);
  auto args = std::make_shared<PlotArgs>();

  auto* sheet = plot->add_subcommand("sheet", "The five-panel result sheet of one run (Figs. 10-40)");
  sheet->add_option("RUN_DIR", args->runs, "Run directory written by tres run")->required()->expected(1);
  sheet->add_option("-o,--out", args->out, "Output PNG file")->required();
  sheet->add_option("--dpi", args->dpi, "Resolution; the page is 8.5 x 11 in (200 dpi: 1700 x 2200 px)");
  sheet->add_option("--figure", args->figure, "The report's figure number, for the caption");
  sheet->add_option("--window", args->window,
                    "Trajectory views: aircraft (its box + 10 ft, tracks clipped), auto (fit the tracks) "
                    "or LENGTH (the aircraft's box + LENGTH ft)");
  sheet->add_flag("--accept-damaged", args->accept_damaged, kAcceptDamagedHelp);
  sheet->callback([args, &exit_code] {
    check_output(args->out);
    render::SheetOptions options;
    options.dpi = args->dpi;
    if (args->figure > 0) options.figure = args->figure;
    options.window = render::parse_window(args->window);
    require_run_directory(args->runs.at(0));  // a wrong path fails before GL starts
    render::FigureMaker maker;                // first: its GL context starts while the run is read and laid out
    std::vector<std::string> stamped;
    const render::RunData run = read_checked_run(args->runs.at(0), args->accept_damaged, stamped);
    const auto aircraft = try_load_aircraft();
    write_figure(maker, maker.result_sheet(run, aircraft.get(), options), stamped, args->out, args->dpi);
    exit_code = kExitOk;
  });

  auto* conditions = plot->add_subcommand("conditions", "Flight conditions of a group of runs (Figs. 2-9)");
  conditions->add_option("RUN_DIR", args->runs, "Run directories written by tres run")->required();
  conditions->add_option("-o,--out", args->out, "Output PNG file")->required();
  conditions->add_option("--dpi", args->dpi, "Resolution; the page is 8.5 x 11 in");
  conditions->add_option("--figure", args->figure, "The report's figure number, for the caption");
  conditions->add_flag("--accept-damaged", args->accept_damaged, kAcceptDamagedHelp);
  conditions->callback([args, &exit_code] {
    check_output(args->out);
    render::SheetOptions options;
    options.dpi = args->dpi;
    if (args->figure > 0) options.figure = args->figure;
    for (const auto& dir : args->runs) require_run_directory(dir);  // a wrong path fails before GL starts
    render::FigureMaker maker;  // first: its GL context starts while the runs are read
    std::vector<std::string> stamped;
    std::vector<render::RunData> runs;
    for (const auto& dir : args->runs) runs.push_back(read_checked_run(dir, args->accept_damaged, stamped));
    write_figure(maker, maker.conditions_sheet(runs, options), stamped, args->out, args->dpi);
    exit_code = kExitOk;
  });

  auto* sequence = plot->add_subcommand(
      "sequence",
      "The sequence still of one run (the report's Fig. 1): a multi-exposure side view in the earth frame from "
      "launch to the end of the judged window; rocket, towline and crewman every 0.1 s (earlier exposures fainter, "
      "each crewman labelled with its time), the aircraft at launch (faint) and at the last exposure, the title and "
      "verdict, a scale bar in ft");
  sequence->add_option("RUN_DIR", args->runs, "Run directory written by tres run")->required()->expected(1);
  sequence->add_option("-o,--out", args->out, "Output PNG file")->required();
  sequence->add_option("--size", args->size, "Image size WIDTHxHEIGHT in pixels")->capture_default_str();
  sequence->add_flag("--accept-damaged", args->accept_damaged, kAcceptDamagedHelp);
  sequence->callback([args, &exit_code] {
    check_output(args->out);
    render::SequenceOptions options;
    parse_size(args->size, options.width_px, options.height_px);
    require_run_directory(args->runs.at(0));  // a wrong path fails before GL starts
    render::FigureMaker maker;                // first: its GL context starts while the run and the models are read
    std::vector<std::string> stamped;
    const render::RunData run = read_checked_run(args->runs.at(0), args->accept_damaged, stamped);
    // The check's warnings go into the title panel (as on the animation's frames), not a band
    // across the top that would cover it.
    options.warnings = stamped;
    const render::SequenceModels models{aircraft_model(), assets::load_rocket(), assets::load_crewman()};
    write_figure(maker, render::render_sequence(maker, run, models, options).figure, {}, args->out, 0.0);
    exit_code = kExitOk;
  });
}

}  // namespace tres::cli
