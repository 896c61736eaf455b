#pragma once
// The libraries name the member of an options struct at fault ("dpi", "t_start_s"), never a
// command-line flag; the user typed a flag. This maps the one to the other where tres prints an
// error, and applies --set with the command line's own wording.
#include <span>
#include <string>
#include <string_view>

#include "tres/common/error.hpp"
#include "tres/sim/scenario.hpp"

namespace tres::cli {

/// The flag for an options-struct field ("dpi" -> "--dpi"), or empty when it is none of them.
[[nodiscard]] std::string_view flag_for_field(std::string_view field);

/// The error as the user sees it: what() with a library field given in place of a location (no
/// where) shown as its flag, "--dpi: 700 is out of range (50 to 600)".
[[nodiscard]] std::string user_message(const InputError& e);

/// Applies each --set NAME=VALUE in order, its errors at "--set".
void apply_set_options(sim::Scenario& s, std::span<const std::string> sets);

/// load_scenario(file) then apply_set_options(sets).
[[nodiscard]] sim::Scenario load_scenario_with_sets(const std::string& file, std::span<const std::string> sets);

}  // namespace tres::cli
