#include "tres/sim/run_directory.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "tres/common/atomic_file.hpp"
#include "tres/common/error.hpp"
#include "tres/common/numfmt.hpp"
#include "tres/common/verify.hpp"
#include "tres/common/version.hpp"
#include "tres/sim/constants.hpp"

namespace tres::sim {

std::string history_csv(const History& h) {
  std::string out;
  out.reserve(64 + h.rows.size() * kColumnCount * 12);
  for (std::size_t c = 0; c < kColumnCount; ++c) {
    if (c) out += ',';
    out += kHistoryColumns[c];
  }
  out += '\n';
  // Each row is laid out in a buffer of its own and appended once. A value with the bits of
  // the one above it is the same text, copied rather than formatted again: more than half the
  // cells of the static case (a prescribed motion's columns, the rail's, the line's before it
  // pays out), each a tenth of the cost of the shortest form.
  std::array<char, kColumnCount*(kShortestMaxChars + 1) + 1> line{};
  std::array<std::uint64_t, kColumnCount> above_bits{};
  std::array<std::size_t, kColumnCount> above_at{};  // the text of the cell above, in `out`
  std::array<std::size_t, kColumnCount> above_len{};
  bool first = true;
  for (const auto& row : h.rows) {
    char* p = line.data();
    const std::size_t row_at = out.size();
    for (std::size_t c = 0; c < kColumnCount; ++c) {
      if (c) *p++ = ',';
      char* const cell = p;
      const auto bits = std::bit_cast<std::uint64_t>(row[c]);
      if (!first && bits == above_bits[c]) {
        std::memcpy(p, out.data() + above_at[c], above_len[c]);
        p += above_len[c];
      } else if (!std::isnan(row[c])) {
        p = write_shortest(p, row[c]);  // S is empty once he is free
      }
      above_bits[c] = bits;
      above_at[c] = row_at + static_cast<std::size_t>(cell - line.data());
      above_len[c] = static_cast<std::size_t>(p - cell);
    }
    *p++ = '\n';
    out.append(line.data(), p);
    first = false;
  }
  return out;
}

namespace {
nlohmann::ordered_json units_ordered() {
  nlohmann::ordered_json j;
  j["format_version"] = format_version();
  nlohmann::ordered_json cols = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < kColumnCount; ++c) cols[std::string(kHistoryColumns[c])] = std::string(kHistoryUnits[c]);
  j["units"] = cols;
  return j;
}
}  // namespace

nlohmann::json history_units_json() { return nlohmann::json::parse(units_ordered().dump()); }

