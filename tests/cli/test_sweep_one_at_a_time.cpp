// tres sweep with one_at_a_time as a user runs it (docs/sweeps.md, "One factor at a time"): two
// factors of condition 1 give five rows in the documented order, each showing the value its run
// used (the base's in the columns not varied), the drag law by name; a bad factor exits 2 with
// FILE:LINE: FIELD; tres plot sweep draws the folder.
#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

using namespace tres::test;

namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f(1);
    for (const char ch : line) {
      if (ch == ',')
        f.emplace_back();
      else
        f.back() += ch;
    }
    rows.push_back(f);
  }
  return rows;
}

double number(const std::string& s) {
  double v = std::numeric_limits<double>::quiet_NaN();
  (void)std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

std::string sweep_file() {
  return "title: two factors\nbase: " + source_path("report/conditions/condition-01.yaml") +
         "\none_at_a_time:\n  vary:\n    LJTMAX: [1600 lbf, 2400 lbf]\n    CREW_AERO: [cg, distributed]\n";
}

}  // namespace

TEST(CliSweepOneAtATime, FiveRowsInOrderWithTheValuesEachRunUsed) {
  TempDir tmp("cli_oat");
  const auto file = tmp.write("oat.yaml", sweep_file());
  const auto r = run_tres("sweep " + file.string() + " --out " + (tmp / "out").string() + " -j 2 --quiet", tmp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 runs (0 resumed, 5 run now)"), std::string::npos) << r.out;

  const auto rows = csv_rows(slurp(tmp / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 6U);
  const auto& h = rows[0];
  ASSERT_GE(h.size(), 12U);
  EXPECT_EQ(h[0], "run");
  EXPECT_EQ(h[1], "LJTMAX [lbf]");
  EXPECT_EQ(h[2], "CREW_AERO");
  EXPECT_EQ(h[3], "extracted");
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  const std::vector<std::vector<std::string>> expect = {
      {"0", "2000", "cg"}, {"1", "1600", "cg"}, {"2", "2400", "cg"}, {"3", "2000", "cg"}, {"4", "2000", "distributed"}};
  for (std::size_t i = 0; i < expect.size(); ++i) {
    ASSERT_EQ(rows[i + 1].size(), h.size()) << i;
    EXPECT_EQ(std::vector<std::string>(rows[i + 1].begin(), rows[i + 1].begin() + 3), expect[i]) << "row " << i;
    EXPECT_EQ(rows[i + 1][col("extracted")], "true") << "row " << i;  // condition 1 extracts at 1600 to 2400 lbf
  }
  // Run 3 is CREW_AERO at cg with LJTMAX at the base's: the base scenario again, the same outcome.
  EXPECT_EQ(std::vector<std::string>(rows[4].begin() + 1, rows[4].end()),
            std::vector<std::string>(rows[1].begin() + 1, rows[1].end()));
  // Less thrust, later out; more thrust, sooner (condition 1: about 0.26 s at 2000 lbf).
  const std::size_t em = col("emergence_s");
  ASSERT_LT(em, h.size());
  const double e0 = number(rows[1][em]), e_low = number(rows[2][em]), e_high = number(rows[3][em]);
  EXPECT_GT(e0, 0.2);
  EXPECT_LT(e0, 0.35);
  EXPECT_GT(e_low, e0 + 0.005);
  EXPECT_LT(e_high, e0 - 0.005);

  const auto j = nlohmann::json::parse(slurp(tmp / "out" / "sweep.json"));
  EXPECT_EQ(j["sampling"], "one_at_a_time");
  EXPECT_EQ(j["runs"], 5);
  EXPECT_EQ(j["variables"][0]["base"], 2000.0);
  EXPECT_EQ(j["variables"][1]["high"], "distributed");

  // The folder's figure: the tornado page, 1700 px wide at 200 dpi. Not under the sanitizers:
  // Mesa's process-lifetime allocations are third-party leaks there (scripts/check-build.sh keeps
  // the GL tests out of that stage; sanitize.sh sets ASAN_OPTIONS).
  if (std::getenv("ASAN_OPTIONS") != nullptr) GTEST_SKIP() << "drawing is not checked under the sanitizers";
  const auto p = run_tres("plot sweep " + (tmp / "out").string() + " -o " + (tmp / "tornado.png").string(), tmp);
  if (p.exit_code != 0 && p.err.find("sweep") != std::string::npos && p.err.find("plot") == std::string::npos)
    GTEST_SKIP() << "tres built without the renderer";
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const std::string png = slurp(tmp / "tornado.png");
  ASSERT_GT(png.size(), 24U);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  unsigned width = 0;  // IHDR's width, big-endian at byte 16
  for (std::size_t i = 16; i < 20; ++i) width = (width << 8) | static_cast<unsigned char>(png[i]);
  EXPECT_EQ(width, 1700U);
}

TEST(CliSweepOneAtATime, AFlightConditionIsNotAFactor) {
  TempDir tmp("cli_oat_bad");
  const auto file =
      tmp.write("bad.yaml", "base: " + source_path("report/conditions/condition-01.yaml") +
                                "\none_at_a_time:\n  vary:\n    TL: [8 ft, 12 ft]\n    airspeed: [100 kt, 200 kt]\n");
  const auto r = run_tres("sweep " + file.string() + " --out " + (tmp / "o").string(), tmp);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.starts_with(file.string() +
                                ":5: one_at_a_time.vary.airspeed: not an escape-system parameter; one_at_a_time "
                                "varies parameters only"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "o"));
}
