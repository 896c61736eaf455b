// The report's three claims tested by simulation (report/src/claims.hpp, docs/claims.md): the
// direction verdicts on made-up tables (holds, does not hold, holds only where with its levels,
// ties, NaN, two measures, claim (c)'s rule by place), the thrust-to-weight interpolation, the
// JSON round trip and its errors, and one real run of the three claims: its structure, each
// verdict recomputed from its own numbers, and --jobs 1 and 2 identical.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "../../report/src/claims.hpp"
#include "tres/common/error.hpp"

namespace tres::test {
namespace {

namespace fs = std::filesystem;
using namespace tres::report::claims;
using Json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void expect_direction(const Direction& d, Verdict v, std::size_t first, std::size_t last) {
  EXPECT_EQ(to_string(d.verdict), std::string(to_string(v)));
  EXPECT_EQ(d.first, first);
  EXPECT_EQ(d.last, last);
}

TEST(Claims, VerdictNames) {
  EXPECT_STREQ(to_string(Verdict::holds), "holds");
  EXPECT_STREQ(to_string(Verdict::does_not_hold), "does not hold");
  EXPECT_STREQ(to_string(Verdict::holds_only_where), "holds only where");
}

TEST(Claims, DirectionHolds) {
  const std::vector<double> up{0.1, 0.2, 0.35, 0.4, 0.9};
  expect_direction(judge_direction(up, +1), Verdict::holds, 0, 4);
  const std::vector<double> down{0.412, 0.38, 0.35, 0.33, 0.301};
  expect_direction(judge_direction(down, -1), Verdict::holds, 0, 4);
}

TEST(Claims, DirectionDoesNotHold) {
  const std::vector<double> down{4, 3, 2, 1};
  expect_direction(judge_direction(down, +1), Verdict::does_not_hold, 0, 0);
  // Fewer than two levels: no step to hold at.
  expect_direction(judge_direction(std::vector<double>{1.0}, +1), Verdict::does_not_hold, 0, 0);
  expect_direction(judge_direction(std::vector<double>{}, -1), Verdict::does_not_hold, 0, 0);
}

TEST(Claims, DirectionHoldsOnlyWhereNamesTheLongestRun) {
  // Steps: rise, fall, rise, rise, rise: the run of three steps spans levels 2..5.
  const std::vector<double> y{1, 3, 2, 4, 5, 6};
  expect_direction(judge_direction(y, +1), Verdict::holds_only_where, 2, 5);
  // Falling: only the step 1 -> 2.
  expect_direction(judge_direction(y, -1), Verdict::holds_only_where, 1, 2);
  // Two runs of equal length: the first is named.
  const std::vector<double> twin{1, 2, 0, 1, 0};
  expect_direction(judge_direction(twin, +1), Verdict::holds_only_where, 0, 1);
}

TEST(Claims, TiesAndNaNDoNotHold) {
  const std::vector<double> tie{1, 2, 2, 3, 4};
  expect_direction(judge_direction(tie, +1), Verdict::holds_only_where, 2, 4);
  const std::vector<double> flat{2, 2, 2};
  expect_direction(judge_direction(flat, +1), Verdict::does_not_hold, 0, 0);
  expect_direction(judge_direction(flat, -1), Verdict::does_not_hold, 0, 0);
  const std::vector<double> gap{1, kNaN, 3, 4};
  expect_direction(judge_direction(gap, +1), Verdict::holds_only_where, 2, 3);
}

TEST(Claims, TwoMeasuresMustBothHoldAtAStep) {
  // Emergence falls at every step; the limit rises everywhere but at the step 1 -> 2.
  const std::vector<std::vector<double>> ys{{0.41, 0.38, 0.35, 0.33, 0.30}, {120, 130, 130, 150, 170}};
  const std::vector<int> signs{-1, +1};
  expect_direction(judge_directions(ys, signs), Verdict::holds_only_where, 2, 4);
  const std::vector<std::vector<double>> both{{0.41, 0.38, 0.35}, {120, 130, 140}};
  expect_direction(judge_directions(both, signs), Verdict::holds, 0, 2);
  // Each holds on its own somewhere, never at the same step: no common run.
  const std::vector<std::vector<double>> apart{{1, 2, 1, 0}, {3, 4, 3, 2}};
  const std::vector<int> up_down{+1, -1};
  expect_direction(judge_directions(apart, up_down), Verdict::does_not_hold, 0, 0);
  // Claim (c)'s rule by place: each place on its own, so some place holding is enough.
  EXPECT_EQ(judge_places(apart, up_down).verdict, Verdict::holds_only_where);
  EXPECT_EQ(judge_places(both, signs).verdict, Verdict::holds);
  const std::vector<std::vector<double>> never{{3, 2, 1}, {1, 2, 3}};  // against +1, -1
  EXPECT_EQ(judge_places(never, up_down).verdict, Verdict::does_not_hold);
  // Shapes that do not match are a bug in the caller.
  const std::vector<int> one_sign{+1};
  EXPECT_THROW((void)judge_directions(ys, one_sign), InternalError);
  const std::vector<std::vector<double>> ragged{{1, 2, 3}, {1, 2}};
  EXPECT_THROW((void)judge_directions(ragged, signs), InternalError);
}

TEST(Claims, ThrustToWeightInterpolation) {
  // A made-up thrust family: emergence against LJTMAX/(WTM + WTR), ascending.
  const std::vector<double> ratio{6.0, 7.0, 8.0, 10.0};
  const std::vector<double> em{0.50, 0.40, 0.35, 0.25};
  EXPECT_DOUBLE_EQ(interpolate_linear(ratio, em, 7.5), 0.375);
  EXPECT_DOUBLE_EQ(interpolate_linear(ratio, em, 9.0), 0.30);
  EXPECT_DOUBLE_EQ(interpolate_linear(ratio, em, 6.0), 0.50);
  EXPECT_DOUBLE_EQ(interpolate_linear(ratio, em, 8.0), 0.35);
  EXPECT_DOUBLE_EQ(interpolate_linear(ratio, em, 10.0), 0.25);
  EXPECT_TRUE(std::isnan(interpolate_linear(ratio, em, 5.9)));  // no extrapolation
  EXPECT_TRUE(std::isnan(interpolate_linear(ratio, em, 10.1)));
  EXPECT_TRUE(std::isnan(interpolate_linear(std::vector<double>{1.0}, std::vector<double>{1.0}, 1.0)));

  const std::vector<double> w_ratio{7.5, 9.0, 11.0, 8.0};
  const std::vector<double> w_em{0.3755, 0.302, 0.2, 0.349};
  const auto cs = compare_at_ratios(ratio, em, w_ratio, w_em);
  ASSERT_EQ(cs.size(), 4u);
  EXPECT_DOUBLE_EQ(cs[0].thrust_emergence_s, 0.375);
  EXPECT_NEAR(cs[0].difference_s, 0.0005, 1e-12);
  EXPECT_TRUE(cs[0].agrees);
  EXPECT_NEAR(cs[1].difference_s, 0.002, 1e-12);
  EXPECT_FALSE(cs[1].agrees);
  EXPECT_TRUE(std::isnan(cs[2].thrust_emergence_s));  // beyond the thrust family's ratios
  EXPECT_FALSE(cs[2].agrees);
  EXPECT_NEAR(cs[3].difference_s, -0.001, 1e-12);  // exactly at the tolerance, within float rounding
}

std::vector<ClaimResult> made_up_claims() {
  ClaimResult a;
  a.claim = "Less thrust, later emergence.";
  a.verdict = Verdict::holds_only_where;
  a.sentence = "Holds only from 85 % thrust to 130 % thrust: …";
  a.numbers = {{"levels", {{"name", "LJTMAX"}, {"values", {1400, 1700, 2000}}}},
               {"measures", Json::array({{{"name", "emergence_s"}, {"sign", -1}, {"values", {0.4, nullptr, 0.3}}}})}};
  ClaimResult b = a;
  b.claim = "Another °/s claim";
  b.verdict = Verdict::does_not_hold;
  ClaimResult c = a;
  c.verdict = Verdict::holds;
  c.numbers = Json::object();
  return {a, b, c};
}

TEST(Claims, JsonRoundTrip) {
  const auto claims = made_up_claims();
  const Json j = to_json(claims);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["verdict"], "holds only where");
  EXPECT_EQ(j[1]["verdict"], "does not hold");
  const auto back = from_json(Json::parse(j.dump()));
  ASSERT_EQ(back.size(), claims.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].claim, claims[i].claim);
    EXPECT_EQ(back[i].verdict, claims[i].verdict);
    EXPECT_EQ(back[i].sentence, claims[i].sentence);
    EXPECT_EQ(back[i].numbers, claims[i].numbers);
  }
  EXPECT_EQ(to_json(back).dump(), j.dump());
}

