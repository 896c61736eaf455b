#pragma once
// The fuzzed entry points, shared by the libFuzzer programs (fuzz/*.cpp) and by the test that
// replays every committed crash input (tests/fuzz_regressions/). Each takes one input's bytes
// and feeds them to a parser as tres does. tres::InputError is the right answer to bad input
// and is swallowed here; anything else that escapes (another exception), a crash, a hang or a
// sanitizer report is a bug.
//
//   scenario: the bytes are a scenario file, parsed with sim::parse_scenario from a folder
//             holding table.csv (so table_csv: table.csv works); on success the resolved
//             scenario is written out (resolved_yaml, scenario_hash) as tres run does.
//   sweep:    the bytes are a sweep file beside base.yaml (condition 1), parsed with
//             sweep::parse_sweep; on success results_header and sweep.json are made.
//   history:  the bytes are a run directory: history.csv, then optionally summary.json,
//             scenario.resolved.yaml and history.units.json, each part after a line
//             "--8<--" (kSeparator); checked with tres::check_run_directory (which must
//             never throw: damage is a list of problems) and read with render::read_run.
//
// No input is skipped: a table_csv: or base: that is a device or a pipe (/dev/zero,
// /dev/stdin) is refused as not a regular file, and YAML aliases are expanded within a budget
// by every reader (docs/reliability.md).
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "tres/common/error.hpp"
#include "tres/common/verify.hpp"
#include "tres/render/run_data.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sweep/sweep.hpp"

namespace tres::fuzz {

inline constexpr std::string_view kSeparator = "--8<--";

/// The base scenario of the sweep target (examples/condition-01.yaml, comments left out).
inline constexpr std::string_view kBaseScenario = R"(title: "Condition 1: level, non-maneuvering, slow"
meta:
  condition: "1"
aircraft:
  PA2: 10000 ft
  airspeed: 110 kt
  flight_path_angle: 0 deg
  THAV: 4 deg
  THAB: 0 deg
  THAR: 0 deg
  interpolation: hold
  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]
  table:
    - [0.0, 0, 0, 0, 0, 0, 0]
output:
  dt: 0.005 s
)";

inline constexpr std::string_view kTableCsv =
    "T, DVA1, DVA2, DVA3, WA1, WA2, WA3\n0, 0, 0, 0, 0, 0, 0\n0.5, 1 g, 0, 0, 10, 0, 0\n";

inline void write_file(const std::filesystem::path& file, std::string_view text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

/// A folder of this process's own, made once: base.yaml and table.csv in it.
inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("tres-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    write_file(d / "base.yaml", kBaseScenario);
    write_file(d / "table.csv", kTableCsv);
    return d;
  }();
  return dir;
}

inline void scenario(std::string_view data) {
  try {
    const sim::Scenario s = sim::parse_scenario(std::string(data), "fuzz.yaml", work_dir());
    (void)sim::resolved_yaml(s);
    (void)sim::scenario_hash(s);
    (void)s.motion();
    // What tres run writes into summary.json: JSON's dump refuses invalid UTF-8 (type_error 316).
    (void)nlohmann::json{{"title", s.title}, {"meta", s.meta}}.dump();
  } catch (const InputError&) {}
}

inline void sweep(std::string_view data) {
  try {
    const sweep::Sweep sw = sweep::parse_sweep(std::string(data), work_dir() / "sweep.yaml");
    (void)sweep::results_header(sw);
    (void)sweep::sweep_json(sw, sweep::Shard{}).dump();  // as tres sweep writes sweep.json
    if (sw.runs > 0) (void)sweep::run_values(sw, sw.runs - 1);
  } catch (const InputError&) {}
}

inline void history(std::string_view data) {
  const std::filesystem::path run = work_dir() / "run";
  std::filesystem::create_directories(run);
  static constexpr const char* kParts[] = {"history.csv", "summary.json", "scenario.resolved.yaml",
                                           "history.units.json"};
  std::size_t part = 0;
  std::size_t pos = 0;
  for (; part < std::size(kParts); ++part) {
    const std::size_t sep = data.find(kSeparator, pos);
    const std::string_view text = data.substr(pos, sep == std::string_view::npos ? std::string_view::npos : sep - pos);
    write_file(run / kParts[part], text);
    if (sep == std::string_view::npos) {
      ++part;
      break;
    }
    pos = sep + kSeparator.size();
    if (pos < data.size() && data[pos] == '\n') ++pos;
  }
  std::error_code ec;
  for (; part < std::size(kParts); ++part) std::filesystem::remove(run / kParts[part], ec);
  const RunCheck check = check_run_directory(run);
  (void)check.text();
  try {
    const render::RunData r = render::read_run(run);
    (void)r.condition();
    (void)r.title();
    if (r.history.has("T")) (void)r.history.column("T");
  } catch (const InputError&) {}
}

}  // namespace tres::fuzz
