#include "tres/test_support/synthetic_run.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include <Eigen/Geometry>

#include "tres/common/atomic_file.hpp"
#include "tres/common/numfmt.hpp"
#include "tres/model/history_schema.hpp"

namespace tres::render {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The history's columns and units are the schema's (tres/model/history_schema.hpp): this writer
// stands in for the simulation, whose file format it must match.
constexpr auto& kColumns = model::kColumnNames;
constexpr auto& kUnits = model::kColumnUnits;

constexpr double kDeploy = 0.0901, kEmerge = 0.29, kBurnout = 0.59, kRelease = 0.73;

double wrap180(double deg) {
  double w = std::fmod(deg + 180.0, 360.0);
  if (w <= 0.0) w += 360.0;
  return w - 180.0;  // (-180, 180]
}

Eigen::Matrix3d R_EA_of(double psi, double theta, double phi) {
  // R_EA = Ry(-psi) Rz(theta) Rx(phi) (docs/file-format.md).
  return (Eigen::AngleAxisd(-psi, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// docs/aircraft.md's overall dimensions grown by BOX_MARGIN = 10 ft: the grown box, A axes, ft.
const Eigen::AlignedBox3d kGrownBox(Eigen::Vector3d(-34.85, -17.25, -35.0), Eigen::Vector3d(24.0, 16.5, 35.0));

}  // namespace

std::string synthetic_v2_outcome(double box_exit_s) {
  return fmt::format(R"({{"extracted": true, "clear": true, "success": true, "emergence_s": {0}, "rail_travel_ft": 4.12,
    "horizon": "exit", "window_end_s": {1},
    "clearance_ft": 0.5, "clearance_t_s": 0.3, "clearance_part": "fuselage", "clear_margin_ft": 0,
    "egress_s": 0.33, "egress_clearance_ft": 0.5,
    "miss_ft": 8.2, "miss_t_s": 0.36, "miss_part": "wing_left", "tail_clearance_ft": 31.04,
    "parts": {{"fin": {{"min_ft": 12.46, "t_s": 0.61}}, "tailplane_left": {{"min_ft": 14.25, "t_s": 0.66}},
      "tailplane_right": {{"min_ft": 14.75, "t_s": 0.665}}, "wing_left": {{"min_ft": 8.2, "t_s": 0.36}},
      "wing_right": {{"min_ft": 9.05, "t_s": 0.37}}, "fuselage": {{"min_ft": 0.5, "t_s": 0.3}}, "propeller": null}},
    "envelope_ft": 3.1, "envelope_t_s": 0.4, "inside_envelope": false,
    "recontact": {{"t_s": 1.05, "min_ft": -1.0, "part": "wing_left", "late_strike": true}},
    "rocket_clearance_ft": 1.9, "rocket_clearance_t_s": 0.05, "rocket_clearance_part": "fuselage",
    "line_clearance_ft": 0.8, "line_clearance_t_s": 0.2, "line_clearance_part": "fuselage", "line_fouled": false,
    "snatch": {{"t_s": 0.0901, "peak_g": 24.7, "peak_t_s": 0.095, "peak_tension_lbf": 5230, "dv_ft_s": 21.4}},
    "tow": {{"from_s": 0.18, "to_s": 0.59, "mean_gmm2_g": 9.1, "max_gmm2_g": 11.0, "max_gees": 11.4}},
    "axes": {{"gmm1": {{"max_g": 2.5, "max_t_s": 0.19, "min_g": -3.3, "min_t_s": 0.69}},
      "gmm2": {{"max_g": 20.0, "max_t_s": 0.19, "min_g": 0.2, "min_t_s": 1.2}},
      "gmm3": {{"max_g": 0.6, "max_t_s": 0.11, "min_g": -0.6, "min_t_s": 0.4}}}},
    "peak_gees": 20.1, "peak_gees_t_s": 0.19,
    "time_above": {{"gees": {{"10": 0.3, "15": 0.1, "20": 0.0}}, "gmm2": {{"10": 0.28, "15": 0.09, "20": 0.0}}}},
    "onset": {{"gees": {{"g_per_s": 410, "t_s": 0.1}}, "gmm1": {{"g_per_s": 60, "t_s": 0.1}},
      "gmm2": {{"g_per_s": 400, "t_s": 0.1}}, "gmm3": {{"g_per_s": 7, "t_s": 0.1}}}}, "onset_window_s": 0.01,
    "dri": 17.1, "dri_t_s": 0.2, "dri_above_18": false, "dri_rail": {{"dri": 16.8, "t_s": 0.2, "above_18": false}},
    "misalignment": {{"at_taut_deg": 12.3, "at_emergence_deg": 21.75, "aircraft_rotation_deg": null}},
    "text": "Extracted at 0.29 s; egress 0.33 s; miss 8.2 ft (wing_left at 0.36 s); tail +31 ft; snatch 24.7 g, pull 9.1 g; DRI 17.1; late STRIKE wing_left -1.0 ft at 1.05 s"}})",
                     kEmerge, box_exit_s);
}

