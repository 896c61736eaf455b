#pragma once
// The one place that turns a history row into a scene (docs/style.md §5): for the sheets, where the
// crewman's head, feet and chest and the rocket's nose and tail are, in aircraft axes A, ft
// (docs/model.md §2, §8); for the animation, a plain scene description (objects with transforms and
// colours, lines, camera, HUD text) that the GL code draws without knowing what a run is.
//   R_EA = Ry(-THAB) Rz(THAV) Rx(THAR);  R_AM = R_EA^T R_EM (R_EM from QM), R_AR = R_EA^T R_ER.
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tres/model/body.hpp"
#include "tres/render/draw_list.hpp"
#include "tres/render/run_data.hpp"
#include "tres/render/silhouette.hpp"

namespace tres::render {

/// The bodies' sizes (tres/model/body.hpp) and the two more numbers the pictures need, from
/// scenario.resolved.yaml (docs/model.md §9 defaults when absent).
struct BodySizes : model::BodySizes {
  double tl_ft = 10.0;         ///< TL, towline length (a deployed line shorter than this chord sags)
  double ljtmax_lbf = 2000.0;  ///< LJTMAX, maximum thrust (sizes the flame)
  [[nodiscard]] static BodySizes from(const Scenario& scenario);
};

struct ScenePose {
  double t_s = 0.0;
  Eigen::Vector3d p_AM_A, head_A, feet_A, m1_A;  ///< crewman CG, head, feet (points), chest axis (unit)
  Eigen::Vector3d p_AR_A, nose_A, tail_A;        ///< rocket CG, nose, tail (points)
};

class SceneTrack {
 public:
  /// The history columns a scene needs.
  static std::span<const model::Column> required_columns();
  /// Throws tres::InputError (via History::require) when a column is missing.
  SceneTrack(const History& history, const BodySizes& sizes);
  [[nodiscard]] ScenePose at_row(std::size_t row) const;
  /// The first row at or after t (the last row if t is past the end).
  [[nodiscard]] std::size_t row_at(double t_s) const;

 private:
  HistoryColumns columns_;
  BodySizes sizes_;
};

// ---------------------------------------------------------------------------------------------
// The animation's scene.

/// One instant of a run in the frames of docs/file-format.md: a history row, or an
/// interpolation between two rows (positions linear, attitudes slerped).
struct SceneState {
  double t_s = 0.0;
  Eigen::Vector3d p_EA_E = Eigen::Vector3d::Zero();          ///< PA: aircraft reference point, E, ft
  Eigen::Quaterniond q_EA = Eigen::Quaterniond::Identity();  ///< R_EA from THAV, THAB, THAR
  Eigen::Vector3d p_AM_A = Eigen::Vector3d::Zero();          ///< AMA: crewman CG, A, ft
  Eigen::Vector3d p_AR_A = Eigen::Vector3d::Zero();          ///< ARA: rocket CG, A, ft
  Eigen::Quaterniond q_EM = Eigen::Quaterniond::Identity();  ///< QM: R_EM
  Eigen::Quaterniond q_ER = Eigen::Quaterniond::Identity();  ///< QR: R_ER
  double thrust_lbf = 0.0;
  double gees = 0.0;                                       ///< g
  double s_ft = std::numeric_limits<double>::quiet_NaN();  ///< rail travel; NaN once free
  int line = 0;                                            ///< 0 paying out, 1 deployed, 2 released
  int crew = 0;                                            ///< 0 seated, 1 on the rail, 2 free

  [[nodiscard]] Eigen::Matrix3d R_AM() const { return q_EA.toRotationMatrix().transpose() * q_EM.toRotationMatrix(); }
  [[nodiscard]] Eigen::Matrix3d R_AR() const { return q_EA.toRotationMatrix().transpose() * q_ER.toRotationMatrix(); }
};

/// R_EA = Ry(-THAB) Rz(THAV) Rx(THAR), angles in degrees (docs/file-format.md): model::q_EA_from_angles.
[[nodiscard]] Eigen::Quaterniond aircraft_attitude(double thav_deg, double thab_deg, double thar_deg);

/// Samples a history at rows or at any instant. Discrete columns (LINE, CREW) and S hold the
/// earlier row's value between rows; everything else is interpolated.
class StateTrack {
 public:
  static std::span<const model::Column> required_columns();
  /// Throws tres::InputError naming history.csv when a column is missing or it has no rows.
  explicit StateTrack(const History& history);
  [[nodiscard]] SceneState at_row(std::size_t row) const;
  /// Clamped to the history's time span.
  [[nodiscard]] SceneState at(double t_s) const;
  [[nodiscard]] double t_first() const { return columns_[model::Column::T].front(); }
  [[nodiscard]] double t_last() const { return columns_[model::Column::T].back(); }
  /// The largest rail travel S in the history (0 when never on the rail).
  [[nodiscard]] double max_rail_travel_ft() const noexcept;

