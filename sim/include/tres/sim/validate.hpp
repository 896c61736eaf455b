#pragma once
// Checking a run's inputs at the library boundary. A scenario file is checked as it is read
// (scenario.hpp); a caller who builds Parameters and AircraftMotion in code is checked here, by
// the same rules: every parameter within its range of the parameter table (docs/model.md §9),
// the cross-field rules of check_consistency, and an aircraft motion the model can follow
// (docs/model.md §3). simulate() calls validate() first and throws the problems as one
// tres::InputError (docs/scenario-format.md "Library use").
#include <vector>

#include "tres/common/error.hpp"
#include "tres/sim/aircraft.hpp"
#include "tres/sim/parameters.hpp"

namespace tres::sim {

/// One thing wrong with an input: the field ("WTM", "aircraft.table[2].T") and the text.
using Problem = tres::Problem;

/// Every problem of the parameters and the motion together: validate_parameters() then
/// validate_motion(). Empty when simulate() can run them.
[[nodiscard]] std::vector<Problem> validate(const Parameters& params, const AircraftMotion& aircraft);

/// Each numeric parameter finite and within its parameter_table() range (field: its name), TRF
/// within 0 to 600 s, the enumerations one of their values; and, only when all of those hold
/// (a NaN would make them say nothing), the cross-field rules of consistency_problems().
[[nodiscard]] std::vector<Problem> validate_parameters(const Parameters& params);

/// The motion (fields "aircraft.MEMBER"): altitude in (0, 60000] ft, finite velocity, wind and
/// angles (within +-90 deg pitch and +-360 deg heading and bank unless launch_R_EA, a rotation,
/// gives the attitude), a known interpolation, and a table of 1 to 100,000 rows, the first at
/// T = 0, times increasing, each value within a table cell's limits. Of the table only the first
/// bad row is reported ("aircraft.table[K].COLUMN", K from 0).
[[nodiscard]] std::vector<Problem> validate_motion(const AircraftMotion& aircraft);

/// The ejection instant T0 on a motion at table time 0 (aircraft.start, docs/model.md §3): the
/// motion's own problems if it has any, else at most one problem with field "aircraft.start":
/// T0 finite, 0 <= T0 < the last row's time (only 0 on a one-row table), a carry of bounded work
/// (README "Limits"), and the aircraft still in the air and at most 60,000 ft up at T0.
[[nodiscard]] std::vector<Problem> validate_start(const AircraftMotion& at_table_zero, double T0_s);

}  // namespace tres::sim
