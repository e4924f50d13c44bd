#include "poinsot/solver/optimal_torque.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "multiple_shooting.hpp"
#include "torque_taylor.hpp"

namespace poinsot::solver {
namespace {

namespace tt = torque_taylor;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using multiple_shooting::MsEvaluation;
using multiple_shooting::MsIterate;
using multiple_shooting::Vec13;
using Clock = std::chrono::steady_clock;

constexpr double kShootTolerance = 1e-16;
constexpr double kJacobianTolerance = 1e-10;
constexpr int kMaxShootSteps = 4000;
constexpr double kDivergence = 1e8;
constexpr int kMaxHalvings = 12;
constexpr double kSegmentTolerance = 1e-9;  // defects (max-norm) at which the polish by single shooting takes over
// A Taylor step carrying derivatives along a whole state (13 directions) costs about two carrying six (measured,
// 50–60 vs 23–35 µs): it is charged so to the work budget, which then bounds the time as before.
constexpr int kWholeStateStepCost = 2;
constexpr int kMaxTrajectoryIterations = 20;
// The direct seed's Newton run: those that converge take at most 15 iterations on 98 % of the anisotropic sweeps;
// beyond that multiple shooting is cheaper than iterating on.
constexpr int kMaxDirectIterations = 15;
constexpr int kMaxContinuationIterations = 6;
// The independent check: RK4 with Richardson extrapolation; 60 steps per radian of the peak rate leave its own
// error near 1e-12 on the paper's cases and the Shuttle-like turns, far below the 1e-9 it must certify.
constexpr double kCheckStepsPerRadian = 60.0;
constexpr int kCheckMinSteps = 128;
constexpr int kCheckMaxSteps = 40000;

enum class Outcome { converged, failed, iteration_limit, time_budget };

// The work budget of one call: Taylor steps of the shooting integrator (plain and dual alike), the deterministic
// stopping rule; the wall clock is only a guard against a starved machine.
struct Budget {
  Clock::time_point deadline;
  long steps_left = 0;
  long steps_spent = 0;
  // Steps one single-shooting integration may take (see solve_optimal_torque): a trial that needs more has reached
  // rates far beyond the manoeuvre's and is rejected like a non-finite one (the line search shortens the step).
  int max_shoot_steps = kMaxShootSteps;
  bool out_of_steps = false;
  bool out_of_time = false;
  void spend(int steps) noexcept {
    steps_left -= steps;
    steps_spent += steps;
    if (steps_left <= 0) out_of_steps = true;
  }
  [[nodiscard]] bool exhausted() noexcept {
    if (!out_of_steps && !out_of_time && Clock::now() > deadline) out_of_time = true;
    return out_of_steps || out_of_time;
  }
  [[nodiscard]] Outcome outcome() const noexcept {
    return out_of_time ? Outcome::time_budget : Outcome::iteration_limit;
  }
};

struct Evaluation {
  bool ok = false;
  Vec6 F = Vec6::Zero();
  Mat6 dF = Mat6::Zero();
  double norm = std::numeric_limits<double>::infinity();
};

// Residuals at z = (M(0), μ(0)): the trajectory to t = 1 at rounding level (plain doubles).
Evaluation residuals(const BoundaryConditions& bc, const tt::Body& body, const Vec6& z, Budget& budget) noexcept {
  tt::State<double> x{bc.q0.w(), bc.q0.x(), bc.q0.y(), bc.q0.z(), bc.w0.x(), bc.w0.y(), bc.w0.z(),
                      z[0],      z[1],      z[2],      z[3],      z[4],      z[5],      0.0};
  tt::Work<double> work;  // NOLINT(cppcoreguidelines-pro-type-member-init): each coefficient is written before use
  Evaluation e;
  int steps = 0;
  e.ok = tt::integrate<double, false>(body, x, 1.0, kShootTolerance, budget.max_shoot_steps, work, &steps);
  budget.spend(steps);
  const Quat q1{x[tt::kQ], x[tt::kQ + 1], x[tt::kQ + 2], x[tt::kQ + 3]};
  e.F.head<3>() = vect(q1 * bc.qT.conjugate());
  e.F.tail<3>() = Vec3{x[tt::kW], x[tt::kW + 1], x[tt::kW + 2]} - bc.wT;
  e.ok = e.ok && e.F.allFinite();
  if (e.ok) e.norm = e.F.lpNorm<Eigen::Infinity>();
  return e;
}

// The Jacobian of the residuals: the six derivatives carried through the Taylor steps (forward mode), at a looser
// tolerance than the residuals, which only slows Newton's last step by a factor near 1 + 1e-10.
bool jacobian(const BoundaryConditions& bc, const tt::Body& body, const Vec6& z, Mat6& dF, Budget& budget) noexcept {
  using tt::Dual;
  tt::State<Dual> x{};
  const double init[tt::kDim] = {bc.q0.w(), bc.q0.x(), bc.q0.y(), bc.q0.z(), bc.w0.x(), bc.w0.y(), bc.w0.z(),
                                 z[0],      z[1],      z[2],      z[3],      z[4],      z[5],      0.0};
  for (int i = 0; i < tt::kDim; ++i) x[static_cast<std::size_t>(i)].v = init[i];
  for (int i = 0; i < 6; ++i) x[static_cast<std::size_t>(tt::kM + i)].d[static_cast<std::size_t>(i)] = 1.0;
  tt::Work<Dual> work;  // NOLINT(cppcoreguidelines-pro-type-member-init): each coefficient is written before use
  int steps = 0;
  const bool ok = tt::integrate<Dual, false>(body, x, 1.0, kJacobianTolerance, budget.max_shoot_steps, work, &steps);
  budget.spend(steps);
  if (!ok) return false;
  // vect(Λ(1) ∘ Λ̃T) is linear in Λ(1): its derivative is the same map applied to δΛ(1).
  const double b0 = bc.qT.w();
  const Vec3 b{-bc.qT.x(), -bc.qT.y(), -bc.qT.z()};
  auto attitude = [&](double a0, const Vec3& a) -> Vec3 { return a0 * b + b0 * a + a.cross(b); };
  for (std::size_t m = 0; m < 6; ++m) {
    const Vec3 dq{x[tt::kQ + 1].d[m], x[tt::kQ + 2].d[m], x[tt::kQ + 3].d[m]};
    dF.col(static_cast<Eigen::Index>(m)).head<3>() = attitude(x[tt::kQ].d[m], dq);
    dF.col(static_cast<Eigen::Index>(m)).tail<3>() = Vec3{x[tt::kW].d[m], x[tt::kW + 1].d[m], x[tt::kW + 2].d[m]};
  }
  return dF.allFinite();
}

struct NewtonResult {
  Outcome outcome = Outcome::failed;
  Vec6 z = Vec6::Zero();
  double residual = std::numeric_limits<double>::infinity();
};

NewtonResult newton(const BoundaryConditions& bc, const tt::Body& body, const Vec6& seed, double tolerance,
                    int max_iterations, Budget& budget, int& iterations) noexcept {
  NewtonResult r;
  r.z = seed;
  Evaluation e = residuals(bc, body, r.z, budget);
  if (!e.ok) return r;
  for (int it = 0;; ++it) {
    r.residual = e.norm;
    if (e.norm <= tolerance) {
      r.outcome = Outcome::converged;
      return r;
    }
    if (it >= max_iterations) {
      r.outcome = Outcome::iteration_limit;
      return r;
    }
    if (budget.exhausted()) {
      r.outcome = budget.outcome();
      return r;
    }
    ++iterations;
    if (!jacobian(bc, body, r.z, e.dF, budget)) return r;
    const Eigen::FullPivLU<Mat6> lu(e.dF);
    if (!lu.isInvertible()) return r;
    const Vec6 dz = -lu.solve(e.F);
    if (!dz.allFinite()) return r;
    double lambda = 1.0;
    Evaluation trial;
    bool accepted = false;
    for (int h = 0; h <= kMaxHalvings; ++h, lambda *= 0.5) {
      if (h > 0 && budget.exhausted()) {
        r.outcome = budget.outcome();
        return r;
      }
      trial = residuals(bc, body, r.z + lambda * dz, budget);
      if (trial.ok && trial.F.squaredNorm() < (1.0 - 1e-4 * lambda) * e.F.squaredNorm()) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      if (e.norm <= 100.0 * tolerance) r.outcome = Outcome::converged;
      return r;
    }
    r.z += lambda * dz;
    if (!(r.z.norm() < kDivergence)) return r;
    e = trial;
  }
}

// The dynamic state (Λ, ω, M, μ) that flying a kinematic extremal's state (Λ, ω, ε, ε' = −p/4 with
// p = vect(Λ̃ ∘ c ∘ Λ)) with inertia I implies: M = Iε + ω × Iω, and μ from M' = Iε' + ε × Iω + ω × Iε through the
// costate equation M' = I⁻¹((Iω) × M) − ω × M − ½ I⁻¹μ. Exact for I = k·E; elsewhere only the kinematic optimum's
// torque history, which is feasible but not an extremal.
Vec13 dynamic_state(const KinematicState& s, const Vec3& c_kin, const Mat3& I) noexcept {
  const Vec3 deps = -0.25 * conj_sandwich(s.q, c_kin);
  const Vec3 M = I * s.eps + s.w.cross(I * s.w);
  const Vec3 dM = I * deps + s.eps.cross(I * s.w) + s.w.cross(I * s.eps);
  const Vec3 mu = 2.0 * ((I * s.w).cross(M) - I * (s.w.cross(M) + dM));
  Vec13 x;
  x << s.q.w(), s.q.x(), s.q.y(), s.q.z(), s.w, M, mu;
  return x;
}

// The dynamic costates at t = 0 of the kinematic extremal (M(0), μ(0)).
Vec6 kinematic_seed(const BoundaryConditions& bc, const ExtremalLaw& kin, const Mat3& I) noexcept {
  return dynamic_state(KinematicState{bc.q0, bc.w0, kin.eps0}, kin.c, I).tail<6>();
}

// ---- Multiple shooting (multiple_shooting.hpp) ------------------------------------------------------------------
// Far from a sphere, or at fast rates, one integration over the whole manoeuvre is a strongly nonlinear map of
// M(0), μ(0), and Newton from the kinematic costates wanders to dearer extremals or runs out of work. Seeded instead
// with the kinematic optimum's whole trajectory (its Λ, ω at every node and the torque and costate it implies,
// dynamic_state), each segment only corrects a short stretch of a feasible profile, and Newton stays near it. The
// converged M(0), μ(0) are then polished by single shooting (the result is a single-shooting extremal, verified
// as every other).

template <int D>
bool integrate_segment(const tt::Body& body, const Vec13& start, double span, int max_steps, Budget& budget, Vec13& end,
                       Eigen::Matrix<double, 13, D>& G) noexcept {
  using S = tt::DualN<D>;
  tt::State<S> x{};
  for (int i = 0; i < 13; ++i) x[static_cast<std::size_t>(i)].v = start[i];
  // D = 13: identity on the whole state; D = 6: the first segment's unknowns M(0), μ(0).
  for (int m = 0; m < D; ++m) {
    x[static_cast<std::size_t>(D == 13 ? m : tt::kM + m)].d[static_cast<std::size_t>(m)] = 1.0;
  }
  tt::Work<S> work;  // NOLINT(cppcoreguidelines-pro-type-member-init): each coefficient is written before use
  int steps = 0;
  const bool ok = tt::integrate<S, false>(body, x, span, kShootTolerance, max_steps, work, &steps);
  budget.spend(D == 13 ? kWholeStateStepCost * steps : steps);
  if (!ok) return false;
  for (int i = 0; i < 13; ++i) {
    const auto is = static_cast<std::size_t>(i);
    end[i] = x[is].v;
    for (int m = 0; m < D; ++m) G(i, m) = x[is].d[static_cast<std::size_t>(m)];
  }
  return end.allFinite() && G.allFinite();
}

MsEvaluation evaluate_segments(const BoundaryConditions& bc, const tt::Body& body, const MsIterate& it,
                               Budget& budget) noexcept {
  MsEvaluation e;
  const double span = 1.0 / it.n;
  Vec13 start0;
  start0 << bc.q0.w(), bc.q0.x(), bc.q0.y(), bc.q0.z(), bc.w0, it.z;
  Vec13 end;
  if (!integrate_segment<6>(body, start0, span, it.max_steps, budget, end, e.G0)) return e;
  double merit = 0.0, norm = 0.0;
  for (int k = 1; k < it.n; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    e.defect[ks - 1] = end - it.start[ks];
    merit += e.defect[ks - 1].cwiseProduct(it.weight).squaredNorm();
    norm = std::max(norm, e.defect[ks - 1].lpNorm<Eigen::Infinity>());
    if (!integrate_segment<13>(body, it.start[ks], span, it.max_steps, budget, end, e.G[ks])) return e;
  }
  ms_close(bc, it, end, merit, norm, e);
  return e;
}

// The largest body rate on the kinematic optimum's knots (rad per manoeuvre time).
double peak_rate(const ExtremalLaw& kin) noexcept {
  double peak = 0.0;
  for (const ExtremalState& k : kin.knots) peak = std::max(peak, k.w.norm());
  return peak;
}

// Segments for the kinematic trajectory: at least 8, and about 0.2 rad of its peak rate each up to 16. Far fewer
// (the kinematic solver's 1.5 rad each) converged in 2–5 % fewer cases of the anisotropic sweeps (docs/dynamics.md);
// more than 8 changed little.
int trajectory_segments(const ExtremalLaw& kin) noexcept {
  return std::clamp(static_cast<int>(std::ceil(5.0 * peak_rate(kin))), 8, multiple_shooting::kMaxSegments);
}

// The kinematic optimum's trajectory as the multiple-shooting iterate for inertia I, n segments. With
// `constant_costate`, μ at every node is vect(Λ̃ ∘ c ∘ Λ) with c the mean over the path of the inertial costate
// vect(Λ ∘ μ ∘ Λ̃) that dynamic_state implies (an extremal holds it constant; one point of a non-extremal does not
// say which): the defects are then in the torque's equation only, and Newton converged from it in 82 instead of 78 of
// the 85 ISS-sweep cases that reach it. Without it (on the sphere, where dynamic_state is exact) the nodes are the
// kinematic extremal itself.
MsIterate trajectory_seed(const BoundaryConditions& bc, const ExtremalLaw& kin, const Mat3& I, int n,
                          bool constant_costate) noexcept {
  MsIterate x;
  x.n = n;
  x.z = kinematic_seed(bc, kin, I);
  for (int k = 1; k < n; ++k) {
    x.start[static_cast<std::size_t>(k)] = dynamic_state(kin.at(static_cast<double>(k) / n), kin.c, I);
  }
  if (constant_costate) {
    constexpr int kSamples = 16;
    Vec3 c = Vec3::Zero();
    for (int i = 0; i < kSamples; ++i) {
      const KinematicState s = kin.at((i + 0.5) / kSamples);
      c += sandwich(s.q, Vec3(dynamic_state(s, kin.c, I).tail<3>()));
    }
    c /= kSamples;
    x.z.tail<3>() = conj_sandwich(bc.q0, c);
    for (int k = 1; k < n; ++k) {
      Vec13& node = x.start[static_cast<std::size_t>(k)];
      node.tail<3>() = conj_sandwich(Quat{node[0], node[1], node[2], node[3]}, c);
    }
  }
  ms_scale(bc, x);
  return x;
}

// ∫|Iε + ω × Iω|² of a kinematic extremal (8-node Gauss–Legendre per knot interval).
double torque_cost_of(const ExtremalLaw& law, const Mat3& I) noexcept {
  constexpr std::array<double, 4> x{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  constexpr std::array<double, 4> w{0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  constexpr double h = 1.0 / (ExtremalLaw::kKnots - 1);
  double J = 0.0;
  for (int k = 0; k + 1 < ExtremalLaw::kKnots; ++k) {
    const double mid = (k + 0.5) * h;
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (double sign : {-1.0, 1.0}) {
        const KinematicState s = law.at(mid + sign * 0.5 * h * x[i]);
        J += 0.5 * h * w[i] * (I * s.eps + s.w.cross(I * s.w)).squaredNorm();
      }
    }
  }
  return J;
}

struct Search {
  TorqueLaw best{};
  std::array<Vec6, 8> found{};
  const BoundaryConditions& bc;
  const OptimalTorqueOptions& opt;
  Mat3 inertia;
  Budget budget;
  OptimalTorqueReport rep{};
  int n_found = 0;
  bool have_best = false;
  bool hit_iteration_limit = false;
  bool failed_verification = false;
  double best_check = 0.0;
  double best_residual = 0.0;

  void note(Outcome o) noexcept {
    if (o == Outcome::iteration_limit) hit_iteration_limit = true;
  }
  // The whole call's budget is gone (not only one Newton run's iterations): every search stops.
  [[nodiscard]] bool stopped(Outcome o) const noexcept {
    return o == Outcome::time_budget || (o == Outcome::iteration_limit && budget.out_of_steps);
  }

  bool seen(const Vec6& z) const noexcept {
    for (int i = 0; i < n_found; ++i) {
      if ((found[static_cast<std::size_t>(i)] - z).norm() <= 1e-7 * (1.0 + z.norm())) return true;
    }
    return false;
  }

  void accept(const Vec6& z, double residual) noexcept {
    if (seen(z)) return;
    if (n_found < static_cast<int>(found.size())) found[static_cast<std::size_t>(n_found++)] = z;
    TorqueLaw law;
    law.q0 = bc.q0;
    law.w0 = bc.w0;
    law.M0 = z.head<3>();
    law.c = sandwich(bc.q0, z.tail<3>());
    law.inertia = inertia;
    if (!law.build()) {
      failed_verification = true;
      return;
    }
    const DynamicCheck check = check_dynamics(law, bc);
    if (!(check.max() <= opt.verify_tolerance)) {
      failed_verification = true;
      return;
    }
    ++rep.extremals_found;
    if (!have_best || law.J < best.J) {
      best = law;
      have_best = true;
      best_check = check.max();
      best_residual = residual;
    }
  }

  bool try_seed(const tt::Body& body, const Vec6& seed, int max_iterations = -1) noexcept {
    ++rep.seeds_tried;
    const NewtonResult r =
        newton(bc, body, seed, opt.residual_tolerance, max_iterations < 0 ? opt.max_newton_iterations : max_iterations,
               budget, rep.newton_iterations);
    note(r.outcome);
    if (r.outcome != Outcome::converged) return false;
    accept(r.z, r.residual);
    return true;
  }

  // Multiple shooting from the kinematic optimum's whole trajectory, then single shooting from its M(0), μ(0); true
  // if both converged.
  bool try_trajectory(const tt::Body& body, const ExtremalLaw& kin, int segments) noexcept {
    ++rep.seeds_tried;
    ++rep.multiple_shooting_seeds;
    MsIterate x = trajectory_seed(bc, kin, body.I, segments, true);
    const multiple_shooting::MsOutcome o = multiple_shooting::ms_newton(
        [&](const MsIterate& y) { return evaluate_segments(bc, body, y, budget); }, [&] { return budget.exhausted(); },
        x, kSegmentTolerance, std::min(opt.max_newton_iterations, kMaxTrajectoryIterations), rep.newton_iterations);
    if (o == multiple_shooting::MsOutcome::exhausted) note(budget.outcome());
    if (o == multiple_shooting::MsOutcome::iteration_limit) hit_iteration_limit = true;
    if (o != multiple_shooting::MsOutcome::converged) return false;
    return try_seed(body, x.z);
  }

  // Continuation in the inertia by multiple shooting: from the sphere of the same trace, where the kinematic
  // trajectory is the extremal, to the requested inertia, each step's Newton starting from the last converged
  // trajectory, extrapolated; then single shooting from its M(0), μ(0).
  bool ms_homotopy(const ExtremalLaw& kin, int segments) noexcept {
    ++rep.seeds_tried;
    ++rep.multiple_shooting_seeds;
    const Mat3 sphere = Mat3::Identity() * (inertia.trace() / 3.0);
    MsIterate x = trajectory_seed(bc, kin, sphere, segments, false), x_prev = x;
    double s = 0.0, s_prev = 0.0, ds = 0.25;
    bool have_prev = false;
    for (int step = 0; step < opt.max_continuation_steps; ++step) {
      if (budget.exhausted()) {
        note(budget.outcome());
        return false;
      }
      const double s_new = std::min(1.0, s + ds);
      const Mat3 I = (1.0 - s_new) * sphere + s_new * inertia;
      const tt::Body b{I, I.inverse()};
      MsIterate trial = have_prev ? ms_add(x, ms_difference(x, x_prev), (s_new - s) / (s - s_prev)) : x;
      ms_scale(bc, trial);
      ++rep.continuation_steps;
      // A step that needs more than a few iterations is too long: halving it is cheaper than iterating on.
      const multiple_shooting::MsOutcome o = multiple_shooting::ms_newton(
          [&](const MsIterate& y) { return evaluate_segments(bc, b, y, budget); }, [&] { return budget.exhausted(); },
          trial, kSegmentTolerance, kMaxContinuationIterations, rep.newton_iterations);
      if (o == multiple_shooting::MsOutcome::exhausted) {
        note(budget.outcome());
        return false;
      }
      if (o == multiple_shooting::MsOutcome::converged) {
        x_prev = x;
        s_prev = s;
        x = trial;
        s = s_new;
        have_prev = true;
        if (s >= 1.0) return try_seed(tt::Body{inertia, inertia.inverse()}, x.z);
        ds = std::min(0.5, 1.5 * ds);
      } else {
        ds *= 0.5;
        if (ds < 1.0 / 1024.0) return false;
      }
    }
    hit_iteration_limit = true;
    return false;
  }

  // From rest to rest at Λ0 (z = 0 is its extremal: no torque, no motion) to the requested conditions, with the
  // requested inertia throughout: rotation s·θ1 about the axis θ1 of Λ̃0 ∘ ΛT, rates s·ω0, s·ωT.
  bool bc_continuation(const tt::Body& body, const Vec3& theta1) noexcept {
    ++rep.seeds_tried;
    const double angle = theta1.norm();
    const Vec3 axis = angle > 0.0 ? Vec3(theta1 / angle) : Vec3::UnitZ();
    double s = 0.0, s_prev = 0.0, ds = 0.25;
    Vec6 z = Vec6::Zero(), z_prev = Vec6::Zero();
    bool have_prev = false;
    for (int step = 0; step < opt.max_continuation_steps; ++step) {
      if (budget.exhausted()) {
        note(budget.outcome());
        return false;
      }
      const double s_new = std::min(1.0, s + ds);
      const BoundaryConditions bs{bc.q0, s_new * bc.w0, bc.q0 * exp_unit(axis, s_new * angle), s_new * bc.wT};
      const Vec6 pred = have_prev ? Vec6(z + (s_new - s) / (s - s_prev) * (z - z_prev)) : z;
      const double tol = s_new < 1.0 ? 1e-8 : opt.residual_tolerance;
      ++rep.continuation_steps;
      const NewtonResult r = newton(bs, body, pred, tol, opt.max_newton_iterations, budget, rep.newton_iterations);
      if (stopped(r.outcome)) {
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
          accept(z, r.residual);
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

  // From the sphere of the same trace (where the kinematic seed is exact) to the requested inertia.
  bool homotopy(const Vec6& seed_sphere) noexcept {
    ++rep.seeds_tried;
    const Mat3 sphere = Mat3::Identity() * (inertia.trace() / 3.0);
    double s = 0.0, s_prev = 0.0, ds = 0.25;
    Vec6 z = seed_sphere, z_prev = seed_sphere;
    bool have_prev = false;
    // s = 0 first, so that the kinematic extremal is polished on the sphere.
    {
      const tt::Body b0{sphere, sphere.inverse()};
      const NewtonResult r = newton(bc, b0, z, 1e-10, opt.max_newton_iterations, budget, rep.newton_iterations);
      if (r.outcome != Outcome::converged) {
        note(r.outcome);
        return false;
      }
      z = z_prev = r.z;
    }
    for (int step = 0; step < opt.max_continuation_steps; ++step) {
      if (budget.exhausted()) {
        note(budget.outcome());
        return false;
      }
      const double s_new = std::min(1.0, s + ds);
      const Mat3 I = (1.0 - s_new) * sphere + s_new * inertia;
      const tt::Body body{I, I.inverse()};
      const Vec6 pred = have_prev ? Vec6(z + (s_new - s) / (s - s_prev) * (z - z_prev)) : z;
      const double tol = s_new < 1.0 ? 1e-8 : opt.residual_tolerance;
      ++rep.continuation_steps;
      const NewtonResult r = newton(bc, body, pred, tol, opt.max_newton_iterations, budget, rep.newton_iterations);
      if (stopped(r.outcome)) {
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
          accept(z, r.residual);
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

double DynamicCheck::max() const noexcept {
  return std::max({attitude, wT, w0});
}

DynamicCheck check_dynamics(const TorqueLaw& law, const BoundaryConditions& bc) noexcept {
  DynamicCheck r;
  double peak = 0.0;
  for (const TorqueState& s : law.knots) peak = std::max(peak, s.w.norm());
  const double wanted = std::ceil(kCheckStepsPerRadian * std::max(1.0, peak));
  int n =
      static_cast<int>(std::clamp(wanted, static_cast<double>(kCheckMinSteps), static_cast<double>(kCheckMaxSteps)));
  n += n % 2;
  const double h = 1.0 / n;
  const Mat3& I = law.inertia;
  const Mat3 Iinv = I.inverse();
  struct X {
    Eigen::Vector4d q;  // w, x, y, z
    Vec3 w;
  };
  auto rate = [&](const X& x, const Vec3& M) {
    const Quat q{x.q[0], x.q[1], x.q[2], x.q[3]};
    return X{kinematics_rate(q, x.w), euler_rate(I, Iinv, x.w, M)};
  };
  auto add = [](const X& x, const X& d, double s) { return X{x.q + s * d.q, x.w + s * d.w}; };
  auto rk4 = [&](X& x, const Vec3& M0, const Vec3& Mm, const Vec3& M1, double step) {
    const X k1 = rate(x, M0);
    const X k2 = rate(add(x, k1, 0.5 * step), Mm);
    const X k3 = rate(add(x, k2, 0.5 * step), Mm);
    const X k4 = rate(add(x, k3, step), M1);
    x.q += step / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
    x.w += step / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
  };
  // A fine run (step h) and a coarse one (step 2h) in lockstep: the coarse run's nodes are fine-grid points, so
  // the torque is evaluated once per node; Richardson's (16 x_h − x_2h)/15 removes the h⁴ term.
  const X start{Eigen::Vector4d{bc.q0.w(), bc.q0.x(), bc.q0.y(), bc.q0.z()}, bc.w0};
  X fine = start, coarse = start;
  Vec3 M_prev = law.state(0.0).M;
  Vec3 M_coarse_start = M_prev;
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    const Vec3 M_mid = law.state(t + 0.5 * h).M;
    const Vec3 M_next = law.state(i + 1 == n ? 1.0 : t + h).M;
    rk4(fine, M_prev, M_mid, M_next, h);
    if (i % 2 == 1) {
      rk4(coarse, M_coarse_start, M_prev, M_next, 2.0 * h);
      M_coarse_start = M_next;
    }
    M_prev = M_next;
  }
  const X x{fine.q + (fine.q - coarse.q) / 15.0, fine.w + (fine.w - coarse.w) / 15.0};
  r.steps = n;
  const Quat q1 = Quat{x.q[0], x.q[1], x.q[2], x.q[3]}.normalized();
  r.attitude = attitude_residual(q1, bc.qT);
  r.wT = (x.w - bc.wT).norm();
  r.w0 = (law.knots[0].w - bc.w0).norm();
  if (!std::isfinite(r.attitude) || !std::isfinite(r.wT) || !std::isfinite(r.w0)) {
    r.attitude = r.wT = r.w0 = std::numeric_limits<double>::infinity();
  }
  return r;
}

Result<TorqueLaw> solve_optimal_torque(const BoundaryConditions& bc, const Mat3& inertia_nd,
                                       const OptimalTorqueOptions& opt, OptimalTorqueReport* report) noexcept {
  if (!inertia_nd.allFinite() || Eigen::LLT<Mat3>(inertia_nd).info() != Eigen::Success) {
    return Error(ErrorCode::bad_inertia, "optimal_torque: the inertia is not symmetric positive definite");
  }
  const Mat3 I = 0.5 * (inertia_nd + inertia_nd.transpose());
  const Mat3 Iinv = I.inverse();
  const auto guard = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::clamp(opt.time_budget_s, 0.0, 1e6)));
  const Clock::time_point deadline = Clock::now() + guard;

  OptimalOptions kopt = opt.kinematic;
  kopt.time_budget_s = std::min(kopt.time_budget_s, opt.time_budget_s);
  const Result<ExtremalLaw> kin = solve_optimal(bc, kopt);
  if (!kin.ok()) {
    return Error(kin.error().code(), "optimal_torque: the kinematic seed failed: %.140s", kin.error().message().data());
  }

  Search search{.bc = bc,
                .opt = opt,
                .inertia = I,
                .budget = Budget{.deadline = deadline, .steps_left = std::max(0L, opt.max_taylor_steps)}};
  // About 2.6/|ω| of time per step at rounding level; a single-shooting trial reaching eight times the kinematic
  // optimum's peak rate (plus 64 rad of headroom) has left the neighbourhood worth searching and is rejected like a
  // non-finite one. Without this cap a failing seed spent up to 4000 steps a trial (most of the work of the cases
  // that failed before multiple shooting).
  search.budget.max_shoot_steps =
      std::min(kMaxShootSteps, 64 + static_cast<int>(std::ceil((64.0 + 8.0 * peak_rate(kin.value())) / 2.6)));
  const tt::Body body{I, Iinv};
  search.try_seed(body, kinematic_seed(bc, kin.value(), I), std::min(opt.max_newton_iterations, kMaxDirectIterations));

  // The kinematic optimum flown by this body is a feasible profile: an extremal costing more is not the minimum,
  // and far from a sphere the kinematic costates can lead Newton there. Then multiple shooting from the kinematic
  // trajectory, and the inertia homotopy, are tried too.
  const double kinematic_cost = torque_cost_of(kin.value(), I);
  auto unsolved = [&] { return !search.have_best || search.best.J > kinematic_cost * (1.0 + 1e-9); };
  if (unsolved()) search.try_trajectory(body, kin.value(), trajectory_segments(kin.value()));
  if (unsolved()) search.ms_homotopy(kin.value(), trajectory_segments(kin.value()));
  if (unsolved()) {
    const Mat3 sphere = Mat3::Identity() * (I.trace() / 3.0);
    search.homotopy(kinematic_seed(bc, kin.value(), sphere));
  }
  // Last resort: continuation in the boundary conditions, the short way and the long way round.
  for (int way = 0; way < 2 && unsolved(); ++way) {
    Quat rel = bc.q0.conjugate() * bc.qT;
    if (rel.w() < 0.0) rel.coeffs() = -rel.coeffs();
    const double sn = rel.vec().norm();
    const Vec3 axis = sn > 1e-12 ? Vec3(rel.vec() / sn) : Vec3::UnitZ();
    const double phi = 2.0 * std::atan2(sn, rel.w());
    search.bc_continuation(body, (way == 0 ? phi : phi - 2.0 * std::numbers::pi) * axis);
  }
  if (report) {
    *report = search.rep;
    report->kinematic_torque_cost = kinematic_cost;
    report->residual = search.best_residual;
    report->check_residual = search.best_check;
    report->taylor_steps = search.budget.steps_spent;
  }
  if (search.have_best && search.best.J <= kinematic_cost * (1.0 + 1e-9)) return search.best;
  if (search.have_best) {
    // A verified extremal, but not the minimum: returning it as the optimum would be wrong.
    return Error(ErrorCode::no_convergence,
                 "optimal_torque: only extremals costlier than the kinematic optimum flown by this body were found "
                 "(%.6g vs %.6g, dimensionless); auto returns the cheaper profile",
                 search.best.J, kinematic_cost);
  }
  const OptimalTorqueReport& r = search.rep;
  if (search.budget.out_of_time) {
    return Error(ErrorCode::time_budget,
                 "optimal_torque: the %.3g s wall-clock guard expired after %d Newton iterations (machine starved?)",
                 opt.time_budget_s, r.newton_iterations);
  }
  if (search.budget.out_of_steps) {
    return Error(ErrorCode::iteration_limit,
                 "optimal_torque: work budget of %ld Taylor steps spent (%d seeds, %d Newton iterations)",
                 opt.max_taylor_steps, r.seeds_tried, r.newton_iterations);
  }
  if (search.failed_verification) {
    return Error(ErrorCode::verification_failed,
                 "optimal_torque: an extremal was found but failed the independent Euler-equation check");
  }
  if (search.hit_iteration_limit) {
    return Error(ErrorCode::iteration_limit, "optimal_torque: no convergence within %d Newton iterations per seed",
                 opt.max_newton_iterations);
  }
  return Error(ErrorCode::no_convergence, "optimal_torque: Newton did not converge from %d seeds (%d iterations)",
               r.seeds_tried, r.newton_iterations);
}

}  // namespace poinsot::solver
