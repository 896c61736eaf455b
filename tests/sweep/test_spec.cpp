// Sweep files: grid expansion, Latin hypercube and Monte Carlo sampling (same seed, same
// rows), and the FILE:LINE: FIELD: errors of bad files.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "sweep_test_util.hpp"
#include "tres/common/error.hpp"
#include "tres/sweep/sweep.hpp"

using namespace tres;
using tres::test::TempDir;

namespace {

sweep::Sweep parse(const std::string& body, const std::string& name = "s.yaml") {
  return sweep::parse_sweep("base: " + test::condition("condition-01.yaml") + "\n" + body, "/tmp/" + name);
}

std::string error_of(const std::string& body) {
  try {
    (void)parse(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(SweepSpec, GridIsTheFullFactorialLastVariableFastest) {
  const auto sw = parse(
      "grid:\n"
      "  airspeed: [100 kt, 200 kt, 300 kt]\n"
      "  WA1: {from: 0 deg/s, to: 200 deg/s, steps: 11}\n"
      "  THARV: [77 deg, 63 deg]\n");
  ASSERT_EQ(sw.runs, 66);
  ASSERT_EQ(sw.variables.size(), 3U);
  EXPECT_EQ(sw.variables[1].values.size(), 11U);
  EXPECT_EQ(sw.variables[1].values[5], 100.0);
  EXPECT_EQ(sw.variables[1].values[10], 200.0);
  EXPECT_EQ(sweep::run_values(sw, 0), (std::vector<double>{100, 0, 77}));
  EXPECT_EQ(sweep::run_values(sw, 1), (std::vector<double>{100, 0, 63}));
  EXPECT_EQ(sweep::run_values(sw, 2), (std::vector<double>{100, 20, 77}));
  EXPECT_EQ(sweep::run_values(sw, 22), (std::vector<double>{200, 0, 77}));
  EXPECT_EQ(sweep::run_values(sw, 65), (std::vector<double>{300, 200, 63}));
  EXPECT_EQ(sweep::results_header(sw),
            "run,airspeed [kt],WA1 [deg/s],THARV [deg],extracted,clear,success,clearance_ft,peak_gees,dri,emergence_s,"
            "egress_s,miss_ft,miss_part,tail_clearance_ft,envelope_ft,inside_envelope,snatch_peak_g,tow_mean_gmm2_g,"
            "recontact_late_strike,line_fouled,margin_ft");
  // The values reach the scenario: condition 1 gives DPA, so airspeed scales it.
  const auto s = sweep::run_scenario(sw, 65);
  EXPECT_NEAR(s.aircraft.DPA_E_ft_s->norm(), 300 * 1.6878098571011957, 1e-9);
  EXPECT_NEAR(s.params.THARV, 63 * M_PI / 180, 1e-15);
  for (const auto& row : s.aircraft.table) EXPECT_NEAR(row.w_EA_A(0), 200 * M_PI / 180, 1e-12);
}

TEST(SweepSpec, SetBlockAndBareNumbersUseTheBareUnit) {
  const auto sw = parse("set:\n  THARV: 63 deg\ngrid:\n  VRL: [100, 120]\n  CROPE: [1.0, 1.4]\n");
  EXPECT_EQ(sw.variables[0].unit, "ft/s");
  EXPECT_EQ(sw.variables[1].unit, "");
  EXPECT_EQ(sw.variables[1].header(), "CROPE");
  EXPECT_NEAR(sw.base.params.THARV, 63 * M_PI / 180, 1e-15);
  EXPECT_EQ(sweep::run_scenario(sw, 3).params.VRL, 120.0);
}

TEST(SweepSpec, MonteCarloSameSeedSameRows) {
  const std::string body =
      "monte_carlo:\n  runs: 2000\n  seed: 1\n  vary:\n    WTM: {normal: [200 lb, 15 lb]}\n"
      "    LJTMAX: {uniform: [1800 lbf, 2200 lbf]}\n";
  const auto a = parse(body), b = parse(body);
  const auto c = parse(
      "monte_carlo:\n  runs: 2000\n  seed: 2\n  vary:\n    WTM: {normal: [200 lb, 15 lb]}\n"
      "    LJTMAX: {uniform: [1800 lbf, 2200 lbf]}\n");
  double sum = 0, sum2 = 0, lo = 1e9, hi = -1e9;
  int differ = 0;
  for (std::int64_t i = 0; i < 2000; ++i) {
    const auto v = sweep::run_values(a, i);
    ASSERT_EQ(v, sweep::run_values(b, i));
    differ += v != sweep::run_values(c, i);
    sum += v[0];
    sum2 += v[0] * v[0];
    lo = std::min(lo, v[1]);
    hi = std::max(hi, v[1]);
  }
  EXPECT_EQ(differ, 2000);
  const double mean = sum / 2000, sd = std::sqrt(sum2 / 2000 - mean * mean);
  EXPECT_NEAR(mean, 200, 5 * 15 / std::sqrt(2000.0));  // 5 sigma of the mean
  EXPECT_NEAR(sd, 15, 15 * 5 / std::sqrt(2 * 2000.0));
  EXPECT_GE(lo, 1800);
  EXPECT_LE(hi, 2200);
  // Golden: pins generator, seed-sequence and AS 241 (run 0 draws u = 0.5599818914378716 first).
  EXPECT_NEAR(sweep::run_values(a, 0)[0], 200 + 15 * 0.15092330398934886, 1e-12);
}

TEST(SweepSpec, LatinHypercubeFillsEveryStratumOnce) {
  const std::string body =
      "latin_hypercube:\n  runs: 50\n  seed: 9\n  vary:\n    VRL: {uniform: [100 ft/s, 120 ft/s]}\n"
      "    TL: {uniform: [9 ft, 11 ft]}\n";
  const auto a = parse(body), b = parse(body);
  std::set<int> s0, s1;
  for (std::int64_t i = 0; i < 50; ++i) {
    const auto v = sweep::run_values(a, i);
    ASSERT_EQ(v, sweep::run_values(b, i));
    s0.insert(static_cast<int>(std::floor((v[0] - 100) / 20 * 50)));
    s1.insert(static_cast<int>(std::floor((v[1] - 9) / 2 * 50)));
  }
  EXPECT_EQ(s0.size(), 50U);
  EXPECT_EQ(s1.size(), 50U);
  EXPECT_EQ(*s0.begin(), 0);
  EXPECT_EQ(*s0.rbegin(), 49);
}

TEST(SweepSpec, ShardsAreContiguousAndCoverEveryRun) {
  std::int64_t next = 0;
  for (int i = 1; i <= 7; ++i) {
    const auto [a, b] = sweep::shard_range(100, {i, 7});
    EXPECT_EQ(a, next);
    next = b;
  }
  EXPECT_EQ(next, 100);
  EXPECT_THROW((void)sweep::parse_shard("0/3"), InputError);
  EXPECT_THROW((void)sweep::parse_shard("4/3"), InputError);
  EXPECT_THROW((void)sweep::parse_shard("x"), InputError);
  EXPECT_EQ(sweep::parse_shard("2/3").index, 2);
}

TEST(SweepSpec, BadFilesNameFileLineAndField) {
  // Line 1 is base:, so the body starts on line 2.
  EXPECT_EQ(error_of("grid:\n  airsped: [100 kt]\n"),
            "/tmp/s.yaml:3: grid.airsped: unknown variable; did you mean 'airspeed'?");
  EXPECT_EQ(error_of("grid:\n  airspeed: [100 kt, 200 kg]\n"),
            "/tmp/s.yaml:3: grid.airspeed[1]: unit 'kg' is a mass, expected a speed such as ft/s");
  EXPECT_EQ(error_of("grid:\n  WA1: {from: 0 deg/s, to: 200 deg/s, steps: 0}\n"),
            "/tmp/s.yaml:3: grid.WA1.steps: 0 is out of range; expected 1 to 1000000");
  EXPECT_EQ(error_of("monte_carlo:\n  runs: 10\n  seed: 1\n  vary:\n    WTM: {gaussian: [200 lb, 15 lb]}\n"),
            "/tmp/s.yaml:6: monte_carlo.vary.WTM.gaussian: unknown distribution; expected uniform or normal");
  EXPECT_EQ(error_of("grid:\n  airspeed: [100 kt, 200 ft/s]\n"),
            "/tmp/s.yaml:3: grid.airspeed[1]: mixed units 'kt' and 'ft/s'; give every value of one variable in the "
            "same unit");
  // (the range itself is sim's: only the place and the start are asserted here)
  EXPECT_TRUE(
      error_of("grid:\n  VRL: [100, -5]\n").starts_with("/tmp/s.yaml:3: grid.VRL: -5 ft/s is out of range; expected"))
      << error_of("grid:\n  VRL: [100, -5]\n");
  EXPECT_EQ(error_of("gird:\n  VRL: [100]\n"), "/tmp/s.yaml:2: gird: unknown key; did you mean 'grid'?");
  EXPECT_EQ(error_of("monte_carlo:\n  runs: 10\n  vary:\n    WTM: {normal: [200 lb, 15 lb]}\n"),
            "/tmp/s.yaml:3: monte_carlo.seed: missing; an integer, so the sample can be reproduced");
  EXPECT_EQ(error_of("monte_carlo:\n  runs: 10\n  seed: 1\n  vary:\n    WTM: {normal: [200 lb, 0 lb]}\n"),
            "/tmp/s.yaml:6: monte_carlo.vary.WTM.normal[1]: the standard deviation must be above zero");
  try {
    (void)sweep::parse_sweep("base: nowhere.yaml\ngrid:\n  VRL: [100]\n", "/tmp/s.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp/s.yaml:1: base: '/tmp/nowhere.yaml' not found");
  }
}
