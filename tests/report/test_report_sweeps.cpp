// `tres report --sweeps` end to end on a small report (--only 1) with a folder of two tiny
// sweep files (a 2 x 2 grid over roll rate and airspeed, an 8-run Monte Carlo): the appendix
// on the page and in report.json against the sweeps' own results.csv, valid PNGs, a rerun
// that does nothing, --jobs 1 and 2 byte-identical, a changed sweep file redoing only its
// sweep, a killed sweep resumed, markup in a sweep title escaped, and bad sweep files and
// lists as FILE:LINE: errors with exit 2 before anything runs. The findings' sentences are
// also checked on made-up tables (a tilt map with failures, a rate map, a sample).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../report/src/report_pages.hpp"
#include "../cli/cli_harness.hpp"
#include "report_test_util.hpp"
#ifdef TRES_TEST_HAVE_RENDER
#include "tres/image/image.hpp"
#endif

namespace tres::test {
namespace {

namespace fs = std::filesystem;

/// A value as the findings write it (up to six significant digits: "180", "0.05").
std::string fmt_like(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

const char* const kGridTitle = "Roll <script>alert(1)</script> & airspeed";

/// The sweeps folder: appendix.txt and two tiny sweeps over the committed condition 1.
fs::path write_sweeps(const TempDir& tmp, const std::string& grid_airspeeds = "[100 kt, 300 kt]") {
  const fs::path dir = tmp / "sweeps";
  fs::create_directories(dir);
  const std::string base = "base: " + source_path("report/conditions/condition-01.yaml") + "\n";
  std::ofstream(dir / "appendix.txt") << "# the test's appendix\ngrid.yaml\n\nmc.yaml  # eight runs\n";
  std::ofstream(dir / "grid.yaml") << "title: \"" << kGridTitle << "\"\n"
                                   << base << "grid:\n  airspeed: " << grid_airspeeds
                                   << "\n  WA1: [0 deg/s, 180 deg/s]\n";
  std::ofstream(dir / "mc.yaml") << "title: \"Monte Carlo, eight runs\"\n"
                                 << base
                                 << "monte_carlo:\n  runs: 8\n  seed: 3\n  vary:\n    WTM: {normal: [200 lb, 15 lb]}\n"
                                    "    VRL: {uniform: [105 ft/s, 125 ft/s]}\n";
  return dir;
}

Invocation report(const TempDir& tmp, const fs::path& out, const fs::path& sweeps,
                  const std::string& extra = "--jobs 2") {
  return run_tres("report --no-animations --only 1 -o " + out.string() + " --conditions " +
                      source_path("report/conditions") + " --sweeps --sweeps-dir " + sweeps.string() + " " + extra,
                  tmp);
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  [[nodiscard]] std::size_t col(const std::string& name) const {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  }
};
Csv read_csv(const fs::path& p) {
  Csv c;
  std::istringstream in(slurp(p));
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    if (!l.empty() && l.back() == ',') f.emplace_back();
    return f;
  };
  if (std::getline(in, line)) c.header = split(line);
  while (std::getline(in, line)) c.rows.push_back(split(line));
  return c;
}

class ReportSweeps : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("MESA_SHADER_CACHE_DIR", (std::string(TRES_BINARY_DIR) + "/mesa-shader-cache").c_str(), 0);
  }
};

