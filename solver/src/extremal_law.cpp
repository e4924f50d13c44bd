#include "poinsot/solver/extremal_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "extremal_taylor.hpp"

namespace poinsot::solver {
namespace {

// Rounding level: the series is cut where its last terms fall below this, relative to the state.
constexpr double kTolerance = 1e-16;
// Steps per knot interval before build() gives up; at dimensionless rates near the validation bound (50) a knot
// interval needs about ten.
constexpr int kMaxStepsPerKnot = 256;
constexpr double kKnotSpacing = 1.0 / (ExtremalLaw::kKnots - 1);

Vec3 body_costate(const Quat& q, const Vec3& c) noexcept {
  return (q.conjugate() * pure(c) * q).vec();
}

taylor::State<double> pack(const Quat& q, const Vec3& w, const Vec3& eps, const Vec3& c) noexcept {
  const Vec3 p = body_costate(q, c);
  return {q.w(), q.x(), q.y(), q.z(), w.x(), w.y(), w.z(), eps.x(), eps.y(), eps.z(), p.x(), p.y(), p.z(), 0.0};
}

ExtremalState unpack(const taylor::State<double>& x) noexcept {
  using namespace taylor;
  return {Quat{x[kQ], x[kQ + 1], x[kQ + 2], x[kQ + 3]}, Vec3{x[kW], x[kW + 1], x[kW + 2]},
          Vec3{x[kE], x[kE + 1], x[kE + 2]}};
}

struct Deriv {
  Eigen::Vector4d q;
  Vec3 w;
  Vec3 eps;
};

Deriv derivative(const ExtremalState& s, const Vec3& c) noexcept {
  return {kinematics_rate(s.q, s.w), s.eps, -0.25 * body_costate(s.q, c)};
}

ExtremalState add(const ExtremalState& s, const Deriv& d, double h) noexcept {
  ExtremalState r;
  r.q.coeffs() = s.q.coeffs() + h * Eigen::Vector4d{d.q[1], d.q[2], d.q[3], d.q[0]};
  r.w = s.w + h * d.w;
  r.eps = s.eps + h * d.eps;
  return r;
}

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

bool ExtremalLaw::build() noexcept {
  taylor::State<double> x = pack(q0, w0, eps0, c);
  taylor::Series<double> series;
  knots[0] = unpack(x);
  J = 0.0;
  for (std::size_t k = 1; k < knots.size(); ++k) {
    // The cost component restarts at zero on each interval so that J accumulates without growing the state scale.
    x[taylor::kJ] = 0.0;
    const bool ok = taylor::integrate<double, true>(x, kKnotSpacing, kTolerance, kMaxStepsPerKnot, series);
    knots[k] = unpack(x);
    J += x[taylor::kJ];
    if (!ok) {
      J = std::numeric_limits<double>::quiet_NaN();
      return false;
    }
    // Restart from the knot with p re-derived from Λ, exactly as at() does, so both integrate the same state.
    x = pack(knots[k].q, knots[k].w, knots[k].eps, c);
  }
  return std::isfinite(J);
}

KinematicState ExtremalLaw::at(double t) const noexcept {
  t = std::clamp(t, 0.0, 1.0);
  const auto k = static_cast<std::size_t>(std::lround(t * (kKnots - 1)));
  const ExtremalState& s = knots[k];
  const double h = t - static_cast<double>(k) * kKnotSpacing;
  if (h == 0.0) return {s.q, s.w, s.eps};
  taylor::State<double> x = pack(s.q, s.w, s.eps, c);
  taylor::Series<double> series;
  if (!taylor::integrate<double, false>(x, h, kTolerance, kMaxStepsPerKnot, series)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {Quat{nan, nan, nan, nan}, Vec3::Constant(nan), Vec3::Constant(nan)};
  }
  const ExtremalState r = unpack(x);
  return {r.q, r.w, r.eps};
}

Vec3 ExtremalLaw::first_integral(const KinematicState& s) const noexcept {
  return 0.25 * body_costate(s.q, c) + s.eps.cross(s.w);
}

double ExtremalLaw::eps_sq_bound(double t) const noexcept {
  const double cn = c.norm();
  const double a = cn * t / 4.0 + eps0.norm();
  const double b = cn * (1.0 - t) / 4.0 + knots.back().eps.norm();
  return std::min(a * a, b * b);
}

}  // namespace poinsot::solver
