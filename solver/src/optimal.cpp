#include "poinsot/solver/optimal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/LU>

#include "extremal_taylor.hpp"
#include "multiple_shooting.hpp"
#include "poinsot/solver/quasi_optimal.hpp"

namespace poinsot::solver {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Clock = std::chrono::steady_clock;

constexpr double kShootTolerance = 1e-16;     // series cut at rounding level: residuals exact to ~1e-15
constexpr double kJacobianTolerance = 1e-10;  // the variations' series: Newton's Jacobian, not its residual
// Where the series of one single-shooting integration are cut (the trajectory's relative to the state, the
// variations' relative to their size). Newton's iterates far from a root only need residuals good to a few digits
// and a Jacobian good to a few tenths of a percent, so they are integrated with longer, lower-order steps;
// convergence is only ever declared on an evaluation at kNear, which still leaves the residuals exact to ~1e-13 of
// the state, a hundred times below the tolerance (the returned law is rebuilt and checked at rounding level
// anyway, build_and_verify). Measured on bench_solver_targets' 1000 cases and three other random sets of 1000
// (rates to 1, 1.5 and 2): the same extremals as kExact everywhere, J the same to 1e-11 (the residual tolerance's
// share of it), half the Taylor steps and 40 % of the time per solve; kFar's trajectory at 1e-6 instead sent one
// seed of the 1000 to a 0.7 % costlier extremal.
struct Accuracy {
  double shoot;
  double jacobian;
  bool far;  // an evaluation at this accuracy is never taken as converged
};
constexpr Accuracy kExact{kShootTolerance, kJacobianTolerance, false};  // shooting_residual: the tests' reference
constexpr Accuracy kNear{1e-13, 1e-7, false};
constexpr Accuracy kFar{1e-8, 1e-3, true};
constexpr double kFarResidual = 1e-2;  // max-norm residual above which an iterate's trial is evaluated at kFar
constexpr int kMaxShootSteps = 4000;   // far above what any validated manoeuvre needs (a few dozen)
constexpr double kDivergence = 1e8;    // |unknowns| beyond this: the seed has run away
constexpr int kMaxHalvings = 12;       // line search
// Below this max-norm residual the Newton step lands at rounding level: its trial is evaluated without the
// variational equations (two thirds of an integration's cost), and should it not have converged the next step
// reuses the Jacobian it came from (a chord step, contracting by ~|Δz|): the same Newton iteration counts on the
// bench's random set as exact Newton, at a tenth fewer instructions per solve.
constexpr double kChordResidual = 1e-3;

// The work done so far, in Taylor steps of the shooting integrator: the deterministic stopping rule. The wall
// clock is only a last-resort guard (OptimalOptions::time_budget_s).
struct Budget {
  Clock::time_point deadline;
  long steps_left = 0;
  // Steps one single-shooting integration may take: a trial that needs more has reached rates far beyond the
  // manoeuvre's and is rejected like a non-finite one (the line search shortens the step).
  int max_shoot_steps = kMaxShootSteps;
  bool out_of_steps = false;
  bool out_of_time = false;
  void spend(int steps) noexcept {
    steps_left -= steps;
    if (steps_left <= 0) out_of_steps = true;
  }
  [[nodiscard]] bool exhausted() noexcept {
    if (!out_of_steps && !out_of_time && Clock::now() > deadline) out_of_time = true;
    return out_of_steps || out_of_time;
  }
};

// ---- Shooting -------------------------------------------------------------------------------------------------

struct Evaluation {
  bool ok = false;
  Vec6 F = Vec6::Zero();
  Mat6 dF = Mat6::Zero();
  double norm = std::numeric_limits<double>::infinity();
  bool far = false;  // see Accuracy
};

// Integrates from the unknowns z = (ε(0), p(0)) (body axes at t = 0) to t = 1 with the variational equations and
// forms the six residuals and their Jacobian; without `jacobian` the trajectory alone, on the same steps (the
// residuals are the same bits), and dF is left zero.
Evaluation evaluate(const BoundaryConditions& bc, const Vec6& z, Budget* budget, bool jacobian,
                    const Accuracy& accuracy) noexcept {
  using namespace taylor;
  const Quat& q = bc.q0;
  State<double> x{q.w(), q.x(), q.y(), q.z(), bc.w0.x(), bc.w0.y(), bc.w0.z(), z[0], z[1], z[2], z[3], z[4], z[5], 0.0};
  VarState<6> dx{};
  for (int i = 0; i < 3; ++i) {
    dx[static_cast<std::size_t>(kE + i)][static_cast<std::size_t>(i)] = 1.0;
    dx[static_cast<std::size_t>(kP + i)][static_cast<std::size_t>(3 + i)] = 1.0;
  }
  Series<double> series;
  VarSeries<6> vseries;
  Evaluation e;
  int steps = 0;
  const int max_steps = budget ? budget->max_shoot_steps : kMaxShootSteps;
  e.far = accuracy.far;
  e.ok = jacobian ? integrate_with_variations<6>(x, dx, 1.0, accuracy.shoot, accuracy.jacobian, max_steps, series,
                                                 vseries, &steps)
                  : integrate<double, false>(x, 1.0, accuracy.shoot, max_steps, series, &steps);
  if (budget) budget->spend(steps);
  // vect(Λ(1) ∘ Λ̃T) = a0 b + b0 a + a × b with a = Λ(1), b = vect(Λ̃T) = −vect(ΛT), b0 = scal(ΛT): linear in Λ(1),
  // so its Jacobian is the same map applied to δΛ(1).
  const double b0 = bc.qT.w();
  const Vec3 b{-bc.qT.x(), -bc.qT.y(), -bc.qT.z()};
  auto attitude = [&](double a0, const Vec3& a) -> Vec3 { return a0 * b + b0 * a + a.cross(b); };
  e.F.head<3>() = attitude(x[kQ], Vec3{x[kQ + 1], x[kQ + 2], x[kQ + 3]});
  e.F.tail<3>() = Vec3{x[kW], x[kW + 1], x[kW + 2]} - bc.wT;
  for (std::size_t m = 0; jacobian && m < 6; ++m) {
    e.dF.col(static_cast<Eigen::Index>(m)).head<3>() =
        attitude(dx[kQ][m], Vec3{dx[kQ + 1][m], dx[kQ + 2][m], dx[kQ + 3][m]});
    e.dF.col(static_cast<Eigen::Index>(m)).tail<3>() = Vec3{dx[kW][m], dx[kW + 1][m], dx[kW + 2][m]};
  }
  e.ok = e.ok && e.F.allFinite() && e.dF.allFinite();
  if (e.ok) e.norm = e.F.lpNorm<Eigen::Infinity>();
  return e;
}

// ---- Newton ---------------------------------------------------------------------------------------------------

enum class Outcome { converged, failed, iteration_limit, time_budget };

Outcome exhausted_outcome(const Budget& budget) noexcept {
  return budget.out_of_time ? Outcome::time_budget : Outcome::iteration_limit;
}

struct NewtonResult {
  Outcome outcome = Outcome::failed;
  Vec6 z = Vec6::Zero();
  double residual = std::numeric_limits<double>::infinity();
};

NewtonResult newton(const BoundaryConditions& bc, const Vec6& seed, double tolerance, int max_iterations,
                    Budget& budget, int& iterations) noexcept {
  NewtonResult r;
  r.z = seed;
  // Seeds are far from their root (a residual of order one): the first evaluation is a cheap one.
  Evaluation e = evaluate(bc, r.z, &budget, true, kFar);
  if (!e.ok) return r;
  bool stale = false;  // e.dF is the previous iterate's (a chord step)
  for (int it = 0;; ++it) {
    r.residual = e.norm;
    if (e.norm <= tolerance && !e.far) {
      r.outcome = Outcome::converged;
      return r;
    }
    if (it >= max_iterations) {
      r.outcome = Outcome::iteration_limit;
      return r;
    }
    if (budget.exhausted()) {
      r.outcome = exhausted_outcome(budget);
      return r;
    }
    ++iterations;
    const Eigen::FullPivLU<Mat6> lu(e.dF);
    if (!lu.isInvertible()) return r;
    const Vec6 dz = -lu.solve(e.F);
    if (!dz.allFinite()) return r;
    const bool near = e.norm <= kChordResidual;
    // Backtracking on the max-norm: full Newton steps near the root, shorter ones when a seed is far off.
    double lambda = 1.0;
    Evaluation trial;
    bool accepted = false;
    for (int h = 0; h <= kMaxHalvings; ++h, lambda *= 0.5) {
      // Far from a root one trial can integrate thousands of steps: the budget is checked per trial.
      if (h > 0 && budget.exhausted()) {
        r.outcome = exhausted_outcome(budget);
        return r;
      }
      trial = evaluate(bc, r.z + lambda * dz, &budget, !near, e.norm > kFarResidual ? kFar : kNear);
      if (trial.ok && trial.F.squaredNorm() < (1.0 - 1e-4 * lambda) * e.F.squaredNorm()) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      if (stale || e.far) {
        // The chord step failed, or the cheap evaluation was not good enough: Newton proper from here.
        e = evaluate(bc, r.z, &budget, true, kNear);
        if (!e.ok) return r;
        stale = false;
        continue;
      }
      // At rounding level the residual cannot decrease any more: accept what is there if it is close enough.
      if (e.norm <= 100.0 * tolerance) r.outcome = Outcome::converged;
      return r;
    }
    r.z += lambda * dz;
    if (!(r.z.norm() < kDivergence)) return r;
    if (near) {
      trial.dF = e.dF;
      stale = true;
    } else {
      stale = false;
    }
    e = trial;
  }
}

// ---- Seeds ----------------------------------------------------------------------------------------------------

struct Rotation {
  Vec3 axis;   // unit, body axes
  double phi;  // angle of the short way, [0, π]
};

Rotation relative_rotation(const BoundaryConditions& bc) noexcept {
  Quat rel = bc.q0.conjugate() * bc.qT;
  if (rel.w() < 0.0) rel.coeffs() = -rel.coeffs();
  const double s = rel.vec().norm();
  if (s > 1e-12) return {rel.vec() / s, 2.0 * std::atan2(s, rel.w())};
  // No net rotation: any axis; the rates' own direction makes the long-way seed meaningful.
  if (bc.w0.norm() > 1e-12) return {bc.w0.normalized(), 0.0};
  if (bc.wT.norm() > 1e-12) return {bc.wT.normalized(), 0.0};
  return {Vec3::UnitZ(), 0.0};
}

// θ(t) = a t + b t² + d t³ in body axes at t = 0 with θ(0) = 0, θ(1) = θ1, θ'(0) = ω0, θ'(1) = ωT: then
// ε(0) ≈ θ''(0) = 2b and ε' ≈ θ''' = 6d = −p/4.
Vec6 cubic_seed(const Vec3& w0, const Vec3& wT, const Vec3& theta1) noexcept {
  const Vec3 d = w0 + wT - 2.0 * theta1;
  const Vec3 b = 3.0 * theta1 - 2.0 * w0 - wT;
  Vec6 z;
  z << 2.0 * b, -24.0 * d;
  return z;
}

double cubic_cost(const Vec3& w0, const Vec3& wT, const Vec3& theta1) noexcept {
  const Vec3 d = w0 + wT - 2.0 * theta1;
  const Vec3 b = 3.0 * theta1 - 2.0 * w0 - wT;
  return 4.0 * b.squaredNorm() + 12.0 * b.dot(d) + 12.0 * d.squaredNorm();
}

// ε(0) of the conical law, and c as the mean over the path of −4 vect(Λ ∘ ε' ∘ Λ̃), which an extremal would hold
// constant (ε' = −p/4): the conical law only approximates it, and the mean is a better seed than any one point.
bool quasi_seed(const BoundaryConditions& bc, const ConicalLaw& law, Vec6& z) noexcept {
  constexpr int kSamples = 16;
  constexpr double h = 1e-4;
  Vec3 c = Vec3::Zero();
  for (int i = 0; i < kSamples; ++i) {
    const double t = (i + 0.5) / kSamples;
    const KinematicState s = law.at(t);
    const Vec3 deps = (law.at(t + h).eps - law.at(t - h).eps) / (2.0 * h);
    c += -4.0 * sandwich(s.q, deps);
  }
  c /= kSamples;
  z << law.at(0.0).eps, conj_sandwich(bc.q0, c);
  return z.allFinite();
}

// ---- Multiple shooting ----------------------------------------------------------------------------------------
// At fast boundary rates one integration over the whole manoeuvre is a strongly nonlinear map of the six unknowns,
// and Newton from a point seed wanders off to costly extremals with huge costates. Multiple shooting splits [0, 1]
// into N segments whose start states (Λ, ω, ε, p) are unknowns too, seeded from a whole trajectory (the conical
// law's, or a cubic in the rotation vector with the exact boundary rates), so each segment only has to correct a
// short stretch. The Newton step is condensed onto the six unknowns of the first segment (the joints' corrections
// follow from the segments' Jacobians), so each iteration solves one 6×6 system; it is exact Newton on the whole
// multiple-shooting system. The converged ε(0), p(0) are then polished by single shooting.

using multiple_shooting::kMaxSegments;
using multiple_shooting::Mat13;
using multiple_shooting::Mat13x6;
using multiple_shooting::MsEvaluation;
using multiple_shooting::MsIterate;
using multiple_shooting::Vec13;

constexpr double kSegmentTolerance = 1e-9;  // defects (max-norm) at which the polish by single shooting takes over

// A guess of the whole extremal: its state (Λ, ω, ε, p; p in body axes) at a dimensionless time.
struct TrajectoryState {
  Quat q;
  Vec3 w;
  Vec3 eps;
  Vec3 p;
};

Vec13 pack13(const TrajectoryState& s) noexcept {
  Vec13 v;
  v << s.q.w(), s.q.x(), s.q.y(), s.q.z(), s.w, s.eps, s.p;
  return v;
}

template <int D>
bool integrate_segment(const Vec13& start, double span, int max_steps, Budget& budget, Vec13& end,
                       Eigen::Matrix<double, 13, D>& G) noexcept {
  using namespace taylor;
  State<double> x{};
  for (int i = 0; i < 13; ++i) x[static_cast<std::size_t>(i)] = start[i];
  VarState<D> dx{};
  // D = 13: identity on the whole state; D = 6: the first segment's unknowns ε(0), p(0).
  for (int m = 0; m < D; ++m) {
    const int row = D == 13 ? m : (m < 3 ? kE + m : kP + m - 3);
    dx[static_cast<std::size_t>(row)][static_cast<std::size_t>(m)] = 1.0;
  }
  Series<double> series;
  VarSeries<D> vseries;
  int steps = 0;
  const bool ok = integrate_with_variations<D>(x, dx, span, kShootTolerance, kJacobianTolerance, max_steps, series,
                                               vseries, &steps);
  budget.spend(steps);
  if (!ok) return false;
  for (int i = 0; i < 13; ++i) {
    end[i] = x[static_cast<std::size_t>(i)];
    for (int m = 0; m < D; ++m) G(i, m) = dx[static_cast<std::size_t>(i)][static_cast<std::size_t>(m)];
  }
  return end.allFinite() && G.allFinite();
}

MsEvaluation evaluate_segments(const BoundaryConditions& bc, const MsIterate& it, Budget& budget) noexcept {
  MsEvaluation e;
  const double span = 1.0 / it.n;
  const int max_steps = it.max_steps;
  Vec13 start0;
  start0 << bc.q0.w(), bc.q0.x(), bc.q0.y(), bc.q0.z(), bc.w0, it.z;
  Vec13 end;
  if (!integrate_segment<6>(start0, span, max_steps, budget, end, e.G0)) return e;
  double merit = 0.0, norm = 0.0;
  for (int k = 1; k < it.n; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    e.defect[ks - 1] = end - it.start[ks];
    merit += e.defect[ks - 1].cwiseProduct(it.weight).squaredNorm();
    norm = std::max(norm, e.defect[ks - 1].lpNorm<Eigen::Infinity>());
    if (!integrate_segment<13>(it.start[ks], span, max_steps, budget, end, e.G[ks])) return e;
  }
  ms_close(bc, it, end, merit, norm, e);
  return e;
}

// Newton on the multiple-shooting system from `x`; on convergence x.z holds ε(0), p(0).
Outcome ms_newton(const BoundaryConditions& bc, MsIterate& x, int max_iterations, Budget& budget,
                  int& iterations) noexcept {
  using multiple_shooting::MsOutcome;
  const MsOutcome o = multiple_shooting::ms_newton([&](const MsIterate& y) { return evaluate_segments(bc, y, budget); },
                                                   [&] { return budget.exhausted(); }, x, kSegmentTolerance,
                                                   max_iterations, iterations);
  switch (o) {
    case MsOutcome::converged:
      return Outcome::converged;
    case MsOutcome::iteration_limit:
      return Outcome::iteration_limit;
    case MsOutcome::exhausted:
      return exhausted_outcome(budget);
    case MsOutcome::failed:
      break;
  }
  return Outcome::failed;
}

// Segments for a trajectory whose rates reach `rate` (rad per manoeuvre time): about one radian of rotation each.
int segments_for(double rate) noexcept {
  return std::clamp(static_cast<int>(std::ceil(rate / 1.5)), 2, kMaxSegments);
}

template <class Guess>
MsIterate ms_seed(const BoundaryConditions& bc, const Guess& guess, int n) noexcept {
  MsIterate x;
  x.n = n;
  const TrajectoryState s0 = guess(0.0);
  x.z << s0.eps, s0.p;
  for (int k = 1; k < n; ++k) x.start[static_cast<std::size_t>(k)] = pack13(guess(static_cast<double>(k) / n));
  ms_scale(bc, x);
  return x;
}

// ε and p = −4 ε' of a guess whose attitude and rate are known, by central differences of the rate.
template <class Rate>
void differentiate(const Rate& rate, double t, TrajectoryState& s) noexcept {
  constexpr double h = 1e-4;
  const Vec3 wp = rate(t + h), wm = rate(t - h);
  s.eps = (wp - wm) / (2.0 * h);
  s.p = -4.0 * (wp - 2.0 * s.w + wm) / (h * h);
}

// Body rate of Λ0 ∘ exp{θ/2} (exp of the rotation vector θ) moving at θ': ω = J_r(θ) θ', the right Jacobian of the
// rotation group.
Vec3 right_jacobian_apply(const Vec3& theta, const Vec3& v) noexcept {
  const double phi = theta.norm();
  // (1 − cos φ)/φ² and (φ − sin φ)/φ³, by their series where the closed forms lose digits.
  const bool small = phi < 1e-4;
  const double a = small ? 0.5 - phi * phi / 24.0 : (1.0 - std::cos(phi)) / (phi * phi);
  const double b = small ? 1.0 / 6.0 - phi * phi / 120.0 : (phi - std::sin(phi)) / (phi * phi * phi);
  return v - a * theta.cross(v) + b * theta.cross(theta.cross(v));
}

Eigen::Matrix3d right_jacobian(const Vec3& theta) noexcept {
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i) J.col(i) = right_jacobian_apply(theta, Vec3::Unit(i));
  return J;
}

