#include "peer.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "hs_nlp.hpp"
#include "poinsot/solver/eigenaxis.hpp"
#include "poinsot/solver/quaternion.hpp"

namespace poinsot::bench {
namespace {

using solver::Quat;
using solver::Vec3;

const char* status_name(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
      return "success";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "acceptable";
    case Ipopt::MAXITER_EXCEEDED:
      return "max_iterations";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "local_infeasibility";
    case Ipopt::RESTORATION_FAILURE:
      return "restoration_failure";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "step_error";
    case Ipopt::DIVERGING_ITERATES:
      return "diverging";
    default:
      return "ipopt_error";
  }
}

// The eigen-axis cubic (NOTES.md §3) for the axis part of the rates, with the off-axis parts of ω0 and ωT blended
// linearly: a feasible-looking, smooth start that is exact for plane rotations.
std::vector<double> eigenaxis_guess(const solver::BoundaryConditions& bc, int segments, double phi, const Vec3& e) {
  const double a = bc.w0.dot(e);
  const double b = bc.wT.dot(e);
  const Vec3 off0 = bc.w0 - a * e;
  const Vec3 offT = bc.wT - b * e;
  // θ = a t + c2 t² + c3 t³ with θ(1) = Φ, θ'(1) = b.
  const double c2 = 3.0 * phi - 2.0 * a - b;
  const double c3 = a + b - 2.0 * phi;
  const int nodes = 2 * segments + 1;
  std::vector<double> x(static_cast<std::size_t>(HermiteSimpsonNlp::kNodeVars * nodes));
  for (int k = 0; k < nodes; ++k) {
    const double t = static_cast<double>(k) / (nodes - 1);
    const double theta = ((c3 * t + c2) * t + a) * t;
    const double dtheta = (3.0 * c3 * t + 2.0 * c2) * t + a;
    const double ddtheta = 6.0 * c3 * t + 2.0 * c2;
    const Quat q = bc.q0 * solver::exp_unit(e, theta);
    const Vec3 w = e * dtheta + (1.0 - t) * off0 + t * offT;
    const Vec3 eps = e * ddtheta + (offT - off0);
    double* xn = HermiteSimpsonNlp::node(x.data(), k);
    xn[0] = q.w();
    xn[1] = q.x();
    xn[2] = q.y();
    xn[3] = q.z();
    for (int i = 0; i < 3; ++i) {
      xn[4 + i] = w[i];
      xn[7 + i] = eps[i];
    }
  }
  return x;
}

}  // namespace

struct IpoptPeer::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

IpoptPeer::IpoptPeer(const PeerOptions& options) : options_(options), impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  auto opts = impl_->app->Options();
  opts->SetIntegerValue("print_level", 0);
  opts->SetStringValue("sb", "yes");
  opts->SetNumericValue("tol", options_.tolerance);
  opts->SetIntegerValue("max_iter", options_.max_iterations);
  opts->SetStringValue("hessian_approximation", options_.exact_hessian ? "exact" : "limited-memory");
  opts->SetStringValue("linear_solver", "mumps");
  impl_->app->Initialize();
}

IpoptPeer::~IpoptPeer() = default;

PeerResult IpoptPeer::solve(const solver::BoundaryConditions& bc) {
  Quat rel = bc.q0.conjugate() * bc.qT;
  if (rel.w() < 0.0) rel.coeffs() = -rel.coeffs();  // Φ ∈ [0, π] first
  const double s = rel.vec().norm();
  Vec3 e = Vec3::UnitZ();
  if (s > 1e-12) {
    e = rel.vec() / s;
  } else if (bc.w0.norm() > 1e-12) {
    e = bc.w0.normalized();
  }
  const double phi_short = 2.0 * std::atan2(s, rel.w());
  const double phi_long = phi_short - 2.0 * std::numbers::pi;
  const double a = bc.w0.dot(e);
  const double b = bc.wT.dot(e);
  std::vector<double> phis{phi_short, phi_long};
  if (solver::eigenaxis_cost(a, b, phi_long) < solver::eigenaxis_cost(a, b, phi_short)) std::swap(phis[0], phis[1]);
  if (!options_.both_branches) phis.resize(1);

  PeerResult best;
  for (double phi : phis) {
    Ipopt::SmartPtr<HermiteSimpsonNlp> nlp =
        new HermiteSimpsonNlp(bc, options_.segments, eigenaxis_guess(bc, options_.segments, phi, e));
    const Ipopt::ApplicationReturnStatus rc = impl_->app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
    PeerResult r;
    r.status = status_name(nlp->status());
    r.ok = rc == Ipopt::Solve_Succeeded || rc == Ipopt::Solved_To_Acceptable_Level;
    if (Ipopt::IsValid(impl_->app->Statistics())) r.iterations = impl_->app->Statistics()->IterationCount();
    const std::vector<double>& x = nlp->solution();
    if (!x.empty()) {
      r.J_nd = nlp->objective();
      r.max_defect = nlp->max_constraint_violation();
      for (int k = 0; k < nlp->nodes(); ++k) {
        const double* xn = HermiteSimpsonNlp::node(x.data(), k);
        const double norm = std::sqrt(xn[0] * xn[0] + xn[1] * xn[1] + xn[2] * xn[2] + xn[3] * xn[3]);
        r.max_norm_error = std::max(r.max_norm_error, std::abs(norm - 1.0));
      }
      const double* qN = HermiteSimpsonNlp::node(x.data(), nlp->nodes() - 1);
      r.attitude_residual = solver::attitude_residual(Quat(qN[0], qN[1], qN[2], qN[3]).normalized(), bc.qT);
    }
    if (!best.ok || (r.ok && r.J_nd < best.J_nd)) {
      const int iterations = best.iterations + r.iterations;
      best = r;
      best.iterations = iterations;
    } else {
      best.iterations += r.iterations;
    }
  }
  return best;
}

}  // namespace poinsot::bench
