// The report's plan against docs/conditions.md: every run's result-sheet figure and flight-condition
// figure, and each flight-condition figure's conditions, hard-coded here from its tables
// (the list of figure captions, which docs/conditions.md calls authoritative).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "tres/common/error.hpp"
#include "tres/report/report.hpp"

namespace tres::report {
namespace {

struct Expected {
  const char* run;
  int figure;
  int conditions_figure;  // 0: none
  double THARV_deg;
  const char* reference;
};

// docs/conditions.md: "10-32 result sheets for conditions 1, 2, 3, 4, 5, 8, 9, 10, ..., 25 in that
// order", "33-40 result sheets for 1b, ..., 10b", the conditions table's figure column, and
// "What the report says came out".
constexpr Expected kRuns[] = {
    {"1", 10, 2, 77, "success"},   {"2", 11, 3, 77, "success"},  {"3", 12, 3, 77, "success"},
    {"4", 13, 3, 77, "success"},   {"5", 14, 3, 77, "success"},  {"8", 15, 4, 77, "failure"},
    {"9", 16, 4, 77, "failure"},   {"10", 17, 4, 77, "success"}, {"11", 18, 4, 77, "success"},
    {"12", 19, 5, 77, "success"},  {"13", 20, 5, 77, "success"}, {"14", 21, 5, 77, "success"},
    {"15", 22, 5, 77, "success"},  {"16", 23, 5, 77, "success"}, {"17", 24, 6, 77, "success"},
    {"18", 25, 7, 77, "success"},  {"19", 26, 8, 77, "success"}, {"20", 27, 9, 77, "success"},
    {"21", 28, 9, 77, "success"},  {"22", 29, 2, 77, "success"}, {"23", 30, 2, 77, "success"},
    {"24", 31, 0, 77, "success"},  {"25", 32, 0, 77, "success"}, {"1b", 33, 2, 63, "success"},
    {"2b", 34, 3, 63, "success"},  {"3b", 35, 3, 63, "success"}, {"4b", 36, 3, 63, "success"},
    {"5b", 37, 3, 63, "failure"},  {"8b", 38, 4, 63, "failure"}, {"9b", 39, 4, 63, "success"},
    {"10b", 40, 4, 63, "success"},
};

// docs/conditions.md "Figure numbers": 2: 1, 22, 23; 3: 2-5; 4: 8-11; 5: 12-16; 6: 17; 7: 18; 8: 19; 9: 20, 21.
const std::map<int, std::vector<std::string>> kConditionsFigures = {
    {2, {"1", "22", "23"}},
    {3, {"2", "3", "4", "5"}},
    {4, {"8", "9", "10", "11"}},
    {5, {"12", "13", "14", "15", "16"}},
    {6, {"17"}},
    {7, {"18"}},
    {8, {"19"}},
    {9, {"20", "21"}},
};

TEST(ReportPlan, RunsMatchConditionsMd) {
  const Plan plan = load_plan(default_conditions_dir());
  ASSERT_EQ(plan.runs.size(), std::size(kRuns));
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const auto& got = plan.runs[i];
    const auto& want = kRuns[i];
    SCOPED_TRACE(want.run);
    EXPECT_EQ(got.run, want.run);
    EXPECT_EQ(got.figure, want.figure);
    EXPECT_EQ(got.conditions_figure.value_or(0), want.conditions_figure);
    EXPECT_EQ(got.THARV_deg, want.THARV_deg);
    EXPECT_EQ(got.reference_outcome, want.reference);
    std::string cond = want.run;
    if (cond.back() == 'b') cond.pop_back();
    EXPECT_EQ(got.condition, cond);
    EXPECT_EQ(got.file, "condition-" + std::string(cond.size() == 1 ? "0" : "") + want.run + ".yaml");
  }
  EXPECT_NE(plan.reconstruction_note.find("reconstruction"), std::string::npos);
}

TEST(ReportPlan, ConditionsFiguresMatchConditionsMd) {
  const Plan plan = load_plan(default_conditions_dir());
  ASSERT_EQ(plan.conditions_figures.size(), kConditionsFigures.size());
  for (const auto& c : plan.conditions_figures) {
    ASSERT_TRUE(kConditionsFigures.count(c.figure)) << c.figure;
    EXPECT_EQ(c.conditions, kConditionsFigures.at(c.figure)) << "Fig. " << c.figure;
  }
}

TEST(ReportPlan, FullReportHasFigures2To40Once) {
  const Plan plan = load_plan(default_conditions_dir());
  std::vector<std::string> all;
  for (const auto& r : plan.runs) all.push_back(r.run);
  const auto figures = plan_figures(plan, all);
  ASSERT_EQ(figures.size(), 39U);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const int n = static_cast<int>(i) + 2;
    EXPECT_EQ(figures[i].figure, n);
    EXPECT_EQ(figures[i].conditions_sheet, n <= 9);
    if (n <= 9) {
      // Drawn from the 13° run of each condition, in the caption's order.
      EXPECT_EQ(figures[i].runs, kConditionsFigures.at(n)) << "Fig. " << n;
    } else {
      ASSERT_EQ(figures[i].runs.size(), 1U);
      EXPECT_EQ(figures[i].runs[0], kRuns[n - 10].run) << "Fig. " << n;
    }
  }
  EXPECT_EQ(figures.front().file_name(), "fig-02.png");
  EXPECT_EQ(figures.back().file_name(), "fig-40.png");
}

