// A one_at_a_time folder read back (common/sweep_results) and turned into a sensitivity
// (common/sensitivity): a choice's cells as indices into its level names, the outputs of each
// factor's low and high run against the base, NaN carried where a run never emerged, and the
// errors for rows that are not a complete one-at-a-time set.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tres/common/error.hpp"
#include "tres/common/sensitivity.hpp"
#include "tres/common/sweep_results.hpp"

namespace fs = std::filesystem;
using namespace tres;

namespace {

constexpr const char* kHeader =
    "run,LJTMAX "
    "[lbf],CREW_AERO,extracted,clear,success,clearance_ft,peak_gees,dri,emergence_s,egress_s,miss_ft,miss_part,"
    "tail_clearance_ft,envelope_ft,inside_envelope,snatch_peak_g,tow_mean_gmm2_g,recontact_late_strike,line_fouled,"
    "margin_ft";

struct Row {
  int run;
  const char* ljtmax;
  const char* aero;
  double margin_ft;  ///< NaN: never extracted
  double snatch_g, tow_g, emergence_s, dri;
};

std::string cell(double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); }

std::string csv_row(const Row& r) {
  const bool extracted = !std::isnan(r.margin_ft), clear = extracted && r.margin_ft > 0.0;
  return fmt::format("{},{},{},{},{},{},{},25,{},{},{},{},{},30,2,false,{},{},,false,{}\n", r.run, r.ljtmax, r.aero,
                     extracted, extracted ? (clear ? "true" : "false") : "", clear,
                     extracted ? (clear ? "0.5" : cell(r.margin_ft)) : "", cell(r.dri), cell(r.emergence_s),
                     extracted ? "0.33" : "", clear ? cell(r.margin_ft) : "", clear ? "wing_left" : "",
                     cell(r.snatch_g), cell(r.tow_g), cell(r.margin_ft));
}

// Two factors, five runs, with round numbers: LJTMAX 1600 lbf is never extracted, 2400 lbf
// strikes (margin -1.5 ft), CREW_AERO distributed misses by 9 ft instead of the base's 8.
const Row kRows[] = {
    {0, "2000", "cg", 8.0, 24.0, 9.0, 0.26, 17.0},
    {1, "1600", "cg", std::nan(""), 20.0, 7.0, std::nan(""), 15.0},
    {2, "2400", "cg", -1.5, 30.0, 11.0, 0.22, 19.0},
    {3, "2000", "cg", 7.5, 24.5, 9.0, 0.26, 17.2},
    {4, "2000", "distributed", 9.0, 23.0, 8.5, 0.27, 16.5},
};

fs::path folder(const std::string& name, const std::string& rows, const std::string& sampling = "one_at_a_time") {
  const fs::path dir = fs::temp_directory_path() / fmt::format("tres_test_common_{}_{}", name, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.json") << fmt::format(
      R"({{"format": "tres-sweep", "format_version": 1, "title": "synthetic", "sampling": "{}", "runs": 5,
  "tres_version": "0.1.0", "fingerprint": "f", "seed": null, "variables": [
  {{"name": "LJTMAX", "unit": "lbf", "column": "LJTMAX [lbf]", "low": 1600, "high": 2400, "base": 2000}},
  {{"name": "CREW_AERO", "unit": "", "column": "CREW_AERO", "low": "cg", "high": "distributed", "base": "cg",
   "levels": ["cg", "distributed"]}}]}})",
      sampling);
  std::ofstream(dir / "results.csv") << kHeader << "\n" << rows;
  return dir;
}

std::string all_rows(int skip = -1) {
  std::string out;
  for (const auto& r : kRows)
    if (r.run != skip) out += csv_row(r);
  return out;
}

std::string sensitivity_error(const fs::path& dir) {
  try {
    (void)sensitivity_of(read_sweep_results(dir));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Sensitivity, ReadsAChoiceAsAnIndexIntoItsLevels) {
  const SweepData d = read_sweep_results(folder("oat_read", all_rows()));
  EXPECT_EQ(d.sampling, "one_at_a_time");
  ASSERT_EQ(d.variables.size(), 2U);
  EXPECT_EQ(d.variables[0].names, std::vector<std::string>{});
  EXPECT_EQ(d.variables[0].low, 1600.0);
  EXPECT_EQ(d.variables[0].high, 2400.0);
  EXPECT_EQ(d.variables[0].base, 2000.0);
  EXPECT_EQ(d.variables[1].names, (std::vector<std::string>{"cg", "distributed"}));
  EXPECT_EQ(d.variables[1].low, 0.0);
  EXPECT_EQ(d.variables[1].high, 1.0);
  EXPECT_EQ(d.variables[1].base, 0.0);
  EXPECT_EQ(d.variables[1].text(1.0), "distributed");
  EXPECT_EQ(d.variables[0].text(1600.0), "1600 lbf");
  ASSERT_EQ(d.rows.size(), 5U);
  EXPECT_EQ(d.rows[4].values, (std::vector<double>{2000, 1}));
  EXPECT_EQ(d.rows[1].values, (std::vector<double>{1600, 0}));
  EXPECT_TRUE(std::isnan(d.rows[1].margin_ft));

  // A level that is not the choice's: the file, its line and the column.
  std::string rows = all_rows();
  rows.replace(rows.find("distributed"), 11, "spread");
  try {
    (void)read_sweep_results(folder("oat_level", rows));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("results.csv:6: CREW_AERO: 'spread' is not one of its levels (cg, distributed)"),
              std::string::npos)
        << msg;
  }
}

