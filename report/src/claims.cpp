// The report's three qualitative claims tested by simulation (docs/claims.md): the families of
// runs, the roll-rate bisection, the verdicts and their sentences, and the result as JSON.
#include "claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/hash.hpp"
#include "tres/common/parallel_for.hpp"
#include "tres/common/version.hpp"
#include "tres/sim/constants.hpp"

namespace tres::report::claims {

using pipeline::JudgedRun;
using pipeline::run_and_judge;
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Bump when a level, a measure, the bisection or a verdict rule changes: the report's cached
/// result is then stale even though the scenarios and the tres version are the same.
constexpr int kDefinitionsVersion = 1;

// The levels (docs/claims.md §3-§5): thrust as a share of the base's, crewman weight, launcher
// elevation (tilt = 90° − THARV) and condition 1's airspeeds for claim (c).
constexpr double kThrustPercent[] = {70, 85, 100, 115, 130};
constexpr double kCrewWeight_lb[] = {160, 180, 200, 220, 240};
constexpr double kTHARV_deg[] = {90, 84, 77, 70, 63};
constexpr double kAirspeed_kt[] = {100, 160, 220, 280, 340};

// The roll-rate limit: condition 1 at kLimitAirspeed_kt with WA1 constant, bisected on a grid
// of kRateStep_deg_s up to kRateTop_deg_s.
constexpr double kLimitAirspeed_kt = 110;
constexpr int kRateStep_deg_s = 2;
constexpr int kRateTop_deg_s = 400;

const char* const kConditionFiles[] = {"condition-01.yaml", "condition-08.yaml", "condition-09.yaml"};

// ---- Running ---------------------------------------------------------------------------

/// What a claim reads from one run: summary.json's `outcome` fields, as results.csv takes them.
struct Sample {
  bool success = false;
  double emergence_s = kNaN;  ///< NaN when he never emerged
  double margin_ft = kNaN;    ///< miss_ft when clear, clearance_ft (≤ CLEAR_MARGIN) when struck; NaN when neither
};

double number_or_nan(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : kNaN;
}

Sample run(const Judge& judge, const sim::Scenario& s) {
  const JudgedRun judged = run_and_judge(judge, s, sim::RunOptions{});
  const Json& j = judged.outcome.json;
  Sample out;
  out.success = j.at("success").get<bool>();
  out.emergence_s = number_or_nan(j, "emergence_s");
  // The margin as sweep/src/runner.cpp writes results.csv's margin_ft (docs/model.md §10).
  const Json& clear = j.at("clear");
  if (clear.is_boolean()) out.margin_ft = number_or_nan(j, clear.get<bool>() ? "miss_ft" : "clearance_ft");
  return out;
}

/// The largest constant WA1 (roll right) that still succeeds. The bisection assumes one boundary,
/// success below it and failure above; docs/claims.md §2 gives where that was checked.
struct RollLimit {
  double limit_deg_s = kNaN;     ///< largest success on the grid; NaN when even 0 °/s fails
  double fails_at_deg_s = kNaN;  ///< the smallest failure found; NaN when the top succeeds
  bool at_top = false;           ///< kRateTop_deg_s succeeded: the limit is "400 or more"
  int runs = 0;
};

RollLimit roll_rate_limit(const Judge& judge, const sim::Scenario& at_limit_speed) {
  RollLimit out;
  auto succeeds = [&](int step) {
    sim::Scenario s = at_limit_speed;
    sim::set_table_column(s, "WA1", step * kRateStep_deg_s * sim::kDegToRad);  // internal rad/s
    ++out.runs;
    return run(judge, s).success;
  };
  int lo = 0, hi = kRateTop_deg_s / kRateStep_deg_s;
  if (!succeeds(lo)) {
    out.fails_at_deg_s = 0.0;
    return out;
  }
  if (succeeds(hi)) {
    out.limit_deg_s = kRateTop_deg_s;
    out.at_top = true;
    return out;
  }
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    (succeeds(mid) ? lo : hi) = mid;
  }
  out.limit_deg_s = lo * kRateStep_deg_s;
  out.fails_at_deg_s = hi * kRateStep_deg_s;
  return out;
}

/// One level of a thrust or weight family: condition 1 as it is, and its roll-rate limit.
struct FamilyLevel {
  sim::Scenario scenario, at_limit_speed;
  double ratio = 0.0;  ///< LJTMAX/(WTM + WTR)
  Sample sample;
  RollLimit limit;
};

