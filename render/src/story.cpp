// The story of a run on each frame (story.hpp): trails, timeline, highlight, follow camera and
// the review layout's insets. Computed once per run from the files, added per frame.
#include "tres/render/story.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tres/render/plot.hpp"

namespace tres::render {
namespace {

// Linear RGB of the sheet's sRGB colours (result_sheet.cpp), for the 3-D trails.
const Eigen::Vector3f kCrewLinear(0.0137F, 0.0781F, 0.456F);    // #1F4FB4
const Eigen::Vector3f kRocketLinear(0.527F, 0.0296F, 0.0232F);  // #C0302A
const Eigen::Vector3f kPale(0.80F, 0.80F, 0.80F);
const Eigen::Vector3f kStrikeLinear(0.90F, 0.05F, 0.03F);
const Eigen::Vector3f kApproachLinear(0.95F, 0.55F, 0.02F);
constexpr Color kCrewSheet = rgb(0x1F4FB4);
constexpr Color kRocketSheet = rgb(0xC0302A);
constexpr double kFadeSpan_s = 1.5;  // a trail point this old is drawn at the floor below
constexpr double kFadeFloor = 0.25;
constexpr double kCameraSmooth_s = 0.15;

double fade(double age_s) { return std::clamp(1.0 - age_s / kFadeSpan_s, kFadeFloor, 1.0); }

Eigen::Vector3f mix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double w) {
  return a + static_cast<float>(w) * (b - a);
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The part's surface point nearest the crewman's body axis (feet to head) at the key instant.
std::optional<Eigen::Vector3d> nearest_point(const assets::MeshPart& part, const Eigen::Vector3d& feet_A,
                                             const Eigen::Vector3d& head_A) {
  std::optional<Eigen::Vector3d> best;
  double best_d = std::numeric_limits<double>::infinity();
  constexpr int kSamples = 24;
  for (int i = 0; i <= kSamples; ++i) {
    const Eigen::Vector3d p = feet_A + (static_cast<double>(i) / kSamples) * (head_A - feet_A);
    for (const auto& tri : part.triangles) {
      const Eigen::Vector3d q =
          closest_on_triangle(p, part.positions_ft[tri[0]], part.positions_ft[tri[1]], part.positions_ft[tri[2]]);
      const double d = (q - p).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = q;
      }
    }
  }
  return best;
}

// A range widened about its centre to the frame's aspect (equal scale on both axes).
void fit_aspect(double& x_lo, double& x_hi, double& y_lo, double& y_hi, const Rect& frame) {
  const double want = frame.width() / frame.height();
  const double w = x_hi - x_lo, h = y_hi - y_lo;
  if (w / h < want) {
    const double c = 0.5 * (x_lo + x_hi), half = 0.5 * h * want;
    x_lo = c - half;
    x_hi = c + half;
  } else {
    const double c = 0.5 * (y_lo + y_hi), half = 0.5 * w / want;
    y_lo = c - half;
    y_hi = c + half;
  }
}

// Interpolates a sampled A-axes quantity at t.
Eigen::Vector3d sample_at(const Story& s, const std::vector<Eigen::Vector3d>& v, double t_s) {
  if (v.empty()) return Eigen::Vector3d::Zero();
  const auto it = std::upper_bound(s.t_s.begin(), s.t_s.end(), t_s);
  if (it == s.t_s.begin()) return v.front();
  if (it == s.t_s.end()) return v.back();
  const auto i = static_cast<std::size_t>(it - s.t_s.begin());
  const double a = s.t_s[i - 1], b = s.t_s[i];
  const double u = b > a ? (t_s - a) / (b - a) : 0.0;
  return v[i - 1] + u * (v[i] - v[i - 1]);
}

// Samples at or before t (the trail drawn so far).
std::size_t samples_until(const Story& s, double t_s) {
  return static_cast<std::size_t>(std::upper_bound(s.t_s.begin(), s.t_s.end(), t_s + 1e-12) - s.t_s.begin());
}

void add_trails(Scene& scene, const SceneState& state, const Story& story, std::size_t n) {
  const double t = state.t_s;
  const auto trail = [&](const char* name, const std::vector<Eigen::Vector3d>& path_A, const Eigen::Vector3d& now_A,
                         const Eigen::Vector3f& color) {
    SceneLine line{name, {}, 2.2, color, {}};
    for (std::size_t i = 0; i < n; ++i) {
      line.points_W.push_back(scene.T_WA * path_A[i]);
      line.colors.push_back(mix(kPale, color, fade(t - story.t_s[i])));
    }
    line.points_W.push_back(scene.T_WA * now_A);
    line.colors.push_back(color);
    if (line.points_W.size() >= 2) scene.lines.push_back(std::move(line));
    // A tick every 0.1 s after t0 (the samples are 0.01 s apart, so every tenth).
    const auto every = static_cast<std::size_t>(std::lround(Story::kMarkInterval_s / Story::kTrailStep_s));
    for (std::size_t i = every; i < n; i += every) {
      scene.markers.push_back({scene.T_WA * path_A[i], 5.0, mix(kPale, color, fade(t - story.t_s[i])), false, ""});
    }
  };
  trail("trail_rocket", story.rocket_A, state.p_AR_A, kRocketLinear);
  trail("trail_crewman", story.crew_A, state.p_AM_A, kCrewLinear);
}

void add_highlight(Scene& scene, const Story& story) {
  const KeyInstant& key = *story.key;
  const Eigen::Vector3f tint = key.strike ? kStrikeLinear : kApproachLinear;
  for (SceneObject& o : scene.objects) {
    if (o.model == "aircraft" && o.part == key.part) o.color = mix(o.color, tint, 0.8);
  }
  if (story.key_point_A) scene.markers.push_back({scene.T_WA * *story.key_point_A, 16.0, tint, true, key.label});
}

SceneInset make_inset(const Story& story, View view, const Rect& frame, std::size_t n, const SceneState& state,
                      bool highlight) {
  SceneInset in;
  in.frame_px = frame;
  const Eigen::AlignedBox3d& b = story.inset_box_A;
  if (view == View::kSide) {
    in.x_lo = b.min().x(), in.x_hi = b.max().x(), in.y_lo = b.min().y(), in.y_hi = b.max().y();
    in.title = "Side view (from the right)";
    in.x_label = "AMA1 (ft, forward)";
    in.y_label = "AMA2 (ft, up)";
    in.silhouette = &story.side_silhouette;
  } else {
    in.x_lo = b.min().x(), in.x_hi = b.max().x(), in.y_lo = b.min().z(), in.y_hi = b.max().z();
    in.y_down = true;
    in.title = "Top view (from above)";
    in.x_label = "AMA1 (ft, forward)";
    in.y_label = "AMA3 (ft, right)";
    in.silhouette = &story.top_silhouette;
  }
  fit_aspect(in.x_lo, in.x_hi, in.y_lo, in.y_hi, frame);
  if (highlight && story.key) {
    in.tinted_part = story.key->part;
    in.tint = story.key->strike ? kStrikeLinear : kApproachLinear;
  }
  const auto series = [&](const std::vector<Eigen::Vector3d>& path_A, const Eigen::Vector3d& now_A, Color color,
                          double width) {
    SceneInset::Series s{{}, color, width, {}};
    for (std::size_t i = 0; i < n; ++i) {
      s.points.push_back(project(view, path_A[i]));
      s.fade.push_back(fade(state.t_s - story.t_s[i]));
    }
    s.points.push_back(project(view, now_A));
    s.fade.push_back(1.0);
    in.series.push_back(std::move(s));
    in.dots.push_back({project(view, now_A), width + 1.5, color});
  };
  series(story.rocket_A, state.p_AR_A, kRocketSheet, 1.4);
  series(story.crew_A, state.p_AM_A, kCrewSheet, 1.8);
  return in;
}

}  // namespace