TEST(Sensitivity, OutputsOfEachFactorAgainstTheBase) {
  const Sensitivity s = sensitivity_of(read_sweep_results(folder("oat_known", all_rows())));
  EXPECT_EQ(s.title, "synthetic");
  EXPECT_EQ(s.base.margin_ft, 8.0);
  EXPECT_EQ(s.base.snatch_peak_g, 24.0);
  EXPECT_EQ(s.base.tow_mean_gmm2_g, 9.0);
  EXPECT_EQ(s.base.emergence_s, 0.26);
  EXPECT_EQ(s.base.dri, 17.0);
  ASSERT_EQ(s.factors.size(), 2U);
  const SensitivityFactor& lj = s.factors[0];
  EXPECT_EQ(lj.name, "LJTMAX");
  EXPECT_EQ(lj.unit, "lbf");
  EXPECT_EQ(lj.low_text, "1600 lbf");
  EXPECT_EQ(lj.high_text, "2400 lbf");
  EXPECT_EQ(lj.base_text, "2000 lbf");
  EXPECT_EQ(lj.label, "LJTMAX 1600 / 2400 lbf");
  // Never extracted at 1600 lbf: no margin, no emergence (NaN carried), the line's figures there.
  EXPECT_TRUE(std::isnan(lj.at_low.margin_ft));
  EXPECT_TRUE(std::isnan(lj.at_low.emergence_s));
  EXPECT_EQ(lj.at_low.snatch_peak_g, 20.0);
  EXPECT_EQ(lj.at_low.dri, 15.0);
  EXPECT_EQ(lj.at_high.margin_ft, -1.5);  // struck: the clearance
  EXPECT_EQ(lj.at_high.emergence_s, 0.22);
  EXPECT_EQ(lj.at_high.tow_mean_gmm2_g, 11.0);
  const SensitivityFactor& aero = s.factors[1];
  EXPECT_EQ(aero.unit, "");
  EXPECT_EQ(aero.low_text, "cg");
  EXPECT_EQ(aero.high_text, "distributed");
  EXPECT_EQ(aero.base_text, "cg");
  EXPECT_EQ(aero.label, "CREW_AERO cg / distributed");
  EXPECT_EQ(aero.low, 0.0);
  EXPECT_EQ(aero.high, 1.0);
  EXPECT_EQ(aero.at_low.margin_ft, 7.5);
  EXPECT_EQ(aero.at_high.margin_ft, 9.0);
  EXPECT_EQ(aero.at_high.dri, 16.5);

  const auto outs = sensitivity_outputs();
  ASSERT_EQ(outs.size(), 5U);
  EXPECT_EQ(outs[0].column, "margin_ft");
  EXPECT_EQ(outs[1].column, "snatch_peak_g");
  EXPECT_EQ(outs[2].column, "tow_mean_gmm2_g");
  EXPECT_EQ(outs[3].column, "emergence_s");
  EXPECT_EQ(outs[4].column, "dri");
  EXPECT_EQ(aero.at_high.*outs[2].field, 8.5);
}

TEST(Sensitivity, AnIncompleteSetNamesTheFolder) {
  const fs::path missing = folder("oat_missing", all_rows(3));
  EXPECT_EQ(
      sensitivity_error(missing),
      (missing / "results.csv").string() +
          ": run: run 3 is missing (4 of 5 runs): not a complete one-at-a-time set (an unfinished sweep, or one shard? "
          "merge the shards first)");
  // Run 3 is CREW_AERO at its low value with LJTMAX at the base's 2000 lbf: a row with 1600 lbf is not run 3.
  std::string rows = all_rows();
  rows.replace(rows.find("3,2000,"), 7, "3,1600,");
  const fs::path wrong = folder("oat_wrong", rows);
  EXPECT_EQ(
      sensitivity_error(wrong),
      (wrong / "results.csv").string() +
          ": run 3: LJTMAX = 1600 lbf, expected the base's value 2000 lbf (run 0 is the base, run 2i+1 factor i low, "
          "run 2i+2 factor i high)");
  const fs::path twice = folder("oat_twice", all_rows() + csv_row(kRows[2]));
  EXPECT_EQ(sensitivity_error(twice), (twice / "results.csv").string() + ": run: run 2 is given twice");
  const fs::path grid = folder("oat_grid", all_rows(), "grid");
  EXPECT_EQ(sensitivity_error(grid),
            (grid / "sweep.json").string() + ": sampling: 'grid': a sensitivity needs a one_at_a_time sweep");
  // Made in memory (no folder): the file's name alone.
  SweepData d = read_sweep_results(missing);
  d.dir.clear();
  try {
    (void)sensitivity_of(d);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("results.csv: run: run 3 is missing")) << e.what();
  }
}
