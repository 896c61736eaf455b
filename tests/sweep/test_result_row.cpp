// results.csv's rows from synthetic outcomes (summary.json's `outcome`, format 2, docs/model.md §10):
// every column after the sweep's variables against the outcome it comes from, null as an empty
// cell, `clear` empty when never extracted, margin_ft for a clear and a struck run, a format-1
// outcome (no egress, miss, ...) degrading to empty cells, and the header's order.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep_test_util.hpp"
#include "tres/common/error.hpp"
#include "tres/sweep/runner.hpp"

using namespace tres;

namespace {

/// Two runs over the committed condition 1: (LJTMAX, TMAX) = (1000 lbf, 0.2 s), (2000 lbf, 0.2 s).
sweep::Sweep two_runs() {
  return sweep::parse_sweep(
      "base: " + test::condition("condition-01.yaml") + "\ngrid:\n  LJTMAX: [1000 lbf, 2000 lbf]\n  TMAX: [0.2 s]\n",
      "/tmp/rows.yaml");
}

std::string row_of(std::int64_t index, const std::string& outcome_json) {
  pipeline::Outcome o;
  o.json = nlohmann::ordered_json::parse(outcome_json);
  return sweep::result_row(two_runs(), index, o, sim::RunResult{});
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (const char ch : line) {
    if (ch == '"') quoted = !quoted;
    if (ch == ',' && !quoted)
      f.emplace_back();
    else
      f.back() += ch;
  }
  return f;
}

// A clean escape: every figure present, no recontact.
const char* const kClear = R"({
  "extracted": true, "clear": true, "success": true, "emergence_s": 0.26, "rail_travel_ft": 2.5,
  "horizon": "exit", "window_end_s": 0.9, "clearance_ft": 0.5, "clearance_t_s": 0.27, "clearance_part": "fuselage",
  "clear_margin_ft": 0, "egress_s": 0.33, "egress_clearance_ft": 0.5,
  "miss_ft": 8.25, "miss_t_s": 0.36, "miss_part": "wing_left", "tail_clearance_ft": 31.125,
  "envelope_ft": 2.5, "envelope_t_s": 0.4, "inside_envelope": false, "recontact": null, "line_fouled": false,
  "snatch": {"t_s": 0.08, "peak_g": 24.7, "peak_t_s": 0.09, "peak_tension_lbf": 5100, "dv_ft_s": 21.5},
  "tow": {"from_s": 0.2, "to_s": 0.6, "mean_gmm2_g": 0.3333333333333333, "max_gmm2_g": 10.5, "max_gees": 11},
  "peak_gees": 24.75, "peak_gees_t_s": 0.09, "dri": 17.1, "text": "Extracted at 0.26 s"})";

// A fuselage strike while the wing was missed by 4.5 ft; dips inside the envelope; a late strike
// on re-entry; the line fouls the fin; the tow interval empty.
const char* const kStruck = R"({
  "extracted": true, "clear": false, "success": false, "emergence_s": 0.31, "rail_travel_ft": 2.5,
  "clearance_ft": -0.25, "clearance_t_s": 0.4, "clearance_part": "fuselage",
  "egress_s": 0.38, "miss_ft": 4.5, "miss_t_s": 0.5, "miss_part": "wing_right", "tail_clearance_ft": -2,
  "envelope_ft": -1.5, "inside_envelope": true, "line_fouled": true,
  "recontact": {"t_s": 2.6, "min_ft": -0.5, "part": "tailplane_left", "late_strike": true},
  "snatch": {"t_s": 0.08, "peak_g": 30, "peak_t_s": 0.09, "peak_tension_lbf": 6000, "dv_ft_s": 25}, "tow": null,
  "peak_gees": 30, "dri": 19.5})";

// Never emerged: `clear` and every figure that needs emergence null.
const char* const kNotExtracted = R"({
  "extracted": false, "clear": null, "success": false, "emergence_s": null, "rail_travel_ft": 1.25,
  "clearance_ft": null, "clearance_part": null, "egress_s": null, "miss_ft": null, "miss_part": null,
  "tail_clearance_ft": null, "envelope_ft": null, "inside_envelope": null, "recontact": null, "line_fouled": false,
  "snatch": null, "tow": null, "peak_gees": 12.5, "dri": 6.25})";

}  // namespace

TEST(SweepResultRow, HeaderOrderAfterTheVariables) {
  EXPECT_EQ(sweep::results_header(two_runs()),
            "run,LJTMAX [lbf],TMAX "
            "[s],extracted,clear,success,clearance_ft,peak_gees,dri,emergence_s,egress_s,miss_ft,miss_part,"
            "tail_clearance_ft,envelope_ft,inside_envelope,snatch_peak_g,tow_mean_gmm2_g,recontact_late_strike,line_"
            "fouled,margin_ft");
}

TEST(SweepResultRow, ClearRunEveryColumnAndMarginIsTheMissDistance) {
  const std::string row = row_of(0, kClear);
  EXPECT_EQ(row,
            "0,1000,0.2,true,true,true,0.5,24.75,17.1,0.26,0.33,8.25,wing_left,31.125,2.5,false,24.7,0."
            "3333333333333333,,false,8.25");
  EXPECT_EQ(fields(row).size(), fields(sweep::results_header(two_runs())).size());
}

TEST(SweepResultRow, StruckRunMarginIsTheStrikeClearance) {
  const std::string row = row_of(1, kStruck);
  EXPECT_EQ(row, "1,2000,0.2,true,false,false,-0.25,30,19.5,0.31,0.38,4.5,wing_right,-2,-1.5,true,30,,true,true,-0.25");
}

TEST(SweepResultRow, NeverExtractedLeavesClearAndTheFiguresEmpty) {
  const std::string row = row_of(0, kNotExtracted);
  EXPECT_EQ(row, "0,1000,0.2,false,,false,,12.5,6.25,,,,,,,,,,,false,");
}

TEST(SweepResultRow, FormatOneOutcomeDegradesToEmptyCells) {
  // What `tres run` wrote before docs/model.md §10's format 2: no egress, miss, envelope, ...
  const std::string row = row_of(1, R"({"extracted": true, "clear": true, "success": true, "emergence_s": 0.25,
      "clearance_ft": 0.5, "clearance_part": "fuselage", "peak_gees": 22.5, "dri": 16, "peak_gmm1_g": 3})");
  EXPECT_EQ(row, "1,2000,0.2,true,true,true,0.5,22.5,16,0.25,,,,,,,,,,,");
  EXPECT_EQ(fields(row).size(), 21U);
}

TEST(SweepResultRow, PartNamesWithACommaAreQuotedAndBadValuesAreInternalErrors) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(kClear);
  j["miss_part"] = "wing \"left\", outer";
  pipeline::Outcome o;
  o.json = j;
  const std::string row = sweep::result_row(two_runs(), 0, o, sim::RunResult{});
  EXPECT_NE(row.find(",\"wing \"\"left\"\", outer\","), std::string::npos) << row;
  EXPECT_EQ(fields(row).size(), 21U);
  o.json["miss_ft"] = nlohmann::ordered_json::array({1, 2});
  EXPECT_THROW((void)sweep::result_row(two_runs(), 0, o, sim::RunResult{}), InternalError);
  o.json["miss_ft"] = 8.25;
  o.json["miss_part"] = "wing\nleft";
  EXPECT_THROW((void)sweep::result_row(two_runs(), 0, o, sim::RunResult{}), InternalError);
}