TEST_F(ReportSweeps, AppendixMatchesTheSweepsAndIsIncremental) {
  const TempDir tmp("report_sweeps");
  const fs::path sweeps = write_sweeps(tmp);
  const fs::path out = tmp / "out";
  const auto first = report(tmp, out, sweeps);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("appendix: 2 sweeps, 12 runs (12 simulated)"), std::string::npos) << first.err;

  // report.json's appendix against each sweep's results.csv.
  const auto rj = read_json(out / "report.json");
  ASSERT_TRUE(rj.contains("appendix")) << rj.dump(2);
  const auto& list = rj["appendix"]["sweeps"];
  ASSERT_EQ(list.size(), 2U);
  EXPECT_EQ(list[0]["name"], "grid");
  EXPECT_EQ(list[0]["title"], kGridTitle);
  EXPECT_EQ(list[0]["sampling"], "grid");
  EXPECT_EQ(list[1]["name"], "mc");
  EXPECT_EQ(list[1]["sampling"], "monte_carlo");
  for (const auto& s : list) {
    SCOPED_TRACE(s["name"].get<std::string>());
    const Csv csv = read_csv(out / s["results"].get<std::string>());
    const std::size_t ok = csv.col("success");
    std::size_t successes = 0;
    for (const auto& r : csv.rows) successes += r.at(ok) == "true" ? 1 : 0;
    EXPECT_EQ(s["runs"], csv.rows.size());
    EXPECT_EQ(s["successes"], successes);
    EXPECT_EQ(s["fingerprint"], read_json(out / s["dir"].get<std::string>() / "sweep.json")["fingerprint"]);
    EXPECT_FALSE(s["finding"].get<std::string>().empty());
  }
  EXPECT_EQ(list[0]["runs"], 4);
  EXPECT_EQ(list[1]["runs"], 8);

  // The findings state what the rows show: the grid's first failing roll rate, the sample's P(success).
  {
    const Csv csv = read_csv(out / "sweeps/grid/results.csv");
    std::optional<double> first_fail;
    for (const auto& r : csv.rows) {
      if (r.at(csv.col("success")) == "false") {
        const double wa1 = std::stod(r.at(csv.col("WA1 [deg/s]")));
        first_fail = first_fail ? std::min(*first_fail, wa1) : wa1;
      }
    }
    const auto& n = list[0]["numbers"];
    EXPECT_EQ(n["kind"], "rate");
    EXPECT_EQ(n["variable"], "WA1");
    if (first_fail) {
      EXPECT_EQ(n["lowest_failing"], *first_fail);
      EXPECT_NE(list[0]["finding"].get<std::string>().find(fmt_like(*first_fail) + "°/s"), std::string::npos)
          << list[0]["finding"];
    } else {
      EXPECT_TRUE(n["lowest_failing"].is_null());
      EXPECT_NE(list[0]["finding"].get<std::string>().find("no run fails"), std::string::npos) << list[0]["finding"];
    }
    EXPECT_NE(list[0]["finding"].get<std::string>().find("100°/s"), std::string::npos) << list[0]["finding"];
    const auto& m = list[1]["numbers"];
    EXPECT_EQ(m["kind"], "probability");
    const double p = list[1]["successes"].get<double>() / 8.0;
    EXPECT_DOUBLE_EQ(m["p_success"].get<double>(), p);
    EXPECT_LE(m["interval_95"][0].get<double>(), p);
    EXPECT_GE(m["interval_95"][1].get<double>(), p);
    EXPECT_NE(list[1]["finding"].get<std::string>().find("P(success) = "), std::string::npos) << list[1]["finding"];
  }

  // The page: the appendix with both sweeps, the title escaped.
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("<h2 id=\"appendix\">Appendix: envelope sweeps</h2>"), std::string::npos);
  EXPECT_NE(html.find("id=\"sweep-grid\""), std::string::npos);
  EXPECT_NE(html.find("id=\"sweep-mc\""), std::string::npos);
  EXPECT_NE(html.find("Roll &lt;script&gt;alert(1)&lt;/script&gt; &amp; airspeed"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("</html>\n"), std::string::npos);

#ifdef TRES_TEST_HAVE_RENDER
  for (const auto& s : list) {
    SCOPED_TRACE(s["name"].get<std::string>());
    ASSERT_TRUE(s["figure"].is_string());
    const std::string file = s["figure"].get<std::string>();
    EXPECT_EQ(file, "fig-sweep-" + s["name"].get<std::string>() + ".png");
    EXPECT_NE(html.find("<a href=\"" + file + "\"><img src=\"thumbs/" + file + "\""), std::string::npos);
    const auto png = image::read_png(out / file);
    EXPECT_EQ(png.image.width, 1700);
    EXPECT_EQ(png.metadata.at("Title"), s["title"].get<std::string>());
    EXPECT_EQ(png.metadata.at("sweep_fingerprint"), s["fingerprint"].get<std::string>());
    EXPECT_NE(png.metadata.at("reconstruction_note").find("reconstruction"), std::string::npos);
    EXPECT_EQ(image::read_png(out / "thumbs" / file).image.width, 425);
  }
  EXPECT_NE(first.err.find("2 sweep figures (2 drawn)"), std::string::npos) << first.err;
#endif

  // A rerun with nothing changed simulates nothing, draws nothing and touches no file.
  const auto before = mtimes(out);
  const auto again = report(tmp, out, sweeps);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("appendix: 2 sweeps, 12 runs (0 simulated)"), std::string::npos) << again.err;
