#pragma once
// Reading a run directory (docs/file-format.md): history.csv, history.units.json, summary.json,
// scenario.resolved.yaml. This is all the renderer knows of a run. history.csv is required;
// the other files are optional (older or partial runs) and their absence is a warning.
// Every problem with the input is a tres::InputError naming the file (and line) and what is
// missing or wrong.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tres/model/history_schema.hpp"

namespace tres::render {

struct History {
  std::filesystem::path file;
  std::vector<std::string> names;            ///< header, in file order
  std::vector<std::vector<double>> columns;  ///< one vector per name; an empty cell is NaN

  [[nodiscard]] std::size_t rows() const noexcept { return columns.empty() ? 0 : columns.front().size(); }
  [[nodiscard]] bool has(std::string_view name) const noexcept;
  /// The column's values; throws tres::InputError naming the file if it is absent.
  [[nodiscard]] const std::vector<double>& column(std::string_view name) const;
  /// The same by the schema's column (tres/model/history_schema.hpp): a misspelt name does not compile.
  [[nodiscard]] const std::vector<double>& column(model::Column c) const { return column(model::name(c)); }
  /// Throws one tres::InputError listing every absent column, "needed by <purpose>".
  void require(std::span<const model::Column> wanted, std::string_view purpose) const;
};

/// The columns a drawing reads row by row, each looked up by name once: a track that looked up
/// its 18 to 26 columns by name for every row spent a twentieth of `tres report` comparing
/// strings. Checks them with History::require on construction (one error listing the absent).
class HistoryColumns {
 public:
  HistoryColumns(const History& history, std::span<const model::Column> wanted, std::string_view purpose);
  /// One of the `wanted` columns (any other is a bug: InternalError).
  [[nodiscard]] const std::vector<double>& operator[](model::Column c) const;

 private:
  std::array<const std::vector<double>*, model::kColumnCount> columns_{};
};

/// A named event time from summary.json (null times are left out).
struct Event {
  std::string name;
  double t_s = 0.0;
};

/// One judged part's least distance over [egress, end of the window] (docs/model.md §10 `parts`).
struct PartMinimum {
  std::string part;              ///< fin, tailplane_left, tailplane_right, wing_left, wing_right, fuselage, propeller
  std::optional<double> min_ft;  ///< signed least distance, ft; nullopt where the part's entry is null
  std::optional<double> t_s;     ///< its time, s after launch
};

/// summary.json's `outcome` as the sheets and the animation show it (docs/model.md §10, format 2).
/// Every figure is optional: a key that is absent (format 1, an unjudged run) or null reads as
/// nullopt, so the figures degrade to "—" rather than fail. has() tells the two apart where the
/// difference shows (a null `recontact` is "none"; an absent one is unknown).
struct Outcome {
  std::string text;  ///< the judge's outcome line, "" when not judged
  std::optional<bool> extracted, clear, success;
  std::optional<double> emergence_s, window_end_s;    ///< s after launch
  std::optional<double> clearance_ft, clearance_t_s;  ///< the strike test's least distance
  std::string clearance_part;
  std::optional<double> egress_s, egress_clearance_ft;
  std::optional<double> miss_ft, miss_t_s;  ///< the ranking figure (parts other than the fuselage)
  std::string miss_part;
  std::optional<double> tail_clearance_ft;          ///< above the fin tip, negative below
  std::optional<double> envelope_ft, envelope_t_s;  ///< CG to the convex hull, negative inside
  std::optional<bool> inside_envelope, line_fouled;
  std::vector<PartMinimum> parts;  ///< the seven of docs/model.md §10 in its order; empty without `parts`

  struct Snatch {
    std::optional<double> t_s, peak_g, peak_t_s, peak_tension_lbf, dv_ft_s;
  };
  std::optional<Snatch> snatch;  ///< nullopt: the line never came taut (or format 1)
  struct Tow {
    std::optional<double> from_s, to_s, mean_gmm2_g, max_gmm2_g, max_gees;
  };
  std::optional<Tow> tow;
  struct Recontact {
    std::optional<double> t_s, min_ft;
    std::string part;
    std::optional<bool> late_strike;
  };
  std::optional<Recontact> recontact;
  struct Misalignment {
    std::optional<double> at_taut_deg, at_emergence_deg, aircraft_rotation_deg;
  };
  Misalignment misalignment;
  std::vector<std::string> keys;  ///< the outcome's keys as found, sorted

  [[nodiscard]] bool has(std::string_view key) const noexcept;
  /// Whether the outcome carries format 2's judgement (docs/model.md §10: `parts` and the rest).
  [[nodiscard]] bool is_v2() const noexcept { return has("parts"); }
};

struct Summary {
  bool present = false;
  int format_version = 0;  ///< 1 or 2; 0 when the file does not say
  std::string tres_version, scenario_hash, title, end_reason;
  std::map<std::string, std::string> meta;
  std::vector<Event> events;  ///< launch, deploy, ignition, emergence, burnout, release, ... by time
  std::string outcome_text;   ///< outcome.text, "" when the run has not been judged
  Outcome outcome;            ///< outcome.text and the figures of docs/model.md §10

  [[nodiscard]] std::optional<double> event(std::string_view name) const;
};

struct ChangedParameter {
  std::string name, value, unit, default_value, meaning;
};

struct Scenario {
  bool present = false;
  std::string title;
  std::map<std::string, std::string> meta;
  std::vector<ChangedParameter> changed;           ///< parameters marked `changed: true`, file order
  std::map<std::string, double> parameters;        ///< every scalar parameter value (in its file unit)
  std::array<double, 3> wind_ft_s{0.0, 0.0, 0.0};  ///< aircraft.wind, E axes

  /// parameters[name] or `fallback` (the model's default) when absent.
  [[nodiscard]] double parameter(const std::string& name, double fallback) const;
};

struct RunData {
  std::filesystem::path dir;
  History history;
  Summary summary;
  Scenario scenario;
  std::vector<std::string> warnings;  ///< e.g. "summary.json missing: no events or outcome"

  /// The condition label: meta.condition from summary or scenario, else the folder name.
  [[nodiscard]] std::string condition() const;
  /// Title from summary.json or scenario.resolved.yaml, else "".
  [[nodiscard]] std::string title() const;
};

[[nodiscard]] History read_history(const std::filesystem::path& file);
[[nodiscard]] RunData read_run(const std::filesystem::path& dir);

}  // namespace tres::render
