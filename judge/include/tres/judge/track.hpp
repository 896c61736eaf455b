#pragma once
// What the judgement reads of a run: plain samples, no simulation internals. The simulation
// (or a reader of history.csv) fills a Track; the judge functions only read it.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tres/model/body.hpp"

namespace tres::judge {

/// One instant of a run, everything relative to the aircraft, in aircraft axes A (ft), except
/// where a name says E.
struct PoseSample {
  double t_s = 0.0;
  Eigen::Vector3d p_AM_A = Eigen::Vector3d::Zero();          ///< crewman CG relative to the aircraft point
  Eigen::Quaterniond q_AM = Eigen::Quaterniond::Identity();  ///< crewman axes -> A
  Eigen::Vector3d p_AR_A = Eigen::Vector3d::Zero();          ///< rocket CG relative to the aircraft point
  Eigen::Quaterniond q_AR = Eigen::Quaterniond::Identity();  ///< rocket axes -> A
  Eigen::Quaterniond q_EA = Eigen::Quaterniond::Identity();  ///< aircraft axes -> E (attitude)
  Eigen::Vector3d v_EM_E = Eigen::Vector3d::Zero();          ///< crewman CG velocity in E (DPM), ft/s
  bool line_attached = true;                                 ///< paying out or deployed (not released)
  double tension_lbf = 0.0;                                  ///< TENSION
  double gmm2_g = 0.0;                                       ///< specific force along foot-to-head, g
  Eigen::Vector3d gmm_g = Eigen::Vector3d::Zero();           ///< GMM1..3, g
  double gees_g = 0.0;                                       ///< GEES, g
};

/// The bodies' sizes (tres/model/body.hpp: HMH, HMF, CREW_RADIUS, XLM1, XLM2, RL, XLR, HTSTR, GAMM;
/// the judge's capsule for the rocket is RL long, centred on its CG) and the two margins of the
/// judgement (docs/model.md §9 names in comments).
struct BodySizes : model::BodySizes {
  double box_margin_ft = 10.0;   ///< BOX_MARGIN
  double clear_margin_ft = 0.0;  ///< CLEAR_MARGIN
};

/// The line's end points in A axes (docs/model.md §5): the rocket's tie point and the harness of
/// tres/model/body.hpp, placed by the bodies' attitudes q_AR and q_AM.
[[nodiscard]] inline Eigen::Vector3d tie_point_A(const Eigen::Vector3d& p_AR_A, const Eigen::Quaterniond& q_AR,
                                                 const BodySizes& sizes) {
  return model::tie_point(p_AR_A, q_AR * Eigen::Vector3d::UnitX(), sizes);
}
[[nodiscard]] inline Eigen::Vector3d harness_point_A(const Eigen::Vector3d& p_AM_A, const Eigen::Quaterniond& q_AM,
                                                     const BodySizes& sizes) {
  return model::harness_point(p_AM_A, q_AM, sizes);
}

/// Until when a strike decides the run (docs/model.md §10 "Window"; JUDGE_HORIZON).
enum class Horizon { exit, end };

/// The judging rules that are parameters of a run (docs/model.md §9).
struct Rules {
  Horizon horizon = Horizon::exit;  ///< JUDGE_HORIZON
  double chimney_height_ft = 6.0;   ///< CHIMNEY_HEIGHT, above HTSTR
  double snatch_window_s = 0.06;    ///< SNATCH_WINDOW
  double thrust_rise_s = 0.03;      ///< TTB: the steady pull starts 3 TTB after ignition
};

struct Track {
  std::vector<PoseSample> samples;    ///< ordered by t_s; includes event instants
  std::optional<double> emergence_s;  ///< when he left the rail; none if never
  std::optional<double> release_s;    ///< when the line was released
  std::optional<double> deploy_s;     ///< the line's first taut instant (deployment)
  std::optional<double> ignition_s, burnout_s;
  std::optional<double> box_exit_s;  ///< his CG first leaving the grown box (the simulation's event)
  double rail_travel_max_ft = 0.0;   ///< largest S reached on the rail
};

}  // namespace tres::judge
