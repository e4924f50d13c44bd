// Taylor-series integrator for the extremals of the dynamic problem (private to the solver).
//
// Minimising ∫|M|² dt subject to 2Λ' = Λ∘ω and I·ω' + ω × Iω = M (NOTES.md §6), Pontryagin's principle with the
// attitude costate carried as a body-axis vector μ = vect(Λ̃ ∘ c ∘ Λ) (c constant, inertial) gives M = ½ I⁻¹ψ for
// the rate costate ψ, and with it (derivation in docs/dynamics.md):
//
//   Λ' = ½ Λ ∘ ω
//   ω' = I⁻¹ (M − ω × Iω)
//   M' = I⁻¹ ((Iω) × M) − ω × M − ½ I⁻¹ μ
//   μ' = μ × ω                                   (J' = |M|²)
//
// For I = E this is the kinematic extremal with M = ε and μ = p/2. Every right-hand side is quadratic, so the
// Taylor coefficients follow from Cauchy products as in extremal_taylor.hpp. The scalar type is a template
// parameter: with Dual (value and six derivatives) the same code integrates the variational equations with respect
// to the six unknowns M(0), μ(0), which is how the shooting Jacobian is formed; with DualN<13>, with respect to a
// whole state (a multiple-shooting segment's).
//
// Everything is fixed-size and allocation-free.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace poinsot::solver::torque_taylor {

constexpr int kOrder = 20;
constexpr int kMinOrder = 4;
// Components: Λ (w, x, y, z), ω, M, μ, and the running cost J.
constexpr int kQ = 0, kW = 4, kM = 7, kU = 10, kJ = 13, kDim = 14;

/// A value with derivatives along N directions (forward-mode automatic differentiation). The loops over the
/// directions are unrolled by request: at -O2 GCC 12 leaves them rolled and keeps every temporary in memory, which
/// made a Taylor step 2–4× (N = 6) and 5–10× (N = 13) slower (bench on the 2 shared cores; the same bits either way,
/// each direction's arithmetic is unchanged).
template <int N>
struct DualN {
  double v = 0.0;
  std::array<double, N> d{};
};
/// The single-shooting Jacobian's: the six unknowns M(0), μ(0).
using Dual = DualN<6>;
template <int N>
inline DualN<N> operator+(const DualN<N>& a, const DualN<N>& b) noexcept {
  DualN<N> r{a.v + b.v, {}};
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <int N>
inline DualN<N> operator-(const DualN<N>& a, const DualN<N>& b) noexcept {
  DualN<N> r{a.v - b.v, {}};
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <int N>
inline DualN<N> operator*(const DualN<N>& a, const DualN<N>& b) noexcept {
  DualN<N> r{a.v * b.v, {}};
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) r.d[i] = a.v * b.d[i] + b.v * a.d[i];
  return r;
}
template <int N>
inline DualN<N> operator*(double s, const DualN<N>& a) noexcept {
  DualN<N> r{s * a.v, {}};
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) r.d[i] = s * a.d[i];
  return r;
}
inline double value(double x) noexcept {
  return x;
}
template <int N>
inline double value(const DualN<N>& x) noexcept {
  return x.v;
}

template <class S>
using State = std::array<S, kDim>;
template <class S>
using Series = std::array<State<S>, kOrder + 1>;

/// The body's constants: I and I⁻¹ (dimensionless).
struct Body {
  Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Iinv = Eigen::Matrix3d::Identity();
};

template <class S>
inline std::array<S, 3> mat_vec(const Eigen::Matrix3d& A, const S& x, const S& y, const S& z) noexcept {
  return {A(0, 0) * x + A(0, 1) * y + A(0, 2) * z, A(1, 0) * x + A(1, 1) * y + A(1, 2) * z,
          A(2, 0) * x + A(2, 1) * y + A(2, 2) * z};
}

