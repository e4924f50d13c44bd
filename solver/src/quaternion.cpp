#include "poinsot/solver/quaternion.hpp"

#include <algorithm>
#include <cmath>

namespace poinsot::solver {

Quat exp_axis(int k, double theta_rad) noexcept {
  const double h = 0.5 * theta_rad;
  Quat q{std::cos(h), 0.0, 0.0, 0.0};
  q.vec()[k] = std::sin(h);
  return q;
}

Quat exp_unit(const Vec3& e, double theta_rad) noexcept {
  const double h = 0.5 * theta_rad;
  const Vec3 v = e * std::sin(h);
  return {std::cos(h), v.x(), v.y(), v.z()};
}

Vec3 conj_sandwich(const Quat& Q, const Vec3& v) noexcept {
  return (Q.conjugate() * pure(v) * Q).vec();
}

Vec3 sandwich(const Quat& Q, const Vec3& v) noexcept {
  return (Q * pure(v) * Q.conjugate()).vec();
}

Eigen::Vector4d kinematics_rate(const Quat& q, const Vec3& w) noexcept {
  const Quat d = q * pure(w);
  return 0.5 * Eigen::Vector4d{d.w(), d.x(), d.y(), d.z()};
}

double attitude_residual(const Quat& a, const Quat& b) noexcept {
  return (a * b.conjugate()).vec().norm();
}

double attitude_error_angle_rad(const Quat& a, const Quat& b) noexcept {
  const Quat d = a * b.conjugate();
  // atan2 of |vect| and |scal| keeps full precision near 0 and treats q, −q alike.
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace poinsot::solver
