// Taylor-series integrator for the extremals of the classical problem (private to the solver).
//
// With p = vect(Λ̃ ∘ c ∘ Λ) carried as a state (p' = p × ω), the extremal equations
//
//   Λ' = ½ Λ ∘ ω,   ω' = ε,   ε' = −p/4,   p' = p × ω,   (J' = |ε|²)
//
// are quadratic, so the Taylor coefficients follow from Cauchy products in O(order²) and the method runs at
// order 20 with steps chosen from the decay of the last coefficients (Jorba & Zou 2005). Why Taylor: the steps
// are long (few per manoeuvre), the error is controlled to rounding level, and the same series is the dense
// output. The variational equations (derivatives with respect to the six unknowns ε(0), p(0)) are linear in the
// variations with the same structure, so their series come from the same Cauchy products and are integrated with
// the trajectory on the same steps (step_with_variations).
//
// Everything is fixed-size and allocation-free.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace poinsot::solver::taylor {

constexpr int kOrder = 20;
// Components: Λ (w, x, y, z), ω, ε, p, and the running cost J.
constexpr int kQ = 0, kW = 4, kE = 7, kP = 10, kJ = 13, kDim = 14;
constexpr int kMinOrder = 4;

template <class S>
using State = std::array<S, kDim>;
template <class S>
using Series = std::array<State<S>, kOrder + 1>;

/// Coefficient k + 1 from coefficients 0..k. The cost component is filled only when kCost.
template <class S, bool kCost>
inline void next_coefficient(Series<S>& x, int k) noexcept {
  S qw{}, qx{}, qy{}, qz{}, px{}, py{}, pz{}, jj{};
  for (int j = 0; j <= k; ++j) {
    const State<S>& a = x[static_cast<std::size_t>(j)];
    const State<S>& b = x[static_cast<std::size_t>(k - j)];
    const S& wx = b[kW];
    const S& wy = b[kW + 1];
    const S& wz = b[kW + 2];
    qw = qw - (a[kQ + 1] * wx + a[kQ + 2] * wy + a[kQ + 3] * wz);
    qx = qx + (a[kQ] * wx + (a[kQ + 2] * wz - a[kQ + 3] * wy));
    qy = qy + (a[kQ] * wy + (a[kQ + 3] * wx - a[kQ + 1] * wz));
    qz = qz + (a[kQ] * wz + (a[kQ + 1] * wy - a[kQ + 2] * wx));
    px = px + (a[kP + 1] * wz - a[kP + 2] * wy);
    py = py + (a[kP + 2] * wx - a[kP] * wz);
    pz = pz + (a[kP] * wy - a[kP + 1] * wx);
    if constexpr (kCost) jj = jj + (a[kE] * b[kE] + a[kE + 1] * b[kE + 1] + a[kE + 2] * b[kE + 2]);
  }
  const double inv = 1.0 / (k + 1);
  const State<S>& c = x[static_cast<std::size_t>(k)];
  State<S>& n = x[static_cast<std::size_t>(k + 1)];
  n[kQ] = (0.5 * inv) * qw;
  n[kQ + 1] = (0.5 * inv) * qx;
  n[kQ + 2] = (0.5 * inv) * qy;
  n[kQ + 3] = (0.5 * inv) * qz;
  for (int i = 0; i < 3; ++i) {
    n[kW + i] = inv * c[kE + i];
    n[kE + i] = (-0.25 * inv) * c[kP + i];
  }
  n[kP] = inv * px;
  n[kP + 1] = inv * py;
  n[kP + 2] = inv * pz;
  n[kJ] = kCost ? inv * jj : S{};
}

/// Largest |value| over the kinematic components (the cost is left out of step control). Four running maxima, not
/// one: a single chain of 13 dependent max operations was the latency of the step's cut test. max is exact (and
/// skips a NaN the same way in every order), so the value is the same bits.
template <class S>
inline double max_abs(const State<S>& s) noexcept {
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0;
  int i = 0;
  for (; i + 3 < kJ; i += 4) {
    m0 = std::max(m0, std::abs(s[i]));
    m1 = std::max(m1, std::abs(s[i + 1]));
    m2 = std::max(m2, std::abs(s[i + 2]));
    m3 = std::max(m3, std::abs(s[i + 3]));
  }
  for (; i < kJ; ++i) m0 = std::max(m0, std::abs(s[i]));
  return std::max(std::max(m0, m1), std::max(m2, m3));
}

/// Σ x_k h^k for k ≤ order (Horner).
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
  double h = 0.0;  ///< signed step taken; 0 means the series is unusable (non-finite state)
  int order = 0;
};