sim::Scenario with(sim::Scenario s, const std::string& name, const std::string& value) {
  sim::apply_setting(s, name, value, "claims");
  return s;
}

FamilyLevel family_level(const sim::Scenario& s) {
  FamilyLevel f;
  f.scenario = s;
  f.at_limit_speed = with(s, "airspeed", fmt::format("{} kt", kLimitAirspeed_kt));
  f.ratio = s.params.LJTMAX / (s.params.WTM + s.params.WTR);
  return f;
}

double airspeed_kt(const sim::Scenario& s) {
  const auto& a = s.aircraft;
  const double v_ft_s = a.airspeed_ft_s ? *a.airspeed_ft_s : a.DPA_E_ft_s ? a.DPA_E_ft_s->norm() : kNaN;
  return v_ft_s / sim::kFtPerS_per_kt;
}

// ---- Text ------------------------------------------------------------------------------

Json number_json(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json numbers_json(std::span<const double> vs) {
  Json j = Json::array();
  for (const double v : vs) j.push_back(number_json(v));
  return j;
}
Json direction_json(const Direction& d) {
  return {{"verdict", to_string(d.verdict)}, {"first", d.first}, {"last", d.last}};
}

/// One measure of a claim: how the sentence names it and writes its values.
struct Measure {
  std::string name, unit, what;  ///< key, unit (as in numbers), words ("emergence")
  int sign = 1;
  std::vector<double> values;
  std::string shown_unit;                   ///< as the page writes it: "s", "ft", "°/s"
  std::function<std::string(double)> bare;  ///< a finite value without its unit
  std::string missing;                      ///< a NaN value in words ("no emergence")
  Json extra = Json::object();              ///< further keys of its numbers entry

  [[nodiscard]] std::string text(double v) const { return std::isfinite(v) ? bare(v) + " " + shown_unit : missing; }
  [[nodiscard]] std::string number(double v) const { return std::isfinite(v) ? bare(v) : missing; }
};

std::string seconds_bare(double v) { return fmt::format("{:.4f}", v); }
std::string feet_bare(double v) { return fmt::format("{:.2f}", v); }
std::string rate_bare(double v) {
  return v >= kRateTop_deg_s ? fmt::format("{} or more", kRateTop_deg_s) : fmt::format("{:g}", v);
}

Measure make_measure(std::string name, std::string what, int sign, std::vector<double> values) {
  Measure m;
  m.name = std::move(name);
  m.what = std::move(what);
  m.sign = sign;
  m.values = std::move(values);
  if (m.name == "emergence_s") {
    m.unit = m.shown_unit = "s";
    m.bare = seconds_bare;
    m.missing = "no emergence";
  } else if (m.name == "margin_ft") {
    m.unit = m.shown_unit = "ft";
    m.bare = feet_bare;
    m.missing = "no margin";
  } else {
    m.unit = "deg/s";
    m.shown_unit = "°/s";
    m.bare = rate_bare;
    m.missing = "none (fails at 0 °/s)";
  }
  return m;
}

/// "a, b and c".
std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return out;
}

Json measure_json(const Measure& m) {
  Json j = {{"name", m.name},
            {"unit", m.unit},
            {"sign", m.sign},
            {"values", numbers_json(m.values)},
            {"direction", direction_json(judge_direction(m.values, m.sign))}};
  for (const auto& [k, v] : m.extra.items()) j[k] = v;
  return j;
}

using Labels = std::vector<std::string>;

/// "8.65, 8.67, 3.22, -0.98 and -0.99 ft".
std::string value_list(const Measure& m) {
  std::vector<std::string> items;
  for (const double v : m.values) items.push_back(m.number(v));
  return joined(items) + " " + m.shown_unit;
}

/// Ties named: a tie does not hold, and the reader should see why a step failed.
std::string ties(const Measure& m, const Labels& at) {
  std::string out;
  for (std::size_t i = 0; i + 1 < m.values.size(); ++i) {
    if (m.values[i] == m.values[i + 1]) out += fmt::format(", equal at {} and {}", at[i], at[i + 1]);
  }
  return out;
}

