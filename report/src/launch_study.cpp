#include "launch_study.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tres/common/error.hpp"

namespace tres::report::detail {
namespace {

using Json = nlohmann::ordered_json;

std::optional<double> number_at(const nlohmann::json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return std::nullopt;
}
std::optional<bool> boolean_at(const nlohmann::json& j, const char* key) {
  if (j.is_object() && j.contains(key) && j[key].is_boolean()) return j[key].get<bool>();
  return std::nullopt;
}
template <class T>
Json or_null(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}

/// Whether any of the three numbers of meta[key] is non-zero; nullopt without that key.
std::optional<bool> any_nonzero(const nlohmann::json& meta, const char* key) {
  if (!meta.is_object() || !meta.contains(key) || !meta[key].is_array()) return std::nullopt;
  bool any = false;
  for (const auto& v : meta[key]) any = any || (v.is_number() && v.get<double>() != 0.0);
  return any;
}

}  // namespace

double launch_period_s(const sim::Scenario& s) {
  if (!rotating(s)) return 1.0;
  const auto p = number_at(s.meta, "rate_period_s");
  return p && *p > 0.0 && std::isfinite(*p) ? *p : 1.0;
}

bool rotating(const sim::Scenario& s) {
  const auto mean = any_nonzero(s.meta, "rate_mean_deg_per_s");
  const auto amp = any_nonzero(s.meta, "rate_amplitude_deg_per_s");
  if (mean || amp) return mean.value_or(false) || amp.value_or(false);
  return std::any_of(s.aircraft.table.begin(), s.aircraft.table.end(),
                     [](const sim::AircraftRow& r) { return !r.w_EA_A.isZero(0.0); });
}

std::vector<double> launch_instants(double period_s) {
  std::vector<double> t;
  for (int k = 0; k < kLaunchInstants; ++k) t.push_back(k * period_s / kLaunchInstants);
  return t;
}

sim::Scenario at_instant(const sim::Scenario& s, double start_s) {
  sim::Scenario out = s;
  // Through the same path as --set start=..., so a start the table cannot give is refused alike.
  sim::apply_setting(out, "start", fmt::format("{} s", start_s), s.source);
  return out;
}

std::optional<double> LaunchPoint::margin_ft() const {
  if (!clear) return std::nullopt;
  return *clear ? miss_ft : clearance_ft;
}

LaunchPoint launch_point(double start_s, const Outcome& outcome) {
  const auto& o = outcome.json;
  return LaunchPoint{start_s,
                     boolean_at(o, "extracted"),
                     boolean_at(o, "clear"),
                     boolean_at(o, "success"),
                     number_at(o, "miss_ft"),
                     number_at(o, "clearance_ft")};
}

int LaunchStudy::successes() const {
  return static_cast<int>(
      std::count_if(points.begin(), points.end(), [](const LaunchPoint& p) { return p.success.value_or(false); }));
}

Interval LaunchStudy::interval_95() const {
  return wilson_interval(successes(), static_cast<std::int64_t>(points.size()));
}

std::optional<double> LaunchStudy::miss_min_ft() const {
  std::optional<double> m;
  for (const auto& p : points) {
    if (p.miss_ft && (!m || *p.miss_ft < *m)) m = p.miss_ft;
  }
  return m;
}

std::optional<double> LaunchStudy::miss_median_ft() const {
  std::vector<double> v;
  for (const auto& p : points) {
    if (p.miss_ft) v.push_back(*p.miss_ft);
  }
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Json to_json(const LaunchStudy& study) {
  Json j;
  j["run"] = study.run;
  j["period_s"] = study.period_s;
  j["rotating"] = study.rotating;
  Json points = Json::array();
  for (const auto& p : study.points) {
    points.push_back({{"start_s", p.start_s},
                      {"extracted", or_null(p.extracted)},
                      {"clear", or_null(p.clear)},
                      {"success", or_null(p.success)},
                      {"miss_ft", or_null(p.miss_ft)},
                      {"clearance_ft", or_null(p.clearance_ft)}});
  }
  j["instants"] = std::move(points);
  return j;
}

LaunchStudy launch_study_from_json(const nlohmann::json& j, const std::string& where) {
  auto bad = [&](const std::string& what) { return InputError(where, "", what); };
  if (!j.is_object() || !j.contains("run") || !j["run"].is_string() || !number_at(j, "period_s") ||
      !boolean_at(j, "rotating") || !j.contains("instants") || !j["instants"].is_array()) {
    throw bad("expected an object with run, period_s, rotating and instants");
  }
  LaunchStudy s{j["run"].get<std::string>(), *number_at(j, "period_s"), *boolean_at(j, "rotating"), {}};
  for (const auto& p : j["instants"]) {
    const auto t = number_at(p, "start_s");
    if (!t) throw bad("an instant without start_s");
    s.points.push_back({*t, boolean_at(p, "extracted"), boolean_at(p, "clear"), boolean_at(p, "success"),
                        number_at(p, "miss_ft"), number_at(p, "clearance_ft")});
  }
  return s;
}

Json launch_instants_json(const LaunchStudy& study) {
  const Interval ci = study.interval_95();
  const auto n = study.points.size();
  Json j;
  j["n"] = n;
  j["successes"] = study.successes();
  j["p_success"] = n == 0 ? Json(nullptr) : Json(static_cast<double>(study.successes()) / static_cast<double>(n));
  j["interval_95"] = {ci.lo, ci.hi};
  j["miss_min_ft"] = or_null(study.miss_min_ft());
  j["miss_median_ft"] = or_null(study.miss_median_ft());
  j["period_s"] = study.period_s;
  j["majority_success"] = study.majority_success();
  return j;
}

}  // namespace tres::report::detail
