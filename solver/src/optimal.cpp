#include "poinsot/solver/optimal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/LU>

#include "extremal_taylor.hpp"
#include "poinsot/solver/quasi_optimal.hpp"

namespace poinsot::solver {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Clock = std::chrono::steady_clock;

constexpr double kShootTolerance = 1e-16;  // series cut at rounding level: residuals exact to ~1e-15
constexpr int kMaxShootSteps = 4000;       // far above what any validated manoeuvre needs (a few dozen)
constexpr double kDivergence = 1e8;        // |unknowns| beyond this: the seed has run away
constexpr int kMaxHalvings = 12;           // line search

// ---- Shooting -------------------------------------------------------------------------------------------------

struct Evaluation {
  bool ok = false;
  Vec6 F = Vec6::Zero();
  Mat6 dF = Mat6::Zero();
  double norm = std::numeric_limits<double>::infinity();
};

// Integrates from the unknowns z = (ε(0), p(0)) (body axes at t = 0) to t = 1 with the variational equations and
// forms the six residuals and their Jacobian.
Evaluation evaluate(const BoundaryConditions& bc, const Vec6& z) noexcept {
  using namespace taylor;
  const Quat& q = bc.q0;
  State<double> x{q.w(), q.x(), q.y(), q.z(), bc.w0.x(), bc.w0.y(), bc.w0.z(), z[0], z[1], z[2], z[3], z[4], z[5], 0.0};
  VarState dx{};
  for (int i = 0; i < 3; ++i) {
    dx[static_cast<std::size_t>(kE + i)][static_cast<std::size_t>(i)] = 1.0;
    dx[static_cast<std::size_t>(kP + i)][static_cast<std::size_t>(3 + i)] = 1.0;
  }
  Series<double> series;
  VarSeries vseries;
  Evaluation e;
  e.ok = integrate_with_variations(x, dx, 1.0, kShootTolerance, kMaxShootSteps, series, vseries);
  // vect(Λ(1) ∘ Λ̃T) = a0 b + b0 a + a × b with a = Λ(1), b = vect(Λ̃T) = −vect(ΛT), b0 = scal(ΛT): linear in Λ(1),
  // so its Jacobian is the same map applied to δΛ(1).
  const double b0 = bc.qT.w();
  const Vec3 b{-bc.qT.x(), -bc.qT.y(), -bc.qT.z()};
  auto attitude = [&](double a0, const Vec3& a) -> Vec3 { return a0 * b + b0 * a + a.cross(b); };
  e.F.head<3>() = attitude(x[kQ], Vec3{x[kQ + 1], x[kQ + 2], x[kQ + 3]});
  e.F.tail<3>() = Vec3{x[kW], x[kW + 1], x[kW + 2]} - bc.wT;
  for (std::size_t m = 0; m < kDirs; ++m) {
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

struct Budget {
  Clock::time_point deadline;
  [[nodiscard]] bool exhausted() const noexcept { return Clock::now() > deadline; }
};

struct NewtonResult {
  Outcome outcome = Outcome::failed;
  Vec6 z = Vec6::Zero();
  double residual = std::numeric_limits<double>::infinity();
};

NewtonResult newton(const BoundaryConditions& bc, const Vec6& seed, double tolerance, int max_iterations,
                    const Budget& budget, int& iterations) noexcept {
  NewtonResult r;
  r.z = seed;
  Evaluation e = evaluate(bc, r.z);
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
      r.outcome = Outcome::time_budget;
      return r;
    }
    ++iterations;
    const Eigen::FullPivLU<Mat6> lu(e.dF);
    if (!lu.isInvertible()) return r;
    const Vec6 dz = -lu.solve(e.F);
    if (!dz.allFinite()) return r;
    // Backtracking on the max-norm: full Newton steps near the root, shorter ones when a seed is far off.
    double lambda = 1.0;
    Evaluation trial;
    bool accepted = false;
    for (int h = 0; h <= kMaxHalvings; ++h, lambda *= 0.5) {
      // Far from a root one trial can integrate thousands of steps: the budget is checked per trial.
      if (h > 0 && budget.exhausted()) {
        r.outcome = Outcome::time_budget;
        return r;
      }
      trial = evaluate(bc, r.z + lambda * dz);
      if (trial.ok && trial.F.squaredNorm() < (1.0 - 1e-4 * lambda) * e.F.squaredNorm()) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      // At rounding level the residual cannot decrease any more: accept what is there if it is close enough.
      if (e.norm <= 100.0 * tolerance) r.outcome = Outcome::converged;
      return r;
    }
    r.z += lambda * dz;
    if (!(r.z.norm() < kDivergence)) return r;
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
bool quasi_seed(const BoundaryConditions& bc, Vec6& z, double& J) noexcept {
  QuasiOptimalOptions qo;
  const Result<ConicalLaw> law = solve_quasi_optimal(bc, qo);
  if (!law.ok()) return false;
  J = law->cost();
  constexpr int kSamples = 16;
  constexpr double h = 1e-4;
  Vec3 c = Vec3::Zero();
  for (int i = 0; i < kSamples; ++i) {
    const double t = (i + 0.5) / kSamples;
    const KinematicState s = law->at(t);
    const Vec3 deps = (law->at(t + h).eps - law->at(t - h).eps) / (2.0 * h);
    c += -4.0 * sandwich(s.q, deps);
  }
  c /= kSamples;
  z << law->at(0.0).eps, conj_sandwich(bc.q0, c);
  return z.allFinite();
}

struct Winding {
  Vec3 theta1;
  double cost;
  bool converged;
};
constexpr int kWindings = 7;             // k = −3..3
constexpr int kMaxWindingFallbacks = 3;  // windings tried beyond the competitive ones when none has converged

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
        hit_time_budget = true;
        return false;
      }
      const double s_new = std::min(1.0, s + ds);
      const BoundaryConditions bs{bc.q0, s_new * bc.w0, bc.q0 * exp_unit(axis, s_new * angle), s_new * bc.wT};
      const Vec6 pred = have_prev ? Vec6(z + (s_new - s) / (s - s_prev) * (z - z_prev)) : z;
      const double tol = s_new < 1.0 ? 1e-8 : opt.residual_tolerance;
      ++rep.continuation_steps;
      const NewtonResult r = newton(bs, pred, tol, opt.max_newton_iterations, budget, rep.newton_iterations);
      if (r.outcome == Outcome::time_budget) {
        hit_time_budget = true;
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
};

}  // namespace

ShootingResidual shooting_residual(const BoundaryConditions& bc, const Vec3& eps0, const Vec3& c) noexcept {
  Vec6 z;
  z << eps0, conj_sandwich(bc.q0, c);
  const Evaluation e = evaluate(bc, z);
  ShootingResidual r;
  r.ok = e.ok;
  r.F = e.F;
  // z's second half is p(0) = Rᵀ c: chain rule to the inertial c.
  const Eigen::Matrix3d R = bc.q0.toRotationMatrix();
  r.dF.leftCols<3>() = e.dF.leftCols<3>();
  r.dF.rightCols<3>() = e.dF.rightCols<3>() * R.transpose();
  return r;
}

Result<ExtremalLaw> solve_optimal(const BoundaryConditions& bc, const OptimalOptions& opt,
                                  OptimalReport* report) noexcept {
  const auto budget_ns = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::clamp(opt.time_budget_s, 0.0, 1e6)));
  Search search{.bc = bc, .opt = opt, .budget = Budget{Clock::now() + budget_ns}};

  // The end attitude is reached by θ1 = (Φ + 2πk) e for any whole k: k = 0 is the short way, k = −1 the long way
  // round, other k add turns, which fast boundary rates can make the cheapest. Seeds in order of cubic cost.
  const Rotation rot = relative_rotation(bc);
  std::array<Winding, kWindings> windings{};
  for (int k = -kWindings / 2; k <= kWindings / 2; ++k) {
    const Vec3 theta1 = (rot.phi + 2.0 * std::numbers::pi * k) * rot.axis;
    windings[static_cast<std::size_t>(k + kWindings / 2)] = {theta1, cubic_cost(bc.w0, bc.wT, theta1), false};
  }
  std::sort(windings.begin(), windings.end(), [](const Winding& a, const Winding& b) { return a.cost < b.cost; });
  const double best_cost = windings[0].cost;
  int failed = 0;
  for (Winding& w : windings) {
    const bool competitive = w.cost <= opt.other_way_cost_ratio * best_cost + 1e-12;
    if (!competitive && (search.have_best || failed >= kMaxWindingFallbacks)) break;
    w.converged = search.try_seed(cubic_seed(bc.w0, bc.wT, w.theta1));
    if (!w.converged) ++failed;
  }
  // The closed form's own extremal guess: always at fast rates (where the cubic seeds can land on a costlier
  // extremal than the conical law's), otherwise when nothing converged.
  const double rate = std::max(bc.w0.norm(), bc.wT.norm());
  if (opt.quasi_optimal_seed && (!search.have_best || rate > opt.quasi_seed_rate)) {
    double quasi_J = 0.0;
    Vec6 z;
    if (quasi_seed(bc, z, quasi_J) && (!search.have_best || quasi_J < search.best.law.J)) search.try_seed(z);
  }
  for (int i = 0; i < 2 && !search.have_best; ++i) search.continuation(windings[static_cast<std::size_t>(i)].theta1);

  if (report) {
    *report = search.rep;
    if (search.have_best) {
      report->residual = search.best.residual;
      report->first_integral_drift = search.best.drift;
    }
  }
  if (search.have_best) return search.best.law;
  const OptimalReport& r = search.rep;
  if (search.hit_time_budget) {
    return Error(ErrorCode::time_budget, "optimal: time budget of %.3g s exhausted after %d Newton iterations",
                 opt.time_budget_s, r.newton_iterations);
  }
  if (search.failed_verification) {
    return Error(ErrorCode::verification_failed,
                 "optimal: Newton converged but the extremal failed its own check (terminal residual or first "
                 "integral above %.1g)",
                 opt.verify_tolerance);
  }
  if (search.hit_iteration_limit) {
    return Error(ErrorCode::iteration_limit, "optimal: iteration cap (%d per seed) reached on %d seeds",
                 opt.max_newton_iterations, r.seeds_tried);
  }
  return Error(ErrorCode::no_convergence, "optimal: shooting did not converge from %d seeds (%d Newton iterations)",
               r.seeds_tried, r.newton_iterations);
}

}  // namespace poinsot::solver