/// "emergence falls from 0.4123 s at 70 % thrust to 0.3010 s at 130 % thrust" (with the levels
/// when `name_levels`, else "from 130 to 180 °/s"), "… only from A to B (values)", "… does not
/// fall at any step (values)".
std::string clause(const Measure& m, const Labels& at, bool name_levels) {
  const Direction d = judge_direction(m.values, m.sign);
  const char* verb = m.sign > 0 ? "rises" : "falls";
  std::string out;
  if (d.verdict == Verdict::holds && name_levels) {
    out = fmt::format("{} {} from {} at {} to {} at {}", m.what, verb, m.text(m.values.front()), at.front(),
                      m.text(m.values.back()), at.back());
  } else if (d.verdict == Verdict::holds) {
    out = fmt::format("{} {} from {} to {}", m.what, verb, m.number(m.values.front()), m.text(m.values.back()));
  } else if (d.verdict == Verdict::holds_only_where) {
    out = fmt::format("{} {} only from {} to {} ({})", m.what, verb, at[d.first], at[d.last], value_list(m));
  } else {
    out = fmt::format("{} does not {} at any step ({})", m.what, m.sign > 0 ? "rise" : "fall", value_list(m));
  }
  return out + ties(m, at);
}

std::string prefix(const Direction& d, const Labels& at) {
  switch (d.verdict) {
    case Verdict::holds:
      return "Holds: ";
    case Verdict::does_not_hold:
      return "Does not hold: ";
    case Verdict::holds_only_where:
      return fmt::format("Holds only from {} to {}: ", at[d.first], at[d.last]);
  }
  return "";
}

Json limits_json(const std::vector<FamilyLevel>& family) {
  Json fails = Json::array(), top = Json::array(), runs = Json::array();
  for (const auto& f : family) {
    fails.push_back(number_json(f.limit.fails_at_deg_s));
    top.push_back(f.limit.at_top);
    runs.push_back(f.limit.runs);
  }
  return {{"fails_at_deg_s", fails}, {"at_top", top}, {"runs", runs}};
}

Json bisection_json() {
  return {{"condition", kConditionFiles[0]},
          {"airspeed_kt", kLimitAirspeed_kt},
          {"column", "WA1"},
          {"from_deg_s", 0},
          {"to_deg_s", kRateTop_deg_s},
          {"step_deg_s", kRateStep_deg_s},
          {"assumes", "one boundary: success below the limit, failure above"}};
}

/// The two measures of claims (a) and (b) over a family's levels.
std::vector<Measure> family_measures(const std::vector<FamilyLevel>& family, int emergence_sign) {
  std::vector<double> em, lim;
  for (const auto& f : family) {
    em.push_back(f.sample.emergence_s);
    lim.push_back(f.limit.limit_deg_s);
  }
  Measure e = make_measure("emergence_s", "emergence", emergence_sign, em);
  Measure l = make_measure("roll_rate_limit_deg_s", fmt::format("the roll-rate limit at {:g} kt", kLimitAirspeed_kt),
                           -emergence_sign, lim);
  l.extra = limits_json(family);
  return {e, l};
}

std::pair<std::vector<std::vector<double>>, std::vector<int>> tables_of(const std::vector<Measure>& ms) {
  std::vector<std::vector<double>> ys;
  std::vector<int> signs;
  for (const auto& m : ms) {
    ys.push_back(m.values);
    signs.push_back(m.sign);
  }
  return {ys, signs};
}

Direction judge_measures(const std::vector<Measure>& ms) {
  const auto [ys, signs] = tables_of(ms);
  return judge_directions(ys, signs);
}

Json measures_json(const std::vector<Measure>& ms) {
  Json j = Json::array();
  for (const auto& m : ms) j.push_back(measure_json(m));
  return j;
}

// ---- The claims ------------------------------------------------------------------------

ClaimResult claim_a(const std::vector<FamilyLevel>& thrust) {
  const std::vector<Measure> ms = family_measures(thrust, -1);
  Labels at;
  Json ljtmax = Json::array();
  for (std::size_t i = 0; i < thrust.size(); ++i) {
    at.push_back(fmt::format("{:g} % thrust ({:g} lbf)", kThrustPercent[i], thrust[i].scenario.params.LJTMAX));
    ljtmax.push_back(thrust[i].scenario.params.LJTMAX);
  }
  const Direction d = judge_measures(ms);
  ClaimResult r;
  r.claim = "Less rocket thrust lengthens the time to emergence and lowers the roll rates the crewman survives.";
  r.verdict = d.verdict;
  r.sentence = prefix(d, at) + clause(ms[0], at, true) + "; " + clause(ms[1], at, false) + ".";
  r.numbers = {{"condition", kConditionFiles[0]},
               {"levels",
                {{"name", "LJTMAX"},
                 {"unit", "lbf"},
                 {"values", ljtmax},
                 {"percent_of_base", Json(std::vector<double>(std::begin(kThrustPercent), std::end(kThrustPercent)))}}},
               {"measures", measures_json(ms)},
               {"bisection", bisection_json()},
               {"direction", direction_json(d)}};
  return r;
}

