#include "tres/sim/crewman.hpp"

#include <algorithm>
#include <cmath>

namespace tres::sim {

model::BodySizes body_sizes(const Parameters& p) {
  model::BodySizes b;
  b.head_ft = p.HMH;
  b.feet_ft = p.HMF;
  b.crew_radius_ft = p.CREW_RADIUS;
  b.harness_m1_ft = p.XLM1;
  b.harness_m2_ft = p.XLM2;
  b.rocket_length_ft = p.RL;
  b.rocket_tie_ft = p.XLR;
  b.structure_ft = p.HTSTR;
  b.rail_aft_rad = p.GAMM;
  return b;
}

Vec3 rail_axis_A(const Parameters& p) { return model::rail_axis_A(p.GAMM); }

Mat3 R_AM_seated(const Parameters& p) { return model::R_AM_seated(p.GAMM); }

Vec3 seated_harness_A(const Parameters& p) {
  // The harness point (XLM1, XLM2, 0) in M axes turned into A, summed column by column.
  return model::harness_point(Vec3::Zero(), R_AM_seated(p), body_sizes(p));
}

double emergence_travel_ft(const Parameters& p) { return p.HMF + p.HTSTR / std::cos(p.GAMM); }

double exposed_fraction(const Parameters& p, double s_ft) {
  // Along his body, lambda in [-HMF, HMH] from the CG; height (s + lambda) cos GAMM. The part
  // above HTSTR is lambda > HTSTR / cos GAMM - s.
  const double length = p.HMH + p.HMF;
  const double lambda_cut = p.HTSTR / std::cos(p.GAMM) - s_ft;
  const double exposed = p.HMH - std::max(-p.HMF, lambda_cut);
  return std::clamp(exposed, 0.0, length) / length;
}

RailForces rail_forces(const Parameters& p, const Vec3& F_eff_E, const Vec3& u_E) {
  const double along = F_eff_E.dot(u_E);
  const Vec3 normal = F_eff_E - along * u_E;
  return {along, p.CFR1C * normal.norm(), normal};
}

}  // namespace tres::sim
