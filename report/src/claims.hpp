#pragma once
// The report's three qualitative claims, "inferred from basic physical laws and not from these
// simulation studies", tested by simulation for the appendix (docs/claims.md): (a) less thrust
// lengthens the time to emergence and lowers the roll rates he survives, (b) more crewman weight
// acts like less thrust, (c) more forward tilt of the launcher compensates higher flight speed
// but, slow in a rotating aircraft, worsens the pull angle. Wiring into `tres report` (page,
// report.json, caching) is the caller's: this module computes, and keeps its result as JSON.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tres/pipeline/run_and_judge.hpp"

namespace tres::report::claims {

using pipeline::Judge;

enum class Verdict { holds, does_not_hold, holds_only_where };
[[nodiscard]] const char* to_string(Verdict v);  // "holds", "does not hold", "holds only where"

/// Whether y follows `sign` (+1 rising, -1 falling) strictly at every step of the ordered levels:
/// the verdict, and for holds_only_where the longest contiguous run of levels [first, last]
/// (indices) over which it does. A step is a pair of neighbouring levels; a tie, or a value that
/// is not a number (NaN: no emergence, no margin), does not hold. For holds, [first, last] is
/// every level; for does_not_hold (no step holds, or fewer than two levels) both are 0. Of
/// equally long runs, the first (lowest indices) is named.
struct Direction {
  Verdict verdict = Verdict::does_not_hold;
  std::size_t first = 0, last = 0;
};
[[nodiscard]] Direction judge_direction(std::span<const double> y, int sign);
/// Several measures over the same levels: all must hold at a step for the step to count.
/// Throws InternalError when the measures and signs differ in number or the measures in length.
[[nodiscard]] Direction judge_directions(std::span<const std::vector<double>> ys, std::span<const int> signs);

/// Claim (c)'s rule (docs/claims.md §5): each measure is the claim at one place (an airspeed of
/// condition 1, or condition 8 or 9), judged on its own over the tilt levels. holds: every place
/// holds; holds_only_where: some place holds at one step or more (the sentence names where);
/// does_not_hold: none does at any step. [first, last] is judge_directions' common run (0, 0 if none).
[[nodiscard]] Direction judge_places(std::span<const std::vector<double>> ys, std::span<const int> signs);

/// Linear interpolation of y(x) at x0 over ascending x; NaN outside [x.front(), x.back()] (no
/// extrapolation) or when x and y differ in length or hold fewer than two points.
[[nodiscard]] double interpolate_linear(std::span<const double> x, std::span<const double> y, double x0);

/// Claim (b)'s comparison at equal thrust-to-weight ratio LJTMAX/(WTM + WTR): one weight-family level.
struct RatioComparison {
  double ratio = 0.0;               ///< the weight-family level's LJTMAX/(WTM + WTR), lbf/lbf
  double weight_emergence_s = 0.0;  ///< its emergence time
  double thrust_emergence_s = 0.0;  ///< the thrust family's, interpolated at the same ratio (NaN outside its ratios)
  double difference_s = 0.0;        ///< weight − thrust
  bool agrees = false;              ///< |difference| ≤ kAgreement_s
};
inline constexpr double kAgreement_s = 0.001;
/// For each weight-family level, the thrust family's emergence time at the same ratio.
[[nodiscard]] std::vector<RatioComparison> compare_at_ratios(std::span<const double> thrust_ratios,
                                                             std::span<const double> thrust_emergence_s,
                                                             std::span<const double> weight_ratios,
                                                             std::span<const double> weight_emergence_s);

struct ClaimResult {
  std::string claim;  ///< the claim in our words, one sentence
  Verdict verdict = Verdict::does_not_hold;
  std::string sentence;            ///< the verdict with the numbers, for the page
  nlohmann::ordered_json numbers;  ///< every number the sentence rests on (levels, measures, limits, ratios)
};

/// The three claims (a), (b), (c), in that order, simulated from the conditions folder
/// (condition-01/08/09.yaml) over `jobs` threads. The result does not depend on `jobs`.
[[nodiscard]] std::vector<ClaimResult> test_claims(const Judge& judge, const std::filesystem::path& conditions_dir,
                                                   int jobs);

/// What the results depend on: the three scenarios as resolved (sim::scenario_hash), the tres
/// version (tres/common/version.hpp), and a version number of this module's definitions; for the
/// report's incremental rerun. 16 hex digits.
[[nodiscard]] std::string claims_fingerprint(const std::filesystem::path& conditions_dir);

/// To and from JSON (an array of {"claim","verdict","sentence","numbers"}), so the report can keep
/// the result between runs. In `numbers` a value that is not a number (NaN: no emergence, no
/// margin, no limit) is null.
[[nodiscard]] nlohmann::ordered_json to_json(const std::vector<ClaimResult>& claims);
/// Throws tres::InputError on a malformed one, naming the entry and key ("[1].verdict").
[[nodiscard]] std::vector<ClaimResult> from_json(const nlohmann::ordered_json& j);

}  // namespace tres::report::claims
