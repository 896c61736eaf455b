// The report's appendix of envelope sweeps (docs/report.md, "Appendix"): the list of sweep
// files, a finished sweep folder read back, and what it shows, measured from its rows and set
// against the report's claims. Running and drawing the sweeps is the caller's (report.hpp,
// appendix_sweep.hpp) and the drawer's (report_figures.cpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "report_pages.hpp"
#include "tres/common/data_dir.hpp"
#include "tres/common/error.hpp"
#include "tres/common/sensitivity.hpp"

namespace tres::report {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using detail::SweepFinding;
using detail::SweepInfo;

std::string trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

/// A sweep file's name in the folder: it names OUT/sweeps/<stem>/ and fig-sweep-<stem>.png,
/// so it stays a plain, URL-safe file name.
bool plain_sweep_name(const std::string& name) {
  if (name.empty() || name.front() == '.') return false;
  const bool chars = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           c == '.';
  });
  const std::string ext = fs::path(name).extension().string();
  return chars && (ext == ".yaml" || ext == ".yml") && !fs::path(name).stem().empty();
}

// ---- Text of values -------------------------------------------------------------------

/// "140", "0.05": up to six significant digits, no trailing zeros.
std::string num(double v) { return fmt::format("{:g}", v); }

/// A value with its display unit, as a reader writes it: 13°, 160°/s, 340 kt.
std::string with_unit(double v, const std::string& unit) {
  if (unit == "deg") return num(v) + "°";
  if (unit == "deg/s") return num(v) + "°/s";
  return unit.empty() ? num(v) : num(v) + " " + unit;
}
std::string unit_only(const std::string& unit) {
  if (unit == "deg") return "°";
  if (unit == "deg/s") return "°/s";
  return unit.empty() ? "" : " " + unit;
}

/// "80, 100 and 120 kt" (the unit once, at the end; ° after every value).
std::string list_of(const std::vector<double>& vs, const std::string& unit) {
  const bool each = unit == "deg" || unit == "deg/s";
  std::string out;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    if (i > 0) out += i + 1 == vs.size() ? " and " : ", ";
    out += each ? with_unit(vs[i], unit) : num(vs[i]);
  }
  return each ? out : out + unit_only(unit);
}

/// "a to b unit", or "a unit" when they are equal.
std::string span_of(double a, double b, const std::string& unit) {
  if (a == b) return with_unit(a, unit);
  const bool each = unit == "deg" || unit == "deg/s";
  return each ? with_unit(a, unit) + " to " + with_unit(b, unit) : num(a) + " to " + num(b) + unit_only(unit);
}

/// "between a and b unit", or "at a unit" when they are equal.
std::string between_of(double a, double b, const std::string& unit) {
  if (a == b) return "at " + with_unit(a, unit);
  const bool each = unit == "deg" || unit == "deg/s";
  return each ? "between " + with_unit(a, unit) + " and " + with_unit(b, unit)
              : "between " + num(a) + " and " + num(b) + unit_only(unit);
}