/// "agree within 1 ms only at 9.05, the base, …; the weight family's emergence less the thrust
/// family's is -7.66 ms at 11.05, …".
std::string agreement_text(const std::vector<RatioComparison>& cs, double base_ratio) {
  std::vector<std::string> agree, diffs;
  bool only_base = true;
  for (const auto& c : cs) {
    diffs.push_back(std::isfinite(c.difference_s) ? fmt::format("{:+.2f} ms at {:.2f}", c.difference_s * 1e3, c.ratio)
                                                  : fmt::format("none at {:.2f} (outside the thrust family)", c.ratio));
    if (!c.agrees) continue;
    agree.push_back(fmt::format("{:.2f}", c.ratio));
    only_base = only_base && c.ratio == base_ratio;
  }
  std::string out = fmt::format(
      " At equal thrust-to-weight ratio LJTMAX/(WTM + WTR) the two families' emergence times agree "
      "within {:g} ms ",
      kAgreement_s * 1e3);
  if (agree.empty())
    out += "at none of the weight family's ratios";
  else if (only_base)
    out += fmt::format("only at {}, the base, a run both families share", joined(agree));
  else
    out += "at " + joined(agree) + fmt::format(" (the base is {:.2f})", base_ratio);
  return out + "; the weight family's emergence less the thrust family's is " + joined(diffs) + ".";
}

ClaimResult claim_b(const std::vector<FamilyLevel>& weight, const std::vector<FamilyLevel>& thrust) {
  const std::vector<Measure> ms = family_measures(weight, +1);
  Labels at;
  std::vector<double> wtm, w_ratio, w_em, t_ratio, t_em;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    at.push_back(fmt::format("{:g} lb", kCrewWeight_lb[i]));
    wtm.push_back(weight[i].scenario.params.WTM);
    w_ratio.push_back(weight[i].ratio);
    w_em.push_back(weight[i].sample.emergence_s);
  }
  for (const auto& f : thrust) {
    t_ratio.push_back(f.ratio);
    t_em.push_back(f.sample.emergence_s);
  }
  const std::vector<RatioComparison> cs = compare_at_ratios(t_ratio, t_em, w_ratio, w_em);
  Json compare = Json::array();
  for (const auto& c : cs) {
    compare.push_back({{"ratio", c.ratio},
                       {"weight_emergence_s", number_json(c.weight_emergence_s)},
                       {"thrust_emergence_s", number_json(c.thrust_emergence_s)},
                       {"difference_s", number_json(c.difference_s)},
                       {"agrees", c.agrees}});
  }
  const Direction d = judge_measures(ms);
  const double base_ratio = thrust[thrust.size() / 2].ratio;  // 100 % thrust, the base weight
  ClaimResult r;
  r.claim = "A heavier crewman acts like less thrust: later emergence and a lower roll-rate limit.";
  r.verdict = d.verdict;
  r.sentence =
      prefix(d, at) + clause(ms[0], at, true) + "; " + clause(ms[1], at, false) + "." + agreement_text(cs, base_ratio);
  r.numbers = {{"condition", kConditionFiles[0]},
               {"levels", {{"name", "WTM"}, {"unit", "lbf"}, {"values", wtm}}},
               {"measures", measures_json(ms)},
               {"bisection", bisection_json()},
               {"direction", direction_json(d)},
               {"thrust_to_weight",
                {{"thrust_family_ratios", t_ratio},
                 {"thrust_family_emergence_s", numbers_json(t_em)},
                 {"agreement_s", kAgreement_s},
                 {"weight_family", compare}}}};
  return r;
}

/// Part 1's grid and part 2's rows, each over the tilt levels.
struct TiltRuns {
  std::vector<std::vector<Sample>> by_airspeed;   ///< [airspeed][tilt], condition 1
  std::vector<std::vector<Sample>> by_condition;  ///< [condition 8, 9][tilt]
  std::vector<double> rotating_airspeed_kt;       ///< conditions 8 and 9's own
};

