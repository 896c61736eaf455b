// Running sweeps: a map with a known boundary, results independent of --jobs, shards merged
// byte-identical to the unsharded run, resume after an interruption (in the library and by
// killing the tres process), and the command line's errors.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sweep_test_util.hpp"
#include "tres/common/error.hpp"
#include "tres/sweep/runner.hpp"

using namespace tres;
using tres::test::slurp;
using tres::test::TempDir;

namespace {

const pipeline::Judge& shared_judge() {
  static const pipeline::Judge j;
  return j;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cur;
    for (char ch : line) {
      if (ch == ',') {
        f.push_back(cur);
        cur.clear();
      } else
        cur += ch;
    }
    f.push_back(cur);
    rows.push_back(f);
  }
  return rows;
}

bool is_number(const std::string& s) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && ec == std::errc() && p == s.data() + s.size();
}

/// The judged columns of a real run's row are there and well formed: booleans true/false (or
/// empty where docs/model.md §10 allows null), numbers in full, a part name of the model, margin_ft
/// the miss distance of a clear run and the clearance of a struck one. Values are checked on
/// synthetic outcomes (test_result_row.cpp).
void expect_judged_columns(const std::vector<std::string>& header, const std::vector<std::string>& r) {
  const std::vector<std::string> judged = {
      "extracted",       "clear",         "success",           "clearance_ft",
      "peak_gees",       "dri",           "emergence_s",       "egress_s",
      "miss_ft",         "miss_part",     "tail_clearance_ft", "envelope_ft",
      "inside_envelope", "snatch_peak_g", "tow_mean_gmm2_g",   "recontact_late_strike",
      "line_fouled",     "margin_ft"};
  ASSERT_EQ(header.size(), r.size());
  ASSERT_GE(header.size(), judged.size());
  const std::size_t base = header.size() - judged.size();
  ASSERT_EQ(std::vector<std::string>(header.begin() + static_cast<long>(base), header.end()), judged);
  auto cell = [&](const std::string& name) {
    const auto at = std::find(judged.begin(), judged.end(), name) - judged.begin();
    return r.at(base + static_cast<std::size_t>(at));
  };
  for (const char* b : {"extracted", "success"})
    EXPECT_TRUE(cell(b) == "true" || cell(b) == "false") << b << ": " << cell(b);
  for (const char* b : {"clear", "inside_envelope", "recontact_late_strike", "line_fouled"})
    EXPECT_TRUE(cell(b).empty() || cell(b) == "true" || cell(b) == "false") << b << ": " << cell(b);
  for (const char* n : {"clearance_ft", "emergence_s", "egress_s", "miss_ft", "tail_clearance_ft", "envelope_ft",
                        "snatch_peak_g", "tow_mean_gmm2_g", "margin_ft"})
    EXPECT_TRUE(cell(n).empty() || is_number(cell(n))) << n << ": " << cell(n);
  EXPECT_TRUE(is_number(cell("peak_gees"))) << cell("peak_gees");
  EXPECT_TRUE(is_number(cell("dri"))) << cell("dri");
  const std::set<std::string> parts = {"",          "fin",        "tailplane_left", "tailplane_right",
                                       "wing_left", "wing_right", "propeller"};
  EXPECT_TRUE(parts.count(cell("miss_part"))) << cell("miss_part");
  EXPECT_EQ(cell("miss_ft").empty(), cell("miss_part").empty());
  if (cell("clear") == "true") {
    EXPECT_EQ(cell("margin_ft"), cell("miss_ft"));
  } else if (cell("clear") == "false" && cell("extracted") == "true") {
    EXPECT_EQ(cell("margin_ft"), cell("clearance_ft"));
  }
  if (cell("extracted") == "false") {
    for (const char* n :
         {"emergence_s", "egress_s", "miss_ft", "miss_part", "envelope_ft", "inside_envelope", "margin_ft"})
      EXPECT_EQ(cell(n), "") << "not extracted: " << n;
  }
}

}  // namespace

