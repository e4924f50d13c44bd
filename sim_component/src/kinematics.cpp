#include "kinematics.hpp"

namespace poinsot::sim {

solver::Vec3 attitude_error_vector(const solver::Quat& q, const solver::Quat& q_ref) noexcept {
  const solver::Quat d = q.conjugate() * q_ref;
  const double sign = d.w() < 0.0 ? -1.0 : 1.0;
  return 2.0 * sign * d.vec();
}

}  // namespace poinsot::sim
