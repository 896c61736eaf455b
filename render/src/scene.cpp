#include "tres/render/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "tres/common/error.hpp"
#include "tres/model/constants.hpp"
#include "tres/model/frames.hpp"

namespace tres::render {
namespace {
constexpr double kDeg = model::kDegToRad;
using C = model::Column;
constexpr std::array<model::Column, 18> kColumns = {C::T,    C::THAV, C::THAB, C::THAR, C::AMA1, C::AMA2,
                                                    C::AMA3, C::ARA1, C::ARA2, C::ARA3, C::QM0,  C::QM1,
                                                    C::QM2,  C::QM3,  C::QR0,  C::QR1,  C::QR2,  C::QR3};
}  // namespace

BodySizes BodySizes::from(const Scenario& scenario) {
  BodySizes b;
  b.head_ft = scenario.parameter("HMH", b.head_ft);
  b.feet_ft = scenario.parameter("HMF", b.feet_ft);
  b.crew_radius_ft = scenario.parameter("CREW_RADIUS", b.crew_radius_ft);
  b.rocket_length_ft = scenario.parameter("RL", b.rocket_length_ft);
  b.rocket_tie_ft = scenario.parameter("XLR", b.rocket_tie_ft);
  b.structure_ft = scenario.parameter("HTSTR", b.structure_ft);
  b.rail_aft_rad = scenario.parameter("GAMM", 7.0) * kDeg;  // the file's unit is deg
  b.harness_m1_ft = scenario.parameter("XLM1", b.harness_m1_ft);
  b.harness_m2_ft = scenario.parameter("XLM2", b.harness_m2_ft);
  b.tl_ft = scenario.parameter("TL", b.tl_ft);
  b.ljtmax_lbf = scenario.parameter("LJTMAX", b.ljtmax_lbf);
  return b;
}

std::span<const model::Column> SceneTrack::required_columns() { return kColumns; }

SceneTrack::SceneTrack(const History& history, const BodySizes& sizes)
    : columns_(history, kColumns, "the trajectory views"), sizes_(sizes) {}

std::size_t SceneTrack::row_at(double t_s) const {
  const auto& t = columns_[model::Column::T];
  const auto it = std::lower_bound(t.begin(), t.end(), t_s - 1e-9);
  return it == t.end() ? t.size() - 1 : static_cast<std::size_t>(it - t.begin());
}

ScenePose SceneTrack::at_row(std::size_t r) const {
  const auto v = [&](model::Column c) { return columns_[c][r]; };
  using enum model::Column;
  ScenePose p;
  p.t_s = v(T);
  const Eigen::Matrix3d R_EA =
      model::q_EA_from_angles(v(THAB) * kDeg, v(THAV) * kDeg, v(THAR) * kDeg).toRotationMatrix();
  const Eigen::Quaterniond q_EM(v(QM0), v(QM1), v(QM2), v(QM3));
  const Eigen::Quaterniond q_ER(v(QR0), v(QR1), v(QR2), v(QR3));
  const Eigen::Matrix3d R_AM = R_EA.transpose() * q_EM.normalized().toRotationMatrix();
  const Eigen::Matrix3d R_AR = R_EA.transpose() * q_ER.normalized().toRotationMatrix();
  p.p_AM_A = {v(AMA1), v(AMA2), v(AMA3)};
  p.head_A = model::head_point(p.p_AM_A, R_AM.col(1), sizes_);
  p.feet_A = model::feet_point(p.p_AM_A, R_AM.col(1), sizes_);
  p.m1_A = R_AM.col(0);
  p.p_AR_A = {v(ARA1), v(ARA2), v(ARA3)};
  // The tie point (tail end) is XLR behind the CG; the nose the rest of the length ahead.
  p.tail_A = model::tie_point(p.p_AR_A, R_AR.col(0), sizes_);
  p.nose_A = model::nose_point(p.p_AR_A, R_AR.col(0), sizes_);
  return p;
}

// ---------------------------------------------------------------------------------------------
// The animation's scene.

namespace {

constexpr std::array<model::Column, 26> kStateColumns = {
    C::T,    C::PA1,  C::PA2,  C::PA3,  C::THAV,   C::THAB, C::THAR, C::AMA1, C::AMA2,
    C::AMA3, C::ARA1, C::ARA2, C::ARA3, C::THRUST, C::GEES, C::S,    C::LINE, C::CREW,
    C::QR0,  C::QR1,  C::QR2,  C::QR3,  C::QM0,    C::QM1,  C::QM2,  C::QM3};

constexpr std::array<std::string_view, 6> kCameras = {"follow", "aircraft", "chase", "side", "rear", "top"};

// The aircraft's parts that are drawn: the canopy is jettisoned before launch (docs/aircraft.md).
bool drawn(const ScenePart& p) { return !(p.model == "aircraft" && p.part == "canopy"); }

Eigen::Vector3f rgb3(float r, float g, float b) { return {r, g, b}; }

}  // namespace

Eigen::Quaterniond aircraft_attitude(double thav_deg, double thab_deg, double thar_deg) {
  return model::q_EA_from_angles(thab_deg * kDeg, thav_deg * kDeg, thar_deg * kDeg);
}

std::span<const model::Column> StateTrack::required_columns() { return kStateColumns; }

StateTrack::StateTrack(const History& history) : columns_(history, required_columns(), "the animation") {
  if (history.rows() == 0) throw InputError(history.file.string(), "", "no rows: nothing to animate");
}

SceneState StateTrack::at_row(std::size_t r) const {
  const auto v = [&](model::Column c) { return columns_[c][r]; };
  using enum model::Column;
  SceneState s;
  s.t_s = v(T);
  s.p_EA_E = {v(PA1), v(PA2), v(PA3)};
  s.q_EA = aircraft_attitude(v(THAV), v(THAB), v(THAR));
  s.p_AM_A = {v(AMA1), v(AMA2), v(AMA3)};
  s.p_AR_A = {v(ARA1), v(ARA2), v(ARA3)};
  s.q_EM = Eigen::Quaterniond(v(QM0), v(QM1), v(QM2), v(QM3)).normalized();
  s.q_ER = Eigen::Quaterniond(v(QR0), v(QR1), v(QR2), v(QR3)).normalized();
  s.thrust_lbf = v(THRUST);
  s.gees = v(GEES);
  s.s_ft = v(S);
  s.line = static_cast<int>(std::lround(v(LINE)));
  s.crew = static_cast<int>(std::lround(v(CREW)));
  return s;
}

SceneState StateTrack::at(double t_s) const {
  const auto& t = columns_[model::Column::T];
  if (!(t_s > t.front())) return at_row(0);
  if (t_s >= t.back()) return at_row(t.size() - 1);
  // Row i is the last at or before t_s; an event row shares its instant with the next state.
  const auto i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t_s) - t.begin()) - 1;
  const SceneState a = at_row(i);
  const SceneState b = at_row(i + 1);
  const double span = t[i + 1] - t[i];
  if (!(span > 0.0)) return b;
  const double u = (t_s - t[i]) / span;
  SceneState s = a;  // discrete state (LINE, CREW) holds the earlier row's value
  s.t_s = t_s;
  s.p_EA_E = a.p_EA_E + u * (b.p_EA_E - a.p_EA_E);
  s.p_AM_A = a.p_AM_A + u * (b.p_AM_A - a.p_AM_A);
  s.p_AR_A = a.p_AR_A + u * (b.p_AR_A - a.p_AR_A);
  // Eigen's slerp takes the shorter arc (q and -q are the same attitude).
  s.q_EA = a.q_EA.slerp(u, b.q_EA);
  s.q_EM = a.q_EM.slerp(u, b.q_EM);
  s.q_ER = a.q_ER.slerp(u, b.q_ER);
  s.thrust_lbf = a.thrust_lbf + u * (b.thrust_lbf - a.thrust_lbf);
  s.gees = a.gees + u * (b.gees - a.gees);
  if (std::isfinite(a.s_ft) && std::isfinite(b.s_ft)) s.s_ft = a.s_ft + u * (b.s_ft - a.s_ft);
  return s;
}

