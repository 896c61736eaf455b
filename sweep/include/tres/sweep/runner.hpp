#pragma once
// Running a sweep into a folder, resuming it, and merging shards (docs/sweeps.md).
//
// DIR/sweep.json        the sweep, the tres version, the seed (and the shard, for a shard)
// DIR/results.csv       one row per run in run-index order; written last, atomically
// DIR/parts/NNN.csv     rows of one chunk of runs, each written atomically when the chunk is
//                       done: the resume record (a rerun skips every chunk found here)
// DIR/runs/run-NNNNNN/  run directories, with --histories only
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sweep/sweep.hpp"

namespace tres::sweep {

/// Runs per chunk (the unit of work and of resume). Chunks are cut on the global run index,
/// so a chunk's runs and its record's name do not depend on jobs or shards.
inline constexpr std::int64_t kChunkRuns = 16;

struct Progress {
  std::int64_t done = 0, total = 0;  ///< runs of this invocation's share (resumed ones included)
  std::int64_t resumed = 0;          ///< runs found finished at the start
  double elapsed_s = 0.0;
};

struct RunOptions {
  int jobs = 1;  ///< worker threads (1 or more)
  Shard shard{};
  bool histories = false;  ///< also write DIR/runs/run-NNNNNN/
  /// Called from the coordinating thread about twice a second and once at the end.
  std::function<void(const Progress&)> progress{};
  /// Stop after this many chunks have been finished by this invocation (tests of resume;
  /// negative: no limit). The sweep then returns without writing results.csv.
  std::int64_t stop_after_chunks = -1;
};

struct RunReport {
  std::int64_t runs = 0, resumed = 0, computed = 0;
  bool complete = false;  ///< results.csv written
  double elapsed_s = 0.0;
  std::vector<std::string> redone;  ///< what a resume found damaged and redid, and why
};

/// One results.csv row (no newline) of run `index`.
[[nodiscard]] std::string result_row(const Sweep& sweep, std::int64_t index, const pipeline::Outcome& outcome,
                                     const sim::RunResult& result);

/// Runs the sweep (or its shard) into `dir`, continuing whatever a previous invocation with
/// the same sweep left there. Throws InputError if `dir` holds a different sweep.
RunReport run_sweep(const Sweep& sweep, const std::filesystem::path& dir, const pipeline::Judge& judge,
                    const RunOptions& options);

/// For the report's appendix: loads `sweep_file` and runs it whole into `dir` (resuming),
/// with `jobs` threads and no progress output. Returns the results folder (`dir`).
std::filesystem::path run_sweep_file(const std::filesystem::path& sweep_file, const std::filesystem::path& dir,
                                     int jobs = 1);

/// Joins shard folders into `out` (sweep.json and results.csv byte-identical to one unsharded
/// run). Every shard must be complete and of the same sweep, and together cover every run
/// once. Throws InputError naming the folder at fault.
void merge_shards(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out);

}  // namespace tres::sweep