 private:
  HistoryColumns columns_;
};

/// "payout" (LINE 0), "rail" (deployed, crewman not yet free), "free" (deployed, free),
/// "coast" (line released).
[[nodiscard]] std::string_view phase_name(int line, int crew) noexcept;

/// A projection. Eye, target and up are in the scene's world axes W, ft.
struct SceneCamera {
  enum class Kind { kPerspective, kOrthographic } kind = Kind::kPerspective;
  Eigen::Vector3d eye_W = Eigen::Vector3d(0, 0, 10), target_W = Eigen::Vector3d::Zero(),
                  up_W = Eigen::Vector3d::UnitY();
  double fov_y_deg = 40.0;       ///< perspective: vertical field of view
  double half_height_ft = 20.0;  ///< orthographic: half the visible height
  double near_ft = 0.5, far_ft = 5000.0;

  /// World to camera (OpenGL convention: camera looks down its -z, y up).
  [[nodiscard]] Eigen::Isometry3d view() const;
  /// Camera to clip coordinates for a width/height aspect ratio.
  [[nodiscard]] Eigen::Matrix4d projection(double aspect) const;
  /// Where a world point lands in an image of width x height px: (x right, y down, pixel
  /// (i, j) centred on (i + 0.5, j + 0.5)) and its clip-space w; w <= 0 means behind the eye.
  [[nodiscard]] Eigen::Vector3d to_pixel(const Eigen::Vector3d& p_W, int width_px, int height_px) const;
};

/// A mesh of the library (scene_renderer.hpp) placed in the world: model axes (ft) to W.
struct SceneObject {
  std::string model, part;  ///< e.g. "aircraft" / "fin"; "flame" / "cone"
  Eigen::Affine3d model_to_W = Eigen::Affine3d::Identity();
  Eigen::Vector3f color{0.7F, 0.7F, 0.7F};  ///< linear RGB
  float alpha = 1.0F;                       ///< < 1: translucent, drawn after the opaque objects
  bool emissive = false;                    ///< not lit (the flame)
};

/// A polyline drawn `width_px` wide at its depth (rail, towline).
struct SceneLine {
  std::string name;
  std::vector<Eigen::Vector3d> points_W;
  double width_px = 3.0;                    ///< at 720 px image height; scaled with the height
  Eigen::Vector3f color{0.1F, 0.1F, 0.1F};  ///< linear RGB
  std::vector<Eigen::Vector3f> colors;      ///< per point (a fading trail); empty: `color` throughout
};

/// A mark at a point of the world: a small square at its depth (a trail's 0.1 s ticks), or, on
/// top of everything, a ring with a cross and a label (the strike's closest point).
struct SceneMarker {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double size_px = 5.0;                     ///< at 720 px image height; scaled with the height
  Eigen::Vector3f color{0.1F, 0.1F, 0.1F};  ///< linear RGB
  bool on_top = false;                      ///< a ring drawn over the scene (not depth-tested)
  std::string label;                        ///< beside an on-top ring
};

/// The run's events along the bottom of the 3-D view with a cursor at the current instant.
struct SceneTimeline {
  struct Mark {
    std::string label;
    double t_s = 0.0;
    Eigen::Vector3f color{0.85F, 0.85F, 0.85F};  ///< linear RGB (a strike red)
  };
  bool shown = false;
  double t0_s = 0.0, t1_s = 1.0;  ///< the bar's span
  double t_s = 0.0;               ///< the cursor
  std::vector<Mark> marks;
};

/// A small orthographic panel beside the 3-D view, drawn as the sheet draws its trajectory
/// views (plot.hpp axes, the aircraft's silhouette, the paths in the sheet's colours).
struct SceneInset {
  Rect frame_px;                                          ///< the data frame, px (ticks and labels outside it)
  double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;  ///< data range, ft (equal aspect by the caller)
  bool y_down = false;                                    ///< the top view: A3 increases downward
  std::string title, x_label, y_label;
  const std::vector<SilhouettePart>* silhouette = nullptr;  ///< owned by the caller, outlives the scene
  std::string tinted_part;                                  ///< a silhouette part drawn in `tint` (the highlight)
  Eigen::Vector3f tint{0.9F, 0.2F, 0.1F};
  struct Series {
    std::vector<Eigen::Vector2d> points;  ///< data coordinates
    Color color{};
    double width_px = 2.0;
    std::vector<double> fade;  ///< per point, 0 (background) to 1 (full colour); empty: 1
  };
  std::vector<Series> series;
  struct Dot {
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    double radius_px = 2.0;
    Color color{};
  };
  std::vector<Dot> dots;
};

/// 2-D text at a pixel anchor, drawn after the HUD (the sequence still's time labels and scale).
struct SceneLabel {
  std::string text;
  double x_px = 0.0, y_px = 0.0;  ///< anchor, px from the top left (to_pixel's x, y): x per `align`, y the text's top
  enum class Align { kLeft, kCenter, kRight } align = Align::kLeft;
  int size_px = 16;                         ///< not scaled with the image
  Eigen::Vector3f color{0.1F, 0.1F, 0.1F};  ///< linear RGB
  bool bold = false;
};

struct Scene {
  double t_s = 0.0;
  /// W: the aircraft axes A (origin at PA), or the earth axes E with the origin at the crewman's CG.
  enum class World { kAircraft, kEarth } world = World::kAircraft;
  SceneCamera camera;
  std::vector<SceneObject> objects;
  std::vector<SceneLine> lines;
  bool horizon = false;                                ///< sky above / ground below the horizontal through the eye
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitY();     ///< earth's up in W (E axis 2)
  Eigen::Vector3f background{0.86F, 0.88F, 0.90F};     ///< linear RGB, when there is no horizon
  std::vector<std::string> hud;                        ///< text lines, top left
  Eigen::Affine3d T_WA = Eigen::Affine3d::Identity();  ///< aircraft axes A to W (trails are A-fixed)
  std::vector<SceneMarker> markers;
  SceneTimeline timeline;
  /// Where the 3-D view goes, px; empty (the default): the whole image. The rest is background
  /// for the insets.
  Rect view_px{};
  Eigen::Vector3f inset_background{1.0F, 1.0F, 1.0F};  ///< linear RGB, behind the insets
  std::vector<SceneInset> insets;
  std::vector<SceneLabel> labels;  ///< drawn after the HUD

