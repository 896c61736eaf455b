#include "tres/sim/towline.hpp"

#include <algorithm>

namespace tres::sim {

double line_tension_lbf(const Parameters& p, LineMode mode, bool taut, const LineGeometry& g) {
  switch (mode) {
    case LineMode::payout:
      return p.TBYO + p.TBYD * g.d_ft;
    case LineMode::deployed:
      if (!taut) return 0.0;
      return std::max(0.0, p.TKL * (g.d_ft - p.TL) + p.TVL * g.ddot_ft_s);
    case LineMode::released:
      return 0.0;
  }
  return 0.0;
}

Vec3 line_crosswind_E(const Parameters& p, double rho, const LineGeometry& g, const Vec3& wind_E) {
  const Vec3 v_mid = 0.5 * (g.v_R_E + g.v_M_E) - wind_E;
  const Vec3 v_perp = v_mid - v_mid.dot(g.u_E) * g.u_E;
  return -0.5 * rho * p.CROPE * p.DROPE * g.d_ft * v_perp.norm() * v_perp;
}

}  // namespace tres::sim