/// Consecutive runs of `chosen` among the sorted grid values `all`: "0° to 8° and 14° to 30°".
std::string ranges_of(const std::vector<double>& all, const std::set<double>& chosen, const std::string& unit) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < all.size();) {
    if (!chosen.count(all[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < all.size() && chosen.count(all[j + 1])) ++j;
    parts.push_back(span_of(all[i], all[j], unit));
    i = j + 1;
  }
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return out;
}

std::string plural(std::int64_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

// ---- The claims -------------------------------------------------------------------------

constexpr double kClaimRate_deg_s = 100.0;  // "success while roll and pitch rates stay below about 100°/s"
constexpr double kClaimTilt_deg = 15.0;     // "about 15° of launcher tilt suffices up to 340 kt"
constexpr double kClaimAirspeed_kt = 340.0;
constexpr double kDriLimit = 18.0;

bool is_rate(const SweepVariable& v) { return v.name == "WA1" || v.name == "WA2" || v.name == "WA3"; }
// docs/model.md §2: WA1 rolls right, WA2 yaws the nose left, WA3 pitches the nose up.
const char* rate_name(const std::string& name) {
  return name == "WA1" ? "roll rate" : name == "WA2" ? "yaw rate" : "pitch rate";
}
/// THARV in degrees: the launcher's tilt ahead of vertical is 90° - THARV.
bool is_tilt(const SweepVariable& v) { return v.name == "THARV" && v.unit == "deg"; }
double tilt_of(double THARV_deg) { return 90.0 - THARV_deg; }

/// The rows grouped by the values of `panel_vars`, in the order the groups first appear.
struct Panel {
  std::vector<double> key;
  std::vector<std::size_t> rows;
};
std::vector<Panel> panels_of(const SweepData& t, const std::vector<std::size_t>& panel_vars) {
  std::vector<Panel> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> key;
    for (const auto v : panel_vars) key.push_back(t.rows[r].values[v]);
    auto it = std::find_if(out.begin(), out.end(), [&](const Panel& p) { return p.key == key; });
    if (it == out.end()) it = out.insert(out.end(), Panel{key, {}});
    it->rows.push_back(r);
  }
  return out;
}

/// "At 13° of launcher tilt (THARV 77°)", "At CROPE = 0.5".
std::string panel_text(const SweepData& t, const std::vector<std::size_t>& panel_vars, const std::vector<double>& key) {
  std::string out;
  for (std::size_t i = 0; i < panel_vars.size(); ++i) {
    const auto& v = t.variables[panel_vars[i]];
    out += i == 0 ? "At " : ", ";
    out += is_tilt(v) ? fmt::format("{} of launcher tilt (THARV {})", with_unit(tilt_of(key[i]), "deg"),
                                    with_unit(key[i], "deg"))
                      : fmt::format("{} = {}", v.name, with_unit(key[i], v.unit));
  }
  return out;
}
Json panel_json(const SweepData& t, const std::vector<std::size_t>& panel_vars, const std::vector<double>& key) {
  Json j = Json::object();
  for (std::size_t i = 0; i < panel_vars.size(); ++i) j[t.variables[panel_vars[i]].name] = key[i];
  return j;
}

std::vector<double> sorted_unique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

struct Speeds {
  std::optional<std::size_t> var;  ///< the airspeed variable, if the sweep varies it
  double lo = 0.0, hi = 0.0;
  std::string unit;
  /// " at every airspeed from 80 to 340 kt", or "" without an airspeed variable.
  [[nodiscard]] std::string every() const {
    return var ? fmt::format(" at every airspeed from {}", span_of(lo, hi, unit)) : "";
  }
};
Speeds speeds_of(const SweepData& t) {
  Speeds s;
  for (std::size_t i = 0; i < t.variables.size(); ++i) {
    if (t.variables[i].name != "airspeed") continue;
    s.var = i;
    s.unit = t.variables[i].unit;
    s.lo = HUGE_VAL;
    s.hi = -HUGE_VAL;
    for (const auto& r : t.rows) {
      s.lo = std::min(s.lo, r.values[i]);
      s.hi = std::max(s.hi, r.values[i]);
    }
  }
  return s;
}

/// The airspeeds of `rows`, sorted, as text: " (100 and 120 kt)"; "" without an airspeed variable.
std::string speeds_in(const SweepData& t, const Speeds& s, const std::vector<std::size_t>& rows) {
  if (!s.var) return "";
  std::vector<double> v;
  for (const auto r : rows) v.push_back(t.rows[r].values[*s.var]);
  return " (" + list_of(sorted_unique(v), s.unit) + ")";
}

/// How `rows` (failures) failed: "extracted but not clear" or "not extracted" for one; "all
/// extracted, not clear", "none extracted" or "K not extracted, the rest not clear" for more.
std::string failure_kind(const SweepData& t, const std::vector<std::size_t>& rows) {
  std::size_t not_extracted = 0;
  for (const auto r : rows) not_extracted += t.rows[r].extracted ? 0 : 1;
  if (rows.size() == 1) return not_extracted == 0 ? "extracted but not clear" : "not extracted";
  if (not_extracted == 0) return "all extracted, not clear";
  if (not_extracted == rows.size()) return "none extracted";
  return fmt::format("{} not extracted, the rest not clear", not_extracted);
}
/// "fails" for one, "fail" for more.
const char* fail_verb(std::size_t n) { return n == 1 ? "fails" : "fail"; }

// ---- Findings ---------------------------------------------------------------------------

/// A grid over an angular rate (WA1..WA3): per panel, the rate up to which every run succeeds
/// and the first failures; then the lowest failing rate against the report's 100°/s.
SweepFinding rate_finding(const SweepData& t, std::size_t rate, SweepFinding f) {
  const Speeds speeds = speeds_of(t);
  const auto& rv = t.variables[rate];
  std::vector<std::size_t> panel_vars;
  for (std::size_t i = 0; i < t.variables.size(); ++i) {
    if (i != rate && (!speeds.var || i != *speeds.var)) panel_vars.push_back(i);
  }
  const std::string what = rate_name(rv.name);
  Json panels = Json::array();
  std::vector<std::string> sentences;
  std::optional<double> lowest_failing;
  for (const auto& p : panels_of(t, panel_vars)) {
    std::vector<double> rates;
    std::optional<double> first_fail;
    std::int64_t failures = 0;
    for (const auto r : p.rows) {
      const double a = std::abs(t.rows[r].values[rate]);
      rates.push_back(a);
      if (!t.rows[r].success) {
        ++failures;
        first_fail = first_fail ? std::min(*first_fail, a) : a;
      }
    }
    rates = sorted_unique(rates);
    std::optional<double> safe_to;
    for (const double a : rates) {
      if (!first_fail || a < *first_fail) safe_to = a;
    }
    std::vector<std::size_t> at_first, failed;
    for (const auto r : p.rows) {
      if (t.rows[r].success) continue;
      failed.push_back(r);
      if (std::abs(t.rows[r].values[rate]) == *first_fail) at_first.push_back(r);
    }
    std::string s = panel_text(t, panel_vars, p.key);
    s += s.empty() ? "" : ": ";
    if (!first_fail) {
      s += fmt::format("all {} runs succeed, at {}s up to {}{}", p.rows.size(), what, with_unit(rates.back(), rv.unit),
                       speeds.every());
    } else {
      if (safe_to && *safe_to == rates.front()) {
        s += fmt::format("every run at a {} of {} succeeds{}; ", what, with_unit(*safe_to, rv.unit), speeds.every());
      } else if (safe_to) {
        s += fmt::format("every run succeeds up to a {} of {}{}; ", what, with_unit(*safe_to, rv.unit), speeds.every());
      } else {
        s += "runs fail already at the lowest " + what + "; ";
      }
      const std::string where = with_unit(*first_fail, rv.unit) + speeds_in(t, speeds, at_first);
      if (failures == 1) {
        s += fmt::format("the only failure is at {}, {}", where, failure_kind(t, failed));
      } else {
        s += fmt::format("the first {} at {}", at_first.size() == 1 ? "failure is" : "failures are", where);
        const std::string all = failures == 2 ? std::string("both failures") : fmt::format("all {} failures", failures);
        if (speeds.var) {
          double lo = HUGE_VAL, hi = -HUGE_VAL;
          for (const auto r : failed) {
            lo = std::min(lo, t.rows[r].values[*speeds.var]);
            hi = std::max(hi, t.rows[r].values[*speeds.var]);
          }
          s += fmt::format(", and {} ({}) are {}", all, failure_kind(t, failed), between_of(lo, hi, speeds.unit));
        } else {
          s += fmt::format("; {} failures in all ({})", failures, failure_kind(t, failed));
        }
      }
      lowest_failing = lowest_failing ? std::min(*lowest_failing, *first_fail) : *first_fail;
    }
    if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    sentences.push_back(s + ".");
    Json pj;
    pj["at"] = panel_json(t, panel_vars, p.key);
    pj["runs"] = p.rows.size();
    pj["failures"] = failures;
    pj["succeeds_up_to"] = safe_to ? Json(*safe_to) : Json(nullptr);
    pj["first_failure_at"] = first_fail ? Json(*first_fail) : Json(nullptr);
    panels.push_back(std::move(pj));
  }
  f.numbers["kind"] = "rate";
  f.numbers["variable"] = rv.name;
  f.numbers["unit"] = rv.unit;
  f.numbers["panels"] = std::move(panels);
  f.numbers["lowest_failing"] = lowest_failing ? Json(*lowest_failing) : Json(nullptr);
  for (const auto& s : sentences) f.text += (f.text.empty() ? "" : " ") + s;

  if (rv.unit == "deg/s") {
    std::int64_t below = 0, below_failed = 0;
    for (const auto& r : t.rows) {
      if (std::abs(r.values[rate]) >= kClaimRate_deg_s) continue;
      ++below;
      below_failed += r.success ? 0 : 1;
    }
    f.text += fmt::format(" The report: success while roll and pitch rates stay below about {}. Here ",
                          with_unit(kClaimRate_deg_s, "deg/s"));
    if (below == 0)
      f.text += fmt::format("no run has a {} below it", what);
    else if (below_failed == 0)
      f.text += fmt::format("every run below {} succeeds", with_unit(kClaimRate_deg_s, "deg/s"));
    else {
      f.text += fmt::format("{} of the {} runs below {} {}", below_failed, below, with_unit(kClaimRate_deg_s, "deg/s"),
                            fail_verb(static_cast<std::size_t>(below_failed)));
    }
    if (lowest_failing) {
      const char* rel = *lowest_failing > kClaimRate_deg_s    ? "above"
                        : *lowest_failing == kClaimRate_deg_s ? "at"
                                                              : "below";
      f.text += fmt::format(", and the lowest failing {} is {}, {} the report's figure.", what,
                            with_unit(*lowest_failing, rv.unit), rel);
    } else {
      f.text += ", and no run fails: the map does not reach a limit.";
    }
    f.numbers["claim"] =
        fmt::format("success while roll and pitch rates stay below about {:g} deg/s", kClaimRate_deg_s);
    f.numbers["runs_below_claim"] = below;
    f.numbers["failures_below_claim"] = below_failed;
  }
  return f;
}

/// A grid over the launcher's tilt (THARV in degrees) without a rate: the tilts at which every
/// airspeed succeeds, and the tilts nearest the report's 15° against its 340 kt.
SweepFinding tilt_finding(const SweepData& t, std::size_t tharv, SweepFinding f) {
  const Speeds speeds = speeds_of(t);
  std::vector<double> tilts;
  std::set<double> failing;
  std::vector<std::size_t> failed;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double tilt = tilt_of(t.rows[r].values[tharv]);
    tilts.push_back(tilt);
    if (!t.rows[r].success) {
      failing.insert(tilt);
      failed.push_back(r);
    }
  }
  tilts = sorted_unique(tilts);
  std::set<double> ok;
  for (const double x : tilts) {
    if (!failing.count(x)) ok.insert(x);
  }
  const std::int64_t n_failed = static_cast<std::int64_t>(failed.size());
  if (failed.empty()) {
    f.text = fmt::format("All {} runs succeed: every launcher tilt from {} (THARV {} to {}){}.", t.rows.size(),
                         span_of(tilts.front(), tilts.back(), "deg"), with_unit(90.0 - tilts.front(), "deg"),
                         with_unit(90.0 - tilts.back(), "deg"), speeds.every());
  } else {
    f.text = ok.empty() ? fmt::format("No tilt succeeds{}", speeds.every())
                        : fmt::format("Every run succeeds at launcher tilts of {}{}", ranges_of(tilts, ok, "deg"),
                                      speeds.every());
    f.text += fmt::format("; {} {} ({}) at tilts of {}{}.", n_failed, n_failed == 1 ? "run fails" : "runs fail",
                          failure_kind(t, failed), ranges_of(tilts, failing, "deg"), speeds_in(t, speeds, failed));
  }

  // The grid's tilts nearest the claim's 15°.
  double best = HUGE_VAL;
  for (const double x : tilts) best = std::min(best, std::abs(x - kClaimTilt_deg));
  std::vector<double> nearest;
  for (const double x : tilts) {
    if (std::abs(x - kClaimTilt_deg) == best) nearest.push_back(x);
  }
  std::vector<std::size_t> near_rows, near_failed;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (std::find(nearest.begin(), nearest.end(), tilt_of(t.rows[r].values[tharv])) == nearest.end()) continue;
    near_rows.push_back(r);
    if (!t.rows[r].success) near_failed.push_back(r);
  }
  f.text += fmt::format(" The report: about {} of launcher tilt suffices up to {} kt. ",
                        with_unit(kClaimTilt_deg, "deg"), num(kClaimAirspeed_kt));
  const std::string claim = with_unit(kClaimTilt_deg, "deg");
  f.text += best == 0.0 ? "At " + claim
                        : fmt::format("At {}, the {} nearest {}", list_of(nearest, "deg"),
                                      nearest.size() == 1 ? "tilt" : "tilts", claim);
  if (near_failed.empty()) {
    f.text += speeds.var ? fmt::format(", every airspeed up to {} succeeds", with_unit(speeds.hi, speeds.unit))
                         : std::string(", every run succeeds");
  } else {
    f.text += fmt::format(", {} of {} runs {}{}", near_failed.size(), near_rows.size(), fail_verb(near_failed.size()),
                          speeds_in(t, speeds, near_failed));
  }
  if (speeds.var && speeds.unit == "kt" && speeds.hi < kClaimAirspeed_kt)
    f.text += fmt::format(" (the map ends at {} kt)", num(speeds.hi));
  f.text += ".";
  if (!failed.empty() && !ok.empty())
    f.text += fmt::format(" The smallest tilt at which every run succeeds is {}.", with_unit(*ok.begin(), "deg"));

  f.numbers["kind"] = "tilt";
  f.numbers["claim"] = "about 15 deg of launcher tilt suffices up to 340 kt";
  f.numbers["tilts_deg"] = tilts;
  f.numbers["tilts_all_succeed_deg"] = std::vector<double>(ok.begin(), ok.end());
  f.numbers["nearest_claim_deg"] = nearest;
  f.numbers["failures_nearest_claim"] = near_failed.size();
  f.numbers["airspeed_max"] = speeds.var ? Json(speeds.hi) : Json(nullptr);
  return f;
}