double StateTrack::max_rail_travel_ft() const noexcept {
  double m = 0.0;
  for (const double v : columns_[model::Column::S]) {
    if (std::isfinite(v)) m = std::max(m, v);
  }
  return m;
}

std::string_view phase_name(int line, int crew) noexcept {
  if (line <= 0) return "payout";
  if (line >= 2) return "coast";
  return crew >= 2 ? "free" : "rail";
}

Eigen::Isometry3d SceneCamera::view() const {
  // Rows of the rotation are the camera's right, up and backward axes in W.
  const Eigen::Vector3d back = (eye_W - target_W).normalized();
  const Eigen::Vector3d right = up_W.cross(back).normalized();
  const Eigen::Vector3d up = back.cross(right);
  Eigen::Matrix3d R_CW;
  R_CW.row(0) = right.transpose();
  R_CW.row(1) = up.transpose();
  R_CW.row(2) = back.transpose();
  Eigen::Isometry3d v = Eigen::Isometry3d::Identity();
  v.linear() = R_CW;
  v.translation() = -R_CW * eye_W;
  return v;
}

Eigen::Matrix4d SceneCamera::projection(double aspect) const {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double n = near_ft, f = far_ft;
  if (kind == Kind::kPerspective) {
    // gluPerspective.
    const double cot = 1.0 / std::tan(0.5 * fov_y_deg * kDeg);
    p(0, 0) = cot / aspect;
    p(1, 1) = cot;
    p(2, 2) = (f + n) / (n - f);
    p(2, 3) = 2.0 * f * n / (n - f);
    p(3, 2) = -1.0;
  } else {
    // glOrtho with the view volume centred on the camera's axis.
    p(0, 0) = 1.0 / (half_height_ft * aspect);
    p(1, 1) = 1.0 / half_height_ft;
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  }
  return p;
}