Quat rotation_vector_exp(const Vec3& theta) noexcept {
  const double phi = theta.norm();
  if (phi < 1e-300) return Quat{1.0, 0.0, 0.0, 0.0};
  return exp_unit(theta / phi, phi);
}

// The cubic in the rotation vector, Λ(t) = Λ0 ∘ exp{θ(t)/2} with θ(0) = 0, θ(1) = θ1, and end slopes chosen so that
// the body rates are exactly ω0 and ωT: a feasible trajectory at any rate (the small-angle cubic seed ignores the
// difference between θ' and ω, which is what makes it poor at fast rates).
struct RotationVectorCubic {
  Quat q0;
  Vec3 m0, theta1, m1;

  RotationVectorCubic(const BoundaryConditions& bc, const Vec3& theta1_) noexcept
      : q0(bc.q0), m0(bc.w0), theta1(theta1_), m1(right_jacobian(theta1_).fullPivLu().solve(bc.wT)) {}

  [[nodiscard]] Vec3 theta(double t) const noexcept {
    const double t2 = t * t, t3 = t2 * t;
    return (t3 - 2.0 * t2 + t) * m0 + (3.0 * t2 - 2.0 * t3) * theta1 + (t3 - t2) * m1;
  }
  [[nodiscard]] Vec3 rate(double t) const noexcept {
    const double t2 = t * t;
    const Vec3 dtheta = (3.0 * t2 - 4.0 * t + 1.0) * m0 + (6.0 * t - 6.0 * t2) * theta1 + (3.0 * t2 - 2.0 * t) * m1;
    return right_jacobian_apply(theta(t), dtheta);
  }
  [[nodiscard]] TrajectoryState operator()(double t) const noexcept {
    TrajectoryState s;
    s.q = q0 * rotation_vector_exp(theta(t));
    s.w = rate(t);
    differentiate([this](double u) { return rate(u); }, t, s);
    return s;
  }
  // ∫|ε|² by the midpoint rule: only to rank the windings.
  [[nodiscard]] double cost() const noexcept {
    constexpr int kPoints = 16;
    double J = 0.0;
    for (int i = 0; i < kPoints; ++i) {
      TrajectoryState s;
      const double t = (i + 0.5) / kPoints;
      s.w = rate(t);
      differentiate([this](double u) { return rate(u); }, t, s);
      J += s.eps.squaredNorm();
    }
    return J / kPoints;
  }
};