TEST(SweepRun, KnownBoundaryTmaxAgainstEmergence) {
  TempDir tmp("boundary");
  const auto file = tmp.write("b.yaml", test::boundary_sweep());
  const auto sw = sweep::load_sweep(file);
  ASSERT_EQ(sw.runs, 16);
  const auto rep = sweep::run_sweep(sw, tmp / "out", shared_judge(), {.jobs = 2});
  ASSERT_TRUE(rep.complete);
  const auto rows = csv_rows(slurp(tmp / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 17U);
  EXPECT_EQ(rows[0][1], "LJTMAX [lbf]");
  EXPECT_EQ(rows[0][2], "TMAX [s]");
  // Per LJTMAX: failures (not extracted) up to a TMAX, successes after, and every success
  // emerged before its TMAX. A weaker rocket emerges later, so its boundary is at a larger TMAX.
  double boundary[2] = {0, 0};
  for (int l = 0; l < 2; ++l) {
    bool seen_success = false;
    for (int k = 0; k < 8; ++k) {
      const auto& r = rows[static_cast<std::size_t>(1 + 8 * l + k)];
      const double tmax = std::stod(r[2]);
      const bool success = r[5] == "true";
      ASSERT_EQ(r.size(), 21U);
      expect_judged_columns(rows[0], r);
      EXPECT_EQ(r[3], r[5]) << "extraction decides success here";
      if (success) {
        EXPECT_LT(std::stod(r[9]), tmax);
        if (!seen_success) boundary[l] = tmax;
        seen_success = true;
      } else {
        EXPECT_FALSE(seen_success) << "success must not come back to failure as TMAX grows";
        EXPECT_EQ(r[9], "") << "not extracted: no emergence time";
        EXPECT_EQ(r[6], "") << "not extracted: no clearance";
      }
    }
    EXPECT_TRUE(seen_success);
  }
  EXPECT_GT(boundary[0], boundary[1]);  // 1000 lbf after 2000 lbf
  EXPECT_GT(boundary[1], 0.20);
}

TEST(SweepRun, JobsDoNotChangeTheBytes) {
  TempDir tmp("jobs");
  const auto sw = sweep::load_sweep(tmp.write("b.yaml", test::boundary_sweep()));
  (void)sweep::run_sweep(sw, tmp / "j1", shared_judge(), {.jobs = 1});
  (void)sweep::run_sweep(sw, tmp / "j3", shared_judge(), {.jobs = 3});
  EXPECT_EQ(slurp(tmp / "j1" / "results.csv"), slurp(tmp / "j3" / "results.csv"));
  EXPECT_EQ(slurp(tmp / "j1" / "sweep.json"), slurp(tmp / "j3" / "sweep.json"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "j1" / "parts"));
}

TEST(SweepRun, ResumeRedoesNothingFinished) {
  TempDir tmp("resume");
  const auto sw = sweep::load_sweep(tmp.write("b.yaml", test::boundary_sweep(20)));  // 40 runs, 3 chunks
  (void)sweep::run_sweep(sw, tmp / "whole", shared_judge(), {.jobs = 1});
  // Interrupted after one chunk: no results.csv, one record.
  const auto first = sweep::run_sweep(sw, tmp / "part", shared_judge(), {.jobs = 1, .stop_after_chunks = 1});
  EXPECT_FALSE(first.complete);
  EXPECT_FALSE(std::filesystem::exists(tmp / "part" / "results.csv"));
  EXPECT_EQ(first.computed, sweep::kChunkRuns);
  const auto second = sweep::run_sweep(sw, tmp / "part", shared_judge(), {.jobs = 2});
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.resumed, sweep::kChunkRuns);
  EXPECT_EQ(second.computed, 40 - sweep::kChunkRuns);
  EXPECT_EQ(slurp(tmp / "part" / "results.csv"), slurp(tmp / "whole" / "results.csv"));
  const auto third = sweep::run_sweep(sw, tmp / "part", shared_judge(), {.jobs = 1});
  EXPECT_EQ(third.computed, 0);
  // Another sweep into the same folder is refused.
  const auto other = sweep::load_sweep(tmp.write("c.yaml", test::boundary_sweep(3)));
  EXPECT_THROW((void)sweep::run_sweep(other, tmp / "part", shared_judge(), {}), InputError);
}

