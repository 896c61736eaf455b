// The run table and the confusion matrix of index.html and report.json, from synthetic
// summaries carrying summary.json's `outcome` of format 2 (docs/model.md §10): each new cell against
// the outcome it shows (miss with part, tail clearance, envelope and "inside", snatch and pull g,
// recontact with its late-strike flag), a dash where a value is null or a format-1 summary lacks
// it, input strings escaped, and the four cells of the matrix (each non-zero, all different, so
// a swap shows) with the runs that are not compared.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../report/src/report_pages.hpp"

namespace tres::test {
namespace {

using report::PlannedRun;
using report::detail::PageInput;
using report::detail::RunPage;

/// A clean escape: extracted, clear, every figure of §10 present, no recontact.
nlohmann::json clear_outcome() {
  return nlohmann::json::parse(R"json({
    "extracted": true, "clear": true, "success": true, "emergence_s": 0.261, "rail_travel_ft": 2.5,
    "horizon": "exit", "window_end_s": 0.9, "clearance_ft": 0.5, "clearance_t_s": 0.27, "clearance_part": "fuselage",
    "clear_margin_ft": 0, "egress_s": 0.33, "egress_clearance_ft": 0.5,
    "miss_ft": 8.24, "miss_t_s": 0.36, "miss_part": "wing_left", "tail_clearance_ft": 31.04,
    "parts": {"fin": {"min_ft": 31.5, "t_s": 0.9}, "tailplane_left": null, "tailplane_right": null, "wing_left": {"min_ft": 8.24, "t_s": 0.36},
              "wing_right": null, "fuselage": {"min_ft": 0.5, "t_s": 0.27}, "propeller": null},
    "envelope_ft": 2.44, "envelope_t_s": 0.4, "inside_envelope": false, "recontact": null,
    "rocket_clearance_ft": 3.5, "rocket_clearance_t_s": 0.1, "rocket_clearance_part": "fuselage",
    "line_clearance_ft": 1.5, "line_clearance_t_s": 0.2, "line_clearance_part": "fuselage", "line_fouled": false,
    "snatch": {"t_s": 0.08, "peak_g": 24.66, "peak_t_s": 0.09, "peak_tension_lbf": 5100, "dv_ft_s": 21.5},
    "tow": {"from_s": 0.2, "to_s": 0.6, "mean_gmm2_g": 9.08, "max_gmm2_g": 10.5, "max_gees": 11},
    "peak_gees": 24.66, "peak_gees_t_s": 0.09, "dri": 17.13, "dri_t_s": 0.1, "dri_above_18": false,
    "misalignment": {"at_taut_deg": 4.5, "at_emergence_deg": 12.25, "aircraft_rotation_deg": 0.5},
    "text": "Extracted at 0.26 s; egress 0.33 s; miss 8.2 ft (wing_left at 0.36 s)"})json");
}

/// Clear inside the window, but a tailplane strike on re-entry (a late strike), a path inside the hull.
nlohmann::json late_strike_outcome() {
  auto o = clear_outcome();
  o["miss_ft"] = 3.96;
  o["miss_part"] = "tailplane_left";
  o["tail_clearance_ft"] = -2.04;
  o["envelope_ft"] = -1.46;
  o["inside_envelope"] = true;
  o["recontact"] = {{"t_s", 2.613}, {"min_ft", -0.4}, {"part", "tailplane_left"}, {"late_strike", true}};
  return o;
}

/// A strike on the fin: not clear.
nlohmann::json struck_outcome() {
  auto o = clear_outcome();
  o["clear"] = false;
  o["success"] = false;
  o["clearance_ft"] = -0.31;
  o["clearance_part"] = "fin";
  o["miss_ft"] = -0.31;
  o["miss_part"] = "fin";
  o["recontact"] = {{"t_s", 1.5}, {"min_ft", 2.25}, {"part", "wing_right"}, {"late_strike", false}};
  return o;
}

/// Never emerged: clear and every figure that needs emergence null; the line never taut.
nlohmann::json not_extracted_outcome() {
  return nlohmann::json::parse(R"json({
    "extracted": false, "clear": null, "success": false, "emergence_s": null, "rail_travel_ft": 1.25,
    "clearance_ft": null, "clearance_part": null, "egress_s": null, "miss_ft": null, "miss_t_s": null, "miss_part": null,
    "tail_clearance_ft": null, "envelope_ft": null, "inside_envelope": null, "recontact": null, "line_fouled": false,
    "snatch": null, "tow": null, "peak_gees": 2.5, "dri": 1.25, "misalignment": {"at_taut_deg": null,
    "at_emergence_deg": null, "aircraft_rotation_deg": null}, "text": "Not extracted"})json");
}

/// What `tres run` wrote before format 2: the flat keys only.
nlohmann::json format_one_outcome() {
  return nlohmann::json::parse(R"json({"extracted": true, "clear": true, "success": true, "emergence_s": 0.25,
    "clearance_ft": 0.5, "clearance_part": "fuselage", "peak_gees": 22.5, "peak_gmm1_g": 3, "time_above_10g_s": 0.01,
    "dri": 16, "text": "Extracted at 0.25 s"})json");
}