  [[nodiscard]] const SceneObject* find(std::string_view model, std::string_view part) const noexcept;
  [[nodiscard]] const SceneLine* find_line(std::string_view name) const noexcept;
};

/// A mesh to draw for each part of each model, with its colour (from the model file).
struct ScenePart {
  std::string model, part;
  Eigen::Vector3f color{0.7F, 0.7F, 0.7F};
  float alpha = 1.0F;
};

/// Everything constant over a run that the scene needs.
struct SceneSetup {
  BodySizes sizes;
  std::string title;                  ///< condition title for the HUD
  std::string verdict;                ///< the run's verdict for the HUD (hud_verdict()); "" for none
  std::vector<std::string> warnings;  ///< each drawn as "WARNING: ..." lines at the HUD's end (a damaged run)
  std::string camera = "aircraft";    ///< aircraft | chase | side | rear | top
  double rail_length_ft = 3.0;        ///< drawn rail, from the seated CG along u_A
  std::vector<ScenePart> parts;       ///< every part of "aircraft", "rocket" and "crewman" to draw
  // The model files' own sizes, to scale them to the run's RL, XLR, HMH and HMF.
  double rocket_model_tail_ft = -1.2, rocket_model_nose_ft = 1.16, rocket_model_tie_ft = -1.2;  ///< x, rocket axes
  double crewman_model_feet_ft = -3.5, crewman_model_head_ft = 2.5;                             ///< y, crewman axes

  [[nodiscard]] static std::span<const std::string_view> camera_names();
};

/// The HUD's verdict: "SUCCESS: " or "FAILURE: " (from outcome.success, when known) and the
/// judge's outcome line; "" when the run has not been judged.
[[nodiscard]] std::string hud_verdict(const Outcome& outcome);
/// The verdict broken into HUD lines of at most `max_chars` characters (UTF-8 code points) at
/// its "; " clauses (a clause longer than that gets a line of its own), the later lines indented.
[[nodiscard]] std::vector<std::string> hud_verdict_lines(std::string_view verdict, std::size_t max_chars = 60);

/// The rocket's tie point CG - XLR r1 and the harness CG + XLM1 m1 + XLM2 m2 (tres/model/body.hpp),
/// A axes, ft.
[[nodiscard]] Eigen::Vector3d tie_point_A(const SceneState& s, const BodySizes& sizes);
[[nodiscard]] Eigen::Vector3d harness_A(const SceneState& s, const BodySizes& sizes);

/// The scene of one instant, seen by setup.camera. Throws tres::InputError for an unknown camera.
[[nodiscard]] Scene build_scene(const SceneState& state, const SceneSetup& setup);

}  // namespace tres::render