std::vector<double> margins(const std::vector<Sample>& row) {
  std::vector<double> out;
  for (const auto& s : row) out.push_back(s.margin_ft);
  return out;
}

/// How claim (c) names a group of its places: "at 100, 160 and 220 kt", "in conditions 8 and 9".
std::string place_names(const std::vector<std::string>& names, bool speeds) {
  if (speeds) return "at " + joined(names) + " kt";
  return (names.size() == 1 ? "in condition " : "in conditions ") + joined(names);
}

/// Claim (c) at its places [from, to) (each measure's `what` is the bare airspeed or condition
/// number): "at every step at 100, 160 and 220 kt (by 0.12 to 0.13 ft from 0° to 27°), only from
/// 0° to 6° at 340 kt (…), at no step in condition 9 (…)".
std::string places_text(const std::vector<Measure>& ms, const Labels& tilt, std::size_t from, std::size_t to,
                        bool speeds) {
  std::vector<std::string> whole, parts;
  double least_ft = std::numeric_limits<double>::infinity(), most_ft = -least_ft;
  for (std::size_t i = from; i < to; ++i) {
    const Measure& m = ms[i];
    const Direction d = judge_direction(m.values, m.sign);
    const std::string where = place_names({m.what}, speeds);
    if (d.verdict == Verdict::holds) {
      whole.push_back(m.what);
      const double change_ft = std::abs(m.values.back() - m.values.front());
      least_ft = std::min(least_ft, change_ft);
      most_ft = std::max(most_ft, change_ft);
    } else if (d.verdict == Verdict::holds_only_where) {
      parts.push_back(fmt::format("only from {} to {} {} ({}{})", tilt[d.first], tilt[d.last], where, value_list(m),
                                  ties(m, tilt)));
    } else {
      parts.push_back(fmt::format("at no step {} ({}{})", where, value_list(m), ties(m, tilt)));
    }
  }
  std::string out;
  if (!whole.empty()) {
    const std::string lo = fmt::format("{:.2f}", least_ft), hi = fmt::format("{:.2f}", most_ft);
    const std::string by = lo == hi ? lo : lo + " to " + hi;
    out = fmt::format("at every step {} (by {} ft from {} to {})", place_names(whole, speeds), by, tilt.front(),
                      tilt.back());
  }
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

/// What the verdict leaves out (docs/claims.md §5): at a fixed tilt, does the margin fall as speed
/// rises, and how much does the whole tilt range gain at each airspeed?
Json speed_json(const TiltRuns& runs, std::string& text) {
  Json per_tilt = Json::array(), gain = Json::array();
  std::vector<std::string> falls, rises;
  for (std::size_t t = 0; t < std::size(kTHARV_deg); ++t) {
    std::vector<double> ys;
    for (const auto& row : runs.by_airspeed) ys.push_back(row[t].margin_ft);
    const Direction d = judge_direction(ys, -1);
    if (d.verdict == Verdict::holds) falls.push_back(fmt::format("{:g}°", 90 - kTHARV_deg[t]));
    if (judge_direction(ys, +1).verdict == Verdict::holds) rises.push_back(fmt::format("{:g}°", 90 - kTHARV_deg[t]));
    per_tilt.push_back(
        {{"tilt_deg", 90 - kTHARV_deg[t]}, {"values", numbers_json(ys)}, {"direction", direction_json(d)}});
  }
  for (const auto& row : runs.by_airspeed) gain.push_back(number_json(row.back().margin_ft - row.front().margin_ft));
  std::vector<double> at_base;  // the base tilt, 13°: the middle level
  for (const auto& row : runs.by_airspeed) at_base.push_back(row[row.size() / 2].margin_ft);
  const Measure base = make_measure("margin_ft", "", -1, at_base);
  text = fmt::format(
      " Not part of the verdict: as speed rises from {:g} to {:g} kt at a fixed tilt, the margin falls at every "
      "step {}{} ({:g}°: {}).",
      kAirspeed_kt[0], kAirspeed_kt[std::size(kAirspeed_kt) - 1],
      falls.empty() ? std::string("at no tilt") : "at " + joined(falls),
      rises.empty() ? std::string()
                    : " and rises at every step at " +
                          (rises.size() == std::size(kTHARV_deg) ? std::string("every tilt") : joined(rises)),
      90 - kTHARV_deg[std::size(kTHARV_deg) / 2], value_list(base));
  return {{"in_verdict", false},
          {"sign", -1},
          {"airspeeds_kt", Json(std::vector<double>(std::begin(kAirspeed_kt), std::end(kAirspeed_kt)))},
          {"per_tilt", per_tilt},
          {"tilt_gain_ft", gain}};
}

std::vector<Measure> tilt_measures(const TiltRuns& runs) {
  std::vector<Measure> ms;
  for (std::size_t a = 0; a < runs.by_airspeed.size(); ++a) {
    Measure m = make_measure("margin_ft", fmt::format("{:g}", kAirspeed_kt[a]), +1, margins(runs.by_airspeed[a]));
    m.extra = {{"part", 1}, {"condition", kConditionFiles[0]}, {"airspeed_kt", kAirspeed_kt[a]}};
    ms.push_back(m);
  }
  for (std::size_t c = 0; c < runs.by_condition.size(); ++c) {
    Measure m = make_measure("margin_ft", c == 0 ? "8" : "9", -1, margins(runs.by_condition[c]));
    m.extra = {{"part", 2}, {"condition", kConditionFiles[c + 1]}, {"airspeed_kt", runs.rotating_airspeed_kt[c]}};
    ms.push_back(m);
  }
  return ms;
}

ClaimResult claim_c(const TiltRuns& runs) {
  Labels tilt;
  Json tharv = Json::array(), tilt_deg = Json::array();
  for (const double v : kTHARV_deg) {
    tilt.push_back(fmt::format("{:g}°", 90 - v));
    tharv.push_back(v);
    tilt_deg.push_back(90 - v);
  }
  const std::vector<Measure> ms = tilt_measures(runs);
  const auto [ys, signs] = tables_of(ms);
  const Direction d = judge_places(ys, signs);
  const Direction common = judge_directions(ys, signs);
  std::string speed_text;
  const Json speed = speed_json(runs, speed_text);
  const std::size_t n1 = runs.by_airspeed.size();
  const std::string lead = d.verdict == Verdict::holds           ? "Holds: "
                           : d.verdict == Verdict::does_not_hold ? "Does not hold: "
                                                                 : "Holds only where: ";
  std::string common_text;
  if (d.verdict == Verdict::holds_only_where) {
    common_text = common.verdict == Verdict::does_not_hold
                      ? fmt::format(" No tilt step holds at all {} places at once.", ms.size())
                      : fmt::format(" At all {} places at once it holds from {} to {}.", ms.size(), tilt[common.first],
                                    tilt[common.last]);
  }
  const double v_rot_kt = runs.rotating_airspeed_kt.front();
  ClaimResult r;
  r.claim =
      "More forward tilt of the launcher compensates a higher flight speed, but slow in a rotating aircraft it "
      "worsens the pull angle.";
  r.verdict = d.verdict;
  r.sentence = fmt::format(
      "{}in condition 1 the margin rises with tilt {}; in the rotating conditions at {:.0f} kt it falls with "
      "tilt {}.{}{}",
      lead, places_text(ms, tilt, 0, n1, true), v_rot_kt, places_text(ms, tilt, n1, ms.size(), false), common_text,
      speed_text);
  r.numbers = {{"levels", {{"name", "THARV"}, {"unit", "deg"}, {"values", tharv}, {"tilt_deg", tilt_deg}}},
               {"measures", measures_json(ms)},
               {"rule", "by place: each measure judged on its own (docs/claims.md §5)"},
               {"direction", direction_json(d)},
               {"common", direction_json(common)},
               {"speed", speed}};
  return r;
}

// ---- Scenarios and tasks ---------------------------------------------------------------

struct Conditions {
  sim::Scenario c1, c8, c9;
};

Conditions load_conditions(const fs::path& dir) {
  return {sim::load_scenario(dir / kConditionFiles[0]), sim::load_scenario(dir / kConditionFiles[1]),
          sim::load_scenario(dir / kConditionFiles[2])};
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::holds:
      return "holds";
    case Verdict::does_not_hold:
      return "does not hold";
    case Verdict::holds_only_where:
      return "holds only where";
  }
  return "?";
}