/// A Monte Carlo or Latin hypercube sample: P(success) with its Wilson interval, and the
/// spread of peak g and DRI.
SweepFinding sampled_finding(const SweepData& t, const SweepInfo& info, SweepFinding f) {
  const std::int64_t n = f.runs, k = f.successes;
  std::int64_t extracted = 0, clear = 0, dri_above = 0;
  double g_lo = HUGE_VAL, g_hi = -HUGE_VAL, d_lo = HUGE_VAL, d_hi = -HUGE_VAL;
  for (const auto& r : t.rows) {
    extracted += r.extracted ? 1 : 0;
    clear += r.clear ? 1 : 0;
    dri_above += r.dri > kDriLimit ? 1 : 0;
    g_lo = std::min(g_lo, r.peak_gees);
    g_hi = std::max(g_hi, r.peak_gees);
    d_lo = std::min(d_lo, r.dri);
    d_hi = std::max(d_hi, r.dri);
  }
  const auto [lo, hi] = wilson_interval(k, n);
  std::string varied;
  for (std::size_t i = 0; i < t.variables.size(); ++i) {
    varied += (i == 0 ? "" : i + 1 == t.variables.size() ? " and " : ", ") + t.variables[i].name;
  }
  f.text = fmt::format("{} of {} runs succeed{}: P(success) = {:.3f}, 95 % Wilson interval {:.3f} to {:.3f}", k, n,
                       varied.empty() ? "" : " with " + varied + " spread",
                       n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0, lo, hi);
  if (info.reference_outcome == "success" || info.reference_outcome == "failure") {
    f.text += fmt::format(" (the report's outcome for the base condition: {})", info.reference_outcome);
  }
  f.text += fmt::format(". Extracted in {} and clear in {} of the runs.", extracted, clear);
  if (n > 0) {
    f.text += fmt::format(" Peak g {:.1f} to {:.1f}; DRI {:.1f} to {:.1f}, above {:g} in {}.", g_lo, g_hi, d_lo, d_hi,
                          kDriLimit, plural(dri_above, "run", "runs"));
  }
  f.numbers["kind"] = "probability";
  f.numbers["p_success"] = n > 0 ? Json(static_cast<double>(k) / static_cast<double>(n)) : Json(nullptr);
  f.numbers["interval_95"] = {lo, hi};
  f.numbers["extracted"] = extracted;
  f.numbers["clear"] = clear;
  f.numbers["peak_gees"] = n > 0 ? Json({g_lo, g_hi}) : Json(nullptr);
  f.numbers["dri"] = n > 0 ? Json({d_lo, d_hi}) : Json(nullptr);
  f.numbers["dri_above_18"] = dri_above;
  return f;
}