/// Coefficient k + 1 from coefficients 0..k. `L` holds the coefficients of I·ω (filled here for index k).
template <class S, bool kCost>
inline void next_coefficient(const Body& body, Series<S>& x, std::array<std::array<S, 3>, kOrder + 1>& L,
                             int k) noexcept {
  {
    const State<S>& c = x[static_cast<std::size_t>(k)];
    L[static_cast<std::size_t>(k)] = mat_vec(body.I, c[kW], c[kW + 1], c[kW + 2]);
  }
  S qw{}, qx{}, qy{}, qz{};
  std::array<S, 3> wL{}, wM{}, LM{}, uw{};
  S jj{};
  for (int j = 0; j <= k; ++j) {
    const State<S>& a = x[static_cast<std::size_t>(j)];
    const State<S>& b = x[static_cast<std::size_t>(k - j)];
    const std::array<S, 3>& La = L[static_cast<std::size_t>(j)];
    const S& wx = b[kW];
    const S& wy = b[kW + 1];
    const S& wz = b[kW + 2];
    qw = qw - (a[kQ + 1] * wx + a[kQ + 2] * wy + a[kQ + 3] * wz);
    qx = qx + (a[kQ] * wx + (a[kQ + 2] * wz - a[kQ + 3] * wy));
    qy = qy + (a[kQ] * wy + (a[kQ + 3] * wx - a[kQ + 1] * wz));
    qz = qz + (a[kQ] * wz + (a[kQ + 1] * wy - a[kQ + 2] * wx));
    // ω × (Iω), ω × M, (Iω) × M, μ × ω: a from the left factor, b from the right.
    const S& aw0 = a[kW];
    const S& aw1 = a[kW + 1];
    const S& aw2 = a[kW + 2];
    const S& bm0 = b[kM];
    const S& bm1 = b[kM + 1];
    const S& bm2 = b[kM + 2];
    const std::array<S, 3>& Lb = L[static_cast<std::size_t>(k - j)];
    wL[0] = wL[0] + (aw1 * Lb[2] - aw2 * Lb[1]);
    wL[1] = wL[1] + (aw2 * Lb[0] - aw0 * Lb[2]);
    wL[2] = wL[2] + (aw0 * Lb[1] - aw1 * Lb[0]);
    wM[0] = wM[0] + (aw1 * bm2 - aw2 * bm1);
    wM[1] = wM[1] + (aw2 * bm0 - aw0 * bm2);
    wM[2] = wM[2] + (aw0 * bm1 - aw1 * bm0);
    LM[0] = LM[0] + (La[1] * bm2 - La[2] * bm1);
    LM[1] = LM[1] + (La[2] * bm0 - La[0] * bm2);
    LM[2] = LM[2] + (La[0] * bm1 - La[1] * bm0);
    uw[0] = uw[0] + (a[kU + 1] * wz - a[kU + 2] * wy);
    uw[1] = uw[1] + (a[kU + 2] * wx - a[kU] * wz);
    uw[2] = uw[2] + (a[kU] * wy - a[kU + 1] * wx);
    if constexpr (kCost) jj = jj + (a[kM] * bm0 + a[kM + 1] * bm1 + a[kM + 2] * bm2);
  }
  const double inv = 1.0 / (k + 1);
  const State<S>& c = x[static_cast<std::size_t>(k)];
  State<S>& n = x[static_cast<std::size_t>(k + 1)];
  n[kQ] = (0.5 * inv) * qw;
  n[kQ + 1] = (0.5 * inv) * qx;
  n[kQ + 2] = (0.5 * inv) * qy;
  n[kQ + 3] = (0.5 * inv) * qz;
  const std::array<S, 3> wdot = mat_vec(body.Iinv, c[kM] - wL[0], c[kM + 1] - wL[1], c[kM + 2] - wL[2]);
  const std::array<S, 3> mdot =
      mat_vec(body.Iinv, LM[0] - 0.5 * c[kU], LM[1] - 0.5 * c[kU + 1], LM[2] - 0.5 * c[kU + 2]);
  for (int i = 0; i < 3; ++i) {
    n[kW + i] = inv * wdot[static_cast<std::size_t>(i)];
    n[kM + i] = inv * (mdot[static_cast<std::size_t>(i)] - wM[static_cast<std::size_t>(i)]);
    n[kU + i] = inv * uw[static_cast<std::size_t>(i)];
  }
  n[kJ] = kCost ? inv * jj : S{};
}

