#pragma once
// A sweep file of the report's appendix, read and checked by tres::sweep (docs/sweeps.md) and
// run into its folder. tres::sweep and the report both sit on tres::pipeline, so the report
// calls the sweep library directly.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sweep_info.hpp"
#include "tres/sweep/sweep.hpp"

namespace tres::report::detail {

class AppendixSweep {
 public:
  /// Reads and checks one sweep file; throws tres::InputError "FILE:LINE: FIELD: ..." for a mistake.
  explicit AppendixSweep(const std::filesystem::path& file);
  [[nodiscard]] const SweepInfo& info() const { return info_; }
  /// Runs the whole sweep into `dir` (sweep.json, results.csv), resuming what a previous run of
  /// the same sweep left there, over `jobs` threads; `progress(done, total)` now and then from
  /// the calling thread; what the resume had to redo, and why, into `notes`. Returns the number
  /// of runs simulated now.
  std::int64_t run(const std::filesystem::path& dir, int jobs,
                   const std::function<void(std::int64_t done, std::int64_t total)>& progress,
                   std::vector<std::string>& notes) const;

 private:
  sweep::Sweep sweep_;
  SweepInfo info_;
};

}  // namespace tres::report::detail
