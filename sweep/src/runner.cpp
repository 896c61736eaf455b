#include "tres/sweep/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/common/numfmt.hpp"
#include "tres/common/parallel_for.hpp"
#include "tres/common/verify.hpp"
#include "tres/sim/run_directory.hpp"

namespace fs = std::filesystem;

namespace tres::sweep {
namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string(), "", fs::exists(p) ? "cannot read the file" : "file not found");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string json_text(const nlohmann::ordered_json& j) { return j.dump(2) + "\n"; }

struct Chunk {
  std::int64_t first = 0, end = 0;  ///< runs [first, end)
  [[nodiscard]] fs::path record(const fs::path& dir) const {
    return dir / "parts" / fmt::format("{:010d}-{:010d}.csv", first, end);
  }
};

/// The chunks of runs [first, last): cut on multiples of kChunkRuns of the global index.
std::vector<Chunk> chunks_of(std::int64_t first, std::int64_t last) {
  std::vector<Chunk> out;
  for (std::int64_t a = first; a < last;) {
    const std::int64_t b = std::min(last, (a / kChunkRuns + 1) * kChunkRuns);
    out.push_back({a, b});
    a = b;
  }
  return out;
}

// A part (parts/FIRST-END.csv) is its rows followed by one line "#xxh3 HASH", the XXH3-64 of
// the sweep's fingerprint, a newline and the rows: a part cut short, edited or left by another
// sweep does not verify and is run again. results.csv is checked against results.check.json
// ({"results.csv": {"bytes", "rows", "hash"}}, as summary.json's `files`), written after it.
constexpr std::string_view kPartTrailer = "#xxh3 ";

std::string sealed_part(const std::string& fingerprint, const std::string& rows) {
  return rows + std::string(kPartTrailer) + xxh3_hex(fingerprint + "\n" + rows) + "\n";
}

/// The rows of the part at `p` when it verifies (one row per run of `c`, in order, and its
/// hash); otherwise nullopt and, for a part that exists, why in `why`.
std::optional<std::string> verified_part(const fs::path& p, const Chunk& c, const std::string& fingerprint,
                                         std::string& why) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return std::nullopt;
  const auto text = read_bytes_if_any(p);
  const std::string name = "parts/" + p.filename().string();
  if (!text) {
    why = name + ": cannot be read";
    return std::nullopt;
  }
  const std::size_t at = text->rfind(kPartTrailer);
  if (at == std::string::npos || (at > 0 && (*text)[at - 1] != '\n')) {
    why = fmt::format("{}: no hash line ({} bytes): truncated or damaged", name, text->size());
    return std::nullopt;
  }
  std::string rows = text->substr(0, at);
  if (*text != sealed_part(fingerprint, rows)) {
    why = name + ": does not match its hash: damaged, edited or another sweep's";
    return std::nullopt;
  }
  std::int64_t expect = c.first;
  for (std::size_t start = 0; start < rows.size();) {
    const std::size_t end = rows.find('\n', start);
    if (rows.compare(start, std::to_string(expect).size() + 1, std::to_string(expect) + ",") != 0) break;
    ++expect;
    start = end == std::string::npos ? rows.size() : end + 1;
  }
  if (expect != c.end) {
    why = fmt::format("{}: {} rows, expected {}", name, expect - c.first, c.end - c.first);
    return std::nullopt;
  }
  return rows;
}

/// What is wrong with DIR/results.csv against DIR/results.check.json, or "".
std::string results_problem(const fs::path& dir) {
  const auto check = read_bytes_if_any(dir / "results.check.json");
  if (!check) return "results.check.json: missing: results.csv cannot be checked";
  StatedRecord stated;
  try {
    const auto j = nlohmann::json::parse(*check).at("results.csv");
    stated = {j.at("bytes").get<std::uint64_t>(), j.at("rows").get<std::uint64_t>(), j.at("hash").get<std::string>()};
  } catch (const nlohmann::json::exception&) {
    return "results.check.json: damaged (not the JSON tres writes)";
  }
  return record_problem(dir, "results.csv", stated, "results.check.json");
}

/// Writes results.csv and then its check file.
void write_results(const fs::path& dir, const std::string& csv) {
  write_file_atomic(dir / "results.csv", csv);
  const FileRecord r = file_record("results.csv", csv);
  nlohmann::ordered_json j;
  j["results.csv"] = {{"bytes", r.bytes}, {"rows", *r.rows}, {"hash", r.hash}};
  write_file_atomic(dir / "results.check.json", j.dump(2) + "\n");
}

using Json = nlohmann::ordered_json;

const Json& null_json() {
  static const Json null;  // const: no state, only something to refer to
  return null;
}