struct ConicalGuess {
  const ConicalLaw& law;
  [[nodiscard]] TrajectoryState operator()(double t) const noexcept {
    const KinematicState k = law.at(t);
    TrajectoryState s{k.q, k.w, k.eps, Vec3::Zero()};
    constexpr double h = 1e-5;
    s.p = -4.0 * (law.at(t + h).eps - law.at(t - h).eps) / (2.0 * h);
    return s;
  }
};

struct Winding {
  Vec3 theta1;
  double cost;
  bool tried;
};
constexpr int kWindings = 7;             // k = −3..3
constexpr int kMaxWindingFallbacks = 3;  // windings tried beyond the competitive ones when none has converged
// At fast rates a trajectory seed that fails costs far more (long integrations, 13 variations a step): fewer
// windings are tried before the closed form and the continuation, and each gets fewer Newton iterations (those that
// converge do so in under ten).
constexpr int kMaxFastWindingFailures = 2;
constexpr int kMaxTrajectoryIterations = 10;
constexpr int kMaxContinuationIterations = 6;
constexpr double kSameCost = 1e-9;  // relative: costs closer than this are the same extremal's

// ---- Candidates -----------------------------------------------------------------------------------------------

struct Candidate {
  ExtremalLaw law;
  double residual = 0.0;
  double drift = 0.0;
};

