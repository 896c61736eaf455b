// tres animate: a run directory in, numbered PNG frames and animation.mp4 (and .gif) out.
// Stages, per frame: sample the history at the frame's instant (scene.cpp), build the scene
// description (scene.cpp), draw it (scene_renderer.cpp), write the PNG, pipe the pixels to
// ffmpeg. Every output appears under its final name only once complete.
#include "tres/render/animation.hpp"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <regex>
#include <utility>

#include <fmt/format.h>

#include "frame_writer.hpp"
#include "tres/assets/model.hpp"
#include "tres/common/error.hpp"
#include "tres/image/image.hpp"
#include "tres/render/run_data.hpp"
#include "tres/render/scene.hpp"
#include "tres/render/scene_renderer.hpp"
#include "tres/render/schedule.hpp"
#include "tres/render/sheets.hpp"
#include "tres/render/story.hpp"
#include "video_pipe.hpp"

namespace fs = std::filesystem;

namespace tres::render {
namespace {

void check_options(const AnimationOptions& o) {
  if (o.fps < 1 || o.fps > 240) throw InputError("", "fps", fmt::format("{} is not a frame rate from 1 to 240", o.fps));
  if (!(o.slowmo > 0.0) || o.slowmo > 1000.0) {
    throw InputError("", "slowmo", fmt::format("{} is not a factor above 0 and at most 1000", o.slowmo));
  }
  if (o.width < 16 || o.height < 16 || o.width > 7680 || o.height > 4320 || o.width % 2 != 0 || o.height % 2 != 0) {
    throw InputError("", "size",
                     fmt::format("{}x{}: width and height must be even (H.264 with yuv420p), from 16x16 to 7680x4320",
                                 o.width, o.height));
  }
  bool known = false;
  for (const auto name : SceneSetup::camera_names()) known = known || name == o.camera;
  if (!known)
    throw InputError("", "camera",
                     fmt::format("'{}' is not one of follow, aircraft, chase, side, rear, top", o.camera));
  if (!std::isfinite(o.t_start_s) || o.t_start_s < 0.0) throw InputError("", "t_start_s", "must be a time >= 0 s");
  if (o.samples < 1 || o.samples > 16) throw InputError("samples", "", "MSAA samples must be 1 to 16");
  if (o.layout != "single" && o.layout != "review") {
    throw InputError("", "layout", fmt::format("'{}' is not one of single, review", o.layout));
  }
  if (o.pace != "review" && o.pace != "constant")
    throw InputError("pace", "", fmt::format("'{}' is not review or constant", o.pace));
}

// One encoder: ffmpeg writing to a temporary sibling of `final_path`, renamed on success.
struct Encoder {
  fs::path final_path, partial_path, log_path;
  std::unique_ptr<FfmpegPipe> pipe;
  bool failed = false;
  Encoder() = default;
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;
  // Abandoned mid-run (an exception): reap ffmpeg and remove its unfinished output.
  ~Encoder() {
    if (!pipe) return;
    pipe.reset();
    std::error_code ec;
    fs::remove(partial_path, ec);
    fs::remove(log_path, ec);
  }
};

std::unique_ptr<Encoder> start_encoder(const fs::path& exe, const fs::path& out_dir, const std::string& name,
                                       const std::vector<std::string>& output_args, const AnimationOptions& o) {
  auto e = std::make_unique<Encoder>();
  e->final_path = out_dir / name;
  e->partial_path = out_dir / ("." + name + ".partial");
  e->log_path = out_dir / ("." + name + ".ffmpeg.log");
  fs::remove(e->partial_path);
  fs::remove(e->log_path);
  std::vector<std::string> args = {"-hide_banner", "-loglevel",
                                   "error",        "-y",
                                   "-f",           "rawvideo",
                                   "-pix_fmt",     "rgba",
                                   "-s",           fmt::format("{}x{}", o.width, o.height),
                                   "-r",           std::to_string(o.fps),
                                   "-i",           "-",
                                   "-an"};
  args.insert(args.end(), output_args.begin(), output_args.end());
  args.push_back(e->partial_path.string());
  e->pipe = std::make_unique<FfmpegPipe>(exe, args, e->log_path);
  return e;
}

// Closes the encoder; renames its output into place when ffmpeg succeeded. Returns "" or why not.
std::string finish_encoder(Encoder& e) {
  const int status = e.pipe->finish();
  e.pipe.reset();
  std::error_code ec;
  if (status == 0 && !e.failed && fs::exists(e.partial_path)) {
    fs::rename(e.partial_path, e.final_path, ec);
    if (!ec) {
      fs::remove(e.log_path, ec);
      return "";
    }
  }
  const std::string why = fmt::format("ffmpeg failed writing {} (exit {}): {}", e.final_path.filename().string(),
                                      status, file_tail(e.log_path));
  fs::remove(e.partial_path, ec);
  return why;
}

std::string clock_text(double seconds) {
  const auto s = static_cast<long>(std::lround(std::max(0.0, seconds)));
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

// Removes the frames this call wrote unless it completes: a failure (a full disk, a file-size
// limit) leaves no frame of an unfinished animation under its final name (docs/reliability.md).
class FramesUnlessDone {
 public:
  explicit FramesUnlessDone(fs::path dir) : dir_(std::move(dir)) {}
  FramesUnlessDone(const FramesUnlessDone&) = delete;
  FramesUnlessDone& operator=(const FramesUnlessDone&) = delete;
  ~FramesUnlessDone() {
    if (done_) return;
    std::error_code ec;
    for (std::size_t k = 0; k < count_; ++k) fs::remove(dir_ / fmt::format("frame-{:05d}.png", k), ec);
  }
  void started(std::size_t k) noexcept { count_ = k + 1; }
  void done() noexcept { done_ = true; }

 private:
  fs::path dir_;
  std::size_t count_ = 0;
  bool done_ = false;
};

// Frames of a previous run in the same folder would mix with this run's: remove ours only.
void remove_old_frames(const fs::path& dir) {
  static const std::regex frame_name(R"(frame-\d{5}\.png)");
  std::vector<fs::path> old;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), frame_name))
      old.push_back(entry.path());
  }
  for (const auto& p : old) fs::remove(p);
}

}  // namespace

