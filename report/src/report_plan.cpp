// The report's plan: which runs and figures exist (report/conditions/groups.json), --only.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tres/common/data_dir.hpp"
#include "tres/common/error.hpp"
#include "tres/report/report.hpp"

namespace tres::report {
namespace {

/// "08b" -> "8b", " 1 " -> "1".
std::string normalize_run(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  while (text.size() > 1 && text.front() == '0' && text[1] >= '0' && text[1] <= '9') text.remove_prefix(1);
  std::string s(text);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

const PlannedRun* Plan::find(std::string_view run) const {
  for (const auto& r : runs) {
    if (r.run == run) return &r;
  }
  return nullptr;
}

std::filesystem::path default_conditions_dir() {
  return data_folder("TRES_CONDITIONS_DIR", "conditions", "groups.json and the condition files");
}

Plan load_plan(const std::filesystem::path& conditions_dir) {
  const auto file = conditions_dir / "groups.json";
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file.string(), "", "cannot be read; expected the report's groups.json (report/conditions/)");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", fmt::format("not valid JSON: {}", e.what()));
  }
  Plan plan;
  plan.conditions_dir = conditions_dir;
  try {
    plan.reconstruction_note = j.at("reconstruction_note").get<std::string>();
    for (const auto& r : j.at("runs")) {
      PlannedRun p;
      p.run = r.at("run").get<std::string>();
      p.condition = r.at("condition").get<std::string>();
      p.figure = r.at("figure").get<int>();
      if (!r.at("conditions_figure").is_null()) p.conditions_figure = r.at("conditions_figure").get<int>();
      p.THARV_deg = r.at("THARV_deg").get<double>();
      p.description = r.at("description").get<std::string>();
      p.reference_outcome = r.at("reference_outcome").get<std::string>();
      p.file = r.at("file").get<std::string>();
      plan.runs.push_back(std::move(p));
    }
    for (const auto& f : j.at("flight_condition_figures")) {
      ConditionsFigure c;
      c.figure = f.at("figure").get<int>();
      c.conditions = f.at("conditions").get<std::vector<std::string>>();
      plan.conditions_figures.push_back(std::move(c));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", fmt::format("unexpected layout: {}", e.what()));
  }
  std::sort(plan.runs.begin(), plan.runs.end(), [](const auto& a, const auto& b) { return a.figure < b.figure; });
  std::sort(plan.conditions_figures.begin(), plan.conditions_figures.end(),
            [](const auto& a, const auto& b) { return a.figure < b.figure; });
  return plan;
}

std::vector<std::string> parse_only(std::string_view text, const Plan& plan) {
  std::set<std::string> wanted;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string run = normalize_run(text.substr(start, comma - start));
    if (!run.empty()) {
      if (plan.find(run) == nullptr) {
        std::string valid;
        for (const auto& r : plan.runs) valid += (valid.empty() ? "" : ", ") + r.run;
        throw InputError("", "only", fmt::format("'{}' is not a run of the report; the runs are {}", run, valid));
      }
      wanted.insert(run);
    }
    start = comma + 1;
  }
  if (wanted.empty()) throw InputError("", "only", "no run given; expected a list such as 1,8,8b");
  std::vector<std::string> out;
  for (const auto& r : plan.runs) {
    if (wanted.count(r.run) != 0) out.push_back(r.run);
  }
  return out;
}

std::string PlannedFigure::file_name() const { return fmt::format("fig-{:02d}.png", figure); }

std::vector<PlannedFigure> plan_figures(const Plan& plan, const std::vector<std::string>& selected) {
  const std::set<std::string> chosen(selected.begin(), selected.end());
  std::vector<PlannedFigure> out;
  for (const auto& c : plan.conditions_figures) {
    PlannedFigure f{.figure = c.figure, .conditions_sheet = true, .runs = {}};
    for (const auto& cond : c.conditions) {
      // The aircraft's motion is the condition's whatever THARV: draw it from the 13° run, or
      // from the "b" run when only that one is selected.
      if (chosen.count(cond) != 0)
        f.runs.push_back(cond);
      else if (chosen.count(cond + "b") != 0)
        f.runs.push_back(cond + "b");
    }
    if (!f.runs.empty()) out.push_back(std::move(f));
  }
  for (const auto& r : plan.runs) {
    if (chosen.count(r.run) != 0) out.push_back({.figure = r.figure, .conditions_sheet = false, .runs = {r.run}});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.figure < b.figure; });
  return out;
}

}  // namespace tres::report
