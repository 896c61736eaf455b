#pragma once
// The sequence still (the counterpart of the report's Fig. 1, "Test of Tractor Rocket Escape
// System"): one multi-exposure picture of a run seen from the side in the earth frame, from
// launch to the end of the judged window. The rocket, the towline and the crewman are drawn
// every `interval_s` (and at the window's end), the earliest exposure faintest, each crewman
// labelled with its time; the aircraft at launch (faint) and at the last exposure. A title panel
// (condition title and verdict, as the animation's HUD) and a scale bar in ft.
//
// For the report: runs/<run>/sequence.png and fig-01.png (run 1's) are
//   const render::Figure fig = render::sequence_figure(maker, render::read_run(dir));
//   image::write_png(dir / "sequence.png", fig.image, fig.metadata);
// The picture depends on nothing but the run directory, the models and the options: the same
// input gives the same bytes on one stack (render.md, determinism).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tres/assets/model.hpp"
#include "tres/render/run_data.hpp"
#include "tres/render/scene.hpp"
#include "tres/render/sheets.hpp"

namespace tres::render {

struct SequenceOptions {
  int width_px = 1600, height_px = 900;  ///< the image, px (16 to 7680 x 16 to 4320)
  double interval_s = 0.1;               ///< time between exposures, s (the report's strobe)
  int samples = 4;                       ///< MSAA samples (1: none)
  double first_alpha = 0.22;             ///< weight of the earliest exposure; the last is 1
  double launch_aircraft_alpha = 0.35;   ///< weight of the aircraft drawn at launch
  std::vector<std::string> warnings;     ///< drawn as "WARNING: ..." lines in the title panel (a damaged run)
};

/// The exposure instants: t_start + k interval for k = 0, 1, ... while at most t_end (within
/// 1e-9 s), then t_end itself when it is not one of them. One instant when t_end <= t_start.
/// Each instant is computed from k (no accumulated rounding).
[[nodiscard]] std::vector<double> sequence_times(double t_start_s, double t_end_s, double interval_s);

/// The last exposure's instant: summary.json's outcome.window_end_s (the judged window's end,
/// docs/judging-clearance.md), else events.box_exit, else the history's last row; clamped to
/// the history's span.
[[nodiscard]] double sequence_end_s(const RunData& run);

/// The weight of exposure k of n: first_alpha for the first, rising linearly to 1 for the last.
[[nodiscard]] double exposure_alpha(std::size_t k, std::size_t n, double first_alpha);

/// The meshes the still draws (tres::assets' aircraft, rocket and crewman models).
struct SequenceModels {
  assets::Model aircraft, rocket, crewman;
  /// assets::load_aircraft(), load_rocket(), load_crewman(). Throws tres::InputError when a file is missing.
  [[nodiscard]] static SequenceModels load();
};

/// Where the still put things, for tests and for anyone placing more on it.
struct SequenceLayout {
  SceneCamera camera;           ///< orthographic, in W; SceneCamera::to_pixel gives a W point's pixel
  Eigen::Vector3d p_EW_E;       ///< W's origin in E (the aircraft reference point at launch), ft; W has E's axes
  std::vector<double> times_s;  ///< the exposures (sequence_times from the launch to sequence_end_s)
  std::vector<Eigen::Vector3d> p_WM_W;  ///< the crewman's CG at each exposure, W, ft
  std::vector<bool> labelled;           ///< whether exposure k got its time label (an overlapping one is left out)
  double px_per_ft = 0.0;               ///< the picture's scale
  double scale_bar_ft = 0.0;            ///< the scale bar's length
};

/// The still and its layout.
struct SequenceStill {
  Figure figure;  ///< image, metadata (tres version, scenario hash, condition, exposures, fingerprint)
  SequenceLayout layout;
};

/// Draws `run` (its history needs StateTrack::required_columns()). Throws tres::InputError for
/// bad options ("--size", "interval") or a history without the needed columns.
[[nodiscard]] SequenceStill render_sequence(FigureMaker& maker, const RunData& run, const SequenceModels& models,
                                            const SequenceOptions& options = {});
/// The same with the models loaded from assets/: the report's one-line call.
[[nodiscard]] Figure sequence_figure(FigureMaker& maker, const RunData& run, const SequenceOptions& options = {});

}  // namespace tres::render