namespace {
/// From per-step truth to a Direction: all steps, the longest run of at least one, or none (docs/claims.md §1).
Direction from_steps(const std::vector<bool>& holds_at) {
  Direction d;
  const std::size_t n = holds_at.size();
  if (n == 0) return d;
  std::size_t best_len = 0, best_first = 0;
  for (std::size_t i = 0; i < n;) {
    if (!holds_at[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && holds_at[j]) ++j;
    if (j - i > best_len) {
      best_len = j - i;
      best_first = i;
    }
    i = j;
  }
  if (best_len == 0) return d;
  d.verdict = best_len == n ? Verdict::holds : Verdict::holds_only_where;
  d.first = best_first;
  d.last = best_first + best_len;  // levels: a run of k steps spans k + 1 levels
  return d;
}

bool step_holds(std::span<const double> y, int sign, std::size_t i) {
  const double rise = y[i + 1] - y[i];
  return sign > 0 ? rise > 0.0 : rise < 0.0;  // NaN and ties are false
}
}  // namespace

Direction judge_direction(std::span<const double> y, int sign) {
  std::vector<bool> steps;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) steps.push_back(step_holds(y, sign, i));
  return from_steps(steps);
}

Direction judge_directions(std::span<const std::vector<double>> ys, std::span<const int> signs) {
  if (ys.size() != signs.size())
    throw InternalError(fmt::format("claims: {} measures but {} signs", ys.size(), signs.size()));
  if (ys.empty()) return {};
  const std::size_t n = ys.front().size();
  for (const auto& y : ys) {
    if (y.size() != n) throw InternalError(fmt::format("claims: measures over {} and {} levels", n, y.size()));
  }
  std::vector<bool> steps(n > 0 ? n - 1 : 0, true);
  for (std::size_t m = 0; m < ys.size(); ++m) {
    for (std::size_t i = 0; i < steps.size(); ++i) steps[i] = steps[i] && step_holds(ys[m], signs[m], i);
  }
  return from_steps(steps);
}