Vec3 costate_inertial(const Quat& q0, const Vec3& p0) noexcept {
  return sandwich(q0, p0);
}

// Builds the law and checks it independently of Newton's own residual: terminal state from the knots (a different
// step pattern), and the first integral p/4 + ε × ω with p recomputed from Λ at every knot.
bool build_and_verify(const BoundaryConditions& bc, const Vec6& z, double tolerance, Candidate& out) noexcept {
  ExtremalLaw& law = out.law;
  law.q0 = bc.q0;
  law.w0 = bc.w0;
  law.eps0 = z.head<3>();
  law.c = costate_inertial(bc.q0, z.tail<3>());
  if (!law.build()) return false;
  const ExtremalState& end = law.knots.back();
  out.residual = std::max(attitude_residual(end.q, bc.qT), (end.w - bc.wT).lpNorm<Eigen::Infinity>());
  const Vec3 i0 = law.first_integral({law.knots[0].q, law.knots[0].w, law.knots[0].eps});
  const double scale = std::max(1.0, i0.norm());
  out.drift = 0.0;
  for (const ExtremalState& s : law.knots) {
    out.drift = std::max(out.drift, (law.first_integral({s.q, s.w, s.eps}) - i0).norm() / scale);
  }
  return out.residual <= tolerance && out.drift <= tolerance && std::isfinite(law.J);
}