TEST(ReportPlan, SmallReportFigures) {
  const Plan plan = load_plan(default_conditions_dir());
  const auto figures = plan_figures(plan, parse_only("1,8,8b", plan));
  std::vector<int> numbers;
  for (const auto& f : figures) numbers.push_back(f.figure);
  EXPECT_EQ(numbers, (std::vector<int>{2, 4, 10, 15, 38}));
  EXPECT_EQ(figures[0].runs, std::vector<std::string>{"1"});
  EXPECT_EQ(figures[1].runs, std::vector<std::string>{"8"});
  // Only a "b" run selected: its condition is drawn from it.
  const auto only_b = plan_figures(plan, parse_only("9b", plan));
  ASSERT_EQ(only_b.size(), 2U);
  EXPECT_EQ(only_b[0].figure, 4);
  EXPECT_EQ(only_b[0].runs, std::vector<std::string>{"9b"});
  EXPECT_EQ(only_b[1].figure, 39);
}

TEST(ReportPlan, ParseOnly) {
  const Plan plan = load_plan(default_conditions_dir());
  EXPECT_EQ(parse_only("8b, 01,8", plan), (std::vector<std::string>{"1", "8", "8b"}));  // plan order, zeros ignored
  EXPECT_EQ(parse_only("08B", plan), std::vector<std::string>{"8b"});
  try {
    (void)parse_only("1,7", plan);
    FAIL() << "7 accepted";
  } catch (const InputError& e) {
    // The library names ReportOptions' field; the command line shows it as --only.
    EXPECT_EQ(e.where(), "");
    EXPECT_EQ(e.field(), "only");
    EXPECT_NE(e.message().find("'7' is not a run of the report"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("10b"), std::string::npos) << e.message();
  }
  EXPECT_THROW((void)parse_only(",", plan), InputError);
}

TEST(ReportPlan, MissingGroupsFileNamesIt) {
  try {
    (void)load_plan("/nonexistent-tres-conditions");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.where().find("groups.json"), std::string::npos);
  }
}

TEST(ReportPlan, HtmlEscape) {
  EXPECT_EQ(html_escape("<script>alert(\"x\") & 'y'</script>"),
            "&lt;script&gt;alert(&quot;x&quot;) &amp; &#39;y&#39;&lt;/script&gt;");
  EXPECT_EQ(html_escape("27° ahead"), "27° ahead");
}

}  // namespace
}  // namespace tres::report