/// The outcome's `key`, or null when it is absent (a format-1 outcome has no egress, miss, ...).
const Json& field(const Json& j, const char* key) {
  if (!j.is_object()) return null_json();
  const auto it = j.find(key);
  return it == j.end() ? null_json() : *it;
}

/// A string cell, quoted as in the header when it holds a comma or a quote (RFC 4180).
void append_text(std::string& out, const std::string& s) {
  if (s.find_first_of("\r\n") != std::string::npos)
    throw InternalError(fmt::format("results.csv: a line break in the cell '{}'", s));
  if (s.find_first_of(",\"") == std::string::npos) {
    out += s;
    return;
  }
  out += '"';
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  out += '"';
}

/// One cell from an outcome value: a number in its shortest round-trip text, true/false, a
/// string, or empty for null.
void append_cell(std::string& out, const Json& v, const char* column) {
  out += ',';
  if (v.is_null()) return;
  if (v.is_boolean())
    out += v.get<bool>() ? "true" : "false";
  else if (v.is_number())
    append_shortest(out, v.get<double>());
  else if (v.is_string())
    append_text(out, v.get<std::string>());
  else
    throw InternalError(fmt::format("results.csv: {}: the outcome holds {}, expected a number, a boolean or a string",
                                    column, v.dump()));
}

}  // namespace

// Every cell comes from the outcome object written to summary.json (docs/model.md §10), so a row and
// its run's summary cannot disagree; docs/sweeps.md lists the columns.
std::string result_row(const Sweep& sw, std::int64_t index, const pipeline::Outcome& o,
                       const sim::RunResult& /*result*/) {
  const Json& j = o.json;
  std::string row = std::to_string(index);
  const std::vector<double> values = run_values(sw, index);
  for (std::size_t v = 0; v < values.size(); ++v) {
    row += ',';
    // A choice's level by name (cg, distributed); numbers in their shortest text.
    if (sw.variables[v].levels.empty())
      append_shortest(row, values[v]);
    else
      append_text(row, sw.variables[v].cell(values[v]));
  }
  for (const char* key : {"extracted", "clear", "success", "clearance_ft", "peak_gees", "dri", "emergence_s",
                          "egress_s", "miss_ft", "miss_part", "tail_clearance_ft", "envelope_ft", "inside_envelope"}) {
    append_cell(row, field(j, key), key);
  }
  append_cell(row, field(field(j, "snatch"), "peak_g"), "snatch_peak_g");
  append_cell(row, field(field(j, "tow"), "mean_gmm2_g"), "tow_mean_gmm2_g");
  append_cell(row, field(field(j, "recontact"), "late_strike"), "recontact_late_strike");
  append_cell(row, field(j, "line_fouled"), "line_fouled");
  // The margin: the miss distance of a clear run (its ranking figure), the strike's clearance
  // (at or below CLEAR_MARGIN) of a struck one; its zero contour is the success boundary.
  const Json& clear = field(j, "clear");
  const Json& margin = !clear.is_boolean() ? null_json() : field(j, clear.get<bool>() ? "miss_ft" : "clearance_ft");
  append_cell(row, margin, "margin_ft");
  return row;
}