/// Any other grid: the count, and the span of each variable over the failures.
// ---- One factor at a time -----------------------------------------------------------------

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json outputs_json(const SensitivityOutputs& o) {
  Json j = Json::object();
  for (const auto& info : sensitivity_outputs()) j[std::string(info.column)] = number_or_null(o.*(info.field));
  return j;
}

/// "8.9 ft", "23.4 g", "16.3" (the DRI), "n/a" for NaN.
std::string output_text(double v, std::string_view unit) {
  if (!std::isfinite(v)) return "n/a";
  const int digits = unit == "s" ? 3 : unit == "ft" ? 2 : 1;
  return unit.empty() ? fmt::format("{:.{}f}", v, digits) : fmt::format("{:.{}f} {}", v, digits, unit);
}

/// A tornado chart's sentence: per output its base value and the three factors that move it
/// most (by |high - low|; a factor without both values last), with the output at each end.
SweepFinding sensitivity_finding(const SweepData& t, SweepFinding f) {
  const Sensitivity s = sensitivity_of(t);
  Json factors = Json::array();
  for (const auto& fa : s.factors) {
    factors.push_back({{"name", fa.name},
                       {"low", fa.low_text},
                       {"high", fa.high_text},
                       {"base", fa.base_text},
                       {"at_low", outputs_json(fa.at_low)},
                       {"at_high", outputs_json(fa.at_high)}});
  }
  std::vector<std::string> parts;
  for (const auto& info : sensitivity_outputs()) {
    std::vector<const SensitivityFactor*> order;
    for (const auto& fa : s.factors) order.push_back(&fa);
    const auto spread = [&](const SensitivityFactor* fa) {
      const double d = std::abs(fa->at_high.*(info.field) - fa->at_low.*(info.field));
      return std::isfinite(d) ? d : -1.0;
    };
    std::stable_sort(order.begin(), order.end(), [&](auto* a, auto* b) { return spread(a) > spread(b); });
    std::string top;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, order.size()); ++i) {
      const auto* fa = order[i];
      top +=
          fmt::format("{}{} ({} / {})", i == 0 ? "" : ", ", fa->label, output_text(fa->at_low.*(info.field), info.unit),
                      output_text(fa->at_high.*(info.field), info.unit));
    }
    parts.push_back(
        fmt::format("{} (base {}): most moved by {}", info.title, output_text(s.base.*(info.field), info.unit), top));
  }
  f.text = fmt::format("{} of {} runs succeed (the base and each of {} factors at its low and high value). ",
                       f.successes, f.runs, s.factors.size());
  for (std::size_t i = 0; i < parts.size(); ++i) f.text += parts[i] + (i + 1 == parts.size() ? "." : "; ");
  f.numbers["kind"] = "sensitivity";
  f.numbers["base"] = outputs_json(s.base);
  f.numbers["factors"] = std::move(factors);
  return f;
}

