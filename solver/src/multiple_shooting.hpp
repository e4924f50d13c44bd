// Multiple shooting shared by the kinematic (optimal.cpp) and the dynamic (optimal_torque.cpp) shooting (private to
// the solver). Both carry a 13-component state laid out alike: Λ (4), ω (3), then a 3-vector that is the control
// (ε or M) and a 3-vector costate (p or μ), and the same six unknowns at t = 0 (the last six components there). The
// interval [0, 1] is split into n segments whose start states are unknowns too; each Newton step is condensed
// onto the first segment's six unknowns (the joints' corrections follow from the segments' Jacobians), so it solves
// one 6×6 system and is exact Newton on the whole multiple-shooting system. The integration of the segments is the
// caller's (it knows the equations); everything here is fixed-size and allocation-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "poinsot/solver/maneuver_spec.hpp"

namespace poinsot::solver::multiple_shooting {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec13 = Eigen::Matrix<double, 13, 1>;
using Mat13 = Eigen::Matrix<double, 13, 13>;
using Mat13x6 = Eigen::Matrix<double, 13, 6>;
using Mat6x13 = Eigen::Matrix<double, 6, 13>;

constexpr int kMaxSegments = 16;
constexpr int kMaxSegmentSteps = 4000;  // per segment integration, as the single shooting's cap
constexpr int kMaxHalvings = 12;        // line search
constexpr double kDivergence = 1e8;     // |unknowns| beyond this: the iterate has run away

struct MsIterate {
  Vec6 z = Vec6::Zero();                    // the first segment's unknowns (ε(0), p(0) or M(0), μ(0))
  std::array<Vec13, kMaxSegments> start{};  // start states of segments 1..n−1
  Vec13 weight = Vec13::Ones();             // 1/scale of each state component in the line search's merit
  int n = 1;
  int max_steps = kMaxSegmentSteps;  // per segment: a trial that needs more has left the guess's neighbourhood
};

struct MsEvaluation {
  bool ok = false;
  Mat13x6 G0 = Mat13x6::Zero();                            // ∂(end of segment 0)/∂z
  std::array<Mat13, kMaxSegments> G{};                     // ∂(end of segment k)/∂(start of segment k), k ≥ 1
  std::array<Vec13, kMaxSegments> defect{};                // end of segment k − start of segment k + 1, k < n − 1
  Vec6 F = Vec6::Zero();                                   // terminal residuals
  Mat6x13 C = Mat6x13::Zero();                             // ∂F/∂(end state of the last segment)
  double merit = std::numeric_limits<double>::infinity();  // sum of squares of every residual
  double norm = std::numeric_limits<double>::infinity();   // their max-norm
};

/// The last rows of the system, after the segments' defects: vect(Λ(1) ∘ Λ̃T), which is linear in Λ(1), and
/// ω(1) − ωT, with `end` the last segment's end state; completes e's merit and norm from the defects' `merit`, `norm`.
inline void ms_close(const BoundaryConditions& bc, const MsIterate& it, const Vec13& end, double merit, double norm,
                     MsEvaluation& e) noexcept {
  const double b0 = bc.qT.w();
  const Vec3 b{-bc.qT.x(), -bc.qT.y(), -bc.qT.z()};
  Eigen::Matrix<double, 3, 4> A;
  A.col(0) = b;
  for (int i = 0; i < 3; ++i) A.col(1 + i) = b0 * Vec3::Unit(i) + Vec3::Unit(i).cross(b);
  e.C.block<3, 4>(0, 0) = A;
  e.C.block<3, 3>(3, 4).setIdentity();
  e.F.head<3>() = A * end.head<4>();
  e.F.tail<3>() = end.segment<3>(4) - bc.wT;
  merit += e.F.head<3>().squaredNorm() + e.F.tail<3>().cwiseProduct(it.weight.segment<3>(4)).squaredNorm();
  norm = std::max(norm, e.F.lpNorm<Eigen::Infinity>());
  e.merit = merit;
  e.norm = norm;
  e.ok = std::isfinite(merit);
}

// The Newton correction of every unknown, condensed onto the first segment's six (see the section comment).
inline bool ms_step(const MsEvaluation& e, int n, MsIterate& step) noexcept {
  // Δs_1 = d_0 + G_0 Δz; Δs_{k+1} = d_k + G_k Δs_k; the terminal residual is linear in the last segment's end.
  std::array<Vec13, kMaxSegments> a{};
  std::array<Mat13x6, kMaxSegments> B{};
  Mat6 M;
  Vec6 rhs;
  if (n == 1) {
    M = e.C * e.G0;
    rhs = -e.F;
  } else {
    a[1] = e.defect[0];
    B[1] = e.G0;
    for (int k = 1; k + 1 < n; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      a[ks + 1] = e.defect[ks] + e.G[ks] * a[ks];
      B[ks + 1] = e.G[ks] * B[ks];
    }
    const auto last = static_cast<std::size_t>(n - 1);
    M = e.C * e.G[last] * B[last];
    rhs = -e.F - e.C * (e.G[last] * a[last]);
  }
  const Eigen::FullPivLU<Mat6> lu(M);
  if (!lu.isInvertible()) return false;
  step.n = n;
  step.z = lu.solve(rhs);
  for (int k = 1; k < n; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    step.start[ks] = a[ks] + B[ks] * step.z;
  }
  return step.z.allFinite();
}

inline MsIterate ms_add(const MsIterate& x, const MsIterate& dx, double lambda) noexcept {
  // x's weights are kept: dx carries none.
  MsIterate r = x;
  r.z += lambda * dx.z;
  for (int k = 1; k < x.n; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    r.start[ks] += lambda * dx.start[ks];
  }
  return r;
}

inline MsIterate ms_difference(const MsIterate& a, const MsIterate& b) noexcept {
  MsIterate d = a;
  d.z -= b.z;
  for (int k = 1; k < a.n; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    d.start[ks] -= b.start[ks];
  }
  return d;
}

inline double ms_size(const MsIterate& x) noexcept {
  double m = x.z.norm();
  for (int k = 1; k < x.n; ++k) m = std::max(m, x.start[static_cast<std::size_t>(k)].norm());
  return m;
}

// Sets the line search's weights and the per-segment step cap from the iterate's own states: the merit weighs each
// kind of defect by the trajectory's size of that quantity, so that the large costates of a fast manoeuvre do not
// drown the attitude; an order-20 step at rounding level covers about 2.6/|ω| of time, and a trial reaching eight
// times the trajectory's rates has left the neighbourhood Newton should search.
inline void ms_scale(const BoundaryConditions& bc, MsIterate& x) noexcept {
  double w = std::max(bc.w0.norm(), bc.wT.norm()), eps = x.z.head<3>().norm(), p = x.z.tail<3>().norm();
  for (int k = 1; k < x.n; ++k) {
    const Vec13& s = x.start[static_cast<std::size_t>(k)];
    w = std::max(w, s.segment<3>(4).norm());
    eps = std::max(eps, s.segment<3>(7).norm());
    p = std::max(p, s.segment<3>(10).norm());
  }
  x.max_steps = std::min(kMaxSegmentSteps, 16 + static_cast<int>(std::ceil(8.0 * (1.0 + w) / (2.6 * x.n))));
  x.weight << Eigen::Vector4d::Ones(), Vec3::Constant(1.0 / (1.0 + w)), Vec3::Constant(1.0 / (1.0 + eps)),
      Vec3::Constant(1.0 / (1.0 + p));
}

enum class MsOutcome { converged, failed, iteration_limit, exhausted };

// Newton with a backtracking line search on the weighted merit, from `x` until every defect and terminal residual
// is at most `tolerance` (max-norm). `evaluate(const MsIterate&)` integrates the segments into an MsEvaluation;
// `exhausted()` says whether the caller's work budget is spent (checked before each iteration and each trial).
template <class Evaluate, class Exhausted>
MsOutcome ms_newton(const Evaluate& evaluate, const Exhausted& exhausted, MsIterate& x, double tolerance,
                    int max_iterations, int& iterations) noexcept {
  MsEvaluation e = evaluate(x);
  if (!e.ok) return MsOutcome::failed;
  for (int it = 0;; ++it) {
    if (e.norm <= tolerance) return MsOutcome::converged;
    if (it >= max_iterations) return MsOutcome::iteration_limit;
    if (exhausted()) return MsOutcome::exhausted;
    ++iterations;
    MsIterate dx;
    if (!ms_step(e, x.n, dx)) return MsOutcome::failed;
    double lambda = 1.0;
    bool accepted = false;
    MsEvaluation trial;
    MsIterate candidate;
    for (int h = 0; h <= kMaxHalvings; ++h, lambda *= 0.5) {
      if (h > 0 && exhausted()) return MsOutcome::exhausted;
      candidate = ms_add(x, dx, lambda);
      trial = evaluate(candidate);
      if (trial.ok && trial.merit < (1.0 - 1e-4 * lambda) * e.merit) {
        accepted = true;
        break;
      }
    }
    if (!accepted) return MsOutcome::failed;
    x = candidate;
    if (!(ms_size(x) < kDivergence)) return MsOutcome::failed;
    e = trial;
  }
}

}  // namespace poinsot::solver::multiple_shooting