/// One Taylor step from x towards x + h_want (h_want may be negative). Stops the series early when the last two
/// terms at h_want are below tol relative to the state; at full order shortens the step so that they are.
/// On return x holds the state at the step's end and `series` its coefficients.
template <class S, bool kCost>
inline StepResult step(State<S>& x, double h_want, double tol, Series<S>& series) noexcept {
  series[0] = x;
  const double scale = std::max(1.0, max_abs(x));
  if (!std::isfinite(scale)) return {};
  const double limit = tol * scale;
  const double a = std::abs(h_want);
  double prev_term = std::numeric_limits<double>::infinity();
  double hpow = 1.0;
  for (int k = 0; k < kOrder; ++k) {
    next_coefficient<S, kCost>(series, k);
    hpow *= a;
    const double term = max_abs(series[static_cast<std::size_t>(k + 1)]) * hpow;
    if (k + 1 >= kMinOrder && prev_term + term <= limit) {
      x = evaluate(series, k + 1, h_want);
      return {h_want, k + 1};
    }
    prev_term = term;
  }
  // Full order: the step where each of the last two terms is about tol/2.
  double h = a;
  for (int k = kOrder - 1; k <= kOrder; ++k) {
    const double n = max_abs(series[static_cast<std::size_t>(k)]);
    if (n > 0.0) h = std::min(h, std::pow(0.5 * limit / n, 1.0 / k));
  }
  if (!(h > 0.0) || !std::isfinite(h)) return {};
  const double signed_h = std::copysign(h, h_want);
  x = evaluate(series, kOrder, signed_h);
  return {signed_h, kOrder};
}

/// Integrates x over a signed interval of length `span` with at most max_steps steps; false if that was not
/// enough or the state stopped being finite. `steps_taken` (if given) receives the steps, also on failure.
template <class S, bool kCost>
inline bool integrate(State<S>& x, double span, double tol, int max_steps, Series<S>& series,
                      int* steps_taken = nullptr) noexcept {
  double done = 0.0;
  int steps = 0;
  while (std::abs(span - done) > 0.0) {
    if (steps_taken) *steps_taken = steps;
    if (steps >= max_steps) return false;
    const double remaining = span - done;
    const StepResult r = step<S, kCost>(x, remaining, tol, series);
    if (r.h == 0.0) return false;
    ++steps;
    // A step that lands within rounding of the end counts as the end.
    done = (r.h == remaining || std::abs(remaining - r.h) <= 1e-15 * std::abs(span)) ? span : done + r.h;
  }
  if (steps_taken) *steps_taken = steps;
  for (int i = 0; i < kDim; ++i) {
    if (!std::isfinite(x[i])) return false;
  }
  return true;
}

// ---- Variational equations ------------------------------------------------------------------------------------
// δΛ' = ½ (δΛ ∘ ω + Λ ∘ δω),  δω' = δε,  δε' = −δp/4,  δp' = δp × ω + p × δω, for D directions at once: six for
// single shooting (the unknowns ε(0), p(0)), thirteen for a multiple-shooting segment (its whole start state).

template <int D>
using Directions = std::array<double, static_cast<std::size_t>(D)>;
template <int D>
using VarState = std::array<Directions<D>, kJ>;  // no cost component
template <int D>
using VarSeries = std::array<VarState<D>, kOrder + 1>;