std::optional<KeyInstant> key_instant(const Outcome& o) {
  if (!o.success) return std::nullopt;
  KeyInstant k;
  if (!*o.success) {
    k.strike = true;
    if (o.clearance_ft && o.clearance_t_s && !o.clearance_part.empty() && *o.clearance_ft <= 0.0) {
      k.t_s = *o.clearance_t_s;
      k.part = o.clearance_part;
      k.distance_ft = o.clearance_ft;
      k.label =
          fmt::format("STRIKE {} {} ft at {} s", k.part, format_number(*o.clearance_ft, 1), format_number(k.t_s, 2));
    } else if (o.recontact && o.recontact->t_s && !o.recontact->part.empty()) {
      k.t_s = *o.recontact->t_s;
      k.part = o.recontact->part;
      k.distance_ft = o.recontact->min_ft;
      k.label = fmt::format("RECONTACT {} at {} s", k.part, format_number(k.t_s, 2));
    } else {
      return std::nullopt;
    }
    return k;
  }
  if (!o.miss_ft || !o.miss_t_s || o.miss_part.empty()) return std::nullopt;
  k.t_s = *o.miss_t_s;
  k.part = o.miss_part;
  k.distance_ft = o.miss_ft;
  k.label = fmt::format("miss {} ft ({}) at {} s", format_number(*o.miss_ft, 1), k.part, format_number(k.t_s, 2));
  return k;
}

