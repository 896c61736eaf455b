#pragma once
// 3-D animation of one run (issue: tres animate): frames sampled at a fixed rate from the
// history (positions interpolated, attitudes slerped), drawn from plain scene descriptions,
// written as numbered PNGs and piped to the ffmpeg command line for MP4 (and GIF).
#include <filesystem>
#include <string>
#include <vector>

#include "tres/render/antialias.hpp"

namespace tres::render {

struct AnimationOptions {
  int fps = 30;  ///< frames per second of video
  /// "review": 4x slow motion to the box exit + 0.5 s, then 1x, 16x around the strike or the
  /// nearest approach with a 1 s hold (schedule.hpp); "constant": `slowmo` throughout.
  std::string pace = "review";
  double slowmo = 4.0;            ///< pace "constant": one simulated second lasts `slowmo` seconds of video
  int width = 960, height = 540;  ///< pixels (even, for H.264)
  std::string camera = "follow";  ///< follow | aircraft | chase | side | rear | top
  std::string layout = "single";  ///< single (one 3-D view) | review (with side and top insets)
  bool write_frames = true;       ///< numbered PNG frames (frame-00000.png, ...)
  bool write_video = true;        ///< animation.mp4 through ffmpeg, when ffmpeg is found
  bool write_gif = false;         ///< animation.gif through ffmpeg
  double t_start_s = 0.0;         ///< first simulated instant
  double t_end_s = -1.0;          ///< last simulated instant (< 0: the run's end)
  bool progress = false;          ///< frames done, rate, time left on stderr
  /// kFxaa: one sample per pixel and a post pass, about a quarter of 4x MSAA's cost on
  /// llvmpipe (docs/performance.md, "Animation"); kMsaa: `samples` per pixel, as the stills.
  Antialias antialias = Antialias::kFxaa;
  int samples = 4;                    ///< MSAA samples per pixel (1: none), with kMsaa
  std::string ffmpeg = "ffmpeg";      ///< the encoder: a name looked up on PATH, or a path
  std::vector<std::string> warnings;  ///< drawn on every frame (a damaged run drawn with --accept-damaged)
};

struct AnimationResult {
  int frames = 0;
  bool video_written = false;
  bool gif_written = false;
  std::string note;  ///< e.g. why no video ("ffmpeg not found on PATH")
};

/// The simulated instants of the frames: t_start + k / (fps * slowmo) for k = 0, 1, ... up to
/// and including t_end (one frame when t_end == t_start). Independent of the history's rows.
/// The instants of constant_schedule() (schedule.hpp).
[[nodiscard]] std::vector<double> frame_times(double t_start_s, double t_end_s, int fps, double slowmo);

/// Renders the run in `run_dir` into `out_dir` (created). Throws tres::InputError for a bad run
/// directory or options.
AnimationResult animate_run(const std::filesystem::path& run_dir, const std::filesystem::path& out_dir,
                            const AnimationOptions& options);

}  // namespace tres::render