/// Variation coefficient k + 1 from value coefficients 0..k (x) and variation coefficients 0..k (v).
template <int D>
inline void next_variation(const Series<double>& x, VarSeries<D>& v, int k) noexcept {
  Directions<D> qw{}, qx{}, qy{}, qz{}, px{}, py{}, pz{};
  for (int j = 0; j <= k; ++j) {
    const State<double>& a = x[static_cast<std::size_t>(j)];
    const State<double>& b = x[static_cast<std::size_t>(k - j)];
    const VarState<D>& da = v[static_cast<std::size_t>(j)];
    const VarState<D>& db = v[static_cast<std::size_t>(k - j)];
    const double bwx = b[kW], bwy = b[kW + 1], bwz = b[kW + 2];
    const double a0 = a[kQ], a1 = a[kQ + 1], a2 = a[kQ + 2], a3 = a[kQ + 3];
    const double p0 = a[kP], p1 = a[kP + 1], p2 = a[kP + 2];
    for (std::size_t m = 0; m < static_cast<std::size_t>(D); ++m) {
      const double dwx = db[kW][m], dwy = db[kW + 1][m], dwz = db[kW + 2][m];
      const double d0 = da[kQ][m], d1 = da[kQ + 1][m], d2 = da[kQ + 2][m], d3 = da[kQ + 3][m];
      const double e0 = da[kP][m], e1 = da[kP + 1][m], e2 = da[kP + 2][m];
      qw[m] -= d1 * bwx + d2 * bwy + d3 * bwz + a1 * dwx + a2 * dwy + a3 * dwz;
      qx[m] += d0 * bwx + d2 * bwz - d3 * bwy + a0 * dwx + a2 * dwz - a3 * dwy;
      qy[m] += d0 * bwy + d3 * bwx - d1 * bwz + a0 * dwy + a3 * dwx - a1 * dwz;
      qz[m] += d0 * bwz + d1 * bwy - d2 * bwx + a0 * dwz + a1 * dwy - a2 * dwx;
      px[m] += e1 * bwz - e2 * bwy + p1 * dwz - p2 * dwy;
      py[m] += e2 * bwx - e0 * bwz + p2 * dwx - p0 * dwz;
      pz[m] += e0 * bwy - e1 * bwx + p0 * dwy - p1 * dwx;
    }
  }
  const double inv = 1.0 / (k + 1);
  const VarState<D>& c = v[static_cast<std::size_t>(k)];
  VarState<D>& n = v[static_cast<std::size_t>(k + 1)];
  for (std::size_t m = 0; m < static_cast<std::size_t>(D); ++m) {
    n[kQ][m] = 0.5 * inv * qw[m];
    n[kQ + 1][m] = 0.5 * inv * qx[m];
    n[kQ + 2][m] = 0.5 * inv * qy[m];
    n[kQ + 3][m] = 0.5 * inv * qz[m];
    for (int i = 0; i < 3; ++i) {
      n[kW + i][m] = inv * c[kE + i][m];
      n[kE + i][m] = -0.25 * inv * c[kP + i][m];
    }
    n[kP][m] = inv * px[m];
    n[kP + 1][m] = inv * py[m];
    n[kP + 2][m] = inv * pz[m];
  }
}

template <int D>
inline VarState<D> evaluate(const VarSeries<D>& v, int order, double h) noexcept {
  VarState<D> r = v[static_cast<std::size_t>(order)];
  for (int k = order - 1; k >= 0; --k) {
    const VarState<D>& c = v[static_cast<std::size_t>(k)];
    for (int i = 0; i < kJ; ++i) {
      for (std::size_t m = 0; m < static_cast<std::size_t>(D); ++m) r[i][m] = h * r[i][m] + c[i][m];
    }
  }
  return r;
}

/// Largest |value| over every component and direction of a variation coefficient: a running maximum per direction
/// (independent chains, as in max_abs of a state), then the largest of those; the same bits as one running maximum.
template <int D>
inline double max_abs(const VarState<D>& v) noexcept {
  Directions<D> m{};
  for (const Directions<D>& d : v) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) m[i] = std::max(m[i], std::abs(d[i]));
  }
  double r = 0.0;
  for (double e : m) r = std::max(r, e);
  return r;
}

/// As step(), carrying the variations along: the step and order are chosen on the trajectory alone (the
/// variations share its radius of convergence). Their series is cut on its own rule, at var_tol relative to the
/// variations' size: they only feed Newton's Jacobian, where 1e-10 costs no iteration, and the terms from there
/// to the trajectory's order (rounding level) are about half the Cauchy products of a step.
template <int D>
inline StepResult step_with_variations(State<double>& x, VarState<D>& dx, double h_want, double tol, double var_tol,
                                       Series<double>& series, VarSeries<D>& vseries) noexcept {
  const StepResult r = step<double, false>(x, h_want, tol, series);
  if (r.h == 0.0) return r;
  vseries[0] = dx;
  const double limit = var_tol * std::max(1.0, max_abs<D>(dx));
  const double a = std::abs(r.h);
  double prev_term = std::numeric_limits<double>::infinity();
  double hpow = 1.0;
  int order = r.order;
  for (int k = 0; k < r.order; ++k) {
    next_variation<D>(series, vseries, k);
    hpow *= a;
    const double term = max_abs<D>(vseries[static_cast<std::size_t>(k + 1)]) * hpow;
    if (k + 1 >= kMinOrder && prev_term + term <= limit) {
      order = k + 1;
      break;
    }
    prev_term = term;
  }
  dx = evaluate<D>(vseries, order, r.h);
  return r;
}

/// integrate() with variations; `steps_taken` (if given) receives the number of steps, also on failure.
template <int D>
inline bool integrate_with_variations(State<double>& x, VarState<D>& dx, double span, double tol, double var_tol,
                                      int max_steps, Series<double>& series, VarSeries<D>& vseries,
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
    const StepResult r = step_with_variations<D>(x, dx, remaining, tol, var_tol, series, vseries);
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
    if (!std::isfinite(x[i])) return false;
  }
  for (const Directions<D>& d : dx) {
    for (double e : d) {
      if (!std::isfinite(e)) return false;
    }
  }
  return true;
}

}  // namespace poinsot::solver::taylor
