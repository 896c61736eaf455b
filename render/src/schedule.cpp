// Frame instants (schedule.hpp): a piecewise-constant slow-motion factor over simulated time
// becomes a piecewise-linear video-time -> simulated-time map, sampled at k / fps.
#include "tres/render/schedule.hpp"

#include <algorithm>
#include <cmath>

namespace tres::render {
namespace {

struct Knot {
  double video_s, t_s;
};

// Simulated-time breakpoints with the factor that holds from each to the next, then the knots.
struct Piece {
  double from_s, to_s, slowmo;
};

std::vector<FrameTime> sample(const std::vector<Knot>& knots, int fps, double t1_s) {
  std::vector<FrameTime> frames;
  const double video_end = knots.back().video_s;
  const auto n = static_cast<long>(std::floor(video_end * fps + 1e-9)) + 1;
  frames.reserve(static_cast<std::size_t>(n) + 1);
  std::size_t i = 0;  // knots[i].video_s <= v < knots[i + 1].video_s
  for (long k = 0; k < n; ++k) {
    const double v = static_cast<double>(k) / fps;
    while (i + 2 < knots.size() && knots[i + 1].video_s <= v) ++i;
    const Knot& a = knots[i];
    const Knot& b = knots[i + 1];
    const double dv = b.video_s - a.video_s;
    FrameTime f;
    f.held = b.t_s == a.t_s && dv > 0.0;
    f.slowmo = f.held ? 0.0 : dv / (b.t_s - a.t_s);
    f.video_s = v;
    f.t_s = dv > 0.0 ? a.t_s + (b.t_s - a.t_s) * std::clamp((v - a.video_s) / dv, 0.0, 1.0) : b.t_s;
    frames.push_back(f);
  }
  // The last instant is always shown (a span shorter than a frame still has its end).
  if (frames.back().t_s < t1_s - 1e-12) {
    FrameTime last = frames.back();
    last.t_s = t1_s;
    last.held = false;
    last.video_s = static_cast<double>(frames.size()) / fps;
    frames.push_back(last);
  }
  return frames;
}

}  // namespace

std::vector<FrameTime> constant_schedule(double t0_s, double t1_s, int fps, double slowmo) {
  // Frame k at t0 + k / (fps slowmo) (the same instants tres animate --slowmo always had).
  const double rate = fps * slowmo;
  const auto n = static_cast<long>(std::floor((t1_s - t0_s) * rate + 1e-9)) + 1;
  std::vector<FrameTime> frames;
  frames.reserve(static_cast<std::size_t>(std::max(0L, n)));
  for (long k = 0; k < n; ++k) {
    frames.push_back({t0_s + static_cast<double>(k) / rate, slowmo, false, static_cast<double>(k) / fps});
  }
  return frames;
}

double video_time_of(const std::vector<FrameTime>& frames, double t_s) {
  for (const FrameTime& f : frames) {
    if (f.t_s >= t_s - 1e-12) return f.video_s;
  }
  return frames.empty() ? 0.0 : frames.back().video_s;
}

std::vector<FrameTime> review_schedule(double t0_s, double t1_s, int fps, const ScheduleMarks& marks,
                                       const ReviewPace& pace) {
  if (!(t1_s > t0_s)) return {{t0_s, pace.slowmo, false, 0.0}};
  // Breakpoints in simulated time: the end of the slow part, the key window's edges.
  const double slow_end = marks.box_exit_s ? *marks.box_exit_s + pace.after_exit_s : t1_s;
  std::vector<double> cuts = {t0_s, t1_s, std::clamp(slow_end, t0_s, t1_s)};
  const bool key = marks.key_s && *marks.key_s >= t0_s && *marks.key_s <= t1_s;
  if (key) {
    cuts.push_back(std::clamp(*marks.key_s - pace.key_half_width_s, t0_s, t1_s));
    cuts.push_back(std::clamp(*marks.key_s + pace.key_half_width_s, t0_s, t1_s));
    cuts.push_back(*marks.key_s);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  const auto factor = [&](double mid) {
    if (key && std::abs(mid - *marks.key_s) < pace.key_half_width_s) return pace.key_slowmo;
    return mid < slow_end ? pace.slowmo : pace.outside;
  };
  std::vector<Knot> knots = {{0.0, cuts.front()}};
  if (key && cuts.front() == *marks.key_s) knots.push_back({pace.hold_video_s, cuts.front()});  // a hold at the start
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    knots.push_back({knots.back().video_s + (b - a) * factor(0.5 * (a + b)), b});
    if (key && b == *marks.key_s) knots.push_back({knots.back().video_s + pace.hold_video_s, b});  // the hold
  }
  return sample(knots, fps, t1_s);
}

}  // namespace tres::render
