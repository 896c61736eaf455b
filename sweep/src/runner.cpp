#include "tres/sweep/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/common/numfmt.hpp"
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

/// A record is complete when it holds one row per run, in order (it was written atomically,
/// so anything else is someone else's file).
bool record_complete(const fs::path& p, const Chunk& c) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;
  std::ifstream in(p, std::ios::binary);
  std::string line;
  std::int64_t expect = c.first;
  while (std::getline(in, line)) {
    if (!line.starts_with(std::to_string(expect) + ",")) return false;
    ++expect;
  }
  return expect == c.end;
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
  if (s.find_first_of("\r\n") != std::string::npos) throw InternalError(fmt::format("results.csv: a line break in the cell '{}'", s));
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
  if (v.is_boolean()) out += v.get<bool>() ? "true" : "false";
  else if (v.is_number()) append_shortest(out, v.get<double>());
  else if (v.is_string()) append_text(out, v.get<std::string>());
  else throw InternalError(fmt::format("results.csv: {}: the outcome holds {}, expected a number, a boolean or a string", column, v.dump()));
}

}  // namespace

// Every cell comes from the outcome object written to summary.json (MODEL.md §10), so a row and
// its run's summary cannot disagree; docs/sweeps.md lists the columns.
std::string result_row(const Sweep& sw, std::int64_t index, const report::Outcome& o, const sim::RunResult& /*result*/) {
  const Json& j = o.json;
  std::string row = std::to_string(index);
  for (const double v : run_values(sw, index)) {
    row += ',';
    append_shortest(row, v);
  }
  for (const char* key : {"extracted", "clear", "success", "clearance_ft", "peak_gees", "dri", "emergence_s", "egress_s", "miss_ft",
                          "miss_part", "tail_clearance_ft", "envelope_ft", "inside_envelope"}) {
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

RunReport run_sweep(const Sweep& sw, const fs::path& dir, const report::Judge& judge, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  fs::create_directories(dir / "parts");

  // sweep.json: the record of what this folder holds. A rerun must be the same sweep and shard.
  const std::string meta = json_text(sweep_json(sw, options.shard));
  const fs::path meta_file = dir / "sweep.json";
  if (fs::exists(meta_file)) {
    const std::string old = read_text(meta_file);
    if (old != meta) {
      std::string why = "holds a different sweep";
      try {
        const auto j = nlohmann::ordered_json::parse(old);
        if (j.value("fingerprint", "") == sweep_fingerprint(sw)) why = "holds another shard of this sweep";
      } catch (const nlohmann::json::exception&) {
      }
      throw InputError(dir.string(), "--out", why + "; give another --out or remove the folder");
    }
  } else {
    write_file_atomic(meta_file, meta);
  }

  const auto [first, last] = shard_range(sw.runs, options.shard);
  RunReport rep;
  rep.runs = last - first;
  const fs::path results = dir / "results.csv";
  if (fs::exists(results)) {
    rep.resumed = rep.runs;
    rep.complete = true;
    if (options.progress) options.progress({rep.runs, rep.runs, rep.runs, seconds()});
    return rep;
  }

  std::vector<Chunk> pending;
  const std::vector<Chunk> all = chunks_of(first, last);
  for (const auto& c : all) {
    if (record_complete(c.record(dir), c)) rep.resumed += c.end - c.first;
    else pending.push_back(c);
  }
  if (options.histories) fs::create_directories(dir / "runs");

  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> done{rep.resumed};
  std::atomic<std::int64_t> finished_chunks{0};
  std::atomic<bool> stop{false};
  std::mutex mu;
  std::condition_variable cv;
  std::exception_ptr failure;
  int active = std::max(1, options.jobs);

  auto worker = [&] {
    try {
      for (;;) {
        if (stop.load()) break;
        const std::size_t k = next.fetch_add(1);
        if (k >= pending.size()) break;
        if (options.stop_after_chunks >= 0 && static_cast<std::int64_t>(k) >= options.stop_after_chunks) break;
        const Chunk& c = pending[k];
        std::string rows;
        for (std::int64_t i = c.first; i < c.end && !stop.load(); ++i) {
          const sim::Scenario s = run_scenario(sw, i);
          const report::JudgedRun jr = report::run_and_judge(judge, s, sim::RunOptions{});
          rows += result_row(sw, i, jr.outcome, jr.result);
          rows += '\n';
          if (options.histories)
            sim::write_run_directory(dir / "runs" / fmt::format("run-{:06d}", i), s, jr.result, jr.outcome.json);
          done.fetch_add(1);
        }
        if (stop.load()) break;
        write_file_atomic(c.record(dir), rows);
        finished_chunks.fetch_add(1);
      }
    } catch (...) {
      std::lock_guard lock(mu);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
    std::lock_guard lock(mu);
    --active;
    cv.notify_all();
  };
  std::vector<std::thread> threads;
  const int n_threads = active;
  threads.reserve(static_cast<std::size_t>(n_threads));
  for (int t = 0; t < n_threads; ++t) threads.emplace_back(worker);
  {
    std::unique_lock lock(mu);
    while (active > 0) {
      cv.wait_for(lock, std::chrono::milliseconds(500), [&] { return active == 0; });
      if (options.progress) {
        lock.unlock();
        options.progress({done.load(), rep.runs, rep.resumed, seconds()});
        lock.lock();
      }
    }
  }
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  rep.computed = done.load() - rep.resumed;
  rep.elapsed_s = seconds();
  if (static_cast<std::size_t>(finished_chunks.load()) < pending.size()) return rep;  // stopped early (tests)

  // Every chunk is recorded: join them in run order into results.csv, atomically.
  std::string csv = results_header(sw) + "\n";
  for (const auto& c : all) {
    const std::string part = read_text(c.record(dir));
    if (!record_complete(c.record(dir), c)) throw InternalError(fmt::format("{}: incomplete record", c.record(dir).string()));
    csv += part;
  }
  write_file_atomic(results, csv);
  std::error_code ec;
  fs::remove_all(dir / "parts", ec);  // redundant once results.csv exists
  rep.complete = true;
  if (options.progress) options.progress({rep.runs, rep.runs, rep.resumed, rep.elapsed_s});
  return rep;
}

fs::path run_sweep_file(const fs::path& sweep_file, const fs::path& dir, int jobs) {
  const Sweep sw = load_sweep(sweep_file);
  const report::Judge judge;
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
      if (idx < 0 || idx >= runs) throw InputError(location((d / "results.csv").string(), line_no), "run", "run index out of range");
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
    throw InputError("sweep merge", "DIR", fmt::format("the shards hold {} of {} runs; run {} is missing (is a shard left out?)",
                                                       rows.size(), runs, missing));
  }
  std::string csv = header + "\n";
  for (const auto& [i, line] : rows) csv += line + "\n";
  fs::create_directories(out);
  write_file_atomic(out / "sweep.json", json_text(*whole));
  write_file_atomic(out / "results.csv", csv);
}

}  // namespace tres::sweep
