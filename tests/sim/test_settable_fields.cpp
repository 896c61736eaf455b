// The names a sweep may vary besides the parameters come from the scenario reader's own tables
// (sim::settable_fields): each is one that --set accepts, in the unit the sweep reads it in.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tres/common/error.hpp"
#include "tres/sim/scenario.hpp"

namespace {

using tres::sim::apply_setting;
using tres::sim::load_scenario;
using tres::sim::settable_fields;

TEST(SettableFields, TheReadersNamesInTheSweepsOrder) {
  std::vector<std::string> names;
  for (const auto& f : settable_fields()) names.emplace_back(f.name);
  const std::vector<std::string> expected = {
      "PA2", "airspeed", "flight_path_angle", "THAV", "THAB", "THAR", "WA1", "WA2", "WA3", "DVA1", "DVA2", "DVA3",
      "TRF", "start"};
  EXPECT_EQ(names, expected);
}

TEST(SettableFields, EachIsAcceptedBySetInItsUnit) {
  // A small value with the field's bare unit written out: accepted, and a unit of another
  // dimension refused naming the field.
  for (const auto& f : settable_fields()) {
    tres::sim::Scenario s = load_scenario(TRES_SOURCE_DIR "/report/conditions/condition-01.yaml");
    const std::string name(f.name);
    const std::string value = f.unit.bare_unit.empty() ? "0.1" : "0.1 " + std::string(f.unit.bare_unit);
    EXPECT_NO_THROW(apply_setting(s, name, value, "test")) << name << " = " << value;
    tres::sim::Scenario t = load_scenario(TRES_SOURCE_DIR "/report/conditions/condition-01.yaml");
    EXPECT_THROW(apply_setting(t, name, "0.1 lbf/ft^2", "test"), tres::InputError) << name;
  }
}

}  // namespace
