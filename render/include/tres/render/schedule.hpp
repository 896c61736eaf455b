#pragma once
// When each video frame is: the simulated instant of frame k and the slow-motion factor it is
// shown at. A review schedule slows the interesting part down (launch to the box exit plus
// 0.5 s at 4x, the strike or nearest approach at 16x and held for a second); a constant one
// is `tres animate --slowmo X`.
//
// The schedule is a monotone piecewise-linear map from video time to simulated time, given
// by its knots; frame k is at video time k / fps. A hold is two knots with the same simulated
// time. Every frame's instant is computed from k and the knots (no accumulated rounding), so
// the same run gives the same frames on every machine.
#include <optional>
#include <string>
#include <vector>

namespace tres::render {

struct FrameTime {
  double t_s = 0.0;      ///< simulated instant, s
  double slowmo = 1.0;   ///< video seconds per simulated second here (0 during a hold)
  bool held = false;     ///< inside the highlight's hold (the simulated time stands still)
  double video_s = 0.0;  ///< the frame's time in the video, k / fps
};

/// The video time at which simulated instant t is first shown (the first frame at or after
/// it; the last frame's time when t is past the end).
[[nodiscard]] double video_time_of(const std::vector<FrameTime>& frames, double t_s);

/// The instants a review schedule needs, s after launch (from summary.json).
struct ScheduleMarks {
  std::optional<double> box_exit_s;  ///< the end of the judged window; none: 4x to the end
  std::optional<double> key_s;       ///< the strike or the nearest approach; none: no highlight
};

/// The review schedule's constants (issue 15's defaults).
struct ReviewPace {
  double slowmo = 4.0;  ///< launch to the box exit + after_exit_s
  double after_exit_s = 0.5;
  double outside = 1.0;      ///< after that
  double key_slowmo = 16.0;  ///< key_s +- key_half_width_s: a further 4x
  double key_half_width_s = 0.1;
  double hold_video_s = 1.0;  ///< the highlight held at key_s
};

/// Frames from t0 to t1 at `fps`, one simulated second lasting `slowmo` video seconds.
[[nodiscard]] std::vector<FrameTime> constant_schedule(double t0_s, double t1_s, int fps, double slowmo);
/// Frames from t0 to t1 at `fps` paced by `pace` around `marks`. The last frame is at t1.
[[nodiscard]] std::vector<FrameTime> review_schedule(double t0_s, double t1_s, int fps, const ScheduleMarks& marks,
                                                     const ReviewPace& pace = {});

}  // namespace tres::render
