#pragma once
// The checks a scenario file and validate() share, so that a value refused in a file and in a
// library caller's struct is refused by one rule with one text (docs/scenario-format.md).
// Internal to tres::sim.
#include <cstddef>
#include <string>
#include <string_view>

#include "tres/sim/constants.hpp"

namespace tres::sim::checks {

// Limits that keep a run's work bounded (README "Limits").
inline constexpr std::size_t kMaxTableRows = 100000;
inline constexpr double kMaxRate_deg_s = 10000.0;
inline constexpr double kMaxDVA_ft_s2 = 100.0 * kG0_ft_s2;
/// The atmosphere model's range (docs/model.md §3, §9 "Air density"): PA2 in (0, 60000] ft.
inline constexpr double kMaxAltitude_ft = 60000.0;

/// "" when v (in `unit`) is finite and within [lo, hi] (lo itself excluded when lo_exclusive);
/// otherwise "V UNIT is out of range; expected at least LO UNIT and at most HI UNIT".
[[nodiscard]] std::string range_problem(double v, double lo, double hi, bool lo_exclusive, std::string_view unit);

/// What is wrong with a table column's value (T, DVA1..DVA3, WA1..WA3; internal units), or "":
/// one text for a table cell, a column set as a constant and validate().
[[nodiscard]] std::string table_value_problem(std::string_view column, double v);

/// Row `row` (0-based) of a table at time t after a row at t_before: the first row must be at 0
/// and the times must increase. "" when they do.
[[nodiscard]] std::string table_time_problem(std::size_t row, double t_s, double t_before_s);

/// TRF, the timer ignition time, 0 to 600 s.
[[nodiscard]] std::string timer_problem(double TRF_s);

}  // namespace tres::sim::checks
