// The report's drawing side (compiled only when tres is built with the renderer): sheets from
// run directories through tres::render, the appendix's sweep figures, a thumbnail of each, and
// the animations.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <system_error>

#include <fmt/format.h>

#include "tres/assets/model.hpp"
#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/animation.hpp"
#include "tres/render/launch_plot.hpp"
#include "tres/render/renderer.hpp"
#include "tres/render/sequence.hpp"
#include "tres/render/sheets.hpp"
#include "tres/render/sweep_plot.hpp"
#include "tres/report/report.hpp"

#include "background_writer.hpp"

namespace tres::report {
namespace {

namespace fs = std::filesystem;
constexpr double kDpi = 200.0;
constexpr int kThumbFactor = 8;       // 1700 x 2200 -> 212 x 275
constexpr int kSweepThumbFactor = 4;  // 1700 px wide -> 425: the maps stay legible beside their text

/// A box-filtered copy `factor` times smaller (pixel means over factor x factor blocks).
image::Image shrink(const image::Image& in, int factor) {
  image::Image out(in.width / factor, in.height / factor);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        for (int dx = 0; dx < factor; ++dx) {
          const std::uint8_t* p = in.at(x * factor + dx, y * factor + dy);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      }
      std::uint8_t* q = out.at(x, y);
      const unsigned n = static_cast<unsigned>(factor * factor);
      for (int c = 0; c < 4; ++c) q[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

class RenderFigureDrawer final : public FigureDrawer {
 public:
  RenderFigureDrawer() {
    const auto file = assets::assets_dir() / "models" / "aircraft.gltf";
    if (fs::exists(file)) aircraft_ = std::make_unique<assets::Model>(assets::load_aircraft());
  }
  [[nodiscard]] const std::string& fingerprint() const override { return maker_.fingerprint(); }

  void draw(const PlannedFigure& figure, const std::vector<fs::path>& run_dirs, const fs::path& out,
            const std::string& note, std::function<void()> written) override {
    render::SheetOptions options;
    options.dpi = kDpi;
    options.figure = figure.figure;
    auto fig = std::make_shared<render::Figure>();
    if (figure.conditions_sheet) {
      std::vector<render::RunData> runs;
      for (const auto& d : run_dirs) runs.push_back(run_data(d));
      *fig = maker_.conditions_sheet(runs, options);
    } else {
      *fig = maker_.result_sheet(run_data(run_dirs.at(0)), aircraft_.get(), options);
    }
    add_note(fig->image, note);
    fig->metadata["reconstruction_note"] = note;
    const fs::path png = out / figure.file_name(), thumb = out / "thumbs" / figure.file_name();
    const std::string thumb_title = fmt::format("Fig. {} (thumbnail)", figure.figure);
    writer_.post([fig, png, thumb, thumb_title, note, written = std::move(written)] {
      image::write_png(png, fig->image, fig->metadata,
                       {.compression_level = 1, .filter = image::PngFilter::kNone, .dpi = kDpi});
      image::write_png(thumb, shrink(fig->image, kThumbFactor), {{"Title", thumb_title}, {"reconstruction_note", note}},
                       {.compression_level = 6, .filter = image::PngFilter::kSub, .dpi = kDpi / kThumbFactor});
      if (written) written();
    });
  }

  void draw_sequence(const fs::path& run_dir, const std::vector<fs::path>& pngs, const fs::path& thumb,
                     const std::string& note, std::function<void()> written) override {
    // The three models once for all the report's stills (each load is an assimp import); the
    // aircraft is the one the sheets already use.
    if (!sequence_models_) {
      sequence_models_ = std::make_unique<render::SequenceModels>(
          aircraft_ ? render::SequenceModels{*aircraft_, assets::load_rocket(), assets::load_crewman()}
                    : render::SequenceModels::load());
    }
    auto fig =
        std::make_shared<render::Figure>(render::render_sequence(maker_, run_data(run_dir), *sequence_models_).figure);
    fig->metadata["reconstruction_note"] = note;
    writer_.post([fig, pngs, thumb, note, written = std::move(written)] {
      for (const fs::path& png : pngs) {
        image::write_png(png, fig->image, fig->metadata, {.compression_level = 1, .filter = image::PngFilter::kSub});
      }
      if (!thumb.empty()) {
        image::write_png(thumb, shrink(fig->image, kThumbFactor),
                         {{"Title", "Fig. 1 (thumbnail)"}, {"reconstruction_note", note}},
                         {.compression_level = 6, .filter = image::PngFilter::kSub});
      }
      if (written) written();
    });
  }

  void flush() override { writer_.flush(); }

  void draw_sweep(const fs::path& sweep_dir, const fs::path& out, const std::string& file_name,
                  const std::string& note) override {
    render::SweepPlotOptions options;
    options.dpi = kDpi;
    const render::SweepData data = render::read_sweep_results(sweep_dir);
    render::Figure fig = render::sweep_figure(maker_, data, options);
    // A success map says under its panels that the base scenarios are reconstructions; the
    // Monte Carlo page does not, so the note goes into its bottom margin, as on the sheets.
    if (data.sampling != "grid") add_note(fig.image, note);
    fig.metadata["reconstruction_note"] = note;
    image::write_png(out / file_name, fig.image, fig.metadata,
                     {.compression_level = 1, .filter = image::PngFilter::kSub, .dpi = kDpi});
    image::write_png(out / "thumbs" / file_name, shrink(fig.image, kSweepThumbFactor),
                     {{"Title", fmt::format("{} (thumbnail)", fig.metadata["Title"])}, {"reconstruction_note", note}},
                     {.compression_level = 6, .filter = image::PngFilter::kSub, .dpi = kDpi / kSweepThumbFactor});
  }

  /// The panels' conditions have periods of their own (2 to 3 s in one group), so the shared x
  /// axis is the instant as a fraction of its period, T0/P from 0 to 1; each panel's title says P.
  void draw_launch(const LaunchPlot& plot, const fs::path& out, const std::string& file_name,
                   const std::string& note) override {
    render::LaunchFigureData data;
    data.title = plot.title;
    data.note = note;
    data.period_s = 1.0;
    data.x_label = "ejection instant as a fraction of the condition's period, T\u2080/P";
    for (const auto& s : plot.series) {
      render::LaunchSeries series{s.run, fmt::format("{} (P = {:g} s)", s.label, s.period_s), {}};
      for (const auto& p : s.points) series.instants.push_back({p.start_s / s.period_s, p.success, p.margin_ft});
      data.series.push_back(std::move(series));
    }
    render::Figure fig = render::launch_figure(maker_, data, kDpi);
    fig.metadata["reconstruction_note"] = note;
    image::write_png(out / file_name, fig.image, fig.metadata,
                     {.compression_level = 1, .filter = image::PngFilter::kSub, .dpi = kDpi});
    image::write_png(out / "thumbs" / file_name, shrink(fig.image, kSweepThumbFactor),
                     {{"Title", fmt::format("{} (thumbnail)", plot.title)}, {"reconstruction_note", note}},
                     {.compression_level = 6, .filter = image::PngFilter::kSub, .dpi = kDpi / kSweepThumbFactor});
  }

 private:
  /// The sheets have no way yet to take a note under their caption (asked of the renderer's
  /// owner: SheetOptions::caption_note), so it is drawn here into the page's empty bottom margin
  /// (the caption's last baseline is 60 px above the bottom at 200 dpi), centred, 8 pt, grey.
  /// The glyphs' coverage from the text engine's atlas is blended on the CPU: rendering a strip
  /// of another size through the renderer would rebuild its page-sized framebuffer each figure.
  void add_note(image::Image& page, const std::string& note) {
    const double k = kDpi / 200.0;
    int size = static_cast<int>(std::lround(8.0 * kDpi / 72.0));
    while (size > 10 && maker_.text().measure(note, size) > page.width - static_cast<int>(240 * k)) --size;
    const render::TextLayout layout = maker_.text().layout(note, size);
    const render::GlyphAtlas& atlas = maker_.text().atlas();
    const int x0 = (page.width - layout.advance) / 2;
    const int baseline = page.height - static_cast<int>(std::lround(24.0 * k));
    constexpr int kGrey = 0x50;
    for (const auto& g : layout.glyphs) {
      for (int y = 0; y < g.height; ++y) {
        for (int x = 0; x < g.width; ++x) {
          const int px = x0 + g.x + x, py = baseline + g.y + y;
          if (px < 0 || py < 0 || px >= page.width || py >= page.height) continue;
          const int a = atlas.coverage[static_cast<std::size_t>(g.atlas_y + y) * static_cast<std::size_t>(atlas.width) +
                                       static_cast<std::size_t>(g.atlas_x + x)];
          std::uint8_t* p = page.at(px, py);
          for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>((p[c] * (255 - a) + kGrey * a + 127) / 255);
        }
      }
    }
  }

  /// Each run directory read once: a run is drawn in its sheet, its condition group's sheet and
  /// its still (about a hundred reads of 31 directories, each parsing history.csv and the
  /// scenario's YAML), and make_report writes and checks every run before it draws any figure.
  const render::RunData& run_data(const fs::path& dir) {
    auto it = runs_.find(dir);
    if (it == runs_.end()) it = runs_.emplace(dir, render::read_run(dir)).first;
    return it->second;
  }

  render::FigureMaker maker_;
  std::map<fs::path, render::RunData> runs_;
  std::unique_ptr<assets::Model> aircraft_;
  std::unique_ptr<render::SequenceModels> sequence_models_;
  detail::BackgroundWriter writer_;  // last, so destroyed first: its thread ends before the maker goes
};

}  // namespace

std::unique_ptr<FigureDrawer> make_figure_drawer() { return std::make_unique<RenderFigureDrawer>(); }

bool animations_available() { return true; }

AnimationOutcome write_animation(const fs::path& run_dir, const fs::path& out_dir) {
  StagedDirectory stage(out_dir);
  render::AnimationOptions options;
  options.fps = 30;
  options.width = 960;
  options.height = 540;
  options.layout = "review";
  options.pace = "review";
  options.camera = "follow";
  options.write_frames = false;
  options.write_video = true;
  const render::AnimationResult video = render::animate_run(run_dir, stage.path(), options);
  AnimationOutcome outcome{video.video_written, video.note};

  // The poster: the frame that decided the run (its highlight on), kept as poster.png.
  const render::RunData run = render::read_run(run_dir);
  const render::Outcome& o = run.summary.outcome;
  std::optional<double> key = o.success && !*o.success ? o.clearance_t_s : o.miss_t_s;
  const double t = key.value_or(run.summary.event("emergence").value_or(0.0));
  render::AnimationOptions poster = options;
  poster.write_frames = true;
  poster.write_video = false;
  poster.t_start_s = t;
  poster.t_end_s = t;
  const fs::path frames = stage.path() / "poster-frames";
  (void)render::animate_run(run_dir, frames, poster);
  std::vector<fs::path> pngs;
  for (const auto& e : fs::directory_iterator(frames)) {
    if (e.path().extension() == ".png") pngs.push_back(e.path());
  }
  std::sort(pngs.begin(), pngs.end());
  if (pngs.empty()) throw std::runtime_error(fmt::format("{}: the animator wrote no poster frame", run_dir.string()));
  fs::rename(pngs.front(), stage.path() / "poster.png");
  fs::remove_all(frames);
  stage.commit();
  return outcome;
}

}  // namespace tres::report
