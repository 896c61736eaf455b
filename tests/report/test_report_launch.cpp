// The launch-instant study (docs/report.md, "The launch instant"): the instants and the period
// from a condition's meta, the Wilson interval against published values, the least and median
// miss, the JSON round trip; and `tres report --sweeps --only 8` end to end: launch/8.json's 24
// instants against an independent `tres run --set start=...` of three of them, k = 0 equal to the
// standard run, report.json's launch_instants and the second confusion matrix computed from the
// file, the figure, the three claims on the page and in report.json, and a rerun that simulates nothing.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../../report/src/launch_study.hpp"
#include "../cli/cli_harness.hpp"
#include "report_test_util.hpp"
#include "tres/common/error.hpp"
#include "tres/sim/scenario.hpp"
#ifdef TRES_TEST_HAVE_RENDER
#include "tres/image/image.hpp"
#endif

namespace tres::test {
namespace {

namespace fs = std::filesystem;
using report::detail::LaunchPoint;
using report::detail::LaunchStudy;

TEST(LaunchStudy, InstantsAreKPOver24FromTheConditionsPeriod) {
  const auto spin = sim::load_scenario(source_path("report/conditions/condition-09.yaml"));
  ASSERT_TRUE(report::detail::rotating(spin));
  EXPECT_DOUBLE_EQ(report::detail::launch_period_s(spin), 2.8);
  const auto level = sim::load_scenario(source_path("report/conditions/condition-01.yaml"));
  EXPECT_FALSE(report::detail::rotating(level));
  EXPECT_DOUBLE_EQ(report::detail::launch_period_s(level), 1.0);  // non-rotating: 1 s
  const auto t = report::detail::launch_instants(2.8);
  ASSERT_EQ(t.size(), 24U);
  for (int k = 0; k < 24; ++k) EXPECT_DOUBLE_EQ(t[static_cast<std::size_t>(k)], k * 2.8 / 24.0) << k;
  // The scenario entered at an instant carries it as aircraft.start; the rest is the same.
  const auto s = report::detail::at_instant(spin, t[5]);
  EXPECT_DOUBLE_EQ(s.aircraft.start_s, 5 * 2.8 / 24.0);
  EXPECT_EQ(s.aircraft.table.size(), spin.aircraft.table.size());
}

TEST(LaunchStudy, WilsonIntervalMatchesPublishedValues) {
  // Newcombe (1998), Statistics in Medicine 17, Table I, method 3 (Wilson score, no continuity
  // correction): 81/263 -> 0.2553 to 0.3662; 15/148 -> 0.0624 to 0.1605; 0/20 -> 0 to 0.1611.
  LaunchStudy study;
  auto with = [&](int k, int n) {
    study.points.assign(static_cast<std::size_t>(n), LaunchPoint{});
    for (int i = 0; i < k; ++i) study.points[static_cast<std::size_t>(i)].success = true;
    return study.interval_95();
  };
  const auto a = with(81, 263);
  EXPECT_NEAR(a.lo, 0.2553, 5e-5);
  EXPECT_NEAR(a.hi, 0.3662, 5e-5);
  const auto b = with(15, 148);
  EXPECT_NEAR(b.lo, 0.0624, 5e-5);
  EXPECT_NEAR(b.hi, 0.1605, 5e-5);
  const auto c = with(0, 20);
  EXPECT_NEAR(c.lo, 0.0, 1e-12);
  EXPECT_NEAR(c.hi, 0.1611, 5e-5);
  // 13 of 24 is the majority; 12 is not.
  with(13, 24);
  EXPECT_TRUE(study.majority_success());
  with(12, 24);
  EXPECT_FALSE(study.majority_success());
}

TEST(LaunchStudy, MissMinimumMedianAndMarginAndTheFileRoundTrip) {
  LaunchStudy s{"8", 2.0, true, {}};
  const double miss[] = {4.0, 1.5, 3.0, 2.0};
  for (int k = 0; k < 4; ++k) s.points.push_back({k * 0.5, true, true, true, miss[k], 0.4});
  s.points.push_back({2.0, true, false, false, std::nullopt, -0.7});  // struck: no miss
  EXPECT_DOUBLE_EQ(*s.miss_min_ft(), 1.5);
  EXPECT_DOUBLE_EQ(*s.miss_median_ft(), 2.5);        // of 1.5, 2, 3, 4
  EXPECT_DOUBLE_EQ(*s.points[0].margin_ft(), 4.0);   // clear: the miss distance
  EXPECT_DOUBLE_EQ(*s.points[4].margin_ft(), -0.7);  // struck: the clearance
  EXPECT_FALSE(LaunchPoint{}.margin_ft());           // not judged: none
  const auto j = report::detail::launch_instants_json(s);
  EXPECT_EQ(j["n"], 5);
  EXPECT_EQ(j["successes"], 4);
  EXPECT_DOUBLE_EQ(j["p_success"].get<double>(), 0.8);
  const auto back =
      report::detail::launch_study_from_json(nlohmann::json::parse(report::detail::to_json(s).dump()), "x.json");
  EXPECT_EQ(report::detail::to_json(back).dump(), report::detail::to_json(s).dump());
  EXPECT_THROW((void)report::detail::launch_study_from_json(nlohmann::json::parse(R"({"run": "8"})"), "x.json"),
               InputError);
}

/// An appendix folder with a two-run grid and a five-run one-at-a-time sweep (a tornado chart);
/// the launch-instant study and the claims come with --sweeps.
fs::path small_appendix(const TempDir& tmp) {
  const fs::path dir = tmp / "sweeps";
  fs::create_directories(dir);
  std::ofstream(dir / "appendix.txt") << "two.yaml\ntornado-t.yaml\n";
  std::ofstream(dir / "two.yaml") << "base: " << source_path("report/conditions/condition-01.yaml")
                                  << "\ngrid:\n  airspeed: [200 kt, 250 kt]\n";
  std::ofstream(dir / "tornado-t.yaml") << "title: \"Sensitivity, test\"\nbase: "
                                        << source_path("report/conditions/condition-01.yaml")
                                        << "\none_at_a_time:\n  vary:\n    LJTMAX: [1600 lbf, 2400 lbf]\n"
                                           "    ROCKET_AERO: [cg, distributed]\n";
  return dir;
}

TEST(ReportLaunch, EveryRunAt24InstantsAgreesWithTresRunAndIsIncremental) {
  ::setenv("MESA_SHADER_CACHE_DIR", (std::string(TRES_BINARY_DIR) + "/mesa-shader-cache").c_str(), 0);
  const TempDir tmp("report_launch");
  const fs::path out = tmp / "out";
  const std::string cmd = "report --no-animations --only 8 --jobs 2 -o " + out.string() + " --conditions " +
                          source_path("report/conditions") + " --sweeps --sweeps-dir " + small_appendix(tmp).string();
  const auto first = run_tres(cmd, tmp);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("launch instants: 24 runs (24 simulated)"), std::string::npos) << first.err;