Eigen::Vector3d SceneCamera::to_pixel(const Eigen::Vector3d& p_W, int width_px, int height_px) const {
  const Eigen::Vector4d clip = projection(static_cast<double>(width_px) / height_px) * (view() * p_W).homogeneous();
  const double x_ndc = clip.x() / clip.w(), y_ndc = clip.y() / clip.w();
  // NDC -1..1 spans the whole image; y flips to top-down pixels.
  return {(x_ndc + 1.0) * 0.5 * width_px, (1.0 - y_ndc) * 0.5 * height_px, clip.w()};
}

const SceneObject* Scene::find(std::string_view model, std::string_view part) const noexcept {
  for (const auto& o : objects) {
    if (o.model == model && o.part == part) return &o;
  }
  return nullptr;
}

const SceneLine* Scene::find_line(std::string_view name) const noexcept {
  for (const auto& l : lines) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

std::span<const std::string_view> SceneSetup::camera_names() { return kCameras; }

Eigen::Vector3d tie_point_A(const SceneState& s, const BodySizes& sizes) {
  return model::tie_point(s.p_AR_A, s.R_AR().col(0), sizes);
}

Eigen::Vector3d harness_A(const SceneState& s, const BodySizes& sizes) {
  return model::harness_point(s.p_AM_A, s.R_AM(), sizes);
}

namespace {

// The camera and the world axes W: the aircraft's for the aircraft-relative cameras; for chase, E
// axes with the origin at the crewman's CG (keeps the numbers sent to float small 10,000 ft up).
// Returns T_WA, aircraft axes to W.
Eigen::Affine3d place_camera(Scene& scene, const SceneState& state, const std::string& c, const Eigen::Matrix3d& R_EA) {
  Eigen::Affine3d T_WA = Eigen::Affine3d::Identity();
  SceneCamera& cam = scene.camera;
  if (c == "chase") {
    scene.world = Scene::World::kEarth;
    T_WA.linear() = R_EA;
    T_WA.translation() = -(R_EA * state.p_AM_A);  // p_EA - p_EM, E axes
    scene.up_W = Eigen::Vector3d::UnitY();
    // Earth-fixed directions: behind (south of) the crewman, to the east and above, looking at him.
    cam.eye_W = {-30.0, 10.0, 34.0};
    cam.target_W = Eigen::Vector3d::Zero();
    cam.up_W = Eigen::Vector3d::UnitY();
    cam.fov_y_deg = 45.0;
    scene.horizon = true;
  } else {
    scene.world = Scene::World::kAircraft;
    scene.up_W = R_EA.transpose() * Eigen::Vector3d::UnitY();
    if (c == "aircraft" || c == "follow") {
      // Fixed in the aircraft, aft, to the right and above: the fin, the cockpit and the first
      // 30 ft of the crewman's rise in one view.
      cam.target_W = {-5.0, 6.0, 0.0};
      cam.eye_W = {-33.0, 15.0, 30.0};
      cam.up_W = Eigen::Vector3d::UnitY();
      cam.fov_y_deg = 40.0;
      scene.horizon = true;
    } else if (c == "side" || c == "rear" || c == "top") {
      // As the sheet's views: side from the right wing (x right, y up), rear from behind
      // (z right, y up), top from above (x right, right wing down).
      cam.kind = SceneCamera::Kind::kOrthographic;
      cam.near_ft = 1.0;
      cam.far_ft = 400.0;
      if (c == "side") {
        cam.target_W = {-5.0, 8.0, 0.0};
        cam.eye_W = cam.target_W + Eigen::Vector3d(0.0, 0.0, 200.0);
        cam.up_W = Eigen::Vector3d::UnitY();
        cam.half_height_ft = 24.0;
      } else if (c == "rear") {
        cam.target_W = {0.0, 8.0, 0.0};
        cam.eye_W = cam.target_W + Eigen::Vector3d(-200.0, 0.0, 0.0);
        cam.up_W = Eigen::Vector3d::UnitY();
        cam.half_height_ft = 24.0;
      } else {
        cam.target_W = {-5.0, 0.0, 0.0};
        cam.eye_W = cam.target_W + Eigen::Vector3d(0.0, 200.0, 0.0);
        cam.up_W = -Eigen::Vector3d::UnitZ();
        cam.half_height_ft = 28.0;
      }
    } else {
      throw InputError("", "camera", fmt::format("'{}' is not one of follow, aircraft, chase, side, rear, top", c));
    }
  }
  return T_WA;
}

// Bodies. The rocket and the crewman models are scaled to the run's sizes: the rocket so that its
// tie point lands XLR behind the CG and its length is RL; the crewman so that he spans HMF below
// to HMH above his CG. The flame while the rocket burns.
void add_bodies(Scene& scene, const SceneState& state, const SceneSetup& setup, const Eigen::Affine3d& T_WA,
                const Eigen::Matrix3d& R_AM, const Eigen::Matrix3d& R_AR) {
  const BodySizes& z = setup.sizes;
  const double a_r = z.rocket_length_ft / (setup.rocket_model_nose_ft - setup.rocket_model_tail_ft);
  const Eigen::Affine3d T_R_model =
      Eigen::Translation3d(model::tie_point_R(z).x() - a_r * setup.rocket_model_tie_ft, 0.0, 0.0) * Eigen::Scaling(a_r);
  const double a_m = (z.head_ft + z.feet_ft) / (setup.crewman_model_head_ft - setup.crewman_model_feet_ft);
  const Eigen::Affine3d T_M_model =
      Eigen::Translation3d(0.0, model::head_M(z).y() - a_m * setup.crewman_model_head_ft, 0.0) * Eigen::Scaling(a_m);
  const Eigen::Affine3d T_AR = Eigen::Translation3d(state.p_AR_A) * Eigen::Affine3d(R_AR);
  const Eigen::Affine3d T_AM = Eigen::Translation3d(state.p_AM_A) * Eigen::Affine3d(R_AM);
  for (const ScenePart& p : setup.parts) {
    if (!drawn(p)) continue;
    Eigen::Affine3d M = T_WA;
    if (p.model == "rocket") {
      M = T_WA * T_AR * T_R_model;
    } else if (p.model == "crewman") {
      M = T_WA * T_AM * T_M_model;
    }
    scene.objects.push_back({p.model, p.part, M, p.color, p.alpha, false});
  }
  // The flame while the rocket burns: a cone back from the tail, its length and width growing
  // with thrust (0.8 ft + 3.5 ft at LJTMAX), a translucent orange sheath around a yellow core.
  if (state.thrust_lbf > 0.0) {
    const double f = std::clamp(state.thrust_lbf / z.ljtmax_lbf, 0.0, 1.0);
    const double length = 0.8 + 3.5 * f, radius = 0.28 * (0.6 + 0.4 * f);
    const Eigen::Vector3d tail_R = model::tie_point_R(z);
    const Eigen::Affine3d outer = Eigen::Translation3d(tail_R) * Eigen::Scaling(length, radius, radius);
    const Eigen::Affine3d inner =
        Eigen::Translation3d(tail_R) * Eigen::Scaling(0.55 * length, 0.6 * radius, 0.6 * radius);
    scene.objects.push_back({"flame", "cone", T_WA * T_AR * inner, rgb3(1.0F, 0.85F, 0.25F), 1.0F, true});
    scene.objects.push_back({"flame", "cone", T_WA * T_AR * outer, rgb3(1.0F, 0.38F, 0.05F), 0.55F, true});
  }
}

// Lines: the seat-back rail, and the towline from the tie point to the harness while the line is
// attached. A deployed line whose chord is shorter than TL hangs slack: drawn as a parabola below
// the chord (toward the ground) with the sag that gives it length TL.
void add_lines(Scene& scene, const SceneState& state, const SceneSetup& setup, const Eigen::Affine3d& T_WA,
               const Eigen::Matrix3d& R_EA) {
  const BodySizes& z = setup.sizes;
  const Eigen::Vector3d u_A = model::rail_axis_A(z);
  scene.lines.push_back({"rail",
                         {T_WA * Eigen::Vector3d::Zero(), T_WA * (setup.rail_length_ft * u_A)},
                         4.0,
                         rgb3(0.30F, 0.06F, 0.03F),
                         {}});
  if (state.line <= 1) {
    const Eigen::Vector3d a = tie_point_A(state, z), b = harness_A(state, z);
    SceneLine line{"towline", {T_WA * a, T_WA * b}, 2.5, rgb3(0.02F, 0.02F, 0.03F), {}};
    const double chord = (b - a).norm();
    if (state.line == 1 && chord > 1e-6 && chord < z.tl_ft) {
      const Eigen::Vector3d down_A = -(R_EA.transpose() * Eigen::Vector3d::UnitY());
      const Eigen::Vector3d along = (b - a) / chord;
      Eigen::Vector3d sag_dir = down_A - down_A.dot(along) * along;
      if (sag_dir.norm() < 1e-6) sag_dir = along.unitOrthogonal();
      sag_dir.normalize();
      constexpr int kSegments = 24;
      const auto point = [&](double h, int k) {
        const double u = static_cast<double>(k) / kSegments;
        return Eigen::Vector3d(a + u * (b - a) + 4.0 * h * u * (1.0 - u) * sag_dir);
      };
      const auto length = [&](double h) {
        double l = 0.0;
        for (int k = 0; k < kSegments; ++k) l += (point(h, k + 1) - point(h, k)).norm();
        return l;
      };
      // The sag that makes the drawn polyline TL long (its length grows with h; at h = TL
      // it exceeds 2 TL): bisection, 40 halvings of [0, TL].
      double lo = 0.0, hi = z.tl_ft;
      for (int i = 0; i < 40; ++i) (length(0.5 * (lo + hi)) < z.tl_ft ? lo : hi) = 0.5 * (lo + hi);
      line.points_W.clear();
      for (int k = 0; k <= kSegments; ++k) line.points_W.push_back(T_WA * point(0.5 * (lo + hi), k));
    }
    scene.lines.push_back(std::move(line));
  }
}

// The HUD: title, time and phase, GEES and thrust, camera, verdict and warnings.
void add_hud(Scene& scene, const SceneState& state, const SceneSetup& setup) {
  const std::string& c = setup.camera;
  if (!setup.title.empty()) scene.hud.push_back(setup.title);
  scene.hud.push_back(fmt::format("t = {:.3f} s    phase: {}", state.t_s, phase_name(state.line, state.crew)));
  scene.hud.push_back(fmt::format("GEES {:.1f} g    THRUST {:.0f} lbf", state.gees, state.thrust_lbf));
  scene.hud.push_back(fmt::format("camera: {}", c));
  for (auto& line : hud_verdict_lines(setup.verdict)) scene.hud.push_back(std::move(line));
  for (const auto& w : setup.warnings) {
    for (auto& line : hud_verdict_lines("WARNING: " + w)) scene.hud.push_back(std::move(line));
  }
}

}  // namespace

Scene build_scene(const SceneState& state, const SceneSetup& setup) {
  const Eigen::Matrix3d R_EA = state.q_EA.toRotationMatrix();
  const Eigen::Matrix3d R_AM = state.R_AM();
  const Eigen::Matrix3d R_AR = state.R_AR();
  Scene scene;
  scene.t_s = state.t_s;
  // "follow" starts from the aircraft camera; the story (story.hpp) moves it with the crewman.
  scene.T_WA = place_camera(scene, state, setup.camera, R_EA);
  add_bodies(scene, state, setup, scene.T_WA, R_AM, R_AR);
  add_lines(scene, state, setup, scene.T_WA, R_EA);
  add_hud(scene, state, setup);
  return scene;
}

std::string hud_verdict(const Outcome& outcome) {
  if (outcome.text.empty()) return "";
  if (!outcome.success) return outcome.text;
  return (*outcome.success ? "SUCCESS: " : "FAILURE: ") + outcome.text;
}

std::vector<std::string> hud_verdict_lines(std::string_view verdict, std::size_t max_chars) {
  const auto chars = [](std::string_view s) {
    return static_cast<std::size_t>(
        std::count_if(s.begin(), s.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
  };
  constexpr std::string_view kIndent = "    ";
  std::vector<std::string> lines;
  std::string line;
  while (!verdict.empty()) {
    const std::size_t cut = verdict.find("; ");
    const std::string_view clause = verdict.substr(0, cut == std::string_view::npos ? verdict.size() : cut + 1);
    verdict.remove_prefix(cut == std::string_view::npos ? verdict.size() : cut + 2);
    if (!line.empty() && chars(line) + 1 + chars(clause) > max_chars) {
      lines.push_back(std::move(line));
      line = std::string(kIndent);
    }
    if (!line.empty() && line != kIndent) line += ' ';
    line += clause;
  }
  if (!line.empty() && line != kIndent) lines.push_back(std::move(line));
  return lines;
}

}  // namespace tres::render
