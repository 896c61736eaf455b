// Regression of full runs against committed data (JSBSim style). Two checks of condition 1:
//  - the exact bytes of history.csv (FNV-1a hash): any change to the numbers shows;
//  - the committed reference rows (every 0.05 s) within tolerances, which still passes on
//    another libm or compiler where the last bits differ.
// To update on purpose after a physics change (say why in the same commit):
//   TRES_UPDATE_REGRESSION=1 ctest --test-dir build -R Regression
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "tres/common/hash.hpp"
#include "tres/sim/run_directory.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace {
const std::string kDir = std::string(TRES_SOURCE_DIR) + "/tests/regression/";
bool updating() {
  const char* v = std::getenv("TRES_UPDATE_REGRESSION");
  return v && std::string(v) == "1";
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

tres::sim::History condition1() {
  const auto s = tres::sim::load_scenario(std::string(TRES_SOURCE_DIR) + "/report/conditions/condition-01.yaml");
  tres::sim::RunOptions o;
  o.output_dt_s = s.output_dt_s;
  return tres::sim::simulate(s.params, s.motion(), o).history;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

TEST(Regression, Condition1HistoryBytes) {
  const std::string csv = tres::sim::history_csv(condition1());
  const std::string hash = tres::hash_hex(csv);
  if (updating()) {
    std::ofstream(kDir + "condition-01.history.fnv") << hash << "\n";
    GTEST_SKIP() << "updated condition-01.history.fnv to " << hash;
  }
  std::string pinned = read(kDir + "condition-01.history.fnv");
  pinned = pinned.substr(0, pinned.find('\n'));
  EXPECT_EQ(hash, pinned) << "condition 1's history changed. If on purpose, update with TRES_UPDATE_REGRESSION=1 "
                             "and say why in the commit; Condition1ReferenceRows shows by how much.";
}

TEST(Regression, Condition1ReferenceRows) {
  const tres::sim::History h = condition1();
  if (updating()) {
    // Every 0.05 s and the last row: a small file that still shows the whole run.
    tres::sim::History keep;
    for (const auto& r : h.rows)
      if (std::abs(std::remainder(r[tres::sim::T], 0.05)) < 1e-9 || &r == &h.rows.back()) keep.rows.push_back(r);
    std::ofstream(kDir + "condition-01.reference.csv") << tres::sim::history_csv(keep);
    GTEST_SKIP() << "updated condition-01.reference.csv (" << keep.rows.size() << " rows)";
  }
  const auto ref = parse_csv(read(kDir + "condition-01.reference.csv"));
  ASSERT_GT(ref.size(), 10u);
  const auto now = parse_csv(tres::sim::history_csv(h));
  std::map<std::string, std::size_t> by_time;
  for (std::size_t i = 1; i < now.size(); ++i) by_time[now[i][0]] = i;
  // Tolerance: 1e-6 absolute plus 1e-8 relative in every column's own unit (ft, deg, g, lbf):
  // far below what a reader of the figures sees, far above libm's last-bit differences.
  std::size_t compared = 0;
  for (std::size_t i = 1; i < ref.size(); ++i) {
    // Rows on the output grid are found by their time; the last row is the end event (apogee),
    // whose time moves with the last bits of the run: it is matched by position and its time
    // compared like any other value.
    const bool last = i + 1 == ref.size();
    const auto it = by_time.find(ref[i][0]);
    if (!last) {
      ASSERT_NE(it, by_time.end()) << "no row at T = " << ref[i][0];
    }
    const auto& row = last ? now.back() : now[it->second];
    ASSERT_EQ(row.size(), ref[i].size());
    for (std::size_t c = last ? 0 : 1; c < row.size(); ++c) {
      if (ref[i][c].empty() || row[c].empty()) {
        EXPECT_EQ(ref[i][c], row[c]) << ref[0][c] << " at T = " << ref[i][0];
        continue;
      }
      const double a = std::stod(ref[i][c]), b = std::stod(row[c]);
      EXPECT_NEAR(a, b, 1e-6 + 1e-8 * std::abs(a)) << ref[0][c] << " at T = " << ref[i][0];
      ++compared;
    }
  }
  EXPECT_GT(compared, 4000u);
}