std::vector<SceneTimeline::Mark> timeline_marks(const Summary& summary, double t0_s, double t1_s) {
  std::vector<SceneTimeline::Mark> marks;
  const auto add = [&](std::string label, std::optional<double> t, const Eigen::Vector3f& color) {
    if (!t || *t < t0_s - 1e-9 || *t > t1_s + 1e-9) return;
    // Events at the same instant share one mark ("deploy, ignition").
    for (auto& m : marks) {
      if (std::abs(m.t_s - *t) < 1e-6 && m.color == color) {
        m.label += ", " + label;
        return;
      }
    }
    marks.push_back({std::move(label), *t, color});
  };
  const Eigen::Vector3f grey(0.85F, 0.85F, 0.85F);
  for (const char* name : {"deploy", "ignition", "emergence"}) add(name, summary.event(name), grey);
  add("egress", summary.outcome.egress_s, grey);
  for (const char* name : {"burnout", "release"}) add(name, summary.event(name), grey);
  add("box exit", summary.event("box_exit"), grey);
  add("apogee", summary.event("apogee"), grey);
  if (const auto key = key_instant(summary.outcome); key && key->strike) {
    add(key->label.starts_with("RECONTACT") ? "recontact" : "strike", key->t_s, kStrikeLinear);
  }
  std::stable_sort(marks.begin(), marks.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  return marks;
}

Rect timeline_bar(const Rect& view) {
  const double h = view.height();
  const double margin = std::max(24.0, 0.05 * view.width());
  const double y = view.y1 - 0.085 * h;
  return {view.x0 + margin, y - 0.004 * h, view.x1 - margin, y + 0.004 * h};
}

double timeline_x(const Rect& bar, double t0_s, double t1_s, double t_s) {
  if (!(t1_s > t0_s)) return bar.x0;
  return bar.x0 + bar.width() * std::clamp((t_s - t0_s) / (t1_s - t0_s), 0.0, 1.0);
}

ReviewRects review_rects(int width_px, int height_px) {
  const double w = width_px, h = height_px;
  const double column = std::round(0.32 * w);
  ReviewRects r;
  r.view = {0.0, 0.0, w - column, h};
  const double x0 = w - column, cell_h = 0.5 * h;
  const auto frame = [&](double y0) {
    return Rect{x0 + 0.17 * column, y0 + 0.11 * cell_h, w - 0.05 * column, y0 + cell_h - 0.17 * cell_h};
  };
  r.side = frame(0.0);
  r.top = frame(cell_h);
  return r;
}

Story make_story(const RunData& run, const StateTrack& track, const BodySizes& sizes, const assets::Model* aircraft,
                 double t0_s, double t1_s, Layout layout, int width_px, int height_px) {
  Story s;
  s.t0_s = t0_s;
  s.t1_s = t1_s;
  s.layout = layout;
  s.width_px = width_px;
  s.height_px = height_px;
  s.marks = timeline_marks(run.summary, t0_s, t1_s);
  s.timeline_t0 = t0_s;
  s.timeline_t1 = t1_s;
  // The trails start at launch even when the animation starts later (his path so far).
  const double launch_s = track.t_first();
  const auto n = static_cast<long>(std::floor((t1_s - launch_s) / Story::kTrailStep_s + 1e-9));
  for (long k = 0; k <= n; ++k) s.t_s.push_back(launch_s + static_cast<double>(k) * Story::kTrailStep_s);
  if (s.t_s.back() < t1_s - 1e-12) s.t_s.push_back(t1_s);
  for (const double t : s.t_s) {
    const SceneState st = track.at(t);
    s.crew_A.push_back(st.p_AM_A);
    s.rocket_A.push_back(st.p_AR_A);
  }
  s.key = key_instant(run.summary.outcome);
  const bool have_aircraft = aircraft != nullptr && !aircraft->parts.empty();
  const Eigen::AlignedBox3d box = have_aircraft ? model_bounds_ft(*aircraft) : fallback_aircraft_box();
  // The crewman at the key instant: the part's point nearest him, and the camera's side.
  const std::optional<SceneState> at_key = s.key ? std::optional<SceneState>(track.at(s.key->t_s)) : std::nullopt;
  if (at_key && have_aircraft) {
    if (const assets::MeshPart* part = aircraft->find(s.key->part)) {
      const SceneState& st = *at_key;
      const Eigen::Vector3d up_A = st.R_AM().col(1);
      s.key_point_A =
          nearest_point(*part, model::feet_point(st.p_AM_A, up_A, sizes), model::head_point(st.p_AM_A, up_A, sizes));
    }
  }

  // The follow camera: aimed between his smoothed path and the nearest point of the aircraft's
  // box, from aft, above and the side of the key part, backing off as he gets farther away.
  // The side of the key part (or of him at the key instant), and from above unless he passes
  // under the part there (a wing struck from below is seen from below).
  double side = 1.0, elevation = 0.55;
  if (at_key) {
    const Eigen::Vector3d& crew_A = at_key->p_AM_A;
    if (s.key->part.ends_with("_left")) {
      side = -1.0;
    } else if (!s.key->part.ends_with("_right") && crew_A.z() < 0.0) {
      side = -1.0;
    }
    if (s.key_point_A && crew_A.y() < s.key_point_A->y()) elevation = -0.35;
  }
  const Eigen::Vector3d dir = Eigen::Vector3d(-1.0, elevation, 0.85 * side).normalized();
  const auto half = static_cast<long>(std::lround(kCameraSmooth_s / Story::kTrailStep_s));
  const auto count = static_cast<long>(s.t_s.size());
  for (long i = 0; i < count; ++i) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    long m = 0;
    for (long j = std::max(0L, i - half); j <= std::min(count - 1, i + half); ++j, ++m)
      c += s.crew_A[static_cast<std::size_t>(j)];
    c /= static_cast<double>(m);
    Eigen::Vector3d anchor = c.cwiseMax(box.min()).cwiseMin(box.max());
    if (s.key_point_A) {  // near the key instant the anchor moves to the part's closest point
      const double u = (s.t_s[static_cast<std::size_t>(i)] - s.key->t_s) / 0.35;
      anchor += std::exp(-u * u) * (*s.key_point_A - anchor);
    }
    const double sep = (c - anchor).norm();
    const Eigen::Vector3d target = c + 0.45 * (anchor - c);
    const double distance = std::min(600.0, 40.0 + 1.1 * std::max(0.0, sep - 6.0));
    s.camera_target_A.push_back(target);
    s.camera_eye_A.push_back(target + distance * dir);
  }

  // The insets' range: the aircraft and his path to the end of the judged window (not the
  // whole coast, which would shrink the aircraft to a dot), 3 ft of margin.
  if (layout == Layout::kReview) {
    if (have_aircraft) {
      s.side_silhouette = silhouette(*aircraft, View::kSide);
      s.top_silhouette = silhouette(*aircraft, View::kTop);
    }
    Eigen::AlignedBox3d b = box;
    const double until = run.summary.outcome.window_end_s.value_or(t1_s);
    for (std::size_t i = 0; i < s.t_s.size() && s.t_s[i] <= until + 1e-9; ++i) b.extend(s.crew_A[i]);
    Eigen::AlignedBox3d limit = box;
    limit.min() -= Eigen::Vector3d::Constant(80.0);
    limit.max() += Eigen::Vector3d::Constant(80.0);
    s.inset_box_A = b.intersection(limit);
    s.inset_box_A.min() -= Eigen::Vector3d::Constant(3.0);
    s.inset_box_A.max() += Eigen::Vector3d::Constant(3.0);
  }
  return s;
}