std::vector<double> frame_times(double t_start_s, double t_end_s, int fps, double slowmo) {
  std::vector<double> t;
  for (const FrameTime& f : constant_schedule(t_start_s, t_end_s, fps, slowmo)) t.push_back(f.t_s);
  return t;
}

namespace {

/// The ffmpeg processes of one animation: MP4 and/or GIF, each null when not asked for or when
/// ffmpeg is missing (`notes` says so).
struct Encoders {
  std::unique_ptr<Encoder> mp4, gif;
};
Encoders start_encoders(const fs::path& out_dir, const AnimationOptions& options, std::vector<std::string>& notes) {
  Encoders e;
  if (!options.write_video && !options.write_gif) return e;
  const auto exe = find_executable(options.ffmpeg);
  if (!exe) {
    notes.push_back(
        fmt::format("no video: ffmpeg not found ({} is not on PATH or not executable); install the "
                    "Debian package ffmpeg",
                    options.ffmpeg));
    return e;
  }
  if (options.write_video) {
    e.mp4 = start_encoder(
        *exe, out_dir, "animation.mp4",
        {"-c:v", "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"},
        options);
  }
  if (options.write_gif) {
    // A GIF at full size and rate would be huge: 640 px wide, 20 fps, one palette.
    e.gif = start_encoder(
        *exe, out_dir, "animation.gif",
        {"-vf", "fps=20,scale=640:-1:flags=lanczos,split[a][b];[a]palettegen[p];[b][p]paletteuse", "-f", "gif"},
        options);
  }
  return e;
}

/// The frame count, rate and time left on stderr, at most four times a second: on a terminal one
/// line rewritten in place, otherwise a line per report.
class FrameProgress {
 public:
  FrameProgress(bool enabled, std::size_t total)
      : enabled_(enabled),
        tty_(enabled && ::isatty(STDERR_FILENO) != 0),
        total_(total),
        started_(std::chrono::steady_clock::now()),
        last_report_(started_) {}
  void frame_done(std::size_t k) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const bool last = k + 1 == total_;
    if (!last && now - last_report_ <= std::chrono::milliseconds(250)) return;
    last_report_ = now;
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    const double rate = elapsed > 0.0 ? static_cast<double>(k + 1) / elapsed : 0.0;
    const double left = rate > 0.0 ? static_cast<double>(total_ - k - 1) / rate : 0.0;
    std::fprintf(stderr, "%sframe %zu/%zu  %.1f frames/s  %s left%s", tty_ ? "\r" : "", k + 1, total_, rate,
                 clock_text(left).c_str(), tty_ && !last ? "   " : "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_, tty_;
  std::size_t total_;
  std::chrono::steady_clock::time_point started_, last_report_;
};

}  // namespace

AnimationResult animate_run(const fs::path& run_dir, const fs::path& out_dir, const AnimationOptions& options) {
  check_options(options);
  const RunData run = read_run(run_dir);
  const StateTrack track(run.history);
  const double t0 = std::max(options.t_start_s, track.t_first());
  const double t1 = options.t_end_s < 0.0 ? track.t_last() : std::min(options.t_end_s, track.t_last());
  if (t1 < t0) {
    throw InputError("", "t_end_s",
                     fmt::format("the span {:.3f} s to {:.3f} s is empty (the run lasts {:.3f} s to {:.3f} s)",
                                 options.t_start_s, options.t_end_s, track.t_first(), track.t_last()));
  }

  // The scene's constants: the run's sizes and title, the models (one aircraft description
  // for sheets, judgement and animation).
  const assets::Model aircraft = assets::load_aircraft();
  const assets::Model rocket = assets::load_rocket();
  const assets::Model crewman = assets::load_crewman();
  MeshLibrary library;
  SceneSetup setup;
  for (const assets::Model* m : {&aircraft, &rocket, &crewman}) {
    library.add(*m);
    add_model_parts(setup, *m);
  }
  setup.sizes = BodySizes::from(run.scenario);
  setup.title = run.title();
  setup.verdict = hud_verdict(run.summary.outcome);
  setup.warnings = options.warnings;
  setup.camera = options.camera;
  setup.rail_length_ft = std::max(2.0, track.max_rail_travel_ft());
  const Layout layout = options.layout == "review" ? Layout::kReview : Layout::kSingle;
  Story story = make_story(run, track, setup.sizes, &aircraft, t0, t1, layout, options.width, options.height);
  const std::vector<FrameTime> times =
      options.pace == "constant" ? constant_schedule(t0, t1, options.fps, options.slowmo)
                                 : review_schedule(t0, t1, options.fps,
                                                   {run.summary.event("box_exit"),
                                                    story.key ? std::optional<double>(story.key->t_s) : std::nullopt});
  pace_timeline(story, times);

  fs::create_directories(out_dir);
  if (options.write_frames) remove_old_frames(out_dir);

  AnimationResult result;
  std::vector<std::string> notes;
  const Encoders encoders = start_encoders(out_dir, options, notes);
  Encoder* const mp4 = encoders.mp4.get();
  Encoder* const gif = encoders.gif.get();

  FigureMaker maker;
  SceneRenderer scene_renderer(maker.renderer(), maker.text(), library);
  const FrameOptions frame{options.width, options.height, options.samples, options.antialias};
  FrameProgress progress(options.progress, times.size());
  // The renderer only draws. Everything after the read-back runs on a writer thread, at most
  // two frames behind, so that it overlaps the drawing of the next frames: the FXAA pass
  // (deferred from the renderer), the pipe writes to ffmpeg, the PNG. Three frame buffers
  // (each with its FXAA pass) in turn serve it without fresh pages: frame k draws into the one
  // frame k - 3 used, whose job is done by then. A job's exception surfaces at the next submit.
  struct Slot {
    image::Image image;
    DeferredFxaa fxaa;
  };
  FramesUnlessDone frames_guard(out_dir);  // before the writer: outlives its last job
  std::array<Slot, 3> slots;
  FrameWriter writer(2);  // after the slots: destroyed (its jobs finished) before them
  for (std::size_t k = 0; k < times.size(); ++k) {
    const SceneState state = track.at(times[k].t_s);
    Scene scene = build_scene(state, setup);
    tell_story(scene, state, story, times[k], options.camera);
    Slot& slot = slots[k % slots.size()];
    FrameOptions frame_k = frame;
    frame_k.deferred_fxaa = options.antialias == Antialias::kFxaa ? &slot.fxaa : nullptr;
    scene_renderer.render_into(slot.image, scene, frame_k);
    std::optional<std::pair<fs::path, image::Metadata>> png;
    if (options.write_frames) {
      frames_guard.started(k);
      png.emplace(out_dir / fmt::format("frame-{:05d}.png", k),
                  image::Metadata{{"camera", options.camera},
                                  {"frame", std::to_string(k)},
                                  {"stack_fingerprint", maker.fingerprint()},
                                  {"t_s", fmt::format("{:.6f}", times[k].t_s)}});
    }
    const bool smooth = frame_k.deferred_fxaa != nullptr;
    writer.submit([&slot, smooth, png = std::move(png), encoders = std::array<Encoder*, 2>{mp4, gif}] {
      if (smooth) slot.fxaa.run(slot.image);
      for (Encoder* e : encoders) {
        if (e != nullptr && !e->failed) e->failed = !e->pipe->write(slot.image.rgba.data(), slot.image.rgba.size());
      }
      if (png) image::write_png(png->first, slot.image, png->second);
    });
    ++result.frames;
    progress.frame_done(k);
  }
  writer.wait();
  frames_guard.done();
  if (mp4) {
    const std::string why = finish_encoder(*mp4);
    result.video_written = why.empty();
    if (!why.empty()) notes.push_back(why);
  }
  if (gif) {
    const std::string why = finish_encoder(*gif);
    result.gif_written = why.empty();
    if (!why.empty()) notes.push_back(why);
  }
  for (std::size_t i = 0; i < notes.size(); ++i) result.note += (i > 0 ? "; " : "") + notes[i];
  return result;
}

}  // namespace tres::render
