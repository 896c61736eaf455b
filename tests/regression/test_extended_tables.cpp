// The condition files' tables run to TMAX + P (docs/conditions.md) so that a start anywhere in the
// first period has a full TMAX of manoeuvre. At start 0 the rows after TMAX are never read: every
// condition's history is byte for byte the one its table cut at TMAX gives (the table the files
// had before), and at start = P/2 every condition still runs to its end on table rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "tres/sim/run_directory.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace {

std::vector<std::filesystem::path> condition_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TRES_SOURCE_DIR) + "/report/conditions"))
    if (e.path().extension() == ".yaml" && e.path().filename().string().starts_with("condition-"))
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ExtendedTables, RowsAfterTmaxMoveNoHistoryByteAtStartZero) {
  const auto files = condition_files();
  ASSERT_EQ(files.size(), 31u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const tres::sim::Scenario s = tres::sim::load_scenario(file);
    tres::sim::AircraftMotion full = s.motion();
    ASSERT_GT(full.table.back().t_s, s.params.TMAX + 0.5);  // to TMAX + P, P >= 1 s
    tres::sim::AircraftMotion cut = full;
    while (cut.table.back().t_s > s.params.TMAX + 1e-9) cut.table.pop_back();
    ASSERT_NEAR(cut.table.back().t_s, s.params.TMAX, 1e-9);
    tres::sim::RunOptions o;
    o.output_dt_s = s.output_dt_s;
    EXPECT_EQ(tres::sim::history_csv(tres::sim::simulate(s.params, full, o).history),
              tres::sim::history_csv(tres::sim::simulate(s.params, cut, o).history));
  }
}

TEST(ExtendedTables, EveryConditionAdmitsAStartInItsFirstPeriod) {
  // The latest start the report's launch-instant study uses, 23/24 of the period: the table's
  // last row is then still at least TMAX after the launch.
  for (const auto& file : condition_files()) {
    SCOPED_TRACE(file.filename().string());
    const tres::sim::Scenario base = tres::sim::load_scenario(file);
    const double period_s = base.meta["rate_period_s"].get<double>();
    const std::vector<std::string> sets{fmt::format("start={}s", 23.0 / 24.0 * period_s)};
    const tres::sim::Scenario s = tres::sim::load_scenario(file, sets);
    const tres::sim::AircraftMotion m = s.motion();
    EXPECT_GE(m.table.back().t_s, s.params.TMAX - 1e-9);
  }
}

}  // namespace
