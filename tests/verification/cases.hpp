#pragma once
// Flight conditions shared by the full-run verification tests.
#include <vector>

#include "tres/sim/aircraft.hpp"
#include "tres/sim/constants.hpp"

namespace tres::verification {

/// The report's static, non-maneuvering case (docs/model.md §11): 10,000 ft, 110 kt true airspeed
/// along north, level, pitch 4 deg, one zero table row.
inline sim::AircraftMotion level_flight() {
  sim::AircraftMotion m;
  m.altitude_ft = 10000.0;
  m.v_EA_E = sim::Vec3(110.0 * sim::kFtPerS_per_kt, 0.0, 0.0);  // 185.66 ft/s
  m.pitch_rad = 4.0 * sim::kDegToRad;
  m.table = {sim::AircraftRow{}};
  return m;
}

/// Constant acceleration and rates from t = 0, as rows every 0.1 s up to t_last (the table
/// form the scenario files use; every row is an integrator breakpoint).
inline std::vector<sim::AircraftRow> constant_table(const sim::Vec3& DVA_A, const sim::Vec3& w_A, double t_last) {
  std::vector<sim::AircraftRow> rows;
  for (int k = 0; 0.1 * k <= t_last + 1e-9; ++k) rows.push_back({0.1 * k, DVA_A, w_A});
  return rows;
}

}  // namespace tres::verification
