// Numbers: history CSVs on the base's time grid and JSON field by field, below and above the
// tolerances, with the place of the largest difference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/compare/json_diff.hpp"
#include "tres/compare/table_diff.hpp"

namespace tres::compare {
namespace {

/// A little history: T every 0.01 s to 1 s, PM1 linear in T (so interpolation is exact),
/// THRB crossing the +-180 wrap, LINE stepping at 0.5 s, S empty after 0.8 s.
std::string history(double pm1_bump = 0.0, int bump_row = -1, double extra_event_t = -1.0, double t_end = 1.0) {
  std::string s = "T,PM1,THRB,LINE,S\n";
  auto row = [&](double t, int r) {
    const double pm1 = 3.0 + 20.0 * t + (r == bump_row ? pm1_bump : 0.0);
    double thrb = 170.0 + 20.0 * t;  // 170 .. 190 -> written in (-180, 180]
    if (thrb > 180.0) thrb -= 360.0;
    const int line = t >= 0.5 ? 1 : 0;
    const std::string sc = t > 0.8 ? "" : fmt::format("{}", 4.0 * t);
    s += fmt::format("{},{},{},{},{}\n", t, pm1, thrb, line, sc);
  };
  const int n = static_cast<int>(std::lround(t_end / 0.01));
  for (int r = 0; r <= n; ++r) {
    const double t = r * 0.01;
    if (extra_event_t > t - 0.01 && extra_event_t < t && r > 0) row(extra_event_t, -2);
    row(t, r);
  }
  return s;
}

const ColumnDiff& column(const TableDiff& d, const std::string& name) {
  for (const auto& c : d.columns)
    if (c.column == name) return c;
  throw std::runtime_error("no column " + name);
}

TEST(ParseCsv, ReadsNumbersAndEmptyCells) {
  const Table t = parse_csv("T,S\n0,1.5\n0.1,\n", "h.csv");
  ASSERT_EQ(t.columns.size(), 2u);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.values[1][0], 1.5);
  EXPECT_TRUE(std::isnan(t.values[1][1]));
}

TEST(ParseCsv, BadCellNamesFileLineAndColumn) {
  try {
    (void)parse_csv("T,PM1\n0,1\n0.1,abc\n", "h.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "h.csv:3");
    EXPECT_EQ(e.field(), "PM1");
    EXPECT_NE(std::string(e.what()).find("'abc' is not a number"), std::string::npos);
  }
  EXPECT_THROW((void)parse_csv("T,PM1\n0\n", "h.csv"), InputError);
  EXPECT_THROW((void)parse_csv("T,PM1\n0,1,2\n", "h.csv"), InputError);
}

TEST(HistoryDiff, IdenticalHasNoDifference) {
  const Table a = parse_csv(history(), "a"), b = parse_csv(history(), "b");
  const TableDiff d = diff_tables(a, b);
  EXPECT_TRUE(d.on_time_grid);
  EXPECT_FALSE(d.changed());
  for (const auto& c : d.columns) EXPECT_EQ(c.max_abs, 0.0) << c.column;
}

TEST(HistoryDiff, BelowToleranceIsNoChangeAboveIsOneWithItsPlace) {
  const Table a = parse_csv(history(), "a");
  // PM1's default is 1e-6 ft + 1e-9 * |PM1|.
  const TableDiff below = diff_tables(a, parse_csv(history(5e-7, 40), "b"));
  EXPECT_FALSE(below.changed());
  EXPECT_NEAR(column(below, "PM1").max_abs, 5e-7, 1e-12);
  const TableDiff above = diff_tables(a, parse_csv(history(2e-5, 40), "b"));
  EXPECT_TRUE(above.changed());
  const ColumnDiff& c = column(above, "PM1");
  EXPECT_EQ(c.beyond, 1);
  EXPECT_NEAR(c.max_abs, 2e-5, 1e-12);
  EXPECT_NEAR(c.t, 0.4, 1e-12);
  EXPECT_EQ(c.row, 41);  // data row 41 = file line 42
  EXPECT_EQ(column(above, "THRB").beyond, 0);
  // An override: 1e-4 ft absolute makes it pass.
  EXPECT_FALSE(diff_tables(a, parse_csv(history(2e-5, 40), "b"), {{"PM1", {1e-4, 0.0}}}).changed());
}

TEST(HistoryDiff, AnExtraEventRowDoesNotMisalign) {
  // The new run has an event row at 0.4567 s: row by row everything after it would differ;
  // on the base's time grid nothing does (PM1 and THRB are linear in T, LINE is held).
  const Table a = parse_csv(history(), "a"), b = parse_csv(history(0.0, -1, 0.4567), "b");
  ASSERT_EQ(b.rows(), a.rows() + 1);
  const TableDiff d = diff_tables(a, b);
  EXPECT_FALSE(d.changed()) << column(d, "PM1").max_abs;
  EXPECT_LT(column(d, "PM1").max_abs, 1e-9);
}

TEST(HistoryDiff, AnglesAreDifferencedAcrossTheWrap) {
  const Table a = parse_csv("T,THRB\n0,179.9\n1,179.9\n", "a"), b = parse_csv("T,THRB\n0,-179.9\n1,-179.9\n", "b");
  const TableDiff d = diff_tables(a, b);
  EXPECT_NEAR(column(d, "THRB").max_abs, 0.2, 1e-9);
}

TEST(HistoryDiff, EmptyCellAgainstAValueIsAChange) {
  const Table a = parse_csv("T,S\n0,1\n1,\n", "a"), b = parse_csv("T,S\n0,1\n1,2\n", "b");
  const TableDiff d = diff_tables(a, b);
  EXPECT_TRUE(d.changed());
  EXPECT_TRUE(std::isinf(column(d, "S").max_abs));
}

TEST(HistoryDiff, EndTimeAndColumnsAddedOrRemoved) {
  const Table a = parse_csv(history(), "a"), b = parse_csv(history(0.0, -1, -1.0, 0.9), "b");
  const TableDiff d = diff_tables(a, b);
  EXPECT_TRUE(d.changed());
  ASSERT_EQ(d.problems.size(), 1u);
  EXPECT_NE(d.problems[0].find("ends at T = 0.9"), std::string::npos);
  const TableDiff cols = diff_tables(parse_csv("T,A,B\n0,1,2\n", "a"), parse_csv("T,A,C\n0,1,2\n", "b"));
  EXPECT_EQ(cols.removed_columns, std::vector<std::string>{"B"});
  EXPECT_EQ(cols.added_columns, std::vector<std::string>{"C"});
  EXPECT_TRUE(cols.changed());
}

TEST(HistoryDiff, TableWithoutTIsComparedRowByRow) {
  const TableDiff d = diff_tables(parse_csv("A\n1\n2\n", "a"), parse_csv("A\n1\n2.5\n", "b"));
  EXPECT_FALSE(d.on_time_grid);
  EXPECT_EQ(column(d, "A").row, 2);
  EXPECT_TRUE(d.changed());
}

TEST(DefaultTolerances, AsDocumented) {
  EXPECT_EQ(default_column_tolerance("PM1").abs, 1e-6);
  EXPECT_EQ(default_column_tolerance("PM1").rel, 1e-9);
  EXPECT_EQ(default_column_tolerance("THAV").abs, 1e-6);
  EXPECT_EQ(default_column_tolerance("LINE").abs, 0.0);
  EXPECT_EQ(default_column_tolerance("QR0").abs, 1e-9);
  EXPECT_EQ(default_column_tolerance("T").abs, 1e-9);
}

TEST(JsonDiff, SummaryFieldByField) {
  const auto base = nlohmann::json::parse(R"({"tres_version":"0.1.0","title":"Condition 1","extracted":true,
    "events":{"deploy":0.0901,"ground":null,"rail":[{"t":0.0,"event":"slip"},{"t":0.02,"event":"stick"}]},
    "outcome":{"clearance_ft":3.4,"dri":14.2}})");
  auto next = base;
  next["tres_version"] = "0.2.0";             // ignored
  next["events"]["deploy"] = 0.0901 + 1e-12;  // within 1e-9
  next["events"]["rail"][1]["t"] = 0.025;     // beyond
  next["extracted"] = false;                  // bool: exact
  next["outcome"].erase("dri");               // removed
  next["outcome"]["clear"] = true;            // added
  const JsonDiff d = diff_json(base, next);
  EXPECT_TRUE(d.changed());
  auto has = [&](const std::string& path) {
    return std::any_of(d.differences.begin(), d.differences.end(),
                       [&](const JsonDifference& x) { return x.path == path; });
  };
  auto find = [&](const std::string& path) -> const JsonDifference& {
    for (const auto& x : d.differences)
      if (x.path == path) return x;
    throw std::runtime_error("no difference at " + path);
  };
  EXPECT_FALSE(has("tres_version"));
  ASSERT_TRUE(has("events.deploy"));
  EXPECT_FALSE(find("events.deploy").beyond);
  ASSERT_TRUE(has("events.rail[1].t"));
  EXPECT_TRUE(find("events.rail[1].t").beyond);
  EXPECT_NEAR(find("events.rail[1].t").abs_diff, 0.005, 1e-12);
  ASSERT_TRUE(has("extracted"));
  EXPECT_EQ(find("extracted").base, "true");
  ASSERT_TRUE(has("outcome.dri"));
  EXPECT_EQ(find("outcome.dri").what, "removed");
  ASSERT_TRUE(has("outcome.clear"));
  EXPECT_EQ(find("outcome.clear").what, "added");
  EXPECT_EQ(d.differences.size(), 5u);
  // An override by leaf key or full path.
  JsonDiffOptions o;
  o.overrides["t"] = {0.01, 0.0};
  next["extracted"] = true;
  next["outcome"]["dri"] = 14.2;
  next["outcome"].erase("clear");
  EXPECT_FALSE(diff_json(base, next, o).changed());
  JsonDiffOptions p;
  p.overrides["events.rail[1].t"] = {0.01, 0.0};
  EXPECT_FALSE(diff_json(base, next, p).changed());
}

TEST(JsonDiff, TypeChangeAndStrings) {
  const JsonDiff d = diff_json(nlohmann::json::parse(R"({"a":"x","b":1,"c":[1,2]})"),
                               nlohmann::json::parse(R"({"a":"y","b":"1","c":[1]})"));
  ASSERT_EQ(d.differences.size(), 3u);
  EXPECT_EQ(d.differences[0].path, "a");
  EXPECT_EQ(d.differences[1].what, "type");
  EXPECT_EQ(d.differences[2].what, "length");
}

}  // namespace
}  // namespace tres::compare