#ifdef TRES_TEST_HAVE_RENDER
  EXPECT_NE(again.err.find("2 sweep figures (0 drawn)"), std::string::npos) << again.err;
#endif
  EXPECT_EQ(mtimes(out), before);

  // --jobs 1 writes the same bytes.
  const fs::path out1 = tmp / "out1";
  const auto serial = report(tmp, out1, sweeps, "--jobs 1");
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  expect_same_bytes(out, out1);

  // A sweep killed partway (no results.csv, not in the manifest) is resumed in its folder, not
  // replaced, and completes to the same bytes; nothing else is redone.
  {
    auto manifest = read_json(out / "manifest.json");
    manifest["sweeps"].erase("mc");
    std::ofstream(out / "manifest.json") << manifest.dump(2) << "\n";
    fs::remove(out / "sweeps/mc/results.csv");
  }
  const std::string mc_results = slurp(out1 / "sweeps/mc/results.csv");
  const auto resumed = report(tmp, out, sweeps);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("12 runs (8 simulated)"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("(0 drawn)"), std::string::npos) << resumed.err;
  EXPECT_EQ(fs::last_write_time(out / "sweeps/mc/sweep.json"), before.at("sweeps/mc/sweep.json"));
  EXPECT_EQ(slurp(out / "sweeps/mc/results.csv"), mc_results);
  expect_same_bytes(out, out1);

  // A changed sweep file redoes that sweep (its folder replaced) and its figure only.
  const auto before_change = mtimes(out);
  (void)write_sweeps(tmp, "[100 kt, 200 kt]");
  const auto changed = report(tmp, out, sweeps);
  ASSERT_EQ(changed.exit_code, 0) << changed.err;
  EXPECT_NE(changed.err.find("appendix: 2 sweeps, 12 runs (4 simulated)"), std::string::npos) << changed.err;
  const auto after = mtimes(out);
  for (const auto& [rel, t] : before_change) {
    const bool redone = rel.rfind("sweeps/grid/", 0) == 0 || rel == "fig-sweep-grid.png" ||
                        rel == "thumbs/fig-sweep-grid.png" || rel == "report.json" || rel == "index.html" ||
                        rel == "manifest.json";
    if (!redone) {
      EXPECT_EQ(after.at(rel), t) << rel << " was rewritten";
    }
  }
  EXPECT_NE(slurp(out / "sweeps/grid/results.csv").find("\n2,200,"), std::string::npos);
#ifdef TRES_TEST_HAVE_RENDER
  EXPECT_NE(changed.err.find("2 sweep figures (1 drawn)"), std::string::npos) << changed.err;
  EXPECT_NE(after.at("fig-sweep-grid.png"), before_change.at("fig-sweep-grid.png"));