struct Search {
  // Largest members first: the flags last keep the struct free of padding.
  Candidate best{};
  std::array<Vec6, 8> found{};
  const BoundaryConditions& bc;
  const OptimalOptions& opt;
  Budget budget;
  OptimalReport rep{};
  int n_found = 0;
  bool have_best = false;
  bool hit_iteration_limit = false;
  bool hit_time_budget = false;
  bool failed_verification = false;

  void note(Outcome o) noexcept {
    if (o == Outcome::iteration_limit) hit_iteration_limit = true;
    if (o == Outcome::time_budget) hit_time_budget = true;
  }

  bool seen(const Vec6& z) const noexcept {
    for (int i = 0; i < n_found; ++i) {
      if ((found[static_cast<std::size_t>(i)] - z).norm() <= 1e-7 * (1.0 + z.norm())) return true;
    }
    return false;
  }

  void accept(const Vec6& z) noexcept {
    if (seen(z)) return;
    if (n_found < static_cast<int>(found.size())) found[static_cast<std::size_t>(n_found++)] = z;
    Candidate c;
    if (!build_and_verify(bc, z, opt.verify_tolerance, c)) {
      failed_verification = true;
      return;
    }
    ++rep.extremals_found;
    if (!have_best || c.law.J < best.law.J) {
      best = c;
      have_best = true;
    }
  }

