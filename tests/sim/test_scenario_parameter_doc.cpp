// The parameter table is written once (sim/src/parameters.cpp: parameter_table() and
// named_parameter_table()); `tres params` and the checks read it, and this test holds the
// field comments of sim/include/tres/sim/parameters.hpp to it, so that the header's
// documentation cannot disagree with the table again (XJR1's [choice] mark once did).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "tres/sim/parameters.hpp"

namespace tres::sim {
namespace {

/// The internal unit of a field whose bare unit (the table's) is `bare`: angles in rad, weights in lbf.
std::string internal_unit(const ParameterInfo& info) {
  const std::string bare(info.unit.bare_unit);
  if (bare == "deg") return "rad";
  if (bare == "deg/s") return "rad/s";
  if (bare == "lb") return "lbf";
  if (bare == "lb/s") return "lbf/s";
  return bare;
}

std::string expected_comment(std::string_view unit, std::string_view meaning, bool choice) {
  std::string c = unit.empty() ? "" : std::string(unit) + ", ";
  c += meaning;
  if (choice) c += " [choice]";
  return c;
}

TEST(ParameterDoc, EveryFieldCommentIsTheTablesEntry) {
  std::ifstream in(std::string(TRES_SOURCE_DIR) + "/sim/include/tres/sim/parameters.hpp");
  ASSERT_TRUE(in) << "parameters.hpp not found";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto begin = text.find("struct Parameters {");
  const auto end = text.find("};", begin);
  ASSERT_NE(begin, std::string::npos);
  std::istringstream body(text.substr(begin, end - begin));
  const std::regex field(
      R"(^\s*(?:double|Ignition|AeroLaw|JudgeHorizon|std::optional<double>)\s+(\w+)[^;]*;\s*///<\s*(.*?)\s*$)");
  std::set<std::string> seen;
  std::size_t numeric_index = 0;
  std::string line;
  while (std::getline(body, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, field)) continue;
    const std::string name = m[1], comment = m[2];
    seen.insert(name);
    if (const ParameterInfo* info = find_parameter(name)) {
      EXPECT_EQ(comment, expected_comment(internal_unit(*info), info->meaning, info->choice)) << name;
      // The table's order is the header's (docs/model.md §9's order, `tres params`).
      ASSERT_LT(numeric_index, parameter_table().size());
      EXPECT_EQ(parameter_table()[numeric_index].name, name);
      ++numeric_index;
      continue;
    }
    bool found = false;
    for (const auto& named : named_parameter_table()) {
      if (named.name != name) continue;
      found = true;
      EXPECT_EQ(comment, expected_comment(named.unit, named.meaning, named.choice)) << name;
    }
    EXPECT_TRUE(found) << name << ": a field of Parameters in neither parameter table";
  }
  EXPECT_EQ(numeric_index, parameter_table().size()) << "a table entry without its field comment";
  for (const auto& named : named_parameter_table()) EXPECT_TRUE(seen.count(std::string(named.name))) << named.name;
}

TEST(ParameterDoc, ChoiceMarksFollowTheModelDocument) {
  // docs/model.md §9: the rocket's inertia held constant is a choice (it once lacked its mark
  // in the header but had it in `tres params`).
  ASSERT_NE(find_parameter("XJR1"), nullptr);
  EXPECT_TRUE(find_parameter("XJR1")->choice);
}

}  // namespace
}  // namespace tres::sim
