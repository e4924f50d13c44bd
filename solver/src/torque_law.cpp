#include "poinsot/solver/torque_law.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "torque_taylor.hpp"

namespace poinsot::solver {
namespace {

namespace tt = torque_taylor;

constexpr double kTolerance = 1e-16;  // rounding level, as ExtremalLaw
constexpr int kMaxStepsPerKnot = 256;
constexpr double kKnotSpacing = 1.0 / (TorqueLaw::kKnots - 1);

tt::State<double> pack(const TorqueState& s) noexcept {
  return {s.q.w(), s.q.x(), s.q.y(), s.q.z(),  s.w.x(),  s.w.y(),  s.w.z(),
          s.M.x(), s.M.y(), s.M.z(), s.mu.x(), s.mu.y(), s.mu.z(), 0.0};
}

TorqueState unpack(const tt::State<double>& x) noexcept {
  return {Quat{x[tt::kQ], x[tt::kQ + 1], x[tt::kQ + 2], x[tt::kQ + 3]}, Vec3{x[tt::kW], x[tt::kW + 1], x[tt::kW + 2]},
          Vec3{x[tt::kM], x[tt::kM + 1], x[tt::kM + 2]}, Vec3{x[tt::kU], x[tt::kU + 1], x[tt::kU + 2]}};
}

tt::Body body_of(const Mat3& I) noexcept {
  return {I, I.inverse()};
}

}  // namespace

bool TorqueLaw::build() noexcept {
  const tt::Body body = body_of(inertia);
  TorqueState s0{q0, w0, M0, conj_sandwich(q0, c)};
  tt::State<double> x = pack(s0);
  tt::Work<double> work;  // NOLINT(cppcoreguidelines-pro-type-member-init): each coefficient is written before use
  knots[0] = s0;
  J = 0.0;
  for (std::size_t k = 1; k < knots.size(); ++k) {
    x[tt::kJ] = 0.0;
    const bool ok = tt::integrate<double, true>(body, x, kKnotSpacing, kTolerance, kMaxStepsPerKnot, work);
    knots[k] = unpack(x);
    J += x[tt::kJ];
    if (!ok) {
      J = std::numeric_limits<double>::quiet_NaN();
      return false;
    }
  }
  return std::isfinite(J);
}

TorqueState TorqueLaw::state(double t) const noexcept {
  const double u = std::clamp(t, 0.0, 1.0) / kKnotSpacing;
  const auto k = static_cast<std::size_t>(std::clamp(std::lround(u), 0L, static_cast<long>(kKnots - 1)));
  const double h = t - static_cast<double>(k) * kKnotSpacing;
  if (h == 0.0) return knots[k];
  const tt::Body body = body_of(inertia);
  tt::State<double> x = pack(knots[k]);
  tt::Work<double> work;  // NOLINT(cppcoreguidelines-pro-type-member-init): each coefficient is written before use
  if (!tt::integrate<double, false>(body, x, h, kTolerance, kMaxStepsPerKnot, work)) {
    return knots[k];
  }
  return unpack(x);
}

KinematicState TorqueLaw::at(double t) const noexcept {
  const TorqueState s = state(t);
  const Mat3 Iinv = inertia.inverse();
  return {s.q, s.w, euler_rate(inertia, Iinv, s.w, s.M)};
}

TorqueLawParameters TorqueLaw::parameters() const noexcept {
  TorqueLawParameters p;
  p.values = {q0.w(),        q0.x(),        q0.y(),        q0.z(),        w0.x(),       w0.y(), w0.z(),
              M0.x(),        M0.y(),        M0.z(),        c.x(),         c.y(),        c.z(),  inertia(0, 0),
              inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2), inertia(1, 2)};
  return p;
}

bool TorqueLaw::from_parameters(const TorqueLawParameters& p, double scale_kg_m2, TorqueLaw& out) noexcept {
  for (double v : p.values) {
    if (!std::isfinite(v)) return false;
  }
  if (!(std::isfinite(scale_kg_m2) && scale_kg_m2 > 0.0)) return false;
  const auto& v = p.values;
  out.q0 = Quat{v[0], v[1], v[2], v[3]}.normalized();
  out.w0 = {v[4], v[5], v[6]};
  out.M0 = {v[7], v[8], v[9]};
  out.c = {v[10], v[11], v[12]};
  out.inertia << v[13], v[16], v[17], v[16], v[14], v[18], v[17], v[18], v[15];
  out.scale_kg_m2 = scale_kg_m2;
  if (Eigen::LLT<Mat3>(out.inertia).info() != Eigen::Success) return false;
  return out.build();
}

}  // namespace poinsot::solver
