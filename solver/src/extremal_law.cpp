#include "poinsot/solver/extremal_law.hpp"

#include <algorithm>
#include <cmath>

namespace poinsot::solver {
namespace {

struct Deriv {
  Eigen::Vector4d q;
  Vec3 w;
  Vec3 eps;
};

Deriv derivative(const ExtremalState& s, const Vec3& c) noexcept {
  const Vec3 p = (s.q.conjugate() * pure(c) * s.q).vec();
  return {kinematics_rate(s.q, s.w), s.eps, -0.25 * p};
}

ExtremalState add(const ExtremalState& s, const Deriv& d, double h) noexcept {
  ExtremalState r;
  r.q.coeffs() = s.q.coeffs() + h * Eigen::Vector4d{d.q[1], d.q[2], d.q[3], d.q[0]};
  r.w = s.w + h * d.w;
  r.eps = s.eps + h * d.eps;
  return r;
}

constexpr double kStep = 1.0 / (ExtremalLaw::kStepsPerKnot * (ExtremalLaw::kKnots - 1));

}  // namespace

ExtremalState extremal_rk4_step(const ExtremalState& s, const Vec3& c, double h) noexcept {
  const Deriv k1 = derivative(s, c);
  const Deriv k2 = derivative(add(s, k1, 0.5 * h), c);
  const Deriv k3 = derivative(add(s, k2, 0.5 * h), c);
  const Deriv k4 = derivative(add(s, k3, h), c);
  Deriv sum;
  sum.q = (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q) / 6.0;
  sum.w = (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w) / 6.0;
  sum.eps = (k1.eps + 2.0 * k2.eps + 2.0 * k3.eps + k4.eps) / 6.0;
  return add(s, sum, h);
}

void ExtremalLaw::build() noexcept {
  ExtremalState s{q0, w0, eps0};
  knots[0] = s;
  // Composite Simpson over the RK4 grid for J = ∫|ε|² dt.
  const int n = kStepsPerKnot * (kKnots - 1);
  double simpson = s.eps.squaredNorm();
  for (int i = 1; i <= n; ++i) {
    s = extremal_rk4_step(s, c, kStep);
    simpson += (i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * s.eps.squaredNorm();
    if (i % kStepsPerKnot == 0) knots[static_cast<std::size_t>(i / kStepsPerKnot)] = s;
  }
  J = simpson * kStep / 3.0;
}

KinematicState ExtremalLaw::at(double t) const noexcept {
  t = std::clamp(t, 0.0, 1.0);
  const double knot_pos = t * (kKnots - 1);
  const int k = std::min(static_cast<int>(knot_pos), kKnots - 2);
  ExtremalState s = knots[static_cast<std::size_t>(k)];
  double remaining = t - static_cast<double>(k) / (kKnots - 1);
  while (remaining > 1e-15) {
    const double h = std::min(kStep, remaining);
    s = extremal_rk4_step(s, c, h);
    remaining -= h;
  }
  return {s.q, s.w, s.eps};
}

Vec3 ExtremalLaw::first_integral(const KinematicState& s) const noexcept {
  const Vec3 p = (s.q.conjugate() * pure(c) * s.q).vec();
  return 0.25 * p + s.eps.cross(s.w);
}

double ExtremalLaw::eps_sq_bound(double t) const noexcept {
  const double cn = c.norm();
  const double a = cn * t / 4.0 + eps0.norm();
  const double b = cn * (1.0 - t) / 4.0 + knots.back().eps.norm();
  return std::min(a * a, b * b);
}

}  // namespace poinsot::solver
