#pragma once
// Running one ejection: the coupled model of docs/model.md from launch to the end of the run.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tres/model/body.hpp"
#include "tres/sim/aircraft.hpp"
#include "tres/sim/history.hpp"
#include "tres/sim/parameters.hpp"

namespace tres::sim {

/// How much of the run to keep.
enum class Recording {
  none,     ///< events and peaks only (benchmarks)
  history,  ///< every output row
};

/// The integration method. DOP853 is the model's (since issue 18: at least the accuracy of DOPRI5 at
/// rtol 1e-8 on every report condition, in 60 % of its time: docs/integrator.md, "Work and
/// precision"); DOPRI5 and BS23 are there for the work-precision study and are not offered by
/// the command line.
enum class Integrator {
  dopri5,  ///< Dormand-Prince 5(4), six derivatives a step (dopri5.hpp)
  bs23,    ///< Bogacki-Shampine 3(2), three a step (bs23.hpp)
  dop853,  ///< Dormand-Prince 8(5,3), twelve a step and three for a dense output (dop853.hpp)
};

struct RunOptions {
  /// Integrator relative tolerance: every event of the 31 report conditions within 4e-8 s of a
  /// tight solution (docs/integrator.md, docs/verification.md).
  double rtol = 5e-9;
  double atol = 5e-10;         ///< absolute tolerance, internal units (rtol / 10)
  double output_dt_s = 0.005;  ///< history interval
  Recording recording = Recording::history;
  Integrator integrator = Integrator::dop853;
  /// The aircraft's bounding box in A axes (ft) for the box_exit event (docs/model.md §7). By
  /// default the extent of the docs/aircraft.md layout; tres run passes the loaded model's bounds.
  Eigen::AlignedBox3d aircraft_box_A = model::fallback_aircraft_box_A();
  long max_events = 20000;     ///< guard against chattering stick-slip
  long max_steps = 5'000'000;  ///< bounded work
};

struct TimedEvent {
  double t_s;
  std::string event;  ///< rail: slip, stick, seat; line: taut, slack
};

struct Events {
  std::optional<double> deploy, ignition, emergence, burnout, release, apogee, ground, box_exit;
  double end_s = 0.0;
  std::vector<TimedEvent> rail;
  std::vector<TimedEvent> line;
};

enum class EndReason { apogee, release, tmax, ground, box_exit };
[[nodiscard]] const char* to_string(EndReason r);

struct RunResult {
  History history;
  Events events;
  EndReason end_reason = EndReason::tmax;
  bool extracted = false;
  double rail_travel_max_ft = 0.0;
  double peak_gees = 0.0, peak_gees_t_s = 0.0;
  long derivative_evaluations = 0;
  long steps_accepted = 0, steps_rejected = 0;
};

/// Runs the model. First checks the inputs (validate(), validate.hpp) and throws InputError
/// carrying every problem (InputError::problems(); what() "FIELD: message; ...") when there are
/// any. Throws InternalError on a broken invariant during the run (NaN in a state, a non-unit
/// quaternion), naming the body and quantity.
[[nodiscard]] RunResult simulate(const Parameters& params, const AircraftMotion& aircraft, const RunOptions& options);

}  // namespace tres::sim
