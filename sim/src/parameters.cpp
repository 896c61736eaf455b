#include "tres/sim/parameters.hpp"

#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "input_checks.hpp"
#include "tres/sim/crewman.hpp"
#include "tres/sim/rocket.hpp"

namespace tres::sim {
namespace {
using P = Parameters;

constexpr FieldUnit kFt{dim::length, "ft"};
constexpr FieldUnit kFt2{dim::area, "ft^2"};
constexpr FieldUnit kLbfW{dim::force, "lb", true};
constexpr FieldUnit kLbf{dim::force, "lbf"};
constexpr FieldUnit kS{dim::time, "s"};
constexpr FieldUnit kDeg{dim::angle, "deg"};
constexpr FieldUnit kInertia{dim::inertia, "slug ft^2"};
constexpr FieldUnit kOne{dim::none, ""};

// The table of docs/model.md §9, in its order. Ranges are physical sanity bounds: a value outside
// is a user's mistake (a negative mass, a rate above 10,000 deg/s), not a model limit.
const std::array kTable{
    ParameterInfo{"TL", &P::TL, kFt, "towline length", false, 0.0, 1000.0, true},
    ParameterInfo{"DROPE", &P::DROPE, kFt, "effective line diameter", true, 0.0, 1.0, false},
    ParameterInfo{"TKL", &P::TKL, {dim::stiffness, "lbf/ft"}, "line stiffness (both strands)", false, 0.0, 1e7, true},
    ParameterInfo{"TVL", &P::TVL, {dim::damping, "lbf/(ft/s)"}, "line damping", false, 0.0, 1e6, false},
    ParameterInfo{"TBYO", &P::TBYO, kLbf, "payout resistance", false, 0.0, 1e5, false},
    ParameterInfo{
        "TBYD", &P::TBYD, {dim::stiffness, "lbf/ft"}, "payout resistance rate with length", false, 0.0, 1e5, false},
    ParameterInfo{"CROPE", &P::CROPE, kOne, "line drag coefficient", false, 0.0, 10.0, false},
    ParameterInfo{"WROPE", &P::WROPE, kLbfW, "line weight", true, 0.0, 100.0, false},
    ParameterInfo{"RL", &P::RL, kFt, "rocket length", false, 0.0, 50.0, true},
    ParameterInfo{"XLR", &P::XLR, kFt, "rocket CG to tie point, aft", false, 0.0, 50.0, false},
    ParameterInfo{"WTR", &P::WTR, kLbfW, "rocket weight at launch", false, 0.0, 1e4, true},
    ParameterInfo{"DWTR", &P::DWTR, {dim::force_rate, "lb/s", true}, "propellant burn rate", false, 0.0, 1e4, false},
    ParameterInfo{"ACDR1", &P::ACDR1, kFt2, "rocket end-on drag area", false, 0.0, 100.0, false},
    ParameterInfo{"ACDR2", &P::ACDR2, kFt2, "rocket lateral drag area", false, 0.0, 100.0, false},
    ParameterInfo{"ACDR3", &P::ACDR3, kFt2, "rocket lateral drag area", false, 0.0, 100.0, false},
    ParameterInfo{"XJR1", &P::XJR1, kInertia, "rocket axial moment of inertia", true, 0.0, 1e4, true},
    ParameterInfo{"XJR2", &P::XJR2, kInertia, "rocket central moment of inertia", false, 0.0, 1e4, true},
    ParameterInfo{"XJR3", &P::XJR3, kInertia, "rocket central moment of inertia", false, 0.0, 1e4, true},
    ParameterInfo{"TBR", &P::TBR, kS, "burn time", false, 0.0, 60.0, true},
    ParameterInfo{"TDB", &P::TDB, kS, "ignition delay after deployment", false, 0.0, 60.0, false},
    ParameterInfo{"TTB", &P::TTB, kS, "thrust build-up time constant", false, 0.0, 10.0, true},
    ParameterInfo{"TTD", &P::TTD, kS, "thrust tail-off time constant", true, 0.0, 10.0, true},
    ParameterInfo{"LJTMAX", &P::LJTMAX, kLbf, "maximum thrust", false, 0.0, 1e6, false},
    ParameterInfo{"RELEASE_FRACTION", &P::RELEASE_FRACTION, kOne,
                  "line released when the thrust falls to this fraction of LJTMAX", true, 0.0, 1.0, true},
    ParameterInfo{"WTM", &P::WTM, kLbfW, "crewman with equipment", false, 0.0, 2000.0, true},
    ParameterInfo{"XJM1", &P::XJM1, kInertia, "crewman moment about m1 (perpendicular)", false, 0.0, 1e4, true},
    ParameterInfo{"XJM2", &P::XJM2, kInertia, "crewman moment about m2 (axial)", false, 0.0, 1e4, true},
    ParameterInfo{"XJM3", &P::XJM3, kInertia, "crewman moment about m3 (perpendicular)", false, 0.0, 1e4, true},
    ParameterInfo{"ACDM1", &P::ACDM1, kFt2, "crewman frontal drag area", false, 0.0, 1000.0, false},
    ParameterInfo{"ACDM2", &P::ACDM2, kFt2, "crewman head-on drag area", false, 0.0, 1000.0, false},
    ParameterInfo{"ACDM3", &P::ACDM3, kFt2, "crewman lateral drag area", false, 0.0, 1000.0, false},
    ParameterInfo{"HMH", &P::HMH, kFt, "crewman CG to head", false, 0.0, 20.0, true},
    ParameterInfo{"HMF", &P::HMF, kFt, "crewman CG to feet", false, 0.0, 20.0, true},
    ParameterInfo{"HMA", &P::HMA, kFt, "crewman CG to centre of pressure, toward the feet", true, -20.0, 20.0, false},
    ParameterInfo{"XLM1", &P::XLM1, kFt, "harness forward of the crewman CG", true, -20.0, 20.0, false},
    ParameterInfo{"XLM2", &P::XLM2, kFt, "harness above the crewman CG", true, -20.0, 20.0, false},
    ParameterInfo{"GAMM", &P::GAMM, kDeg, "seat-back rail aft of vertical", false, -80.0, 80.0, false},
    ParameterInfo{"THARV", &P::THARV, kDeg, "launcher elevation above the aircraft's 1-3 plane", false, -90.0, 90.0,
                  false},
    ParameterInfo{"THARB", &P::THARB, kDeg, "launcher bearing, positive to the right", false, -180.0, 180.0, false},
    ParameterInfo{"VRL", &P::VRL, {dim::speed, "ft/s"}, "catapult velocity", false, 0.0, 5000.0, false},
    ParameterInfo{"DR1", &P::DR1, kFt, "rocket forward of the crewman, A axes", false, -100.0, 100.0, false},
    ParameterInfo{"DR2", &P::DR2, kFt, "rocket above the crewman, A axes", false, -100.0, 100.0, false},
    ParameterInfo{"DR3", &P::DR3, kFt, "rocket right of the crewman, A axes", false, -100.0, 100.0, false},
    ParameterInfo{"CFR1C", &P::CFR1C, kOne, "rail friction coefficient", false, 0.0, 5.0, false},
    ParameterInfo{"WRO", &P::WRO, {dim::angular_rate, "deg/s"}, "rocket spin rate", false, -10000.0, 10000.0, false},
    ParameterInfo{"HTSTR", &P::HTSTR, kFt, "fuselage structure above the seated CG", false, 0.0, 20.0, false},
    ParameterInfo{"TMAX", &P::TMAX, kS, "longest run", false, 0.0, 600.0, true},
    ParameterInfo{"BOX_MARGIN", &P::BOX_MARGIN, kFt, "growth of the aircraft's bounding box", true, 0.0, 1000.0, false},
    ParameterInfo{"CREW_RADIUS", &P::CREW_RADIUS, kFt, "radius of the crewman's capsule", true, 0.0, 10.0, true},
    ParameterInfo{"CLEAR_MARGIN", &P::CLEAR_MARGIN, kFt, "least clearance that counts as clear", true, -10.0, 100.0,
                  false},
    ParameterInfo{"CHIMNEY_HEIGHT", &P::CHIMNEY_HEIGHT, kFt, "height of the egress chimney above HTSTR", true, 0.0,
                  20.0, true},
    ParameterInfo{"SNATCH_WINDOW", &P::SNATCH_WINDOW, kS, "the snatch window after the line first comes taut", true,
                  0.0, 0.5, true},
};

const std::array kNamedTable{
    NamedParameterInfo{"ignition", "deploy", "", "deploy (at deployment + TDB) or timer (at TRF)", false},
    NamedParameterInfo{"TRF", "-", "s", "timer ignition time, with ignition: timer", false},
    NamedParameterInfo{"JUDGE_HORIZON", "exit", "",
                       "strikes decide until the first box exit (exit) or to the run's end (end)", true},
    NamedParameterInfo{"ROCKET_AERO", "cg", "",
                       "rocket lateral drag at the CG (cg) or at four stations along it (distributed)", true},
    NamedParameterInfo{"CREW_AERO", "cg", "",
                       "crewman frontal and lateral drag at the centre of pressure (cg) or at four stations along his "
                       "body (distributed)",
                       true},
};
}  // namespace

std::span<const ParameterInfo> parameter_table() { return kTable; }
std::span<const NamedParameterInfo> named_parameter_table() { return kNamedTable; }

const ParameterInfo* find_parameter(std::string_view name) {
  for (const auto& info : kTable)
    if (info.name == name) return &info;
  return nullptr;
}

const char* to_string(AeroLaw law) { return law == AeroLaw::cg ? "cg" : "distributed"; }

double initial_tie_distance_ft(const Parameters& p) {
  const Eigen::Vector3d tie_R = rocket_launch_cg_A(p) - p.XLR * launcher_axis_A(p);
  const Eigen::Vector3d tie_M = seated_harness_A(p);
  return (tie_R - tie_M).norm();
}

std::string parameter_problem(const ParameterInfo& info, double value) {
  return checks::range_problem(value / bare_scale(info.unit), info.min, info.max, info.min_exclusive,
                               info.unit.bare_unit);
}

std::vector<tres::Problem> consistency_problems(const Parameters& p) {
  std::vector<tres::Problem> out;
  if (p.DWTR * p.TBR >= p.WTR)
    out.push_back({"DWTR", fmt::format("burning {} lb/s for TBR = {} s consumes the whole rocket weight WTR = {} lb; "
                                       "expected DWTR * TBR < WTR",
                                       p.DWTR, p.TBR, p.WTR)});
  const double d0 = initial_tie_distance_ft(p);
  if (p.TL <= d0)
    out.push_back({"TL", fmt::format("{} ft is not greater than the initial distance between the tie points, "
                                     "{:.3f} ft; expected a longer line",
                                     p.TL, d0)});
  if (p.ignition == Ignition::timer && !p.TRF)
    out.push_back({"TRF", "ignition is 'timer' but no TRF (the timer ignition time) is given"});
  if (p.ignition == Ignition::timer && p.TRF && *p.TRF > p.TMAX)
    out.push_back({"TRF", fmt::format("{} s is after TMAX = {} s; the rocket would never ignite", *p.TRF, p.TMAX)});
  return out;
}

std::string check_consistency(const Parameters& p) {
  const std::vector<tres::Problem> problems = consistency_problems(p);
  return problems.empty() ? std::string() : problems.front().field + ": " + problems.front().message;
}

}  // namespace tres::sim