nlohmann::json summary_with(const nlohmann::json& outcome) {
  return {{"format_version", 2}, {"title", "synthetic"}, {"scenario_hash", "0"}, {"outcome", outcome}};
}

/// The cells of row `run` of the run table, markup inside a cell kept.
std::vector<std::string> row_cells(const std::string& html, const std::string& run) {
  const auto at = html.find("<tr id=\"run-" + run + "\">");
  if (at == std::string::npos) return {};
  const auto end = html.find("</tr>", at);
  std::vector<std::string> cells;
  for (auto td = html.find("<td", at); td != std::string::npos && td < end; td = html.find("<td", td + 1)) {
    const auto open = html.find('>', td) + 1;
    cells.push_back(html.substr(open, html.find("</td>", open) - open));
  }
  return cells;
}

/// The run table's columns, in the page's order.
enum Col {
  kRun,
  kCondition,
  kTharv,
  kExtracted,
  kClearance,
  kMiss,
  kTail,
  kEnvelope,
  kSnatch,
  kPull,
  kRecontact,
  kDri,
  kOurs,
  kReports,
  kAgreement,
  kFigures,
  kAnimation,
  kColumns
};

struct Synthetic {
  report::Plan plan;
  PageInput in;
};

/// Twelve runs: both success 3, both failure 2, ours success / report failure 1, ours failure /
/// report success 4, one without a stated outcome and one not judged.
Synthetic twelve_runs() {
  struct Spec {
    const char* run;
    const char* reference;
    nlohmann::json outcome;  // null: a summary without an outcome (not judged)
  };
  auto odd_part = clear_outcome();
  odd_part["miss_part"] = "<b>wing</b> & \"tip\"";
  const std::vector<Spec> specs = {
      {"1", "success", clear_outcome()},
      {"2", "success", format_one_outcome()},
      {"3", "success", odd_part},
      {"4", "failure", struck_outcome()},
      {"5", "failure", not_extracted_outcome()},
      {"17", "failure", late_strike_outcome()},
      {"6", "success", struck_outcome()},
      {"7", "success", not_extracted_outcome()},
      {"8", "success", struck_outcome()},
      {"9", "success", struck_outcome()},
      {"10", "", clear_outcome()},
      {"11", "success", nullptr},
  };
  Synthetic s;
  s.plan.reconstruction_note = "Representative reconstruction, not the test data.";
  for (const auto& sp : specs) {
    PlannedRun p;
    p.run = sp.run;
    p.condition = sp.run;
    p.figure = 10;
    p.description = "synthetic";
    p.reference_outcome = sp.reference;
    s.plan.runs.push_back(p);
  }
  s.in.plan = &s.plan;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    RunPage r;
    r.plan = &s.plan.runs[i];
    r.summary = specs[i].outcome.is_null() ? nlohmann::json{{"format_version", 2}, {"title", "synthetic"}}
                                           : summary_with(specs[i].outcome);
    s.in.runs.push_back(std::move(r));
  }
  return s;
}

}  // namespace

TEST(ReportPages, RunTableCellsFromTheFormatTwoOutcome) {
  const Synthetic s = twelve_runs();
  const std::string html = report::detail::index_html(s.in);
  ASSERT_NE(html.find("<th>clearance (strike test)</th><th>miss (part)</th><th>tail clearance</th><th>envelope</th>"
                      "<th>snatch g</th><th>pull g</th><th>recontact</th><th>DRI</th>"),
            std::string::npos);

  const auto clear = row_cells(html, "1");
  ASSERT_EQ(clear.size(), static_cast<std::size_t>(kColumns));
  EXPECT_EQ(clear[kExtracted], "yes, 0.26 s");
  EXPECT_EQ(clear[kClearance], "0.5 ft (fuselage)");
  EXPECT_EQ(clear[kMiss], "8.2 ft (wing_left)");
  EXPECT_EQ(clear[kTail], "+31.0 ft");
  EXPECT_EQ(clear[kEnvelope], "+2.4 ft");
  EXPECT_EQ(clear[kSnatch], "24.7");
  EXPECT_EQ(clear[kPull], "9.1");
  EXPECT_EQ(clear[kRecontact], "none");
  EXPECT_EQ(clear[kDri], "17.1");
  EXPECT_EQ(clear[kOurs], "success");
  EXPECT_NE(clear[kAgreement].find("agrees"), std::string::npos);

  const auto late = row_cells(html, "17");
  ASSERT_EQ(late.size(), static_cast<std::size_t>(kColumns));
  EXPECT_EQ(late[kMiss], "4.0 ft (tailplane_left)");
  EXPECT_EQ(late[kTail], "-2.0 ft");
  EXPECT_EQ(late[kEnvelope], "-1.5 ft, inside");
  EXPECT_EQ(late[kRecontact], "2.61 s (tailplane_left), <span class=\"differ\">late strike</span>");
  EXPECT_EQ(late[kOurs], "success") << "a late strike is shown but does not decide success (horizon exit)";
  EXPECT_NE(late[kAgreement].find("differs"), std::string::npos);

  const auto struck = row_cells(html, "4");
  EXPECT_EQ(struck[kClearance], "NOT clear: -0.3 ft (fin)");
  EXPECT_EQ(struck[kRecontact], "1.50 s (wing_right)") << "not flagged without a late strike";
  EXPECT_EQ(struck[kOurs], "failure");

  const auto never = row_cells(html, "5");
  EXPECT_EQ(never[kExtracted], "no");
  EXPECT_EQ(never[kClearance], "&mdash; (not extracted)");
  for (const Col c : {kMiss, kTail, kEnvelope, kSnatch, kPull}) EXPECT_EQ(never[c], "&mdash;") << c;
  EXPECT_EQ(never[kRecontact], "none");

  const auto old = row_cells(html, "2");  // format 1: the new figures are not there to show
  for (const Col c : {kMiss, kTail, kEnvelope, kSnatch, kPull, kRecontact}) EXPECT_EQ(old[c], "&mdash;") << c;
  EXPECT_EQ(old[kClearance], "0.5 ft (fuselage)");
  EXPECT_EQ(old[kDri], "16.0");

  EXPECT_EQ(row_cells(html, "3")[kMiss], "8.2 ft (&lt;b&gt;wing&lt;/b&gt; &amp; &quot;tip&quot;)");
  EXPECT_EQ(html.find("<b>wing"), std::string::npos);
  EXPECT_EQ(row_cells(html, "10")[kAgreement], "&mdash;") << "no stated outcome: no agreement";
  EXPECT_EQ(row_cells(html, "11")[kOurs], "not judged");
}