namespace {

/// sweep.json: the record of what this folder holds, written when absent. A rerun must be the
/// same sweep and shard: another throws; a damaged record (unreadable, or this very sweep and
/// shard with other bytes) is rewritten, and results.csv beside it removed. Returns what was redone.
std::vector<std::string> claim_folder(const Sweep& sw, const fs::path& dir, const RunOptions& options,
                                      const std::string& fingerprint) {
  const std::string meta = json_text(sweep_json(sw, options.shard));
  const fs::path meta_file = dir / "sweep.json";
  if (!fs::exists(meta_file)) {
    write_file_atomic(meta_file, meta);
    return {};
  }
  const std::string old = read_text(meta_file);
  if (old == meta) return {};
  // The parts carry the sweep's fingerprint in their hashes and results.csv its check file.
  std::string why = "holds a different sweep";
  bool damaged = true;
  try {
    const auto j = nlohmann::ordered_json::parse(old);
    const auto mine = nlohmann::ordered_json::parse(meta);
    if (j.is_object() && j.value("fingerprint", "") == fingerprint) {
      damaged = j.value("shard", nlohmann::ordered_json()) == mine.value("shard", nlohmann::ordered_json());
      why = "holds another shard of this sweep";
    } else {
      damaged = !j.is_object() || !j.contains("fingerprint");
    }
  } catch (const nlohmann::json::exception&) {}
  if (!damaged) throw InputError(dir.string(), "--out", why + "; give another --out or remove the folder");
  std::error_code ec;
  fs::remove(dir / "results.csv", ec);  // not to be trusted beside a damaged record
  write_file_atomic(meta_file, meta);
  return {"sweep.json: damaged or edited: rewritten"};
}

/// Whether DIR/results.csv is there and verifies (the sweep is done); a damaged one is removed
/// and the reason added to rep.redone.
bool results_verified(const fs::path& dir, RunReport& rep) {
  const fs::path results = dir / "results.csv";
  std::error_code ec;
  if (!fs::exists(results, ec)) return false;
  const std::string why = results_problem(dir);
  if (why.empty()) return true;
  rep.redone.push_back(why + ": the sweep is run again");
  fs::remove(results, ec);
  return false;
}

/// The chunks of `all` without a part that verifies; the verified ones count as resumed.
std::vector<Chunk> pending_chunks(const std::vector<Chunk>& all, const fs::path& dir, const std::string& fingerprint,
                                  RunReport& rep) {
  std::vector<Chunk> pending;
  for (const auto& c : all) {
    std::string why;
    if (verified_part(c.record(dir), c, fingerprint, why)) {
      rep.resumed += c.end - c.first;
    } else {
      if (!why.empty()) rep.redone.push_back(why + ": run again");
      pending.push_back(c);
    }
  }
  return pending;
}

/// Runs one chunk's runs and returns its rows (empty when `stop` was raised meanwhile: another
/// thread failed); `done` counts the runs.
std::string chunk_rows(const Sweep& sw, const Chunk& c, const fs::path& dir, const pipeline::Judge& judge,
                       const RunOptions& options, const std::atomic<bool>& stop, std::atomic<std::int64_t>& done) {
  std::string rows;
  for (std::int64_t i = c.first; i < c.end && !stop.load(); ++i) {
    const sim::Scenario s = run_scenario(sw, i);
    const pipeline::JudgedRun jr = pipeline::run_and_judge(judge, s, sim::RunOptions{});
    rows += result_row(sw, i, jr.outcome, jr.result);
    rows += '\n';
    if (options.histories)
      sim::write_run_directory(dir / "runs" / fmt::format("run-{:06d}", i), s, jr.result, jr.outcome.json);
    done.fetch_add(1);
  }
  return rows;
}

/// Runs the pending chunks on options.jobs threads (the one worker pool), each recorded in its
/// part as it finishes, with progress about twice a second. Returns how many chunks were
/// recorded; the first failure stops the others, mid-chunk too, and is rethrown.
std::int64_t run_chunks(const Sweep& sw, const std::vector<Chunk>& pending, const fs::path& dir,
                        const pipeline::Judge& judge, const RunOptions& options, const std::string& fingerprint,
                        RunReport& rep, const std::function<double()>& seconds) {
  std::atomic<std::int64_t> done{rep.resumed};
  std::atomic<std::int64_t> finished_chunks{0};
  std::atomic<bool> stop{false};  // the pool stops taking chunks; this stops the runs of those begun
  const auto limit = options.stop_after_chunks >= 0
                         ? std::min<std::int64_t>(options.stop_after_chunks, static_cast<std::int64_t>(pending.size()))
                         : static_cast<std::int64_t>(pending.size());
  parallel_for_watched(
      static_cast<int>(limit), std::max(1, options.jobs), [] { return 0; },
      [&](int, int k) {
        try {
          const Chunk& c = pending[static_cast<std::size_t>(k)];
          const std::string rows = chunk_rows(sw, c, dir, judge, options, stop, done);
          if (stop.load()) return;
          write_file_atomic(c.record(dir), sealed_part(fingerprint, rows));
          finished_chunks.fetch_add(1);
        } catch (...) {
          stop = true;
          throw;
        }
      },
      std::chrono::milliseconds(500),
      [&] {
        if (options.progress) options.progress({done.load(), rep.runs, rep.resumed, seconds()});
      });
  rep.computed = done.load() - rep.resumed;
  return finished_chunks.load();
}

/// Every chunk is recorded: joins them in run order into results.csv, atomically, with its
/// check file, and removes the parts.
void join_parts(const Sweep& sw, const std::vector<Chunk>& all, const fs::path& dir, const std::string& fingerprint) {
  std::string csv = results_header(sw) + "\n";
  for (const auto& c : all) {
    std::string why;
    const auto part = verified_part(c.record(dir), c, fingerprint, why);
    // Damaged between its writing and now (someone else's hand): say so; a rerun redoes it.
    if (!part)
      throw InputError(c.record(dir).string(), "",
                       (why.empty() ? "missing" : why) + " after its run; run the sweep again");
    csv += *part;
  }
  write_results(dir, csv);
  std::error_code ec;
  fs::remove_all(dir / "parts", ec);  // redundant once results.csv exists
}

}  // namespace

