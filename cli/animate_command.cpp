// tres animate RUN_DIR -o OUT_DIR: the run as a 3-D animation (render/animation.hpp): numbered
// PNG frames and animation.mp4 (optionally animation.gif) through the ffmpeg command line.
// Input problems are tres::InputError (exit 2). A missing ffmpeg is not an error: the frames
// are still written and the message says why there is no video.
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "run_check.hpp"
#include "tres/common/error.hpp"
#include "tres/render/animation.hpp"

namespace tres::cli {
namespace {

struct AnimateArgs {
  std::string run_dir, out_dir;
  std::string size = "960x540";
  render::AnimationOptions options;
  bool no_frames = false;
  bool no_video = false;
  bool accept_damaged = false;
};

void parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  const auto number = [&](std::string_view s, int& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  if (x == std::string::npos || !number(std::string_view(text).substr(0, x), width) ||
      !number(std::string_view(text).substr(x + 1), height)) {
    throw InputError("--size", "", fmt::format("'{}' is not WIDTHxHEIGHT in pixels (e.g. 1280x720)", text));
  }
}

}  // namespace

void add_animate_command(CLI::App& app, int& exit_code) {
  // The frames show the story of the run: trails of the crewman and the rocket in the
  // aircraft's axes, the event timeline, the verdict, and the part at the strike (or nearest
  // approach) tinted with a ring at its closest point (render/story.hpp).
  auto args = std::make_shared<AnimateArgs>();
  auto* cmd = app.add_subcommand("animate", "Render a run as a 3-D animation: PNG frames and animation.mp4");
  cmd->add_option("RUN_DIR", args->run_dir, "Run directory written by tres run")->required();
  cmd->add_option("-o,--out", args->out_dir, "Output folder (created)")->required();
  cmd->add_option("--fps", args->options.fps, "Video frames per second")->capture_default_str();
  auto* slowmo =
      cmd->add_option("--slowmo", args->options.slowmo,
                      "A constant pace: one simulated second lasts SLOWMO seconds of video (default: the review "
                      "pace, 4x to the box exit + 0.5 s then 1x, 16x around the strike or nearest approach, held 1 s)");
  cmd->add_option("--size", args->size, "Frame size WIDTHxHEIGHT, both even")->capture_default_str();
  cmd->add_option("--camera", args->options.camera,
                  "follow (his path relative to the aircraft, the aircraft in view) | aircraft (fixed aft and above) | "
                  "chase (earth axes) | side | rear | top")
      ->capture_default_str();
  cmd->add_option("--layout", args->options.layout,
                  "single (one 3-D view) | review (the 3-D view beside side and top insets drawn as the sheet's views)")
      ->capture_default_str();
  cmd->add_flag("--no-frames", args->no_frames, "Do not write the numbered PNG frames (video only)");
  cmd->add_flag("--no-video", args->no_video, "Do not write animation.mp4");
  cmd->add_flag("--gif", args->options.write_gif, "Also write animation.gif (640 px wide, 20 fps)");
  cmd->add_option("--start", args->options.t_start_s, "First simulated instant, s")->capture_default_str();
  cmd->add_option("--end", args->options.t_end_s, "Last simulated instant, s (default: the run's end)");
  cmd->add_flag("--accept-damaged", args->accept_damaged, kAcceptDamagedHelp);
  cmd->callback([args, slowmo, &exit_code] {
    // Checked before anything is drawn: a damaged directory is refused (exit 2) unless accepted.
    render::AnimationOptions o = args->options;
    if (slowmo->count() > 0) o.pace = "constant";
    o.warnings = check_run_for_use(args->run_dir, args->accept_damaged);  // also drawn on every frame
    for (const auto& w : o.warnings) fmt::print(stderr, "warning: {}\n", w);
    parse_size(args->size, o.width, o.height);
    o.write_frames = !args->no_frames;
    o.write_video = !args->no_video;
    o.progress = ::isatty(STDERR_FILENO) != 0;
    const render::AnimationResult r = render::animate_run(args->run_dir, args->out_dir, o);
    fmt::print("{} frames{} in {}\n", r.frames, o.write_frames ? " (frame-00000.png ...)" : " (no PNG frames)",
               args->out_dir);
    if (r.video_written) fmt::print("{}/animation.mp4\n", args->out_dir);
    if (r.gif_written) fmt::print("{}/animation.gif\n", args->out_dir);
    if (!r.note.empty()) fmt::print(stderr, "note: {}\n", r.note);
    exit_code = kExitOk;
  });
}

}  // namespace tres::cli
