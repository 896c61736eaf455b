#include "tres/common/sensitivity.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "tres/common/error.hpp"

namespace tres {
namespace {

constexpr std::array<SensitivityOutputInfo, 5> kOutputs = {{
    {"margin_ft", "Miss distance / clearance when struck", "ft", &SensitivityOutputs::margin_ft},
    {"snatch_peak_g", "Snatch peak", "g", &SensitivityOutputs::snatch_peak_g},
    {"tow_mean_gmm2_g", "Pull, tow mean GMM2", "g", &SensitivityOutputs::tow_mean_gmm2_g},
    {"emergence_s", "Emergence time", "s", &SensitivityOutputs::emergence_s},
    {"dri", "DRI", "", &SensitivityOutputs::dri},
}};

std::string file_of(const SweepData& d, const char* name) {
  return d.dir.empty() ? std::string(name) : (d.dir / name).string();
}

/// "1600 / 2400 lbf", "cg / distributed": both values, the unit once.
std::string pair_text(const SweepVariable& v) {
  SweepVariable bare = v;
  bare.unit.clear();
  const std::string both = fmt::format("{} / {}", bare.text(v.low), bare.text(v.high));
  return v.unit.empty() ? both : both + " " + v.unit;
}

/// What is wrong with `row` as run `run` of the set, or "".
std::string value_problem(const SweepData& d, const SweepRow& row, std::int64_t run) {
  const std::size_t n = d.variables.size();
  if (row.values.size() != n) return fmt::format("{} values, expected {}", row.values.size(), n);
  for (std::size_t v = 0; v < n; ++v) {
    const SweepVariable& var = d.variables[v];
    double expect = var.base;
    const char* which = "the base's";
    if (run > 0 && static_cast<std::size_t>((run - 1) / 2) == v) {
      expect = run % 2 == 1 ? var.low : var.high;
      which = run % 2 == 1 ? "its low" : "its high";
    }
    if (row.values[v] != expect)
      return fmt::format(
          "{} = {}, expected {} value {} (run 0 is the base, run 2i+1 factor i low, run 2i+2 factor i high)", var.name,
          var.text(row.values[v]), which, var.text(expect));
  }
  return "";
}

}  // namespace

std::span<const SensitivityOutputInfo> sensitivity_outputs() { return kOutputs; }

SensitivityOutputs outputs_of(const SweepRow& row) {
  return {.margin_ft = row.margin_ft,
          .snatch_peak_g = row.snatch_peak_g,
          .tow_mean_gmm2_g = row.tow_mean_gmm2_g,
          .emergence_s = row.emergence_s,
          .dri = row.dri};
}

Sensitivity sensitivity_of(const SweepData& d) {
  const std::string json = file_of(d, "sweep.json"), csv = file_of(d, "results.csv");
  if (d.sampling != "one_at_a_time")
    throw InputError(json, "sampling", fmt::format("'{}': a sensitivity needs a one_at_a_time sweep", d.sampling));
  const auto runs = 1 + 2 * static_cast<std::int64_t>(d.variables.size());
  if (d.variables.empty() || d.runs != runs)
    throw InputError(
        json, "runs",
        fmt::format("{} runs for {} factors; one_at_a_time has 1 + 2 per factor", d.runs, d.variables.size()));
  for (const auto& v : d.variables)
    if (std::isnan(v.low) || std::isnan(v.high) || std::isnan(v.base))
      throw InputError(json, "variables." + v.name, "no low, high and base values: not written by one_at_a_time");

  // Exactly one row per run, each with the values its index implies.
  std::vector<const SweepRow*> by_run(static_cast<std::size_t>(runs), nullptr);
  for (const auto& r : d.rows) {
    if (r.run < 0 || r.run >= runs)
      throw InputError(csv, "run", fmt::format("run {} is out of range; the set has runs 0 to {}", r.run, runs - 1));
    auto& slot = by_run[static_cast<std::size_t>(r.run)];
    if (slot) throw InputError(csv, "run", fmt::format("run {} is given twice", r.run));
    if (const std::string why = value_problem(d, r, r.run); !why.empty())
      throw InputError(csv, fmt::format("run {}", r.run), why);
    slot = &r;
  }
  for (std::size_t i = 0; i < by_run.size(); ++i)
    if (!by_run[i])
      throw InputError(csv, "run",
                       fmt::format("run {} is missing ({} of {} runs): not a complete one-at-a-time set "
                                   "(an unfinished sweep, or one shard? merge the shards first)",
                                   i, d.rows.size(), runs));

  Sensitivity s;
  s.title = d.title;
  s.base = outputs_of(*by_run[0]);
  for (std::size_t v = 0; v < d.variables.size(); ++v) {
    const SweepVariable& var = d.variables[v];
    SensitivityFactor f;
    f.name = var.name;
    f.unit = var.unit;
    f.low = var.low;
    f.high = var.high;
    f.base = var.base;
    f.low_text = var.text(var.low);
    f.high_text = var.text(var.high);
    f.base_text = var.text(var.base);
    f.label = var.name + " " + pair_text(var);
    f.at_low = outputs_of(*by_run[2 * v + 1]);
    f.at_high = outputs_of(*by_run[2 * v + 2]);
    s.factors.push_back(std::move(f));
  }
  return s;
}

}  // namespace tres