Direction judge_places(std::span<const std::vector<double>> ys, std::span<const int> signs) {
  Direction d = judge_directions(ys, signs);  // also checks the shapes
  if (d.verdict == Verdict::holds || ys.empty()) return d;
  bool any = false;
  for (std::size_t m = 0; m < ys.size(); ++m)
    any = any || judge_direction(ys[m], signs[m]).verdict != Verdict::does_not_hold;
  // Every place holding at every step would have made judge_directions hold.
  d.verdict = any ? Verdict::holds_only_where : Verdict::does_not_hold;
  return d;
}

double interpolate_linear(std::span<const double> x, std::span<const double> y, double x0) {
  if (x.size() != y.size() || x.size() < 2 || !(x0 >= x.front() && x0 <= x.back())) return kNaN;
  std::size_t i = 0;
  while (i + 2 < x.size() && x0 > x[i + 1]) ++i;
  if (x0 == x[i + 1]) return y[i + 1];  // a level itself: its value exactly
  const double f = (x0 - x[i]) / (x[i + 1] - x[i]);
  return y[i] + f * (y[i + 1] - y[i]);
}

std::vector<RatioComparison> compare_at_ratios(std::span<const double> thrust_ratios,
                                               std::span<const double> thrust_emergence_s,
                                               std::span<const double> weight_ratios,
                                               std::span<const double> weight_emergence_s) {
  std::vector<RatioComparison> out;
  for (std::size_t i = 0; i < weight_ratios.size() && i < weight_emergence_s.size(); ++i) {
    RatioComparison c;
    c.ratio = weight_ratios[i];
    c.weight_emergence_s = weight_emergence_s[i];
    c.thrust_emergence_s = interpolate_linear(thrust_ratios, thrust_emergence_s, c.ratio);
    c.difference_s = c.weight_emergence_s - c.thrust_emergence_s;
    c.agrees = std::abs(c.difference_s) <= kAgreement_s;  // false for NaN
    out.push_back(c);
  }
  return out;
}