  // Multiple shooting from a whole-trajectory guess, then single shooting from its ε(0), p(0); true if both
  // converged.
  template <class Guess>
  bool try_trajectory(const Guess& guess, int segments) noexcept {
    ++rep.seeds_tried;
    ++rep.multiple_shooting_seeds;
    MsIterate x = ms_seed(bc, guess, segments);
    const Outcome o =
        ms_newton(bc, x, std::min(opt.max_newton_iterations, kMaxTrajectoryIterations), budget, rep.newton_iterations);
    note(o);
    if (o != Outcome::converged) return false;
    const NewtonResult r =
        newton(bc, x.z, opt.residual_tolerance, opt.max_newton_iterations, budget, rep.newton_iterations);
    note(r.outcome);
    if (r.outcome != Outcome::converged) return false;
    accept(r.z);
    return true;
  }

  // Newton from a seed; true if it converged (whatever the verification said).
  bool try_seed(const Vec6& seed) noexcept {
    ++rep.seeds_tried;
    const NewtonResult r =
        newton(bc, seed, opt.residual_tolerance, opt.max_newton_iterations, budget, rep.newton_iterations);
    note(r.outcome);
    if (r.outcome != Outcome::converged) return false;
    accept(r.z);
    return true;
  }

  // From rest-to-rest at Λ0 (the extremal z = 0) to the requested conditions, rotating by s·θ1 about the axis with
  // rates s·ω0, s·ωT; a secant predictor between steps.
  bool continuation(const Vec3& theta1) noexcept {
    ++rep.seeds_tried;
    const double angle = theta1.norm();
    const Vec3 axis = angle > 0.0 ? Vec3(theta1 / angle) : Vec3::UnitZ();
    double s = 0.0, s_prev = 0.0, ds = 0.25;
    Vec6 z = Vec6::Zero(), z_prev = Vec6::Zero();
    bool have_prev = false;
    for (int step = 0; step < opt.max_continuation_steps; ++step) {
      if (budget.exhausted()) {
        note(exhausted_outcome(budget));
        return false;
      }
      const double s_new = std::min(1.0, s + ds);
      const BoundaryConditions bs{bc.q0, s_new * bc.w0, bc.q0 * exp_unit(axis, s_new * angle), s_new * bc.wT};
      const Vec6 pred = have_prev ? Vec6(z + (s_new - s) / (s - s_prev) * (z - z_prev)) : z;
      const double tol = s_new < 1.0 ? 1e-8 : opt.residual_tolerance;
      ++rep.continuation_steps;
      const NewtonResult r = newton(bs, pred, tol, opt.max_newton_iterations, budget, rep.newton_iterations);
      if (r.outcome == Outcome::time_budget || (r.outcome == Outcome::iteration_limit && budget.out_of_steps)) {
        note(r.outcome);
        return false;
      }
      if (r.outcome == Outcome::converged) {
        z_prev = z;
        s_prev = s;
        z = r.z;
        s = s_new;
        have_prev = true;
        if (s >= 1.0) {
          accept(z);
          return true;
        }
        ds = std::min(0.5, 1.5 * ds);
      } else {
        ds *= 0.5;
        if (ds < 1.0 / 1024.0) return false;
      }
    }
    hit_iteration_limit = true;
    return false;
  }

