// The parameter table is written once (sim/src/parameters.cpp: parameter_table() and
// named_parameter_table()); `tres params` and the checks read it, and this test holds the
// field comments of sim/include/tres/sim/parameters.hpp to it, so that the header's
// documentation cannot disagree with the table again (XJR1's [choice] mark once did).
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "tres/common/verify.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sim/scenario.hpp"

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

/// A file of the source tree, "" when it cannot be read (each test asserts it found something).
std::string read_source(const std::string& relative) {
  return tres::read_bytes_if_any(std::string(TRES_SOURCE_DIR) + "/" + relative).value_or("");
}

std::string expected_comment(std::string_view unit, std::string_view meaning, bool choice) {
  std::string c = unit.empty() ? "" : std::string(unit) + ", ";
  c += meaning;
  if (choice) c += " [choice]";
  return c;
}

TEST(ParameterDoc, EveryFieldCommentIsTheTablesEntry) {
  const std::string text = read_source("sim/include/tres/sim/parameters.hpp");
  ASSERT_FALSE(text.empty()) << "parameters.hpp not found";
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

/// A number as docs/scenario-format.md writes it: shortest form, U+2212 for the minus.
std::string doc_number(double v) {
  const std::string t = fmt::format("{:g}", std::abs(v));
  return v < 0 ? "\u2212" + t : t;
}

// The aircraft fields' table (sim::aircraft_fields(), which the reader and --set check with)
// is the one docs/scenario-format.md's `aircraft` table and its output table state: each row's
// unit is the table's and its "allowed" column starts with the table's range.
TEST(AircraftFieldDoc, EveryRangeInTheFormatDocumentIsTheTables) {
  const std::string doc = read_source("docs/scenario-format.md");
  ASSERT_FALSE(doc.empty()) << "docs/scenario-format.md not found";
  ASSERT_FALSE(aircraft_fields().empty());
  for (const AircraftField& f : aircraft_fields()) {
    SCOPED_TRACE(std::string(f.name));
    const std::string start = fmt::format("| `{}` | ", f.name);
    const auto at = doc.find(start);
    ASSERT_NE(at, std::string::npos) << "no row for the field";
    const std::string row = doc.substr(at, doc.find('\n', at) - at);
    std::vector<std::string> cells;
    for (std::size_t b = 1, e; (e = row.find('|', b)) != std::string::npos; b = e + 1) {
      std::string c = row.substr(b, e - b);
      c.erase(0, c.find_first_not_of(' '));
      c.erase(c.find_last_not_of(' ') + 1);
      cells.push_back(c);
    }
    ASSERT_EQ(cells.size(), 4U) << row;
    EXPECT_EQ(cells[2], f.range_unit) << row;
    const std::string range = f.lo_exclusive
                                  ? fmt::format("{} < {} \u2264 {}", doc_number(f.lo), f.name, doc_number(f.hi))
                                  : fmt::format("{} to {}", doc_number(f.lo), doc_number(f.hi));
    EXPECT_TRUE(cells[3].starts_with(range)) << "the document says '" << cells[3] << "', the table " << range;
  }
}

bool is_parameter(std::string_view name) {
  if (find_parameter(name) != nullptr) return true;
  for (const auto& named : named_parameter_table())
    if (named.name == name) return true;
  return false;
}

// And every name a setting takes besides the parameters is in the document's list of overrides.
TEST(AircraftFieldDoc, EverySettableFieldIsListedUnderOverrides) {
  const std::string doc = read_source("docs/scenario-format.md");
  const auto begin = doc.find("## Overrides");
  ASSERT_NE(begin, std::string::npos);
  const std::string section = doc.substr(begin, doc.find("\n## ", begin + 1) - begin);
  for (const SettableField& f : settable_fields()) {
    const std::string name(f.name);
    if (name.starts_with("WA")) {
      EXPECT_NE(section.find("`WA1..WA3`"), std::string::npos);
    } else if (name.starts_with("DVA")) {
      EXPECT_NE(section.find("`DVA1..DVA3`"), std::string::npos);
    } else if (!is_parameter(name)) {  // a parameter (TRF) is "any parameter name above"
      EXPECT_NE(section.find("`" + name + "`"), std::string::npos) << name;
    }
  }
}

}  // namespace
}  // namespace tres::sim