#endif

  // Without --sweeps the page and report.json have no appendix (the folders stay).
  const auto plain = run_tres(
      "report --no-animations --only 1 -o " + out.string() + " --conditions " + source_path("report/conditions"), tmp);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.err.find("appendix"), std::string::npos) << plain.err;
  EXPECT_FALSE(read_json(out / "report.json").contains("appendix"));
  EXPECT_EQ(slurp(out / "index.html").find("id=\"appendix\""), std::string::npos);
}

TEST_F(ReportSweeps, BadSweepFilesAreInputErrorsBeforeAnythingRuns) {
  const TempDir tmp("report_sweeps_bad");
  const fs::path sweeps = write_sweeps(tmp);
  const fs::path out = tmp / "out";
  auto expect_error = [&](const std::string& needle) {
    const auto r = report(tmp, out, sweeps);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "runs" / "1")) << "a run started before the inputs were checked";
  };

  std::ofstream(sweeps / "grid.yaml") << "base: " << source_path("report/conditions/condition-01.yaml")
                                      << "\ngrid:\n  airsped: [100 kt, 300 kt]\n";
  expect_error((sweeps / "grid.yaml").string() + ":3: grid.airsped: unknown variable; did you mean 'airspeed'?");

  std::ofstream(sweeps / "appendix.txt") << "mc.yaml\nmissing.yaml\n";
  expect_error((sweeps / "appendix.txt").string() + ":2: missing.yaml: file not found");
  std::ofstream(sweeps / "appendix.txt") << "mc.yaml\n../mc.yaml\n";
  expect_error((sweeps / "appendix.txt").string() + ":2: ../mc.yaml: not a sweep file's name");
  std::ofstream(sweeps / "appendix.txt") << "mc.yaml\n# again\nmc.yaml\n";
  expect_error((sweeps / "appendix.txt").string() + ":3: mc.yaml: listed twice");
  fs::remove(sweeps / "appendix.txt");
  expect_error((sweeps / "appendix.txt").string() + ": cannot be read");

  // --sweeps-dir needs --sweeps.
  const auto alone =
      run_tres("report --no-animations --only 1 -o " + out.string() + " --sweeps-dir " + sweeps.string(), tmp);
  EXPECT_EQ(alone.exit_code, 2) << alone.err;
  EXPECT_NE(alone.err.find("--sweeps"), std::string::npos) << alone.err;
}

/// A made-up table: one row per entry of `values`, success given by `ok`.
tres::SweepData table(const std::vector<std::pair<std::string, std::string>>& vars,
                      const std::vector<std::vector<double>>& values, const std::vector<bool>& ok) {
  tres::SweepData t;
  for (const auto& [name, unit] : vars) {
    tres::SweepVariable v;
    v.name = v.column = name;
    v.unit = unit;
    t.variables.push_back(v);
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    tres::SweepRow r;
    r.values = values[i];
    r.extracted = true;
    r.clear = ok[i];
    r.success = ok[i];
    r.peak_gees = 20.0 + static_cast<double>(i);
    r.dri = 17.0 + static_cast<double>(i);
    t.rows.push_back(r);
  }
  return t;
}

