#include "option_fields.hpp"

#include <array>
#include <utility>

namespace tres::cli {
namespace {

// Library field (render::AnimationOptions, SheetOptions, SequenceOptions, SweepPlotOptions,
// report::ReportOptions, sweep's shard) -> the flag that sets it. One table for every command:
// a field means the same option wherever it appears.
constexpr std::array<std::pair<std::string_view, std::string_view>, 16> kFlags{{
    {"dpi", "--dpi"},
    {"fps", "--fps"},
    {"slowmo", "--slowmo"},
    {"size", "--size"},
    {"camera", "--camera"},
    {"window", "--window"},
    {"layout", "--layout"},
    {"t_start_s", "--start"},
    {"t_end_s", "--end"},
    {"jobs", "--jobs"},
    {"only", "--only"},
    {"animations", "--animations"},
    {"shard", "--shard"},
    {"x", "--x"},
    {"y", "--y"},
    {"panels", "--panels"},
}};

}  // namespace

std::string_view flag_for_field(std::string_view field) {
  for (const auto& [name, flag] : kFlags)
    if (name == field) return flag;
  return {};
}

std::string user_message(const InputError& e) {
  // A location given (a file, "--set") says where the input was: nothing to map.
  if (!e.where().empty()) return e.what();
  std::string out;
  for (const Problem& p : e.problems()) {
    if (!out.empty()) out += "; ";
    const std::string_view flag = flag_for_field(p.field);
    const std::string_view field = flag.empty() ? std::string_view(p.field) : flag;
    if (!field.empty()) out += std::string(field) + ": ";
    out += p.message;
  }
  return out;
}

void apply_set_options(sim::Scenario& s, std::span<const std::string> sets) {
  for (const std::string& text : sets) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set", text, "expected NAME=VALUE, e.g. --set THARV=63deg or --set \"airspeed=250 kt\"");
    sim::apply_setting(s, text.substr(0, eq), text.substr(eq + 1), "--set");
  }
}

sim::Scenario load_scenario_with_sets(const std::string& file, std::span<const std::string> sets) {
  sim::Scenario s = sim::load_scenario(file);
  apply_set_options(s, sets);
  return s;
}

}  // namespace tres::cli