std::vector<ClaimResult> test_claims(const Judge& judge, const fs::path& conditions_dir, int jobs) {
  const Conditions c = load_conditions(conditions_dir);
  std::vector<FamilyLevel> thrust, weight;
  for (const double pct : kThrustPercent)
    thrust.push_back(family_level(with(c.c1, "LJTMAX", fmt::format("{} lbf", c.c1.params.LJTMAX * pct / 100.0))));
  for (const double w : kCrewWeight_lb) weight.push_back(family_level(with(c.c1, "WTM", fmt::format("{} lb", w))));

  const std::size_t n_tilt = std::size(kTHARV_deg), n_speed = std::size(kAirspeed_kt);
  std::vector<std::vector<sim::Scenario>> grid(n_speed), rotating(2);
  TiltRuns runs;
  runs.by_airspeed.assign(n_speed, std::vector<Sample>(n_tilt));
  runs.by_condition.assign(2, std::vector<Sample>(n_tilt));
  runs.rotating_airspeed_kt = {airspeed_kt(c.c8), airspeed_kt(c.c9)};
  for (std::size_t t = 0; t < n_tilt; ++t) {
    const std::string tharv = fmt::format("{} deg", kTHARV_deg[t]);
    for (std::size_t a = 0; a < n_speed; ++a)
      grid[a].push_back(with(with(c.c1, "THARV", tharv), "airspeed", fmt::format("{} kt", kAirspeed_kt[a])));
    rotating[0].push_back(with(c.c8, "THARV", tharv));
    rotating[1].push_back(with(c.c9, "THARV", tharv));
  }

  // Each task writes only its own slot, so the result does not depend on `jobs` or the order.
  // The bisections come first: they are the long tasks.
  std::vector<std::function<void()>> tasks;
  for (auto* family : {&thrust, &weight}) {
    for (auto& f : *family) tasks.emplace_back([&judge, &f] { f.limit = roll_rate_limit(judge, f.at_limit_speed); });
  }
  for (auto* family : {&thrust, &weight}) {
    for (auto& f : *family) tasks.emplace_back([&judge, &f] { f.sample = run(judge, f.scenario); });
  }
  for (std::size_t a = 0; a < n_speed; ++a) {
    for (std::size_t t = 0; t < n_tilt; ++t)
      tasks.emplace_back([&judge, &grid, &runs, a, t] { runs.by_airspeed[a][t] = run(judge, grid[a][t]); });
  }
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t t = 0; t < n_tilt; ++t)
      tasks.emplace_back([&judge, &rotating, &runs, k, t] { runs.by_condition[k][t] = run(judge, rotating[k][t]); });
  }
  parallel_for(static_cast<int>(tasks.size()), jobs, [&tasks](int i) { tasks[static_cast<std::size_t>(i)](); });

  return {claim_a(thrust), claim_b(weight, thrust), claim_c(runs)};
}

std::string claims_fingerprint(const fs::path& conditions_dir) {
  const Conditions c = load_conditions(conditions_dir);
  return hash_hex(fmt::format("claims\n{}\n{}\n{}\n{}\n{}\n{}\n", kDefinitionsVersion, version(), format_version(),
                              sim::scenario_hash(c.c1), sim::scenario_hash(c.c8), sim::scenario_hash(c.c9)));
}

Json to_json(const std::vector<ClaimResult>& claims) {
  Json j = Json::array();
  for (const auto& c : claims)
    j.push_back(
        {{"claim", c.claim}, {"verdict", to_string(c.verdict)}, {"sentence", c.sentence}, {"numbers", c.numbers}});
  return j;
}

std::vector<ClaimResult> from_json(const Json& j) {
  if (!j.is_array())
    throw InputError("claims", "", fmt::format("expected an array of claims, found {}", j.type_name()));
  std::vector<ClaimResult> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Json& e = j[i];
    const std::string at = fmt::format("[{}]", i);
    if (!e.is_object()) throw InputError("claims", at, fmt::format("expected an object, found {}", e.type_name()));
    auto text = [&](const char* key) {
      const auto it = e.find(key);
      if (it == e.end() || !it->is_string()) throw InputError("claims", at + "." + key, "missing, or not a string");
      return it->get<std::string>();
    };
    ClaimResult c;
    c.claim = text("claim");
    const std::string verdict = text("verdict");
    if (verdict == to_string(Verdict::holds))
      c.verdict = Verdict::holds;
    else if (verdict == to_string(Verdict::does_not_hold))
      c.verdict = Verdict::does_not_hold;
    else if (verdict == to_string(Verdict::holds_only_where))
      c.verdict = Verdict::holds_only_where;
    else
      throw InputError(
          "claims", at + ".verdict",
          fmt::format("'{}' is not a verdict; expected holds, does not hold or holds only where", verdict));
    c.sentence = text("sentence");
    const auto it = e.find("numbers");
    if (it == e.end() || !it->is_object()) throw InputError("claims", at + ".numbers", "missing, or not an object");
    c.numbers = *it;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace tres::report::claims