RunReport run_sweep(const Sweep& sw, const fs::path& dir, const pipeline::Judge& judge, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::function<double()> seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  fs::create_directories(dir / "parts");
  const std::string fingerprint = sweep_fingerprint(sw);
  RunReport rep;
  rep.redone = claim_folder(sw, dir, options, fingerprint);

  const auto [first, last] = shard_range(sw.runs, options.shard);
  rep.runs = last - first;
  if (results_verified(dir, rep)) {
    rep.resumed = rep.runs;
    rep.complete = true;
    if (options.progress) options.progress({rep.runs, rep.runs, rep.runs, seconds()});
    return rep;
  }
  const std::vector<Chunk> all = chunks_of(first, last);
  const std::vector<Chunk> pending = pending_chunks(all, dir, fingerprint, rep);
  if (options.histories) fs::create_directories(dir / "runs");
  const std::int64_t recorded = run_chunks(sw, pending, dir, judge, options, fingerprint, rep, seconds);
  rep.elapsed_s = seconds();
  if (static_cast<std::size_t>(recorded) < pending.size()) return rep;  // stopped early (tests)

  join_parts(sw, all, dir, fingerprint);
  rep.complete = true;
  if (options.progress) options.progress({rep.runs, rep.runs, rep.resumed, rep.elapsed_s});
  return rep;
}

fs::path run_sweep_file(const fs::path& sweep_file, const fs::path& dir, int jobs) {
  const Sweep sw = load_sweep(sweep_file);
  const pipeline::Judge judge;
  RunOptions o;
  o.jobs = jobs;
  (void)run_sweep(sw, dir, judge, o);
  return dir;
}

void merge_shards(const std::vector<fs::path>& dirs, const fs::path& out) {
  if (dirs.empty()) throw InputError("sweep merge", "DIR", "expected at least one shard folder");
  std::optional<nlohmann::ordered_json> whole;
  std::string header;
  std::int64_t runs = 0;
  std::map<std::int64_t, std::string> rows;
  std::map<std::int64_t, fs::path> owner;
  for (const auto& d : dirs) {
    const fs::path mf = d / "sweep.json";
    if (!fs::exists(mf)) throw InputError(d.string(), "sweep.json", "not found: not a sweep folder");
    nlohmann::ordered_json j;
    try {
      j = nlohmann::ordered_json::parse(read_text(mf));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(mf.string(), "", fmt::format("not valid JSON: {}", e.what()));
    }
    if (j.value("format", "") != "tres-sweep") throw InputError(mf.string(), "format", "not a tres sweep");
    if (!fs::exists(d / "results.csv"))
      throw InputError(d.string(), "results.csv", "not found: the shard is not finished (rerun it to resume)");
    if (const std::string why = results_problem(d); !why.empty())
      throw InputError(fmt::format("{}/{} (rerun the shard: tres sweep redoes it)", d.string(), why));
    j.erase("shard");
    if (!whole) {
      whole = j;
      runs = j.at("runs").get<std::int64_t>();
    } else if (j.value("fingerprint", "") != whole->value("fingerprint", "") || j != *whole) {
      throw InputError(mf.string(), "fingerprint", fmt::format("a different sweep from {}", dirs.front().string()));
    }
    const std::string csv = read_text(d / "results.csv");
    std::size_t pos = csv.find('\n');
    if (pos == std::string::npos) throw InputError((d / "results.csv").string(), "", "no header");
    if (header.empty()) header = csv.substr(0, pos);
    int line_no = 1;
    for (std::size_t start = pos + 1; start < csv.size();) {
      ++line_no;
      const std::size_t end = csv.find('\n', start);
      const std::string line = csv.substr(start, end == std::string::npos ? std::string::npos : end - start);
      start = end == std::string::npos ? csv.size() : end + 1;
      std::int64_t idx = -1;
      try {
        idx = std::stoll(line.substr(0, line.find(',')));
      } catch (const std::exception&) {
        throw InputError(location((d / "results.csv").string(), line_no), "run", "expected a run index");
      }
      if (idx < 0 || idx >= runs)
        throw InputError(location((d / "results.csv").string(), line_no), "run", "run index out of range");
      if (rows.count(idx))
        throw InputError(location((d / "results.csv").string(), line_no), "run",
                         fmt::format("run {} is also in {}", idx, owner[idx].string()));
      rows.emplace(idx, line);
      owner.emplace(idx, d);
    }
  }
  if (static_cast<std::int64_t>(rows.size()) != runs) {
    std::int64_t missing = 0;
    while (rows.count(missing)) ++missing;
    throw InputError("sweep merge", "DIR",
                     fmt::format("the shards hold {} of {} runs; run {} is missing (is a shard left out?)", rows.size(),
                                 runs, missing));
  }
  std::string csv = header + "\n";
  for (const auto& [i, line] : rows) csv += line + "\n";
  fs::create_directories(out);
  write_file_atomic(out / "sweep.json", json_text(*whole));
  write_results(out, csv);
}

}  // namespace tres::sweep
