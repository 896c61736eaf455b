// one_at_a_time sweeps (docs/sweeps.md, "One factor at a time"): 1 + 2N runs in their order,
// base values in each factor's display unit, the drag-law choices by name, sweep.json's
// record, every FILE:LINE: FIELD: error, and a real run through resume, shards, merge and
// --histories read back as a sensitivity.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sweep_test_util.hpp"
#include "tres/common/error.hpp"
#include "tres/common/sensitivity.hpp"
#include "tres/common/sweep_results.hpp"
#include "tres/sim/parameters.hpp"
#include "tres/sweep/runner.hpp"
#include "tres/sweep/sweep.hpp"

using namespace tres;
using tres::test::slurp;
using tres::test::TempDir;

namespace {

constexpr double kDeg = M_PI / 180.0;

sweep::Sweep parse(const std::string& body) {
  return sweep::parse_sweep("base: " + test::condition("condition-01.yaml") + "\n" + body, "/tmp/s.yaml");
}

std::string error_of(const std::string& body) {
  try {
    (void)parse(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// Line 1 is base:, line 2 one_at_a_time:, line 3 vary:, the factors from line 4.
std::string oat(const std::string& factors) { return "one_at_a_time:\n  vary:\n" + factors; }

constexpr const char* kFive =
    "    LJTMAX: [1600 lbf, 2400 lbf]\n"
    "    THARV: [70 deg, 84 deg]\n"
    "    WTM: [160 lb, 240 lb]\n"
    "    CFR1C: [0.05, 0.3]\n"
    "    ROCKET_AERO: [cg, distributed]\n";

}  // namespace

TEST(SweepOneAtATime, RunsAreTheBaseThenEachFactorLowAndHigh) {
  const auto sw = parse(oat(kFive));
  ASSERT_EQ(sw.sampling, sweep::Sampling::one_at_a_time);
  ASSERT_EQ(sw.runs, 11);
  ASSERT_EQ(sw.variables.size(), 5U);
  // Condition 1 uses the defaults: LJTMAX 2000 lbf, THARV 77 deg, WTM 200 lb, CFR1C 0.1, cg.
  EXPECT_EQ(sweep::run_values(sw, 0), (std::vector<double>{2000, 77, 200, 0.1, 0}));
  EXPECT_EQ(sweep::run_values(sw, 1), (std::vector<double>{1600, 77, 200, 0.1, 0}));
  EXPECT_EQ(sweep::run_values(sw, 2), (std::vector<double>{2400, 77, 200, 0.1, 0}));
  EXPECT_EQ(sweep::run_values(sw, 3), (std::vector<double>{2000, 70, 200, 0.1, 0}));
  EXPECT_EQ(sweep::run_values(sw, 4), (std::vector<double>{2000, 84, 200, 0.1, 0}));
  EXPECT_EQ(sweep::run_values(sw, 5), (std::vector<double>{2000, 77, 160, 0.1, 0}));
  EXPECT_EQ(sweep::run_values(sw, 6), (std::vector<double>{2000, 77, 240, 0.1, 0}));
  EXPECT_EQ(sweep::run_values(sw, 7), (std::vector<double>{2000, 77, 200, 0.05, 0}));
  EXPECT_EQ(sweep::run_values(sw, 8), (std::vector<double>{2000, 77, 200, 0.3, 0}));
  EXPECT_EQ(sweep::run_values(sw, 9), (std::vector<double>{2000, 77, 200, 0.1, 0}));
  EXPECT_EQ(sweep::run_values(sw, 10), (std::vector<double>{2000, 77, 200, 0.1, 1}));
  EXPECT_THROW((void)sweep::run_values(sw, 11), InternalError);

  // Run 0 is the base unchanged (nothing re-applied from text); each run changes one factor.
  EXPECT_EQ(sim::scenario_hash(sweep::run_scenario(sw, 0)), sim::scenario_hash(sw.base));
  const auto r1 = sweep::run_scenario(sw, 1);
  EXPECT_EQ(r1.params.LJTMAX, 1600.0);
  EXPECT_EQ(r1.params.THARV, sw.base.params.THARV);
  const auto r4 = sweep::run_scenario(sw, 4);
  EXPECT_NEAR(r4.params.THARV, 84 * kDeg, 1e-15);
  EXPECT_EQ(r4.params.LJTMAX, 2000.0);
  EXPECT_EQ(sweep::run_scenario(sw, 8).params.CFR1C, 0.3);
  EXPECT_EQ(sweep::run_scenario(sw, 9).params.ROCKET_AERO, sim::AeroLaw::cg);
  EXPECT_EQ(sweep::run_scenario(sw, 10).params.ROCKET_AERO, sim::AeroLaw::distributed);
  EXPECT_EQ(sweep::run_scenario(sw, 10).params.CREW_AERO, sim::AeroLaw::cg);

  // The choice: its levels, its cells by name, no unit.
  const auto& aero = sw.variables[4];
  EXPECT_EQ(aero.levels, (std::vector<std::string>{"cg", "distributed"}));
  EXPECT_EQ(aero.unit, "");
  EXPECT_EQ(aero.cell(1), "distributed");
  EXPECT_EQ(aero.text(0), "cg");
  EXPECT_EQ(sw.variables[0].text(1600), "1600 lbf");
  EXPECT_EQ(sweep::results_header(sw).substr(0, 72),
            "run,LJTMAX [lbf],THARV [deg],WTM [lb],CFR1C,ROCKET_AERO,extracted,clear,");
}

TEST(SweepOneAtATime, BaseValuesInTheDisplayUnitAndAfterSet) {
  // Other units than the parameter's bare one: the base is shown in the file's unit.
  const auto sw =
      parse(oat("    TL: [96 in, 144 in]\n    THARV: [1.2 rad, 1.5 rad]\n    WTM: [70 kg, 110 kg]\n"
                "    TVL: [22.5 lbf/(ft/s), 67.5 lbf/(ft/s)]\n    ACDM1: [5 ft^2, 20 ft^2]\n"));
  EXPECT_EQ(sw.variables[0].unit, "in");
  EXPECT_EQ(sw.variables[0].base, 120.0);  // TL 10 ft
  EXPECT_DOUBLE_EQ(sw.variables[1].base, 77 * kDeg);
  // 200 lbf of weight in kg (through tres's slug and g0): read back, it is 200 lbf again.
  EXPECT_NEAR(sw.variables[2].base, 90.7186, 1e-4);
  std::string err;
  EXPECT_EQ(sim::parse_quantity(sw.variables[2].text(sw.variables[2].base), sim::find_parameter("WTM")->unit, err),
            200.0)
      << err;
  EXPECT_EQ(sw.variables[3].base, 45.0);
  EXPECT_EQ(sw.variables[4].base, 10.0);
  EXPECT_EQ(sweep::run_values(sw, 0)[0], 120.0);
  EXPECT_EQ(sweep::run_values(sw, 1)[0], 96.0);
  EXPECT_NEAR(sweep::run_scenario(sw, 1).params.TL, 8.0, 1e-15);

  // set: changes the base first; a choice's base follows it.
  const auto set = parse(
      "set:\n  THARV: 63 deg\n  CREW_AERO: distributed\n"
      "one_at_a_time:\n  vary:\n    THARV: [56 deg, 70 deg]\n    CREW_AERO: [cg, distributed]\n");
  EXPECT_EQ(set.variables[0].base, 63.0);
  EXPECT_EQ(set.variables[1].base, 1.0);
  EXPECT_EQ(sweep::run_values(set, 0), (std::vector<double>{63, 1}));
  EXPECT_EQ(sweep::run_values(set, 3), (std::vector<double>{63, 0}));
  EXPECT_EQ(sweep::run_scenario(set, 3).params.CREW_AERO, sim::AeroLaw::cg);
  EXPECT_NEAR(sweep::run_scenario(set, 3).params.THARV, 63 * kDeg, 1e-15);
}

TEST(SweepOneAtATime, SweepJsonHoldsLowHighAndBase) {
  const auto j = sweep::sweep_json(parse(oat(kFive)), {});
  EXPECT_EQ(j["sampling"], "one_at_a_time");
  EXPECT_EQ(j["runs"], 11);
  EXPECT_TRUE(j["seed"].is_null());
  EXPECT_TRUE(j["random"].is_null());
  const auto& v = j["variables"];
  ASSERT_EQ(v.size(), 5U);
  EXPECT_EQ(v[0]["column"], "LJTMAX [lbf]");
  EXPECT_EQ(v[0]["low"], 1600.0);
  EXPECT_EQ(v[0]["high"], 2400.0);
  EXPECT_EQ(v[0]["base"], 2000.0);
  EXPECT_EQ(v[1]["base"], 77.0);
  EXPECT_FALSE(v[0].contains("levels"));
  EXPECT_EQ(v[4]["low"], "cg");
  EXPECT_EQ(v[4]["high"], "distributed");
  EXPECT_EQ(v[4]["base"], "cg");
  EXPECT_EQ(v[4]["levels"], nlohmann::ordered_json::array({"cg", "distributed"}));
}

TEST(SweepOneAtATime, ErrorsNameFileLineAndField) {
  const std::string only =
      "one_at_a_time varies parameters only (docs/model.md §9, tres params) and ROCKET_AERO, CREW_AERO";
  for (const char* name : {"airspeed", "WA1", "start", "PA2", "TRF", "ignition", "JUDGE_HORIZON"}) {
    EXPECT_EQ(
        error_of(oat(fmt::format("    {}: [1, 2]\n", name))),
        fmt::format(
            "/tmp/s.yaml:4: one_at_a_time.vary.{}: not an escape-system parameter; {}; vary it in a grid or fix it "
            "under set:",
            name, only));
  }
  EXPECT_EQ(
      error_of(oat("    LJTMX: [1600 lbf, 2400 lbf]\n")),
      fmt::format("/tmp/s.yaml:4: one_at_a_time.vary.LJTMX: unknown parameter; did you mean 'LJTMAX'? ({})", only));
  EXPECT_EQ(
      error_of(oat("    ROCKET_AREO: [cg, distributed]\n")),
      fmt::format("/tmp/s.yaml:4: one_at_a_time.vary.ROCKET_AREO: unknown parameter; did you mean 'ROCKET_AERO'? ({})",
                  only));
  EXPECT_EQ(error_of(oat("    QQQQQQQQ: [1, 2]\n")),
            fmt::format("/tmp/s.yaml:4: one_at_a_time.vary.QQQQQQQQ: unknown parameter; {}", only));
  // Exactly two values.
  EXPECT_EQ(error_of(oat("    LJTMAX: [1600 lbf]\n")),
            "/tmp/s.yaml:4: one_at_a_time.vary.LJTMAX: one value given; expected exactly two, [LOW, HIGH]");
  EXPECT_EQ(error_of(oat("    VRL: [95, 115, 135]\n")),
            "/tmp/s.yaml:4: one_at_a_time.vary.VRL: 3 values given; expected exactly two, [LOW, HIGH]");
  EXPECT_EQ(error_of(oat("    VRL: 95\n")), "/tmp/s.yaml:4: one_at_a_time.vary.VRL: expected two values, [LOW, HIGH]");
  EXPECT_EQ(error_of(oat("    CREW_AERO: [cg]\n")),
            "/tmp/s.yaml:4: one_at_a_time.vary.CREW_AERO: one value given; expected exactly two, [LOW, HIGH]");
  EXPECT_EQ(error_of(oat("    LJTMAX: [2000 lbf, 2000 lbf]\n")),
            "/tmp/s.yaml:4: one_at_a_time.vary.LJTMAX: LOW and HIGH are both 2000 lbf; expected two different values");
  // Units as for a grid.
  EXPECT_EQ(error_of(oat("    VRL: [95 ft/s, 30 kg]\n")),
            "/tmp/s.yaml:4: one_at_a_time.vary.VRL[1]: unit 'kg' is a mass, expected a speed such as ft/s");
  EXPECT_EQ(error_of(oat("    TL: [8 ft, 144 in]\n")),
            "/tmp/s.yaml:4: one_at_a_time.vary.TL[1]: mixed units 'ft' and 'in'; give every value of one variable in "
            "the same unit");
  EXPECT_TRUE(error_of(oat("    VRL: [95, -5]\n"))
                  .starts_with("/tmp/s.yaml:4: one_at_a_time.vary.VRL: -5 ft/s is out of range; expected"))
      << error_of(oat("    VRL: [95, -5]\n"));
  // A choice's levels.
  EXPECT_EQ(error_of(oat("    LJTMAX: [1600 lbf, 2400 lbf]\n    ROCKET_AERO:\n      - cg\n      - spread\n")),
            "/tmp/s.yaml:7: one_at_a_time.vary.ROCKET_AERO[1]: 'spread' is not a drag law; expected cg or distributed");
  EXPECT_EQ(error_of(oat("    CREW_AERO: [1, 2]\n")),
            "/tmp/s.yaml:4: one_at_a_time.vary.CREW_AERO[0]: '1' is not a drag law; expected cg or distributed");
  // The count follows from the factors; nothing is random.
  EXPECT_EQ(
      error_of("one_at_a_time:\n  runs: 37\n  vary:\n    TL: [8 ft, 12 ft]\n"),
      "/tmp/s.yaml:3: one_at_a_time.runs: not for one_at_a_time: the runs follow from the factors (1 + 2 per factor)");
  EXPECT_EQ(error_of("one_at_a_time:\n  vary:\n    TL: [8 ft, 12 ft]\n  seed: 1\n"),
            "/tmp/s.yaml:5: one_at_a_time.seed: not for one_at_a_time: nothing in it is random");
  EXPECT_EQ(error_of("one_at_a_time:\n  varyy:\n    TL: [8 ft, 12 ft]\n"),
            "/tmp/s.yaml:3: one_at_a_time.varyy: unknown key; did you mean 'vary'?");
  EXPECT_EQ(error_of("one_at_a_time:\n  vary: {}\n"),
            "/tmp/s.yaml:3: one_at_a_time.vary: expected a mapping of parameters to [LOW, HIGH]");
  EXPECT_EQ(error_of(oat("    TL: [8 ft, 12 ft]\n    TL: [9 ft, 11 ft]\n")),
            "/tmp/s.yaml:5: one_at_a_time.vary.TL: given twice");
  EXPECT_EQ(error_of("grid:\n  TL: [8 ft]\n" + oat("    TL: [8 ft, 12 ft]\n")),
            "/tmp/s.yaml:1: monte_carlo: give only one of grid:, latin_hypercube:, monte_carlo:, one_at_a_time:");
}

TEST(SweepOneAtATime, RunsResumesShardsMergesAndReadsBackAsASensitivity) {
  TempDir tmp("oat");
  // Three factors, seven runs of condition 1, cut at 1.2 s of flight (emergence is at about 0.26 s).
  const auto file = tmp.write("o.yaml", "base: " + test::condition("condition-01.yaml") +
                                            "\ntitle: oat test\nset:\n  TMAX: 1.2 s\none_at_a_time:\n  vary:\n"
                                            "    LJTMAX: [1600 lbf, 2400 lbf]\n    THARV: [70 deg, 84 deg]\n"
                                            "    ROCKET_AERO: [cg, distributed]\n")
                        .string();
  const auto all = (tmp / "all").string();
  auto r = test::run_tres("sweep " + file + " --out " + all + " -j 2 --histories", tmp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("7 runs (0 resumed, 7 run now)"), std::string::npos) << r.out;
  // A rerun resumes everything.
  r = test::run_tres("sweep " + file + " --out " + all, tmp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("7 runs (7 resumed, 0 run now)"), std::string::npos) << r.out;
  // --histories: each run's directory holds the scenario it ran.
  EXPECT_NE(
      slurp(tmp / "all" / "runs" / "run-000006" / "scenario.resolved.yaml").find("ROCKET_AERO: {value: distributed,"),
      std::string::npos);
  EXPECT_NE(slurp(tmp / "all" / "runs" / "run-000005" / "scenario.resolved.yaml").find("ROCKET_AERO: {value: cg,"),
            std::string::npos);

  // Shards merge byte-identical to the whole; a single shard is not a complete set.
  std::string dirs;
  for (int i = 1; i <= 3; ++i) {
    const auto d = (tmp / ("s" + std::to_string(i))).string();
    ASSERT_EQ(test::run_tres(fmt::format("sweep {} --out {} --shard {}/3", file, d, i), tmp).exit_code, 0);
    dirs += " " + d;
  }
  const auto merged = (tmp / "merged").string();
  ASSERT_EQ(test::run_tres("sweep merge" + dirs + " --out " + merged, tmp).exit_code, 0);
  EXPECT_EQ(slurp(merged + "/results.csv"), slurp(all + "/results.csv"));
  EXPECT_EQ(slurp(merged + "/sweep.json"), slurp(all + "/sweep.json"));
  try {
    (void)sensitivity_of(read_sweep_results(tmp / "s2"));
    FAIL() << "a shard read as a complete set";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s2/results.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is missing"), std::string::npos) << e.what();
  }

  const SweepData d = read_sweep_results(merged);
  ASSERT_EQ(d.rows.size(), 7U);
  EXPECT_EQ(d.variables[2].names, (std::vector<std::string>{"cg", "distributed"}));
  EXPECT_EQ(d.rows[6].values, (std::vector<double>{2000, 77, 1}));
  const Sensitivity s = sensitivity_of(d);
  ASSERT_EQ(s.factors.size(), 3U);
  EXPECT_EQ(s.title, "oat test");
  EXPECT_EQ(s.factors[0].label, "LJTMAX 1600 / 2400 lbf");
  EXPECT_EQ(s.factors[2].label, "ROCKET_AERO cg / distributed");
  EXPECT_EQ(s.factors[1].base_text, "77 deg");
  EXPECT_EQ(s.base.emergence_s, d.rows[0].emergence_s);
  // Less thrust, later out of the cockpit; more thrust, sooner.
  EXPECT_GT(s.factors[0].at_low.emergence_s, s.base.emergence_s);
  EXPECT_LT(s.factors[0].at_high.emergence_s, s.base.emergence_s);
  EXPECT_GT(s.base.emergence_s, 0.2);
  EXPECT_LT(s.base.emergence_s, 0.35);
}
