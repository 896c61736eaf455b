#pragma once
// What an animation frame tells beyond the bodies (issue 15): where the crewman and the rocket
// have been (trails in the aircraft's axes, fading, a mark every 0.1 s), where the run is in
// its sequence of events (a timeline with a cursor), what decided it (at the strike or the
// nearest approach: the part tinted, a ring at its closest point, the verdict), a camera that
// follows the action, and for the review layout two orthographic insets drawn as the sheet's
// views. Everything is computed once per run from the run directory's files (history and
// summary.json); tell_story() then adds one instant's share to a scene.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tres/assets/model.hpp"
#include "tres/render/run_data.hpp"
#include "tres/render/scene.hpp"
#include "tres/render/schedule.hpp"
#include "tres/render/silhouette.hpp"

namespace tres::render {

/// The instant that decided the run: a strike (or recontact) of a failure, the nearest approach
/// (miss) of a success.
struct KeyInstant {
  double t_s = 0.0;
  std::string part;     ///< the aircraft part involved (docs/model.md §10's names)
  bool strike = false;  ///< a failure's strike or recontact; else a success's nearest approach
  std::optional<double> distance_ft;
  std::string label;  ///< "STRIKE wing_left -1.0 ft" or "miss 8.9 ft (wing_left)"
};

/// Reads the key instant from the outcome (nullopt for an unjudged run or one with no part).
[[nodiscard]] std::optional<KeyInstant> key_instant(const Outcome& outcome);

/// The events on the timeline, in time order (deploy, ignition, emergence, egress, burnout,
/// release, box exit, apogee, strike or recontact), within [t0, t1].
[[nodiscard]] std::vector<SceneTimeline::Mark> timeline_marks(const Summary& summary, double t0_s, double t1_s);

/// The timeline bar in an image (or a 3-D view) of the given size, px; and where an instant
/// lands on it (clamped to the bar).
[[nodiscard]] Rect timeline_bar(const Rect& view_px);
[[nodiscard]] double timeline_x(const Rect& bar, double t0_s, double t1_s, double t_s);

enum class Layout { kSingle, kReview };

/// The review layout: the 3-D view left, the side inset above the top inset on the right.
struct ReviewRects {
  Rect view, side, top;  ///< side and top: the insets' data frames
};
[[nodiscard]] ReviewRects review_rects(int width_px, int height_px);

struct Story {
  double t0_s = 0.0, t1_s = 0.0;  ///< the animation's span
  std::vector<SceneTimeline::Mark> marks;
  double timeline_t0 = 0.0, timeline_t1 = 0.0;  ///< the bar's span: simulated, or video time once paced
  bool timeline_in_video_time = false;
  // The paths, sampled every kTrailStep_s from launch (and at t1): A axes, ft.
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> crew_A, rocket_A;
  std::optional<KeyInstant> key;
  std::optional<Eigen::Vector3d> key_point_A;  ///< the part's point nearest the crewman at the key
  // The follow camera at each sample: target and eye, A axes.
  std::vector<Eigen::Vector3d> camera_target_A, camera_eye_A;
  // The review insets: silhouettes and data ranges (equal aspect, from the aircraft and the
  // crewman's path over the judged window).
  std::vector<SilhouettePart> side_silhouette, top_silhouette;
  Eigen::AlignedBox3d inset_box_A;
  Layout layout = Layout::kSingle;
  int width_px = 1280, height_px = 720;

  static constexpr double kTrailStep_s = 0.01;
  static constexpr double kMarkInterval_s = 0.1;
};

/// Everything constant over the run. `aircraft` may be null (no key point, no silhouettes).
[[nodiscard]] Story make_story(const RunData& run, const StateTrack& track, const BodySizes& sizes,
                               const assets::Model* aircraft, double t0_s, double t1_s, Layout layout, int width_px,
                               int height_px);

/// Puts the timeline in video time: the bar spans the video, each event at the time the video
/// shows it (the slow parts get the room they get on screen, and the cursor moves evenly).
void pace_timeline(Story& story, const std::vector<FrameTime>& frames);

/// Adds this instant's trails, marks, timeline, highlight, HUD pace line, insets and (for the
/// "follow" camera) the camera to a scene made by build_scene().
void tell_story(Scene& scene, const SceneState& state, const Story& story, const FrameTime& frame,
                const std::string& camera);

/// Whether the highlight shows at this frame (within 0.1 s of the key instant, or held).
[[nodiscard]] bool highlight_on(const Story& story, const FrameTime& frame);

}  // namespace tres::render