  const auto study = read_json(out / "launch/8.json");
  ASSERT_EQ(study["instants"].size(), 24U);
  EXPECT_DOUBLE_EQ(study["period_s"].get<double>(), 2.8);
  EXPECT_TRUE(study["rotating"].get<bool>());
  // k = 0 is the standard run.
  const auto summary = read_json(out / "runs/8/summary.json");
  EXPECT_EQ(study["instants"][0]["success"], summary["outcome"]["success"]);
  EXPECT_EQ(study["instants"][0]["clearance_ft"], summary["outcome"]["clearance_ft"]);
  EXPECT_EQ(study["instants"][0]["miss_ft"], summary["outcome"]["miss_ft"]);
  // Three instants against `tres run --set start=T0` (the same path a user takes).
  for (const int k : {5, 12, 23}) {
    SCOPED_TRACE(k);
    const auto& p = study["instants"][static_cast<std::size_t>(k)];
    const double t0 = k * 2.8 / 24.0;
    EXPECT_DOUBLE_EQ(p["start_s"].get<double>(), t0);
    const fs::path dir = tmp / fmt::format("run-{}", k);
    const auto r = run_tres(fmt::format("run {} --set start={}s -o {}",
                                        source_path("report/conditions/condition-08.yaml"), t0, dir.string()),
                            tmp);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto o = read_json(dir / "summary.json")["outcome"];
    EXPECT_EQ(p["success"], o["success"]);
    EXPECT_EQ(p["clearance_ft"], o["clearance_ft"]);
    EXPECT_EQ(p["miss_ft"], o["miss_ft"]);
  }