  // Continuation in the boundary rates by multiple shooting: from rest to rest with the same end attitude about
  // θ1 (where the rotation-vector cubic is the exact extremal) to the requested rates, each step's Newton starting
  // from the last converged trajectory, extrapolated.
  bool ms_continuation(const Vec3& theta1, int segments) noexcept {
    ++rep.seeds_tried;
    ++rep.multiple_shooting_seeds;
    const BoundaryConditions rest{bc.q0, Vec3::Zero(), bc.qT, Vec3::Zero()};
    MsIterate x = ms_seed(rest, RotationVectorCubic(rest, theta1), segments), x_prev = x;
    double s = 0.0, s_prev = 0.0, ds = 0.25;
    bool have_prev = false;
    for (int step = 0; step < opt.max_continuation_steps; ++step) {
      if (budget.exhausted()) {
        note(exhausted_outcome(budget));
        return false;
      }
      const double s_new = std::min(1.0, s + ds);
      const BoundaryConditions bs{bc.q0, s_new * bc.w0, bc.qT, s_new * bc.wT};
      MsIterate trial = have_prev ? ms_add(x, ms_difference(x, x_prev), (s_new - s) / (s - s_prev)) : x;
      ms_scale(bs, trial);
      ++rep.continuation_steps;
      // A step that needs more than a few iterations is too long: halving it is cheaper than iterating on.
      const Outcome o = ms_newton(bs, trial, kMaxContinuationIterations, budget, rep.newton_iterations);
      if (o == Outcome::time_budget || (o == Outcome::iteration_limit && budget.out_of_steps)) {
        note(o);
        return false;
      }
      if (o == Outcome::converged) {
        x_prev = x;
        s_prev = s;
        x = trial;
        s = s_new;
        have_prev = true;
        if (s >= 1.0) {
          const NewtonResult r =
              newton(bc, x.z, opt.residual_tolerance, opt.max_newton_iterations, budget, rep.newton_iterations);
          note(r.outcome);
          if (r.outcome != Outcome::converged) return false;
          accept(r.z);
          return true;
        }
        ds = std::min(0.5, 1.5 * ds);
      } else {
        ds *= 0.5;
        if (ds < 1.0 / 1024.0) return false;
      }
    }
    hit_iteration_limit = true;
    return false;
  }
};

}  // namespace

ShootingResidual shooting_residual(const BoundaryConditions& bc, const Vec3& eps0, const Vec3& c) noexcept {
  Vec6 z;
  z << eps0, conj_sandwich(bc.q0, c);
  const Evaluation e = evaluate(bc, z, nullptr, true, kExact);
  ShootingResidual r;
  r.ok = e.ok;
  r.F = e.F;
  // z's second half is p(0) = Rᵀ c: chain rule to the inertial c.
  const Eigen::Matrix3d R = bc.q0.toRotationMatrix();
  r.dF.leftCols<3>() = e.dF.leftCols<3>();
  r.dF.rightCols<3>() = e.dF.rightCols<3>() * R.transpose();
  return r;
}

