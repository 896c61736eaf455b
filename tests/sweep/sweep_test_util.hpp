#pragma once
// Helpers of the sweep tests: sweep files next to the committed conditions (temp folders and
// running the tres executable come from tests/cli/cli_harness.hpp).
#include <string>

#include "../cli/cli_harness.hpp"  // slurp, TempDir, run_tres

namespace tres::test {

inline std::string condition(const std::string& name) {
  return std::string(TRES_SOURCE_DIR) + "/report/conditions/" + name;
}

/// The known-boundary sweep: condition 1 with TMAX from 0.20 to 0.34 s. A run is extracted
/// only if the crewman emerges before TMAX ends it (about 0.26 s at LJTMAX 2000 lbf, about
/// 0.31 s at 1000 lbf), so success is decided by TMAX crossing the emergence time. Short
/// runs: the whole grid takes well under a second.
inline std::string boundary_sweep(int tmax_steps = 8) {
  return "base: " + condition("condition-01.yaml") +
         "\n"
         "title: known boundary\n"
         "grid:\n"
         "  LJTMAX: [1000 lbf, 2000 lbf]\n"
         "  TMAX: {from: 0.20 s, to: 0.34 s, steps: " +
         std::to_string(tmax_steps) + "}\n";
}

}  // namespace tres::test