void pace_timeline(Story& story, const std::vector<FrameTime>& frames) {
  if (frames.empty()) return;
  for (auto& m : story.marks) m.t_s = video_time_of(frames, m.t_s);
  story.timeline_t0 = frames.front().video_s;
  story.timeline_t1 = frames.back().video_s;
  story.timeline_in_video_time = true;
}

bool highlight_on(const Story& story, const FrameTime& frame) {
  return story.key && (frame.held || std::abs(frame.t_s - story.key->t_s) <= 0.1 + 1e-9);
}

void tell_story(Scene& scene, const SceneState& state, const Story& story, const FrameTime& frame,
                const std::string& camera) {
  const std::size_t n = samples_until(story, state.t_s);
  if (camera == "follow") {
    scene.camera.target_W = scene.T_WA * sample_at(story, story.camera_target_A, state.t_s);
    scene.camera.eye_W = scene.T_WA * sample_at(story, story.camera_eye_A, state.t_s);
    scene.camera.up_W = scene.T_WA.linear() * Eigen::Vector3d::UnitY();
    scene.camera.fov_y_deg = 40.0;
    scene.camera.far_ft = 5000.0;
  }
  add_trails(scene, state, story, n);
  const bool highlight = highlight_on(story, frame);
  if (highlight) add_highlight(scene, story);

  // The pace beside the simulated time on the HUD's time line.
  for (std::string& line : scene.hud) {
    if (!line.starts_with("t = ")) continue;
    line += frame.held ? "    held (1 s)" : fmt::format("    slow motion {:g}\u00d7", frame.slowmo);
    break;
  }

  if (story.layout == Layout::kReview) {
    const ReviewRects r = review_rects(story.width_px, story.height_px);
    scene.view_px = r.view;
    scene.insets.push_back(make_inset(story, View::kSide, r.side, n, state, highlight));
    scene.insets.push_back(make_inset(story, View::kTop, r.top, n, state, highlight));
  }
  scene.timeline.shown = true;
  scene.timeline.t0_s = story.timeline_t0;
  scene.timeline.t1_s = story.timeline_t1;
  scene.timeline.t_s = story.timeline_in_video_time ? frame.video_s : state.t_s;
  scene.timeline.marks = story.marks;
}

}  // namespace tres::render