void write_synthetic_run(const std::filesystem::path& dir, const SyntheticRun& run) {
  std::filesystem::create_directories(dir);
  std::string csv;
  for (std::size_t i = 0; i < std::size(kColumns); ++i) {
    if (i) csv += ',';
    csv += kColumns[i];
  }
  csv += '\n';
  const int n = static_cast<int>(std::lround(run.duration_s / run.dt_s));
  const double gamm = 7.0 * kDeg;
  std::vector<double> row;
  double box_exit_s = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k <= n; ++k) {
    const double t = k * run.dt_s;
    const double theta = run.pitch_deg * kDeg;
    const double phi_deg = run.roll_rate_deg_s * t;
    const Eigen::Matrix3d R_EA = R_EA_of(0.0, theta, phi_deg * kDeg);
    const Eigen::Vector3d p_A_E(run.speed_ft_s * std::cos(theta) * t, 10000.0 + run.speed_ft_s * std::sin(theta) * t,
                                0.0);
    const Eigen::Vector3d v_A_E(run.speed_ft_s * std::cos(theta), run.speed_ft_s * std::sin(theta), 0.0);
    // Crewman: up the rail, then a rising, aft-drifting arc.
    const double u = std::clamp((t - kDeploy) / (run.duration_s - kDeploy), 0.0, 1.0);
    const double rise = run.climb_ft * (1.0 - (1.0 - u) * (1.0 - u));
    const Eigen::Vector3d p_AM_A(-std::sin(gamm) * rise * 0.3 - run.drift_aft_ft * u * u, rise, 1.5 * u * u);
    if (std::isnan(box_exit_s) && !kGrownBox.contains(p_AM_A)) box_exit_s = t;
    const double tilt = gamm + 40.0 * kDeg * u;  // head tips aft as he goes
    const Eigen::Matrix3d R_AM = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Quaterniond q_EM(R_EA * R_AM);
    // Rocket: out along the launcher (77 deg) to the line length, then ahead of the crewman.
    const double launch = 77.0 * kDeg;
    const double towdir = launch + 25.0 * kDeg * u;
    const Eigen::Vector3d DR(-1.7, 2.6, 0.0);
    const Eigen::Vector3d harness = p_AM_A + R_AM * Eigen::Vector3d(0.0, 1.5, 0.0);
    Eigen::Vector3d p_AR_A;
    Eigen::Vector3d r1_A;
    if (t < kDeploy) {
      r1_A = {std::cos(launch), std::sin(launch), 0.0};
      p_AR_A = DR + 115.0 * t * r1_A;
    } else {
      r1_A = {std::cos(towdir), std::sin(towdir), 0.0};
      p_AR_A = harness + 11.2 * r1_A;
      if (t > kBurnout) p_AR_A.x() -= 40.0 * (t - kBurnout) * (t - kBurnout);
    }
    const Eigen::Vector3d r1_E = R_EA * r1_A;
    const Eigen::Quaterniond q_ER = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), r1_E);
    const Eigen::Vector3d p_M_E = p_A_E + R_EA * p_AM_A;
    const Eigen::Vector3d p_R_E = p_A_E + R_EA * p_AR_A;
    // Specific force: seated 1 g along the rail, a pulse on the rail, the burn, then near zero.
    double g2 = std::cos(gamm);
    if (t >= kDeploy && t < kEmerge) g2 = 1.0 + 19.0 * std::sin(std::numbers::pi * (t - kDeploy) / (kEmerge - kDeploy));
    if (t >= kEmerge && t < kBurnout) g2 = 9.0 + 2.0 * std::cos(30.0 * t);
    if (t >= kBurnout) g2 = 9.0 * std::exp(-(t - kBurnout) / 0.04) + 0.2;
    const double g1 = (t >= kDeploy ? 2.5 * std::sin(25.0 * t) : std::sin(gamm)) - (t >= kBurnout ? 0.8 : 0.0);
    const double g3 = t >= kDeploy ? 0.6 * std::sin(11.0 * t + 0.4) : 0.0;
    const double gees = std::sqrt(g1 * g1 + g2 * g2 + g3 * g3);
    const double gmmv = std::acos(std::clamp(g2 / gees, -1.0, 1.0)) / kDeg;
    const double gmmb = std::atan2(g3, g1) / kDeg;
    const double thrust = (t >= kDeploy && t < kBurnout)
                              ? 2000.0 * (1.0 - std::exp(-(t - kDeploy) / 0.03))
                              : (t >= kBurnout ? 2000.0 * std::exp(-(t - kBurnout) / 0.03) : 0.0);
    const double line = t < kDeploy ? 0.0 : (t < kRelease ? 1.0 : 2.0);
    const double crew = t < 0.1 ? 0.0 : (t < kEmerge ? 1.0 : 2.0);
    const double s = crew < 2.0 ? std::max(0.0, rise / std::cos(gamm)) : std::numeric_limits<double>::quiet_NaN();
    const double thrv = std::asin(std::clamp(r1_E.y(), -1.0, 1.0)) / kDeg;
    const double thrb = std::atan2(r1_E.z(), r1_E.x()) / kDeg;
    row = {t,
           p_A_E.x(),
           p_A_E.y(),
           p_A_E.z(),
           v_A_E.x(),
           v_A_E.y(),
           v_A_E.z(),
           run.pitch_deg,
           0.0,
           wrap180(phi_deg),
           run.roll_rate_deg_s,
           0.0,
           0.0,
           (harness - (p_AR_A - 1.2 * r1_A)).norm(),
           p_R_E.x(),
           p_R_E.y(),
           p_R_E.z(),
           v_A_E.x(),
           v_A_E.y() + 80.0,
           v_A_E.z(),
           thrv,
           thrb,
           0.0,
           0.0,
           20.0 * u,
           p_M_E.x(),
           p_M_E.y(),
           p_M_E.z(),
           v_A_E.x() - 20.0 * u,
           60.0 * (1.0 - u),
           0.0,
           0.0,
           0.0,
           40.0,
           p_AM_A.x(),
           p_AM_A.y(),
           p_AM_A.z(),
           g1,
           g2,
           g3,
           gees,
           gmmv,
           gmmb,
           p_AR_A.x(),
           p_AR_A.y(),
           p_AR_A.z(),
           line == 1.0 ? 0.9 * thrust : 0.0,
           thrust,
           s,
           line,
           crew,
           q_ER.w(),
           q_ER.x(),
           q_ER.y(),
           q_ER.z(),
           q_EM.w(),
           q_EM.x(),
           q_EM.y(),
           q_EM.z()};
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) csv += ',';
      if (std::isfinite(row[i])) append_shortest(csv, row[i]);
    }
    csv += '\n';
  }
  write_file_atomic(dir / "history.csv", csv);

  std::string units = fmt::format("{{\"format_version\": {}, \"units\": {{", run.format_version);
  for (std::size_t i = 0; i < std::size(kColumns); ++i) {
    units += fmt::format("{}\"{}\": \"{}\"", i ? ", " : "", kColumns[i], kUnits[i]);
  }
  write_file_atomic(dir / "history.units.json", units + "}}\n");

  const std::string box_exit = std::isnan(box_exit_s) ? "null" : shortest(box_exit_s);
  std::string outcome;
  if (run.with_outcome && run.format_version >= 2) {
    outcome = ",\n  \"outcome\": " + synthetic_v2_outcome(std::isnan(box_exit_s) ? run.duration_s : box_exit_s);
  } else if (run.with_outcome) {
    outcome =
        ",\n  \"outcome\": {\"extracted\": true, \"clear\": true, \"success\": true, \"text\": "
        "\"Extracted at 0.29 s; clear by 3.4 ft (fin at 0.61 s); peak 20.1 g at 0.19 s; DRI 14.2\"}";
  }
  write_file_atomic(dir / "summary.json", fmt::format(R"({{
  "format_version": {8},
  "tres_version": "0.1.0",
  "scenario_hash": "0123456789abcdef",
  "scenario_file": "condition-{0}.yaml",
  "title": "{1}",
  "meta": {{"condition": "{0}", "reconstruction": "synthetic test history"}},
  "events": {{"launch": 0, "deploy": {2}, "ignition": {2}, "emergence": {3}, "burnout": {4}, "release": {5},
    "apogee": null, "ground": null, "box_exit": {9}, "end": {6}, "rail": [], "line": []}},
  "end_reason": "tmax",
  "extracted": true{7}
}}
)",
                                                      run.condition, run.title, kDeploy, kEmerge, kBurnout, kRelease,
                                                      run.duration_s, outcome, run.format_version, box_exit));
  write_file_atomic(dir / "scenario.resolved.yaml",
                    fmt::format(R"(title: "{1}"
source: condition-{0}.yaml
meta: {{condition: "{0}", reconstruction: synthetic test history}}
aircraft:
  PA2: {{value: 10000, unit: ft}}
  DPA: {{value: [{2}, 0, 0], unit: ft/s}}
  THAV: {{value: {3}, unit: deg}}
  wind: {{value: [0, 0, 0], unit: ft/s}}
parameters:
  TL: {{value: 10, unit: ft, default: 10, changed: false, meaning: towline length}}
  THARV: {{value: {4}, unit: deg, default: 77, changed: {5}, meaning: launcher elevation}}
  HMH: {{value: 2.5, unit: ft, default: 2.5, changed: false, meaning: CG to head}}
  HMF: {{value: 3.5, unit: ft, default: 3.5, changed: false, meaning: CG to feet}}
  RL: {{value: 2.36, unit: ft, default: 2.36, changed: false, meaning: rocket length}}
  XLR: {{value: 1.2, unit: ft, default: 1.2, changed: false, meaning: rocket CG to tie point}}
  GAMM: {{value: 7, unit: deg, default: 7, changed: false, meaning: seat-back rail aft of vertical}}
  ignition: {{value: deploy, default: deploy, changed: false}}
output:
  dt: {{value: {6}, unit: s}}
)",
                                run.condition, run.title, run.speed_ft_s, run.pitch_deg, run.changed_tharv ? 63 : 77,
                                run.changed_tharv ? "true" : "false", run.dt_s));
}

}  // namespace tres::render