SweepFinding counts_finding(const SweepData& t, SweepFinding f) {
  f.text = fmt::format("{} of {} runs succeed", f.successes, f.runs);
  if (f.successes < f.runs) {
    std::string spans;
    for (std::size_t i = 0; i < t.variables.size(); ++i) {
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (const auto& r : t.rows) {
        if (r.success) continue;
        lo = std::min(lo, r.values[i]);
        hi = std::max(hi, r.values[i]);
      }
      spans +=
          fmt::format("{}{} {}", spans.empty() ? "" : ", ", t.variables[i].name, span_of(lo, hi, t.variables[i].unit));
    }
    if (!spans.empty()) f.text += "; the failures are at " + spans;
  }
  f.text += ".";
  f.numbers["kind"] = "counts";
  return f;
}

}  // namespace

fs::path default_sweeps_dir() { return data_folder("TRES_SWEEPS_DIR", "sweeps", "appendix.txt and the sweep files"); }

std::vector<fs::path> load_appendix_list(const fs::path& dir) {
  const fs::path list = dir / "appendix.txt";
  std::ifstream in(list, std::ios::binary);
  if (!in) {
    throw InputError(
        list.string(), "",
        "cannot be read; expected the list of the appendix's sweep files, one a line (docs/report.md, --sweeps-dir)");
  }
  std::vector<fs::path> files;
  std::set<std::string> stems;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string name = trim(std::string_view(line).substr(0, line.find('#')));
    if (name.empty()) continue;
    const std::string where = location(list.string(), n);
    if (!plain_sweep_name(name)) {
      throw InputError(where, name,
                       "not a sweep file's name; expected a NAME.yaml in this folder (letters, digits, '-', '_', '.')");
    }
    if (!stems.insert(fs::path(name).stem().string()).second) throw InputError(where, name, "listed twice");
    if (!fs::is_regular_file(dir / name))
      throw InputError(where, name, fmt::format("file not found in {}", dir.string()));
    files.push_back(dir / name);
  }
  if (files.empty()) throw InputError(list.string(), "", "lists no sweep file; expected one sweep file's name a line");
  return files;
}

namespace detail {

SweepFinding sweep_finding(const SweepData& t, const SweepInfo& info) {
  SweepFinding f;
  f.runs = static_cast<std::int64_t>(t.rows.size());
  f.successes = tres::successes(t.rows);
  f.numbers = Json::object();
  if (t.rows.empty()) {
    f.text = "No runs.";
    f.numbers["kind"] = "counts";
    return f;
  }
  if (info.sampling == "one_at_a_time") return sensitivity_finding(t, std::move(f));
  if (info.sampling != "grid") return sampled_finding(t, info, std::move(f));
  for (std::size_t i = 0; i < t.variables.size(); ++i) {
    if (is_rate(t.variables[i])) return rate_finding(t, i, std::move(f));
  }
  for (std::size_t i = 0; i < t.variables.size(); ++i) {
    if (is_tilt(t.variables[i])) return tilt_finding(t, i, std::move(f));
  }
  return counts_finding(t, std::move(f));
}

}  // namespace detail
}  // namespace tres::report