void expect_input_error(const Json& j, const std::string& needle) {
  try {
    (void)from_json(j);
    ADD_FAILURE() << "no error for " << j.dump();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Claims, MalformedJsonIsAnInputError) {
  const Json good = to_json(made_up_claims());
  expect_input_error(Json::object(), "expected an array");
  expect_input_error(Json::array({1}), "[0]");
  Json bad = good;
  bad[1]["verdict"] = "holds mostly";
  expect_input_error(bad, "[1].verdict");
  bad = good;
  bad[2].erase("sentence");
  expect_input_error(bad, "[2].sentence");
  bad = good;
  bad[0]["numbers"] = Json::array();
  expect_input_error(bad, "[0].numbers");
  bad = good;
  bad[0]["claim"] = 3;
  expect_input_error(bad, "[0].claim");
}

std::vector<double> values_of(const Json& arr) {
  std::vector<double> out;
  for (const auto& v : arr) out.push_back(v.is_null() ? kNaN : v.get<double>());
  return out;
}

/// The verdict and direction recomputed from a claim's own numbers.
void expect_verdict_from_numbers(const ClaimResult& c, bool by_place) {
  SCOPED_TRACE(c.claim);
  const Json& n = c.numbers;
  const std::size_t levels = n.at("levels").at("values").size();
  ASSERT_EQ(levels, 5u);
  std::vector<std::vector<double>> ys;
  std::vector<int> signs;
  for (const auto& m : n.at("measures")) {
    ys.push_back(values_of(m.at("values")));
    signs.push_back(m.at("sign").get<int>());
    ASSERT_EQ(ys.back().size(), levels);
    const Direction own = judge_direction(ys.back(), signs.back());
    EXPECT_EQ(m.at("direction").at("verdict"), to_string(own.verdict));
    EXPECT_EQ(m.at("direction").at("first"), own.first);
    EXPECT_EQ(m.at("direction").at("last"), own.last);
  }
  const Direction d = by_place ? judge_places(ys, signs) : judge_directions(ys, signs);
  EXPECT_EQ(c.verdict, d.verdict);
  EXPECT_EQ(n.at("direction").at("verdict"), to_string(d.verdict));
  EXPECT_EQ(n.at("direction").at("first"), d.first);
  EXPECT_EQ(n.at("direction").at("last"), d.last);
  const std::string lead = c.verdict == Verdict::holds           ? "Holds: "
                           : c.verdict == Verdict::does_not_hold ? "Does not hold: "
                                                                 : "Holds only ";
  EXPECT_EQ(c.sentence.rfind(lead, 0), 0u) << c.sentence;
}

TEST(Claims, RealClaimsAgreeWithTheirNumbersAndNotWithJobs) {
  const fs::path dir = fs::path(TRES_SOURCE_DIR) / "report" / "conditions";
  const pipeline::Judge judge;
  const auto t0 = std::chrono::steady_clock::now();
  const auto two = test_claims(judge, dir, 2);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("test_claims with 2 threads: %.2f s\n", elapsed_s);
  for (const auto& c : two) std::printf("%s\n  %s: %s\n", c.claim.c_str(), to_string(c.verdict), c.sentence.c_str());
  // TRES_CLAIMS_DUMP=FILE writes the result, for updating docs/claims.md §8's tables.
  if (const char* dump = std::getenv("TRES_CLAIMS_DUMP")) {
    std::FILE* f = std::fopen(dump, "w");
    if (f) {
      std::fputs(to_json(two).dump(2).c_str(), f);
      std::fclose(f);
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  const auto one = test_claims(judge, dir, 1);
  std::printf("test_claims with 1 thread: %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
  EXPECT_EQ(to_json(one).dump(), to_json(two).dump());

  ASSERT_EQ(two.size(), 3u);
  for (const auto& c : two) {
    EXPECT_FALSE(c.claim.empty());
    EXPECT_FALSE(c.sentence.empty());
    EXPECT_TRUE(c.numbers.is_object());
  }
  expect_verdict_from_numbers(two[0], false);
  expect_verdict_from_numbers(two[1], false);
  expect_verdict_from_numbers(two[2], true);
  EXPECT_EQ(two[0].numbers.at("measures").size(), 2u);
  EXPECT_EQ(two[1].numbers.at("measures").size(), 2u);
  EXPECT_EQ(two[2].numbers.at("measures").size(), 7u);  // five airspeeds of condition 1, conditions 8 and 9

  // (b): at the base weight the two families share a run, so they agree exactly there.
  const Json& tw = two[1].numbers.at("thrust_to_weight").at("weight_family");
  ASSERT_EQ(tw.size(), 5u);
  EXPECT_EQ(tw[2].at("difference_s").get<double>(), 0.0);
  EXPECT_TRUE(tw[2].at("agrees").get<bool>());

  // The result survives the report's keeping it, and the fingerprint is stable and 16 hex digits.
  EXPECT_EQ(to_json(from_json(to_json(two))).dump(), to_json(two).dump());
  const std::string fp = claims_fingerprint(dir);
  EXPECT_EQ(fp.size(), 16u);
  EXPECT_EQ(fp, claims_fingerprint(dir));
}

}  // namespace
}  // namespace tres::test