TEST(SweepCli, ShardsMergeByteIdenticalToTheUnshardedRun) {
  TempDir tmp("shards");
  const auto file = tmp.write("b.yaml", test::boundary_sweep(10)).string();
  ASSERT_EQ(test::run_tres("sweep " + file + " --out " + (tmp / "all").string() + " -j 2", tmp).exit_code, 0);
  std::string dirs;
  for (int i = 1; i <= 3; ++i) {
    const auto d = (tmp / ("s" + std::to_string(i))).string();
    const auto r = test::run_tres(fmt::format("sweep {} --out {} --shard {}/3", file, d, i), tmp);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    dirs += " " + d;
    EXPECT_NE(slurp(d + "/sweep.json").find("\"shard\""), std::string::npos);
  }
  // Out of order on the command line on purpose.
  const auto m = test::run_tres("sweep merge " + (tmp / "s3").string() + " " + (tmp / "s1").string() + " " +
                                    (tmp / "s2").string() + " --out " + (tmp / "merged").string(),
                                tmp);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(slurp(tmp / "merged" / "results.csv"), slurp(tmp / "all" / "results.csv"));
  EXPECT_EQ(slurp(tmp / "merged" / "sweep.json"), slurp(tmp / "all" / "sweep.json"));
  // A shard left out is named.
  const auto bad = test::run_tres(
      "sweep merge " + (tmp / "s1").string() + " " + (tmp / "s3").string() + " --out " + (tmp / "bad").string(), tmp);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("is missing"), std::string::npos) << bad.err;
}

TEST(SweepCli, ResumeAfterTheProcessIsKilled) {
  TempDir tmp("kill");
  // 24 x 4 runs of up to 0.8 s of flight: long enough to be killed part-way.
  const auto file = tmp.write("k.yaml", "base: " + test::condition("condition-01.yaml") +
                                            "\ngrid:\n  LJTMAX: [1000 lbf, 1500 lbf, 2000 lbf, 2500 lbf]\n"
                                            "  TMAX: {from: 0.2 s, to: 0.8 s, steps: 24}\n");
  const auto out = tmp / "out";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string f = file.string(), o = out.string();
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    execl(TRES_EXE, TRES_EXE, "sweep", f.c_str(), "--out", o.c_str(), "--jobs", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill as soon as the first chunk is recorded.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool recorded = false;
  while (std::chrono::steady_clock::now() < deadline && !recorded) {
    std::error_code ec;
    if (std::filesystem::is_directory(out / "parts", ec))
      for (const auto& e : std::filesystem::directory_iterator(out / "parts", ec))
        if (e.path().extension() == ".csv") recorded = true;
    if (!recorded) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(recorded);
  if (std::filesystem::exists(out / "results.csv")) GTEST_SKIP() << "the sweep finished before it could be killed";
  // No half-written final file, only finished records (temporary siblings may remain).
  const auto r = test::run_tres("sweep " + file.string() + " --out " + out.string() + " -j 2", tmp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("(0 resumed"), std::string::npos) << r.out;
  ASSERT_EQ(test::run_tres("sweep " + file.string() + " --out " + (tmp / "fresh").string() + " -j 2", tmp).exit_code,
            0);
  EXPECT_EQ(slurp(out / "results.csv"), slurp(tmp / "fresh" / "results.csv"));
}

TEST(SweepCli, BadSweepFileExitsTwoWithFileLineField) {
  TempDir tmp("bad");
  const auto file =
      tmp.write("bad.yaml", "base: " + test::condition("condition-01.yaml") + "\ngrid:\n  THARVV: [77 deg]\n");
  const auto r = test::run_tres("sweep " + file.string() + " --out " + (tmp / "o").string(), tmp);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, file.string() + ":3: grid.THARVV: unknown variable; did you mean 'THARV'?\n");
  EXPECT_FALSE(std::filesystem::exists(tmp / "o"));
  const auto s = test::run_tres("sweep " + file.string() + " --out " + (tmp / "o").string() + " --shard 3/2", tmp);
  EXPECT_EQ(s.exit_code, 2);
}

TEST(SweepCli, PlotSweepWritesAPng) {
  TempDir tmp("plot");
  const auto file = tmp.write("b.yaml", test::boundary_sweep(4));
  ASSERT_EQ(test::run_tres("sweep " + file.string() + " --out " + (tmp / "o").string(), tmp).exit_code, 0);
  const auto r =
      test::run_tres("plot sweep " + (tmp / "o").string() + " -o " + (tmp / "map.png").string() + " --dpi 60", tmp);
  if (r.exit_code != 0 && r.err.find("sweep") != std::string::npos && r.err.find("plot") == std::string::npos)
    GTEST_SKIP() << "tres built without the renderer";
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = slurp(tmp / "map.png");
  ASSERT_GT(png.size(), 8U);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}
