// The sequence still: many instants of one run in one orthographic side view in the earth
// frame. Stages: the instants (sequence_times), one scene per instant (build_scene with the
// chase camera's world, E axes, moved to a common origin), one merged scene framed to hold
// every body, its labels, then one SceneRenderer pass.
#include "tres/render/sequence.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/version.hpp"
#include "tres/render/draw_list.hpp"
#include "tres/render/scene_renderer.hpp"

namespace tres::render {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Bodies of different instants are drawn at different depths along the view axis (which an
// orthographic view does not see): the aircraft at launch farthest, then the aircraft at the
// end, then the exposures in time order, so that a later exposure covers an earlier one and
// every exposure shows in front of the aircraft (the crewman in his seat too). A layer apart is
// more than an aircraft's diameter (its parts lie within 36 ft of the reference point).
constexpr double kLayerFt = 80.0;
/// The labels' and the scale bar's ink.
const Eigen::Vector3f kInk(0.03F, 0.03F, 0.04F);

void check_options(const SequenceOptions& o) {
  if (o.width_px < 16 || o.height_px < 16 || o.width_px > 7680 || o.height_px > 4320) {
    throw InputError("", "size",
                     fmt::format("{}x{}: width and height must be from 16x16 to 7680x4320", o.width_px, o.height_px));
  }
  if (!(o.interval_s >= 0.001) || o.interval_s > 10.0) {
    throw InputError("interval", "",
                     fmt::format("{} s is not an exposure interval from 0.001 s to 10 s", o.interval_s));
  }
  if (o.samples < 1 || o.samples > 16) throw InputError("samples", "", "MSAA samples must be 1 to 16");
  if (!(o.first_alpha > 0.0 && o.first_alpha <= 1.0) ||
      !(o.launch_aircraft_alpha > 0.0 && o.launch_aircraft_alpha <= 1.0)) {
    throw InputError("alpha", "", "exposure weights must be above 0 and at most 1");
  }
}

// A weight `alpha` over a flat background, as an opaque colour: the bodies are opaque meshes
// and a translucent one would show its own far faces through its near ones.
Eigen::Vector3f faded(const Eigen::Vector3f& c, const Eigen::Vector3f& background, double alpha) {
  return background + static_cast<float>(alpha) * (c - background);
}

// 1, 2 or 5 times a power of ten, the largest not above `ft`.
double nice_length(double ft) {
  const double p = std::pow(10.0, std::floor(std::log10(ft)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * p <= ft) return m * p;
  }
  return p;
}

// "0.3 s" on a tenth of a second, else to the hundredth ("0.447 s" -> "0.45 s").
std::string time_label(double t_s) {
  const double tenths = 10.0 * t_s;
  return std::abs(tenths - std::round(tenths)) < 1e-6 ? fmt::format("{:.1f} s", t_s) : fmt::format("{:.2f} s", t_s);
}

// What ended the sequence (sequence_end_s), for the title panel.
std::string_view end_reason(const RunData& run) {
  if (run.summary.outcome.window_end_s) return "the end of the judged window";
  if (run.summary.event("box_exit")) return "the box exit";
  return "the end of the run";
}

struct Bounds2 {
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
  void add(double u, double v) {
    u0 = std::min(u0, u), u1 = std::max(u1, u);
    v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  [[nodiscard]] bool empty() const { return !(u1 >= u0); }
};

// The screen-plane bounds (u along `right`, v along `up`) of objects and lines, ft.
Bounds2 plane_bounds(const std::vector<SceneObject>& objects, const std::vector<SceneLine>& lines,
                     const MeshLibrary& library, const Eigen::Vector3d& right, const Eigen::Vector3d& up) {
  Bounds2 b;
  for (const SceneObject& o : objects) {
    const assets::MeshPart* mesh = library.find(o.model, o.part);
    if (mesh == nullptr) continue;
    for (const auto& p : mesh->positions_ft) {
      const Eigen::Vector3d q = o.model_to_W * p;
      b.add(q.dot(right), q.dot(up));
    }
  }
  for (const SceneLine& l : lines) {
    for (const auto& q : l.points_W) b.add(q.dot(right), q.dot(up));
  }
  return b;
}

}  // namespace

std::vector<double> sequence_times(double t_start_s, double t_end_s, double interval_s) {
  if (!(interval_s > 0.0)) throw InternalError("sequence_times: interval must be > 0");
  if (!(t_end_s > t_start_s)) return {t_start_s};
  const auto n = static_cast<long>(std::floor((t_end_s - t_start_s) / interval_s + 1e-9));
  std::vector<double> t(static_cast<std::size_t>(n) + 1);
  for (long k = 0; k <= n; ++k) t[static_cast<std::size_t>(k)] = t_start_s + static_cast<double>(k) * interval_s;
  // The grid's last instant within 1e-9 s of the end is the end (0.1 * 3 is not 0.3 exactly).
  const double last = t[static_cast<std::size_t>(n)];
  if (last < t_end_s - 1e-9) {
    t.push_back(t_end_s);
  } else {
    t[static_cast<std::size_t>(n)] = t_end_s;
  }
  return t;
}

double sequence_end_s(const RunData& run) {
  const auto& t = run.history.column(model::Column::T);
  if (t.empty()) throw InputError(run.history.file.string(), "", "no rows: nothing to draw");
  std::optional<double> end = run.summary.outcome.window_end_s;
  if (!end) end = run.summary.event("box_exit");
  const double e = end && std::isfinite(*end) ? *end : t.back();
  return std::clamp(e, t.front(), t.back());
}

double exposure_alpha(std::size_t k, std::size_t n, double first_alpha) {
  if (n <= 1) return 1.0;
  return first_alpha + (1.0 - first_alpha) * static_cast<double>(k) / static_cast<double>(n - 1);
}

SequenceModels SequenceModels::load() {
  return {assets::load_aircraft(), assets::load_rocket(), assets::load_crewman()};
}

namespace {

/// The view of the still: horizontal, from the right of the launch heading; `back` toward the eye.
struct ViewAxes {
  Eigen::Vector3d back, up, right;
};

/// Step 3: one scene per instant, moved into W and onto its layer; the plane bounds of each
/// exposure's crewman and of its bodies and lines (crewman, rocket, flame, towline).
struct Exposures {
  std::vector<Bounds2> crewman, bodies;
};
Exposures add_exposures(Scene& scene, SequenceLayout& layout, const StateTrack& track, const SceneSetup& setup,
                        const MeshLibrary& library, const SequenceOptions& options, const ViewAxes& view) {
  const Eigen::Vector3d& back = view.back;
  const Eigen::Vector3d& up = view.up;
  const Eigen::Vector3d& right = view.right;
  const std::size_t n = layout.times_s.size();
  const Eigen::Vector3f bg = scene.background;
  Exposures ex{std::vector<Bounds2>(n), std::vector<Bounds2>(n)};
  for (std::size_t k = 0; k < n; ++k) {
    const SceneState s = track.at(layout.times_s[k]);
    const Scene one = build_scene(s, setup);
    const Eigen::Vector3d p_EM_E = s.p_EA_E + s.q_EA.toRotationMatrix() * s.p_AM_A;
    layout.p_WM_W.push_back(p_EM_E - layout.p_EW_E);
    const double a = exposure_alpha(k, n, options.first_alpha);
    const bool aircraft_now = k == 0 || k + 1 == n;
    const double aircraft_a = k + 1 == n ? 1.0 : options.launch_aircraft_alpha;
    const auto moved = [&](const Eigen::Affine3d& T, double layer) {
      return Eigen::Affine3d(Eigen::Translation3d(layout.p_WM_W.back() + layer * kLayerFt * back) * T);
    };
    const double body_layer = 2.0 + static_cast<double>(k), aircraft_layer = k + 1 == n ? 1.0 : 0.0;
    std::vector<SceneObject> crewman, bodies;
    std::vector<SceneLine> towline;
    for (const SceneObject& o : one.objects) {
      const bool is_aircraft = o.model == "aircraft";
      if (is_aircraft && !aircraft_now) continue;
      SceneObject m = o;
      m.model_to_W = moved(o.model_to_W, is_aircraft ? aircraft_layer : body_layer);
      m.color = faded(o.color, bg, is_aircraft ? aircraft_a : a);
      if (o.model == "crewman") crewman.push_back(m);
      if (!is_aircraft) bodies.push_back(m);
      scene.objects.push_back(std::move(m));
    }
    ex.crewman[k] = plane_bounds(crewman, {}, library, right, up);
    for (const SceneLine& l : one.lines) {
      const bool rail = l.name == "rail";
      if (rail && !aircraft_now) continue;
      SceneLine m = l;
      const Eigen::Affine3d T = moved(Eigen::Affine3d::Identity(), rail ? aircraft_layer : body_layer);
      for (auto& p : m.points_W) p = T * p;
      m.color = faded(l.color, bg, rail ? aircraft_a : a);
      if (!rail) towline.push_back(m);
      scene.lines.push_back(std::move(m));
    }
    ex.bodies[k] = plane_bounds(bodies, towline, library, right, up);
  }
  return ex;
}

/// Step 5's result: the free region between the title panel and the labels, and the scale.
struct Framing {
  double top = 0.0, bottom = 0.0, side = 0.0, s = 0.0, depth = 0.0;
  int label_size = 0;
};
Framing frame_camera(Scene& scene, SequenceLayout& layout, const MeshLibrary& library, const ViewAxes& view, int w,
                     int h) {
  const Eigen::Vector3d& back = view.back;
  const Eigen::Vector3d& up = view.up;
  const Eigen::Vector3d& right = view.right;
  const std::size_t n = layout.times_s.size();
  // 5. Framing: every body and line within the image less a band for the title panel at the
  // top, one for the labels and the scale bar at the bottom and a margin at the sides.
  const double k_px = h / 720.0;
  const int hud_size = std::max(10, static_cast<int>(std::lround(18.0 * k_px)));  // scene_renderer.cpp's HUD
  const double hud_bottom = 1.2 * hud_size + 1.45 * hud_size * static_cast<double>(scene.hud.size());
  const int label_size = std::max(9, static_cast<int>(std::lround(15.0 * k_px)));
  const double top = std::min(0.5 * h, hud_bottom + 0.03 * h);
  const double bottom = h - std::min(0.3 * h, 3.6 * label_size + 0.03 * h);
  const double side = 0.04 * w;
  Bounds2 all = plane_bounds(scene.objects, scene.lines, library, right, up);
  if (all.empty()) all.add(0.0, 0.0);
  const double span_u = std::max(all.u1 - all.u0, 1.0), span_v = std::max(all.v1 - all.v0, 1.0);
  const double s = std::min((w - 2.0 * side) / span_u, (bottom - top) / span_v);  // px per ft
  layout.px_per_ft = s;
  // The bounds' centre goes to the centre of the free region.
  const double uc = 0.5 * (all.u0 + all.u1), vc = 0.5 * (all.v0 + all.v1);
  const double target_u = uc, target_v = vc - (0.5 * h - 0.5 * (top + bottom)) / s;
  SceneCamera& cam = scene.camera;
  cam.kind = SceneCamera::Kind::kOrthographic;
  cam.half_height_ft = 0.5 * h / s;
  cam.target_W = target_u * right + target_v * up;
  const double depth = kLayerFt * (static_cast<double>(n) + 3.0);
  cam.eye_W = cam.target_W + depth * back;
  cam.up_W = up;
  cam.near_ft = 1.0;
  cam.far_ft = depth + 2.0 * kLayerFt;
  layout.camera = cam;
  return {top, bottom, side, s, depth, label_size};
}

/// Step 6: time labels beside the crewman exposures.
void place_time_labels(Scene& scene, SequenceLayout& layout, FigureMaker& maker, const Exposures& ex,
                       const ViewAxes& view, const Framing& f, int w, int h) {
  const Eigen::Vector3d& up = view.up;
  const Eigen::Vector3d& right = view.right;
  const std::size_t n = layout.times_s.size();
  const SceneCamera& cam = scene.camera;
  const double top = f.top;
  const int label_size = f.label_size;
  // 6. Time labels beside each crewman exposure: below him, else to his right, left or above,
  // the first place clear of every exposure's bodies and of the labels already placed (below
  // him even if it touches a body when none is clear); left out when it would overlap a placed
  // label. The last exposure's label is placed first, so that it is never the one left out.
  layout.labelled.assign(n, false);
  const auto px_rect = [&](const Bounds2& b) {
    const Eigen::Vector3d a = cam.to_pixel(b.u0 * right + b.v1 * up, w, h),
                          c = cam.to_pixel(b.u1 * right + b.v0 * up, w, h);
    return Rect{a.x(), a.y(), c.x(), c.y()};
  };
  std::vector<Rect> blocked;
  for (const Bounds2& b : ex.bodies) {
    if (!b.empty()) blocked.push_back(px_rect(b));
  }
  std::vector<Rect> placed;
  const Eigen::Vector3f ink = kInk;
  std::vector<std::size_t> order;
  order.push_back(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) order.push_back(k);
  const double gap = 0.3 * label_size, text_h = 1.2 * label_size;
  for (const std::size_t k : order) {
    if (ex.crewman[k].empty()) continue;
    const Rect c = px_rect(ex.crewman[k]);
    const double cx = 0.5 * (c.x0 + c.x1), cy = 0.5 * (c.y0 + c.y1) - 0.5 * text_h;
    const std::array<std::pair<Point, SceneLabel::Align>, 4> places = {
        {{{cx, c.y1 + gap}, SceneLabel::Align::kCenter},
         {{c.x1 + gap, cy}, SceneLabel::Align::kLeft},
         {{c.x0 - gap, cy}, SceneLabel::Align::kRight},
         {{cx, c.y0 - gap - text_h}, SceneLabel::Align::kCenter}}};
    SceneLabel label{time_label(layout.times_s[k]), 0.0, 0.0, SceneLabel::Align::kCenter, label_size, ink, k + 1 == n};
    const auto box_at = [&](std::size_t i) {
      const HAlign ha = places[i].second == SceneLabel::Align::kLeft    ? HAlign::kLeft
                        : places[i].second == SceneLabel::Align::kRight ? HAlign::kRight
                                                                        : HAlign::kCenter;
      const TextStyle style{label_size, {}, label.bold ? FontStyle::kBold : FontStyle::kRegular, ha, VAlign::kTop};
      return DrawList::text_box(maker.text(), places[i].first, label.text, style);
    };
    const auto fits = [&](const Rect& box, bool mind_bodies) {
      const Rect room = box.grown(0.15 * label_size);
      if (box.x0 < 0.0 || box.x1 > w || box.y0 < top - 0.03 * h || box.y1 > h) return false;
      const auto hits = [&](const Rect& r) { return r.overlaps(room); };
      return std::none_of(placed.begin(), placed.end(), hits) &&
             (!mind_bodies || std::none_of(blocked.begin(), blocked.end(), hits));
    };
    std::size_t chosen = places.size();
    for (std::size_t i = 0; i < places.size() && chosen == places.size(); ++i) {
      if (fits(box_at(i), true)) chosen = i;
    }
    if (chosen == places.size() && fits(box_at(0), false)) chosen = 0;
    if (chosen == places.size()) continue;
    label.x_px = places[chosen].first.x;
    label.y_px = places[chosen].first.y;
    label.align = places[chosen].second;
    placed.push_back(box_at(chosen));
    layout.labelled[k] = true;
    scene.labels.push_back(std::move(label));
  }
}

/// Step 7: the scale bar, bottom left.
void add_scale_bar(Scene& scene, SequenceLayout& layout, const ViewAxes& view, const Framing& f, int w, int h) {
  const SceneCamera& cam = scene.camera;
  const double s = f.s, depth = f.depth, side = f.side;
  const int label_size = f.label_size;
  const Eigen::Vector3f ink = kInk;
  // A pixel (x down-right, y down) back to W, just behind the eye.
  const auto at_pixel = [&](double x, double y) {
    return Eigen::Vector3d(cam.target_W + (x - 0.5 * w) / s * view.right - (y - 0.5 * h) / s * view.up +
                           (depth - 2.0) * view.back);
  };
  // 7. The scale bar, bottom left: a round length near a sixth of the width, with end ticks.
  layout.scale_bar_ft = nice_length(w / s / 6.0);
  const double bar_px = layout.scale_bar_ft * s;
  const double x0 = side, y0 = h - 0.035 * h, tick = 0.4 * label_size;
  scene.lines.push_back(
      {"scale",
       {at_pixel(x0, y0 - tick), at_pixel(x0, y0), at_pixel(x0 + bar_px, y0), at_pixel(x0 + bar_px, y0 - tick)},
       2.0,
       ink,
       {}});
  scene.labels.push_back({fmt::format("{:g} ft", layout.scale_bar_ft), x0 + bar_px + 0.5 * label_size,
                          y0 - 1.0 * label_size, SceneLabel::Align::kLeft, label_size, ink, false});
}

}  // namespace

SequenceStill render_sequence(FigureMaker& maker, const RunData& run, const SequenceModels& models,
                              const SequenceOptions& options) {
  check_options(options);
  const StateTrack track(run.history);
  const int w = options.width_px, h = options.height_px;

  // 1. The instants, and the scene's constants (as the animation's).
  SequenceLayout layout;
  layout.times_s = sequence_times(track.t_first(), sequence_end_s(run), options.interval_s);
  MeshLibrary library;
  SceneSetup setup;
  for (const assets::Model* m : {&models.aircraft, &models.rocket, &models.crewman}) {
    library.add(*m);
    add_model_parts(setup, *m);
  }
  setup.sizes = BodySizes::from(run.scenario);
  setup.camera = "chase";  // its world: E axes, origin at the crewman's CG of that instant
  setup.rail_length_ft = std::max(2.0, track.max_rail_travel_ft());

  // 2. The view: horizontal, from the right of the aircraft's heading at launch (THAB), so that
  // its flight runs left to right and E's up is up. W has E's axes with the origin at the
  // aircraft reference point at launch.
  const SceneState launch = track.at_row(0);
  layout.p_EW_E = launch.p_EA_E;
  const double psi = run.history.column(model::Column::THAB).front() * kDeg;
  const Eigen::Vector3d back(-std::sin(psi), 0.0, std::cos(psi));  // toward the eye: the launch right wing, level
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = up.cross(back);  // the launch heading, level

  // 3. One scene per instant, moved into W and onto its layer.
  Scene scene;
  scene.world = Scene::World::kEarth;
  const ViewAxes view{back, up, right};
  const Exposures exposures = add_exposures(scene, layout, track, setup, library, options, view);

  // 4. The title panel (as the animation's HUD).
  const std::string title = run.title();
  if (!title.empty()) scene.hud.push_back(title);
  scene.hud.push_back(
      fmt::format("Exposures every {:g} s, launch to {:.2f} s ({}); earth axes, from the right of the launch heading",
                  options.interval_s, layout.times_s.back(), end_reason(run)));
  for (auto& line : hud_verdict_lines(hud_verdict(run.summary.outcome), 90)) scene.hud.push_back(std::move(line));
  for (const auto& warning : options.warnings) {
    for (auto& line : hud_verdict_lines("WARNING: " + warning, 90)) scene.hud.push_back(std::move(line));
  }

  // 5. Framing: every body and line within the image less a band for the title panel at the
  // top, one for the labels and the scale bar at the bottom and a margin at the sides.
  const Framing framing = frame_camera(scene, layout, library, view, w, h);

  // 6. Time labels beside each crewman exposure.
  place_time_labels(scene, layout, maker, exposures, view, framing, w, h);

  // 7. The scale bar, bottom left.
  add_scale_bar(scene, layout, view, framing, w, h);

  // 8. Draw.
  SceneRenderer renderer(maker.renderer(), maker.text(), library);
  SequenceStill out;
  out.figure.image = renderer.render(scene, {w, h, options.samples});
  out.figure.warnings = run.warnings;
  std::string times;
  for (const double t : layout.times_s) times += (times.empty() ? "" : " ") + fmt::format("{:.6f}", t);
  out.figure.metadata = {
      {"Software", fmt::format("tres {}", version())},
      {"Title", fmt::format("Escape sequence, Condition {}", run.condition())},
      {"tres_version", run.summary.tres_version.empty() ? std::string(version()) : run.summary.tres_version},
      {"scenario_hash", run.summary.scenario_hash},
      {"condition", run.condition()},
      {"exposures_s", times},
      {"stack_fingerprint", maker.fingerprint()},
  };
  if (!options.warnings.empty()) {
    std::string text;
    for (const auto& l : options.warnings) text += (text.empty() ? "" : "\n") + l;
    out.figure.metadata["warning"] = text;
  }
  out.layout = std::move(layout);
  return out;
}

Figure sequence_figure(FigureMaker& maker, const RunData& run, const SequenceOptions& options) {
  return render_sequence(maker, run, SequenceModels::load(), options).figure;
}

}  // namespace tres::render