TEST(ReportSweepFindings, TiltMapStatesTheTiltsThatSucceedAndThoseNearest15) {
  // Tilt 0, 10, 14, 16, 20 deg (THARV 90, 80, 76, 74, 70) x 100, 340 kt; failures at 10 deg and at 16 deg / 340 kt.
  std::vector<std::vector<double>> v;
  std::vector<bool> ok;
  for (const double th : {90.0, 80.0, 76.0, 74.0, 70.0}) {
    for (const double kt : {100.0, 340.0}) {
      v.push_back({kt, th});
      ok.push_back(!(th == 80.0 || (th == 74.0 && kt == 340.0)));
    }
  }
  report::detail::SweepInfo info;
  info.sampling = "grid";
  const auto f = report::detail::sweep_finding(table({{"airspeed", "kt"}, {"THARV", "deg"}}, v, ok), info);
  EXPECT_EQ(f.runs, 10);
  EXPECT_EQ(f.successes, 7);
  EXPECT_EQ(f.text,
            "Every run succeeds at launcher tilts of 0°, 14° and 20° at every airspeed from 100 to 340 kt; 3 runs fail "
            "(all extracted, "
            "not clear) at tilts of 10° and 16° (100 and 340 kt). The report: about 15° of launcher tilt suffices up "
            "to 340 kt. At 14° "
            "and 16°, the tilts nearest 15°, 1 of 4 runs fails (340 kt). The smallest tilt at which every run succeeds "
            "is 0°.");
  EXPECT_EQ(f.numbers["kind"], "tilt");
  EXPECT_EQ(f.numbers["failures_nearest_claim"], 1);
  EXPECT_EQ(f.numbers["nearest_claim_deg"], (nlohmann::ordered_json{14.0, 16.0}));
}

TEST(ReportSweepFindings, RateMapStatesTheLimitPerPanelAgainst100DegPerSecond) {
  // WA1 0, 90, 120 deg/s x 100, 300 kt at THARV 77 and 63; at 63 deg one failure at 90 deg/s.
  std::vector<std::vector<double>> v;
  std::vector<bool> ok;
  for (const double kt : {100.0, 300.0}) {
    for (const double wa : {0.0, 90.0, 120.0}) {
      for (const double th : {77.0, 63.0}) {
        v.push_back({kt, wa, th});
        ok.push_back(!((wa == 120.0 && kt == 100.0) || (th == 63.0 && wa == 90.0 && kt == 100.0)));
      }
    }
  }
  report::detail::SweepInfo info;
  info.sampling = "grid";
  const auto f =
      report::detail::sweep_finding(table({{"airspeed", "kt"}, {"WA1", "deg/s"}, {"THARV", "deg"}}, v, ok), info);
  EXPECT_EQ(f.text,
            "At 13° of launcher tilt (THARV 77°): every run succeeds up to a roll rate of 90°/s at every airspeed from "
            "100 to 300 kt; "
            "the only failure is at 120°/s (100 kt), extracted but not clear. At 27° of launcher tilt (THARV 63°): "
            "every run at a roll "
            "rate of 0°/s succeeds at every airspeed from 100 to 300 kt; the first failure is at 90°/s (100 kt), and "
            "both failures "
            "(all extracted, not clear) are at 100 kt. The report: success while roll and pitch rates stay below about "
            "100°/s. Here 1 "
            "of the 8 runs below 100°/s fails, and the lowest failing roll rate is 90°/s, below the report's figure.");
  EXPECT_EQ(f.numbers["panels"][0]["succeeds_up_to"], 90.0);
  EXPECT_EQ(f.numbers["panels"][1]["first_failure_at"], 90.0);
  EXPECT_EQ(f.numbers["lowest_failing"], 90.0);
}

TEST(ReportSweepFindings, SampleStatesPSuccessWithItsWilsonInterval) {
  report::detail::SweepInfo info;
  info.sampling = "monte_carlo";
  info.reference_outcome = "success";
  const auto f = report::detail::sweep_finding(
      table({{"WTM", "lb"}}, {{190}, {200}, {210}, {220}}, {true, true, true, false}), info);
  // Wilson at 95 %: 3 of 4 gives 0.301 to 0.954.
  EXPECT_EQ(f.text,
            "3 of 4 runs succeed with WTM spread: P(success) = 0.750, 95 % Wilson interval 0.301 to 0.954 (the "
            "report's outcome for "
            "the base condition: success). Extracted in 4 and clear in 3 of the runs. Peak g 20.0 to 23.0; DRI 17.0 to "
            "20.0, above 18 "
            "in 2 runs.");
  EXPECT_DOUBLE_EQ(f.numbers["p_success"].get<double>(), 0.75);
}

}  // namespace
}  // namespace tres::test