Result<ExtremalLaw> solve_optimal(const BoundaryConditions& bc, const OptimalOptions& opt, OptimalReport* report,
                                  const Result<ConicalLaw>* closed_form) noexcept {
  const auto guard = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::clamp(opt.time_budget_s, 0.0, 1e6)));
  Search search{.bc = bc,
                .opt = opt,
                .budget = Budget{.deadline = Clock::now() + guard, .steps_left = std::max(0L, opt.max_taylor_steps)}};
  const Rotation rot = relative_rotation(bc);
  const double rate = std::max(bc.w0.norm(), bc.wT.norm());
  const bool fast = rate > opt.multiple_shooting_rate;
  // About 2.6/|ω| of time per step at rounding level (see ms_scale); 64 rad/s of headroom over the boundary rates
  // and the rotation, which no extremal worth finding exceeds.
  search.budget.max_shoot_steps =
      std::min(kMaxShootSteps, 64 + static_cast<int>(std::ceil((64.0 + 8.0 * (rate + rot.phi)) / 2.6)));

  // The end attitude is reached by θ1 = (Φ + 2πk) e for any whole k: k = 0 is the short way, k = −1 the long way
  // round, other k add turns, which fast boundary rates can make the cheapest.
  std::array<Winding, kWindings> windings{};
  for (int k = -kWindings / 2; k <= kWindings / 2; ++k) {
    const Vec3 theta1 = (rot.phi + 2.0 * std::numbers::pi * k) * rot.axis;
    // Slow rates: the small-angle cubic's closed-form cost; fast ones: the cost of the exact-rate cubic.
    const double cost = fast ? RotationVectorCubic(bc, theta1).cost() : cubic_cost(bc.w0, bc.wT, theta1);
    windings[static_cast<std::size_t>(k + kWindings / 2)] = {theta1, cost, false};
  }
  std::sort(windings.begin(), windings.end(), [](const Winding& a, const Winding& b) { return a.cost < b.cost; });
  const double best_cost = windings[0].cost;
  int failed = 0;
  for (Winding& w : windings) {
    const bool competitive = w.cost <= opt.other_way_cost_ratio * best_cost + 1e-12;
    if (!competitive && (search.have_best || failed >= kMaxWindingFallbacks)) break;
    if (fast && !search.have_best && failed >= kMaxFastWindingFailures) break;
    w.tried = true;
    const bool converged =
        fast ? search.try_trajectory(RotationVectorCubic(bc, w.theta1), segments_for(std::max(rate, std::sqrt(w.cost))))
             : search.try_seed(cubic_seed(bc.w0, bc.wT, w.theta1));
    if (!converged) ++failed;
  }
  // The closed form: its trajectory is feasible and near-optimal, so the extremal next to it is at most as costly.
  // It is tried whenever it is cheaper than what was found (or nothing was): by single shooting from its ε(0) and
  // implied costate at slow rates, by multiple shooting from its whole trajectory at fast rates or when that fails.
  // It comes after the cubics, not before: as a point seed it is the worse of the two (bench_solver_targets' 1000
  // cases: initial residual median 2.2 against the short-way cubic's 1.2; Newton converges from it on 739 of the 858
  // cases that have it, from the cubic on all 1000, in a median 5 iterations against 4).
  if (opt.quasi_optimal_seed) {
    const Result<ConicalLaw> own = closed_form ? Result<ConicalLaw>(Error(ErrorCode::no_root, "given"))
                                               : solve_quasi_optimal(bc, QuasiOptimalOptions{});
    const Result<ConicalLaw>& law = closed_form ? *closed_form : own;
    // Cheaper by more than the rounding of J: where the closed form is itself the optimum (rates along the axis)
    // the extremal found has its J to ~1e-12, and seeding from it again would only find the same one.
    if (law.ok() && (!search.have_best || law->cost() < (1.0 - kSameCost) * search.best.law.J)) {
      bool done = false;
      if (!fast) {
        Vec6 z;
        done = quasi_seed(bc, law.value(), z) && search.try_seed(z) && search.best.law.J <= law->cost();
      }
      if (!done) search.try_trajectory(ConicalGuess{law.value()}, segments_for(2.0 * rate));
    }
  }
  // Nothing yet. Slow rates whose point seeds all failed get the whole-trajectory seeds first (they rarely fail);
  // then continuation from rest to rest at the cheapest two windings (in the rates by multiple shooting when they
  // are fast, in the whole boundary conditions by single shooting when they are slow); then multiple shooting from
  // the cubics that were not tried.
  for (int i = 0; i < 2 && !fast && !search.have_best && !search.budget.exhausted(); ++i) {
    Winding& w = windings[static_cast<std::size_t>(i)];
    search.try_trajectory(RotationVectorCubic(bc, w.theta1), segments_for(std::max(2.0 * rate, std::sqrt(w.cost))));
  }
  for (int i = 0; i < 2 && !search.have_best && !search.budget.exhausted(); ++i) {
    const Vec3& theta1 = windings[static_cast<std::size_t>(i)].theta1;
    if (fast) {
      search.ms_continuation(theta1, segments_for(std::max(rate, theta1.norm())));
    } else {
      search.continuation(theta1);
    }
  }
  for (const Winding& w : windings) {
    if (search.have_best || search.budget.exhausted()) break;
    if (!w.tried) search.try_trajectory(RotationVectorCubic(bc, w.theta1), kMaxSegments);
  }

  if (report) {
    *report = search.rep;
    report->taylor_steps = std::max(0L, opt.max_taylor_steps) - search.budget.steps_left;
    if (search.have_best) {
      report->residual = search.best.residual;
      report->first_integral_drift = search.best.drift;
    }
  }
  if (search.have_best) return search.best.law;
  const OptimalReport& r = search.rep;
  if (search.hit_time_budget) {
    return Error(ErrorCode::time_budget,
                 "optimal: wall-clock guard of %.3g s reached after %d Newton iterations (machine overloaded?)",
                 opt.time_budget_s, r.newton_iterations);
  }
  if (search.failed_verification) {
    return Error(ErrorCode::verification_failed,
                 "optimal: Newton converged but the extremal failed its own check (terminal residual or first "
                 "integral above %.1g)",
                 opt.verify_tolerance);
  }
  if (search.hit_iteration_limit) {
    return Error(ErrorCode::iteration_limit,
                 "optimal: work budget reached (%d seeds, %d Newton iterations, cap %d per seed, %ld Taylor steps)",
                 r.seeds_tried, r.newton_iterations, opt.max_newton_iterations, opt.max_taylor_steps);
  }
  return Error(ErrorCode::no_convergence, "optimal: shooting did not converge from %d seeds (%d Newton iterations)",
               r.seeds_tried, r.newton_iterations);
}

}  // namespace poinsot::solver
