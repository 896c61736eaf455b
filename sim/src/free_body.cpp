#include "tres/sim/free_body.hpp"

namespace tres::sim {

BodyVector pack_body(const Vec3& p_E, const Vec3& v_E, const Quat& q_EB, const Vec3& w_B) {
  BodyVector x;
  x << p_E, v_E, to_vec4(q_EB.normalized()), w_B;
  return x;
}

}  // namespace tres::sim
