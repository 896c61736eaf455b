#pragma once
// Scenario files (YAML; docs/scenario-format.md): a flight condition, parameter overrides and
// output settings. Every number may be bare (in docs/model.md's unit) or a string with a unit.
// Mistakes are reported as tres::InputError "FILE:LINE: FIELD: what is wrong, what was expected".
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tres/common/names.hpp"

#include "tres/sim/aircraft.hpp"
#include "tres/sim/parameters.hpp"

namespace tres::sim {

/// The aircraft block as the user gave it (kept for the resolved file and for --set).
struct AircraftInput {
  double PA2_ft = 0.0;
  std::optional<double> airspeed_ft_s;          ///< true airspeed
  std::optional<double> flight_path_angle_rad;  ///< airspeed along the flight path when given
  std::optional<Vec3> DPA_E_ft_s;               ///< or the ground velocity directly
  double THAV_rad = 0.0, THAB_rad = 0.0, THAR_rad = 0.0;
  Interpolation interpolation = Interpolation::hold;
  std::vector<std::string> columns;  ///< as given (T first)
  std::vector<AircraftRow> table;
  std::string table_csv;  ///< the file, when the table came from one
  Vec3 wind_E_ft_s = Vec3::Zero();
  double start_s = 0.0;     ///< aircraft.start: the ejection instant in table time
  std::string start_where;  ///< FILE:LINE of `start:` in the file, for messages
};

struct Scenario {
  std::string title;
  std::string source;  ///< the file as given ("<string>" when parsed from text)
  nlohmann::json meta = nlohmann::json::object();
  AircraftInput aircraft;
  Parameters params;
  double output_dt_s = 0.005;

  /// The aircraft's prescribed motion for the model (initial velocity resolved), entered at
  /// aircraft.start (docs/model.md §3): the state carried there and the table read from there on.
  [[nodiscard]] AircraftMotion motion() const;
  /// The same at table time 0, as the file gives it (no carry).
  [[nodiscard]] AircraftMotion motion_at_table_zero() const;
};

/// Reads a scenario file and applies NAME=VALUE overrides in order (apply_set_option, `sets_where`
/// naming their source in messages: the command line passes "--set").
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& file, std::span<const std::string> sets = {},
                                     const std::string& sets_where = "");
/// Parses scenario text; `file` names it in messages, `base_dir` resolves table_csv.
[[nodiscard]] Scenario parse_scenario(const std::string& text, const std::string& file,
                                      const std::filesystem::path& base_dir);

/// Sets one parameter or aircraft field from text, checked as in a file. `where` names the
/// source in messages ("--set", "sweep.yaml:12"). Names: any docs/model.md §9 parameter, ignition,
/// TRF, PA2, airspeed, flight_path_angle, THAV, THAB, THAR, interpolation, start, dt.
void apply_setting(Scenario& s, const std::string& name, const std::string& value, const std::string& where);
/// "NAME=VALUE" form of apply_setting; `where` names the source in messages as there.
void apply_set_option(Scenario& s, const std::string& name_equals_value, const std::string& where);

/// Replaces an aircraft table column (WA1..WA3, DVA1..DVA3) by a constant, internal units.
void set_table_column(Scenario& s, const std::string& column, double value);

/// A numeric aircraft or output field: the one table of their units and ranges, which a scenario
/// file and a setting (--set, a sweep) both read, and which docs/scenario-format.md's tables are
/// held to by a test (tests/sim/test_scenario_parameter_doc.cpp).
struct AircraftField {
  std::string_view name;
  FieldUnit unit;               ///< how the value is read
  double lo, hi;                ///< its range, in range_unit
  bool lo_exclusive;            ///< lo itself is not allowed
  std::string_view range_unit;  ///< the unit the range and its message are in
  double to_range;              ///< internal value * to_range = the value in range_unit
};
/// PA2, airspeed, flight_path_angle, THAV, THAB, THAR, dt.
[[nodiscard]] std::span<const AircraftField> aircraft_fields();

/// A name a setting (--set, a sweep variable) takes besides the parameters' and the named
/// choices: the aircraft's numeric fields, the table columns given as constants and the timing
/// fields, with the unit a bare number of it is read in. From the reader's own tables, so that a
/// sweep knows exactly what the reader accepts.
struct SettableField {
  std::string_view name;
  FieldUnit unit;
};
/// PA2, airspeed, flight_path_angle, THAV, THAB, THAR, WA1..WA3, DVA1..DVA3, TRF, start, in that order.
[[nodiscard]] std::span<const SettableField> settable_fields();

/// Every value as used, with units, defaults and whether each parameter differs from its
/// default (scenario.resolved.yaml, docs/file-format.md).
[[nodiscard]] std::string resolved_yaml(const Scenario& s);
/// FNV-1a of the resolved scenario (what the run used, not how the file spelled it).
[[nodiscard]] std::string scenario_hash(const Scenario& s);

/// "Did you mean" hints (tres/common/names.hpp), here too for the readers of sim's names.
using tres::nearest_name;

}  // namespace tres::sim