  // report.json's numbers from the file.
  const auto rj = read_json(out / "report.json");
  const auto& li = rj["runs"][0]["launch_instants"];
  int successes = 0;
  for (const auto& p : study["instants"]) successes += p["success"] == true ? 1 : 0;
  EXPECT_EQ(li["n"], 24);
  EXPECT_EQ(li["successes"], successes);
  EXPECT_DOUBLE_EQ(li["p_success"].get<double>(), successes / 24.0);
  EXPECT_LE(li["interval_95"][0].get<double>(), successes / 24.0);
  EXPECT_GE(li["interval_95"][1].get<double>(), successes / 24.0);
  const bool majority = successes >= 13;
  EXPECT_EQ(li["majority_success"], majority);
  const auto& m = rj["counts"]["confusion_majority_of_instants"];
  // Run 8's stated outcome is a failure.
  EXPECT_EQ(m["both_failure"], majority ? 0 : 1);
  EXPECT_EQ(m["ours_success_report_failure"], majority ? 1 : 0);
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("id=\"confusion-launch\""), std::string::npos);
  // The three claims: report.json's are claims.json's, each verdict one of the three, on the page.
  const auto& claims = rj["appendix"]["claims"];
  ASSERT_EQ(claims.size(), 3U);
  EXPECT_EQ(claims, read_json(out / "claims.json"));
  for (const auto& c : claims) {
    const std::string v = c["verdict"].get<std::string>();
    EXPECT_TRUE(v == "holds" || v == "does not hold" || v == "holds only where") << v;
    EXPECT_NE(html.find(c["verdict"].get<std::string>() + "</span>: "), std::string::npos) << v;
    EXPECT_FALSE(c["numbers"].empty());
  }
  EXPECT_NE(html.find("id=\"claims\""), std::string::npos);
  // The tornado chart's numbers: report.json's appendix.sensitivity against its results.csv.
  {
    const auto& sens = rj["appendix"]["sensitivity"];
    ASSERT_EQ(sens.size(), 1U);
    EXPECT_EQ(sens[0]["name"], "tornado-t");
    const auto& factors = sens[0]["factors"];
    ASSERT_EQ(factors.size(), 2U);
    EXPECT_EQ(factors[0]["name"], "LJTMAX");
    EXPECT_EQ(factors[0]["low"], "1600 lbf");
    EXPECT_EQ(factors[1]["high"], "distributed");
    std::istringstream csv(slurp(out / "sweeps/tornado-t/results.csv"));
    std::string header, line;
    std::getline(csv, header);
    std::vector<std::string> cols, rows;
    for (std::stringstream hs(header); std::getline(hs, line, ',');) cols.push_back(line);
    const auto at = [&](const std::string& row, const std::string& col) {
      std::stringstream rs(row);
      std::string cell;
      for (std::size_t i = 0; std::getline(rs, cell, ','); ++i) {
        if (cols[i] == col) return std::stod(cell);
      }
      return std::nan("");
    };
    while (std::getline(csv, line)) rows.push_back(line);
    ASSERT_EQ(rows.size(), 5U);  // the base and two factors at two values
    EXPECT_DOUBLE_EQ(sens[0]["base"]["margin_ft"].get<double>(), at(rows[0], "margin_ft"));
    EXPECT_DOUBLE_EQ(factors[0]["at_low"]["emergence_s"].get<double>(), at(rows[1], "emergence_s"));
    EXPECT_DOUBLE_EQ(factors[0]["at_high"]["emergence_s"].get<double>(), at(rows[2], "emergence_s"));
    EXPECT_DOUBLE_EQ(factors[1]["at_high"]["dri"].get<double>(), at(rows[4], "dri"));
    // Less thrust, later emergence (a sanity check that low and high are not swapped).
    EXPECT_GT(at(rows[1], "emergence_s"), at(rows[2], "emergence_s"));
#ifdef TRES_TEST_HAVE_RENDER
    EXPECT_EQ(sens[0]["figure"], "fig-tornado-t.png");
    EXPECT_EQ(image::read_png(out / "fig-tornado-t.png").image.width, 1700);
#endif
  }
  EXPECT_NE(first.err.find("claims tested"), std::string::npos) << first.err;
  EXPECT_NE(html.find("id=\"launch\""), std::string::npos);
#ifdef TRES_TEST_HAVE_RENDER
  const auto& figs = rj["appendix"]["launch_instants"]["figures"];
  ASSERT_EQ(figs.size(), 1U);
  EXPECT_EQ(figs[0]["figure"], "fig-launch-04.png");
  EXPECT_EQ(figs[0]["runs"], nlohmann::json::array({"8"}));
  const auto png = image::read_png(out / "fig-launch-04.png");
  EXPECT_EQ(png.image.width, 1700);
  EXPECT_NE(html.find("<a href=\"fig-launch-04.png\">"), std::string::npos);
#endif

  // A rerun with nothing changed simulates none of it and rewrites nothing.
  const auto before = mtimes(out);
  const auto again = run_tres(cmd, tmp);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("launch instants: 24 runs (0 simulated)"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("claims unchanged"), std::string::npos) << again.err;
  EXPECT_EQ(mtimes(out), before);
}

}  // namespace
}  // namespace tres::test
