#pragma once
// The escape system's parameters, docs/model.md §9, with the report's values as defaults. Constant
// for a run. Internal units (ft, slug, lbf, s, rad); weights stay forces in lbf as the report
// gives them and are divided by g where a mass is needed.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tres/common/error.hpp"

#include "tres/sim/units.hpp"

namespace tres::sim {

enum class Ignition { deploy, timer };
/// Until when a strike decides a run (docs/model.md §10): the first box exit, or the run's end.
enum class JudgeHorizon { exit, end };
/// Where a body's drag acts (docs/model.md §4, §6): `cg`, the report's law at one point (no
/// aerodynamic damping of rotation), or `distributed`, four stations along the body [choice].
enum class AeroLaw { cg, distributed };

// One field a line, its comment the parameter table's entry: tests/sim/test_scenario_parameter_doc.cpp
// reads them, so the formatter leaves the struct as written.
// clang-format off
struct Parameters {
  // Towline (docs/model.md §5)
  double TL = 10.0;          ///< ft, towline length
  double DROPE = 0.07;       ///< ft, effective line diameter [choice]
  double TKL = 2800.0;       ///< lbf/ft, line stiffness (both strands)
  double TVL = 45.0;         ///< lbf/(ft/s), line damping
  double TBYO = 5.0;         ///< lbf, payout resistance
  double TBYD = 0.0;         ///< lbf/ft, payout resistance rate with length
  double CROPE = 1.2;        ///< line drag coefficient
  double WROPE = 0.0;        ///< lbf, line weight [choice]
  // Rocket (docs/model.md §4)
  double RL = 2.36;          ///< ft, rocket length
  double XLR = 1.2;          ///< ft, rocket CG to tie point, aft
  double WTR = 21.0;         ///< lbf, rocket weight at launch
  double DWTR = 15.5;        ///< lbf/s, propellant burn rate
  double ACDR1 = 0.086;      ///< ft^2, rocket end-on drag area
  double ACDR2 = 0.6;        ///< ft^2, rocket lateral drag area
  double ACDR3 = 0.6;        ///< ft^2, rocket lateral drag area
  double XJR1 = 0.007;       ///< slug ft^2, rocket axial moment of inertia [choice]
  double XJR2 = 0.06;        ///< slug ft^2, rocket central moment of inertia
  double XJR3 = 0.06;        ///< slug ft^2, rocket central moment of inertia
  double TBR = 0.5;          ///< s, burn time
  double TDB = 0.0;          ///< s, ignition delay after deployment
  Ignition ignition = Ignition::deploy;  ///< deploy (at deployment + TDB) or timer (at TRF)
  std::optional<double> TRF;  ///< s, timer ignition time, with ignition: timer
  double TTB = 0.03;         ///< s, thrust build-up time constant
  double TTD = 0.03;         ///< s, thrust tail-off time constant [choice]
  double LJTMAX = 2000.0;    ///< lbf, maximum thrust
  double RELEASE_FRACTION = 0.01;  ///< line released when the thrust falls to this fraction of LJTMAX [choice]
  AeroLaw ROCKET_AERO = AeroLaw::cg;  ///< rocket lateral drag at the CG (cg) or at four stations along it (distributed) [choice]
  // Crewman (docs/model.md §6)
  double WTM = 200.0;        ///< lbf, crewman with equipment
  double XJM1 = 8.0;         ///< slug ft^2, crewman moment about m1 (perpendicular)
  double XJM2 = 1.5;         ///< slug ft^2, crewman moment about m2 (axial)
  double XJM3 = 8.0;         ///< slug ft^2, crewman moment about m3 (perpendicular)
  double ACDM1 = 10.0;       ///< ft^2, crewman frontal drag area
  double ACDM2 = 1.2;        ///< ft^2, crewman head-on drag area
  double ACDM3 = 7.0;        ///< ft^2, crewman lateral drag area
  double HMH = 2.5;          ///< ft, crewman CG to head
  double HMF = 3.5;          ///< ft, crewman CG to feet
  double HMA = 0.5;          ///< ft, crewman CG to centre of pressure, toward the feet [choice]
  double XLM1 = 0.0;         ///< ft, harness forward of the crewman CG [choice]
  double XLM2 = 1.5;         ///< ft, harness above the crewman CG [choice]
  AeroLaw CREW_AERO = AeroLaw::cg;  ///< crewman frontal and lateral drag at the centre of pressure (cg) or at four stations along his body (distributed) [choice]
  // Seat, rail and launcher
  double GAMM = 7.0 * 0.017453292519943295;  ///< rad, seat-back rail aft of vertical
  double THARV = 77.0 * 0.017453292519943295;  ///< rad, launcher elevation above the aircraft's 1-3 plane
  double THARB = 0.0;        ///< rad, launcher bearing, positive to the right
  double VRL = 115.0;        ///< ft/s, catapult velocity
  double DR1 = -1.7;         ///< ft, rocket forward of the crewman, A axes
  double DR2 = 2.6;          ///< ft, rocket above the crewman, A axes
  double DR3 = 0.0;          ///< ft, rocket right of the crewman, A axes
  double CFR1C = 0.1;        ///< rail friction coefficient
  double WRO = 0.0;          ///< rad/s, rocket spin rate
  double HTSTR = 0.5;        ///< ft, fuselage structure above the seated CG
  // Run and judging
  double TMAX = 6.0;         ///< s, longest run
  double BOX_MARGIN = 10.0;  ///< ft, growth of the aircraft's bounding box [choice]
  double CREW_RADIUS = 0.75;  ///< ft, radius of the crewman's capsule [choice]
  double CLEAR_MARGIN = 0.0;  ///< ft, least clearance that counts as clear [choice]
  double CHIMNEY_HEIGHT = 6.0;  ///< ft, height of the egress chimney above HTSTR [choice]
  JudgeHorizon JUDGE_HORIZON = JudgeHorizon::exit;  ///< strikes decide until the first box exit (exit) or to the run's end (end) [choice]
  double SNATCH_WINDOW = 0.06;  ///< s, the snatch window after the line first comes taut [choice]
};
// clang-format on

/// One row of the parameter table: how a numeric field is named, read, checked and shown.
struct ParameterInfo {
  std::string_view name;
  double Parameters::*field;  ///< nullptr for the non-numeric `ignition` and optional TRF
  FieldUnit unit;             ///< dimension and the unit of a bare number (the table's)
  std::string_view meaning;
  bool choice;         ///< marked [choice] in docs/model.md: filled in where the report is silent
  double min, max;     ///< allowed range, in the bare unit
  bool min_exclusive;  ///< min itself is not allowed
};

/// Every numeric parameter of docs/model.md §9 in the table's order (TRF, ignition, JUDGE_HORIZON,
/// ROCKET_AERO and CREW_AERO excluded: they are handled by name). The one parameter table: the
/// field comments above, `tres params` and the checks (parameter_problem, validate()) all come
/// from it; tests/sim/test_scenario_parameter_doc.cpp fails when a comment disagrees with it.
[[nodiscard]] std::span<const ParameterInfo> parameter_table();
[[nodiscard]] const ParameterInfo* find_parameter(std::string_view name);

/// One of the parameters read by name, not as a number of the table: a mode, an optional time
/// or a choice of law, as `tres params` shows it.
struct NamedParameterInfo {
  std::string_view name;
  std::string_view default_text;  ///< "deploy", "-" (none)
  std::string_view unit;          ///< of a number, or ""
  std::string_view meaning;
  bool choice;  ///< marked [choice] in docs/model.md
};

/// ignition, TRF, JUDGE_HORIZON, ROCKET_AERO and CREW_AERO, in `tres params` order.
[[nodiscard]] std::span<const NamedParameterInfo> named_parameter_table();

/// `cg` or `distributed`, as written in files and shown by `tres params`.
[[nodiscard]] const char* to_string(AeroLaw law);

/// What is wrong with `value` (internal units) as the parameter `info`: empty when it is finite and
/// within [min, max] of the table (min itself excluded when min_exclusive), else the text a file,
/// a --set and validate() all give ("-3 lb is out of range; expected above 0 lb and at most ...").
[[nodiscard]] std::string parameter_problem(const ParameterInfo& info, double value);

/// Cross-field checks (mass stays positive through the burn, TL beyond the initial tie-point
/// distance, timer ignition given its time and before TMAX): every one that fails, each naming
/// its field ("TL").
[[nodiscard]] std::vector<tres::Problem> consistency_problems(const Parameters& p);
/// The first of consistency_problems() as "FIELD: message", or an empty string.
[[nodiscard]] std::string check_consistency(const Parameters& p);

/// The distance between the line's tie points at launch (docs/model.md §5: TL must exceed it).
[[nodiscard]] double initial_tie_distance_ft(const Parameters& p);

}  // namespace tres::sim