TEST(ReportPages, ConfusionMatrixOnThePageAndInReportJson) {
  const Synthetic s = twelve_runs();
  const std::string html = report::detail::index_html(s.in);
  EXPECT_NE(html.find("<td class=\"num\" id=\"both-success\">3</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\" id=\"both-failure\">2</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\" id=\"ours-success-report-failure\">1</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\" id=\"ours-failure-report-success\">4</td>"), std::string::npos);
  // The matrix's rows are ours, its columns the report's.
  const auto table = html.substr(html.find("<table id=\"confusion\">"));
  EXPECT_LT(table.find("id=\"both-success\""), table.find("id=\"ours-success-report-failure\""));
  EXPECT_LT(table.find("id=\"ours-success-report-failure\""), table.find("<th>ours: failure</th>"));
  EXPECT_LT(table.find("<th>ours: failure</th>"), table.find("id=\"ours-failure-report-success\""));
  EXPECT_NE(
      html.find("On the diagonal, 5 of 10 runs agree; answering &ldquo;success&rdquo; for every run would agree on 7. "
                "Not counted: 2 runs without the report&#39;s outcome or ours."),
      std::string::npos);
  EXPECT_NE(html.find("<p>12 runs: 5 successes (extracted and clear)."), std::string::npos);
  EXPECT_EQ(html.find(" of 10 agree with"), std::string::npos) << "the old wording is replaced by the matrix";

  const auto rj = nlohmann::json::parse(report::detail::report_json(s.in));
  const auto& counts = rj.at("counts");
  EXPECT_EQ(counts.at("runs"), 12);
  EXPECT_EQ(counts.at("successes"), 5);
  EXPECT_EQ(counts.at("agreements"), 5);
  EXPECT_EQ(counts.at("confusion"), (nlohmann::json{{"both_success", 3},
                                                    {"both_failure", 2},
                                                    {"ours_success_report_failure", 1},
                                                    {"ours_failure_report_success", 4}}));
  EXPECT_EQ(counts.at("not_compared"), 2);

  const auto c = report::detail::confusion(s.in.runs);
  EXPECT_EQ(c.compared(), 10);
  EXPECT_EQ(c.report_successes(), 7);
}

TEST(ReportPages, ReportJsonCarriesTheNewOutcomeKeys) {
  const Synthetic s = twelve_runs();
  const auto rj = nlohmann::json::parse(report::detail::report_json(s.in));
  ASSERT_EQ(rj.at("runs").size(), 12U);
  const auto& late = rj["runs"][5];
  ASSERT_EQ(late.at("run"), "17");
  const auto o = late_strike_outcome();
  for (const char* key :
       {"miss_ft", "miss_part", "miss_t_s", "egress_s", "tail_clearance_ft", "envelope_ft", "inside_envelope",
        "recontact", "snatch", "tow", "line_fouled", "misalignment", "clearance_ft", "dri", "text"}) {
    EXPECT_EQ(late.at(key), o.at(key)) << key;
  }
  EXPECT_EQ(late.at("recontact").at("late_strike"), true);
  EXPECT_EQ(late.at("agrees"), false);
  const auto& old = rj["runs"][1];  // format 1: the keys are there, null
  for (const char* key : {"miss_ft", "recontact", "snatch", "tow", "misalignment"})
    EXPECT_TRUE(old.at(key).is_null()) << key;
  EXPECT_TRUE(rj["runs"][10].at("agrees").is_null()) << "no stated outcome";
  EXPECT_TRUE(rj["runs"][11].at("outcome").is_null()) << "not judged";
}

}  // namespace tres::test