namespace {
nlohmann::ordered_json opt(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}
nlohmann::ordered_json timed_list(const std::vector<TimedEvent>& events) {
  auto a = nlohmann::ordered_json::array();
  for (const auto& e : events) a.push_back({{"t", e.t_s}, {"event", e.event}});
  return a;
}
// The aircraft's state at launch (docs/model.md §3, carried to aircraft.start): the history's row at
// T = 0 when there is one, so the two agree to the bit; else the same numbers from the motion.
nlohmann::ordered_json aircraft_at_launch(const Scenario& s, const RunResult& r) {
  HistoryRow row{};
  if (!r.history.rows.empty()) {
    row = r.history.rows.front();
  } else {
    const AircraftMotion m = s.motion();
    const AttitudeAngles a =
        angles_from_R_EA(m.launch_R_EA ? *m.launch_R_EA : R_EA_from_angles(m.heading_rad, m.pitch_rad, m.bank_rad));
    row[PA2] = m.altitude_ft;
    for (int i = 0; i < 3; ++i) {
      row[static_cast<std::size_t>(DPA1 + i)] = m.v_EA_E(i);
      row[static_cast<std::size_t>(WA1 + i)] = m.table.front().w_EA_A(i) * kRadToDeg;
    }
    row[THAV] = a.pitch_rad * kRadToDeg;
    row[THAB] = a.heading_rad * kRadToDeg;
    row[THAR] = a.bank_rad * kRadToDeg;
  }
  nlohmann::ordered_json j;
  j["PA2_ft"] = row[PA2];
  j["DPA_ft_s"] = {row[DPA1], row[DPA2], row[DPA3]};
  j["THAV_deg"] = row[THAV];
  j["THAB_deg"] = row[THAB];
  j["THAR_deg"] = row[THAR];
  j["WA_deg_s"] = {row[WA1], row[WA2], row[WA3]};
  return j;
}

nlohmann::ordered_json summary_ordered(const Scenario& s, const RunResult& r) {
  nlohmann::ordered_json j;
  j["format_version"] = format_version();
  j["tres_version"] = std::string(version());
  j["scenario_hash"] = scenario_hash(s);
  j["scenario_file"] = s.source;
  j["title"] = s.title;
  j["meta"] = nlohmann::ordered_json::parse(s.meta.dump());
  j["start_s"] = s.aircraft.start_s;
  j["aircraft_at_launch"] = aircraft_at_launch(s, r);
  const Events& e = r.events;
  nlohmann::ordered_json ev;
  ev["launch"] = 0.0;
  ev["deploy"] = opt(e.deploy);
  ev["ignition"] = opt(e.ignition);
  ev["emergence"] = opt(e.emergence);
  ev["burnout"] = opt(e.burnout);
  ev["release"] = opt(e.release);
  ev["apogee"] = opt(e.apogee);
  ev["ground"] = opt(e.ground);
  ev["box_exit"] = opt(e.box_exit);
  ev["end"] = e.end_s;
  ev["rail"] = timed_list(e.rail);
  ev["line"] = timed_list(e.line);
  j["events"] = ev;
  j["end_reason"] = to_string(r.end_reason);
  j["extracted"] = r.extracted;
  j["rail_travel_max_ft"] = r.rail_travel_max_ft;
  j["peak_gees"] = {{"value", r.peak_gees}, {"t", r.peak_gees_t_s}};
  j["derivative_evaluations"] = r.derivative_evaluations;
  return j;
}
}  // namespace

nlohmann::json summary_json(const Scenario& s, const RunResult& r) {
  return nlohmann::json::parse(summary_ordered(s, r).dump());
}

void write_run_directory(const std::filesystem::path& dir, const Scenario& s, const RunResult& r,
                         const nlohmann::json& outcome) {
  // Every file's text first: summary.json lists the others' sizes, rows and hashes, then its own
  // hash over its bytes with that hash zeroed (docs/file-format.md, "files" and "self_hash").
  nlohmann::ordered_json u;
  u["format_version"] = format_version();
  nlohmann::ordered_json cols = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < kColumnCount; ++c) cols[std::string(kHistoryColumns[c])] = std::string(kHistoryUnits[c]);
  u["units"] = cols;
  // Moved in, not listed in an initializer list: that would copy each text (history.csv is
  // 0.4 MB of fresh pages for condition 1).
  std::vector<std::pair<std::string, std::string>> others;
  others.reserve(3);
  others.emplace_back("history.csv", history_csv(r.history));
  others.emplace_back("history.units.json", u.dump(2) + "\n");
  others.emplace_back("scenario.resolved.yaml", resolved_yaml(s));
  nlohmann::ordered_json summary = summary_ordered(s, r);
  if (!outcome.is_null()) summary["outcome"] = nlohmann::ordered_json::parse(outcome.dump());
  nlohmann::ordered_json files = nlohmann::ordered_json::object();
  for (const auto& [name, text] : others) {
    const FileRecord rec = file_record(name, text);
    nlohmann::ordered_json f;
    f["bytes"] = rec.bytes;
    if (rec.rows) f["rows"] = *rec.rows;
    f["hash"] = rec.hash;
    files[name] = f;
  }
  summary["files"] = files;
  summary["self_hash"] = std::string(kZeroHash);
  const std::string summary_text = seal_self_hash(summary.dump(2) + "\n");

  StagedDirectory staged(dir);
  const auto& p = staged.path();
  const auto write = [&](const std::string& name, const std::string& text) {
    try {
      write_file_atomic(p / name, text);
    } catch (const EnvironmentError& e) {
      throw e.renamed((dir / name).string());  // the name the user knows, not the staging folder's
    }
  };
  for (const auto& [name, text] : others) write(name, text);
  write("summary.json", summary_text);
  staged.commit();
}

}  // namespace tres::sim