/// Largest |value| over the state (the cost left out). Four running maxima, as in extremal_taylor.hpp: one chain of
/// dependent max operations is the latency of every step's cut test; max is exact, so the value is the same bits.
template <class S>
inline double max_abs(const State<S>& s) noexcept {
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0;
  int i = 0;
  for (; i + 3 < kJ; i += 4) {
    m0 = std::max(m0, std::abs(value(s[i])));
    m1 = std::max(m1, std::abs(value(s[i + 1])));
    m2 = std::max(m2, std::abs(value(s[i + 2])));
    m3 = std::max(m3, std::abs(value(s[i + 3])));
  }
  for (; i < kJ; ++i) m0 = std::max(m0, std::abs(value(s[i])));
  return std::max(std::max(m0, m1), std::max(m2, m3));
}

template <class S>
inline State<S> evaluate(const Series<S>& x, int order, double h) noexcept {
  State<S> r = x[static_cast<std::size_t>(order)];
  for (int k = order - 1; k >= 0; --k) {
    const State<S>& c = x[static_cast<std::size_t>(k)];
    for (int i = 0; i < kDim; ++i) r[i] = h * r[i] + c[i];
  }
  return r;
}

struct StepResult {
  double h = 0.0;  ///< signed step taken; 0 means the series is unusable
  int order = 0;
};

/// Workspace of one integration (kept by the caller so that nothing large lives on a hot stack twice).
template <class S>
struct Work {
  Series<S> series;
  std::array<std::array<S, 3>, kOrder + 1> L;
};

/// One Taylor step towards x + h_want, step control on the values alone (as extremal_taylor.hpp).
template <class S, bool kCost>
inline StepResult step(const Body& body, State<S>& x, double h_want, double tol, Work<S>& w) noexcept {
  w.series[0] = x;
  const double scale = std::max(1.0, max_abs(x));
  if (!std::isfinite(scale)) return {};
  const double limit = tol * scale;
  const double a = std::abs(h_want);
  double prev_term = std::numeric_limits<double>::infinity();
  double hpow = 1.0;
  for (int k = 0; k < kOrder; ++k) {
    next_coefficient<S, kCost>(body, w.series, w.L, k);
    hpow *= a;
    const double term = max_abs(w.series[static_cast<std::size_t>(k + 1)]) * hpow;
    if (k + 1 >= kMinOrder && prev_term + term <= limit) {
      x = evaluate(w.series, k + 1, h_want);
      return {h_want, k + 1};
    }
    prev_term = term;
  }
  double h = a;
  for (int k = kOrder - 1; k <= kOrder; ++k) {
    const double n = max_abs(w.series[static_cast<std::size_t>(k)]);
    if (n > 0.0) h = std::min(h, std::pow(0.5 * limit / n, 1.0 / k));
  }
  if (!(h > 0.0) || !std::isfinite(h)) return {};
  const double signed_h = std::copysign(h, h_want);
  x = evaluate(w.series, kOrder, signed_h);
  return {signed_h, kOrder};
}

/// Integrates over a signed span in at most max_steps steps; false if not enough or non-finite. `steps_taken`, when
/// given, receives the steps spent (also on failure).
template <class S, bool kCost>
inline bool integrate(const Body& body, State<S>& x, double span, double tol, int max_steps, Work<S>& w,
                      int* steps_taken = nullptr) noexcept {
  double done = 0.0;
  int steps = 0;
  bool ok = true;
  while (std::abs(span - done) > 0.0) {
    if (steps >= max_steps) {
      ok = false;
      break;
    }
    const double remaining = span - done;
    const StepResult r = step<S, kCost>(body, x, remaining, tol, w);
    if (r.h == 0.0) {
      ok = false;
      break;
    }
    ++steps;
    done = (r.h == remaining || std::abs(remaining - r.h) <= 1e-15 * std::abs(span)) ? span : done + r.h;
  }
  if (steps_taken) *steps_taken = steps;
  if (!ok) return false;
  for (int i = 0; i < kDim; ++i) {
    if (!std::isfinite(value(x[i]))) return false;
  }
  return true;
}

}  // namespace poinsot::solver::torque_taylor
