#include "poinsot/solver/regular_precession.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace poinsot::solver {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kScanPoints = 256;
constexpr int kBisections = 80;

double wrap_pi(double x) noexcept {
  return std::remainder(x, 2.0 * kPi);
}

// In a precession the rate turns about the fixed body axis k (the cone axis Q̃∘i3∘Q) by −γ over the manoeuvre,
// with γ = ω·k constant: ωT = Rot(k, −γ) ω0. With |ω0| = |ωT|, every such k is orthogonal to d = ωT − ω0, so the
// search is over one angle ψ in the plane orthogonal to d.
struct AxisCandidate {
  Vec3 k;
  double gamma;
  double mismatch;  ///< wrap(θ + γ), θ the signed angle from ω0⊥ to ωT⊥ about k
};

AxisCandidate candidate(const BoundaryConditions& bc, const Vec3& a, const Vec3& b, double psi) noexcept {
  AxisCandidate c{};
  c.k = std::cos(psi) * a + std::sin(psi) * b;
  c.gamma = bc.w0.dot(c.k);
  const Vec3 p0 = bc.w0 - c.gamma * c.k;
  const Vec3 pT = bc.wT - bc.wT.dot(c.k) * c.k;
  const double theta = std::atan2(c.k.dot(p0.cross(pT)), p0.dot(pT));
  c.mismatch = wrap_pi(theta + c.gamma);
  return c;
}

}  // namespace

BoundaryConditions regular_precession_case(const Quat& q0, const Quat& Q, double beta, double gamma) noexcept {
  BoundaryConditions bc;
  bc.q0 = q0;
  bc.w0 = conj_sandwich(Q, Vec3{0.0, beta, gamma});
  bc.wT = conj_sandwich(Q, Vec3{beta * std::sin(gamma), beta * std::cos(gamma), gamma});
  bc.qT = q0 * Q.conjugate() * exp_axis(1, beta) * exp_axis(2, gamma) * Q;
  return bc;
}

Result<ConicalLaw> solve_regular_precession(const BoundaryConditions& bc,
                                            const RegularPrecessionOptions& opt) noexcept {
  const double tol = opt.tolerance;
  if (std::abs(bc.w0.norm() - bc.wT.norm()) > tol * (1.0 + bc.w0.norm())) {
    return Error(ErrorCode::not_applicable, "regular precession needs |w0| = |wT| (got %.6g and %.6g)", bc.w0.norm(),
                 bc.wT.norm());
  }
  const Vec3 d = bc.wT - bc.w0;
  if (d.norm() <= tol) {
    return Error(ErrorCode::not_applicable, "w0 = wT: a constant rate is a plane rotation, not a precession");
  }
  const Vec3 dn = d.normalized();
  const Vec3 a = dn.unitOrthogonal();
  const Vec3 b = dn.cross(a);

  bool found = false;
  ConicalLaw best;
  double best_J = std::numeric_limits<double>::infinity();
  AxisCandidate prev = candidate(bc, a, b, 0.0);
  for (int i = 1; i <= kScanPoints; ++i) {
    const double psi_hi = 2.0 * kPi * i / kScanPoints;
    const AxisCandidate next = candidate(bc, a, b, psi_hi);
    const bool sign_change = (prev.mismatch <= 0.0) != (next.mismatch <= 0.0);
    const bool wrap_jump = std::abs(prev.mismatch - next.mismatch) > kPi;
    if (sign_change && !wrap_jump) {
      double lo = psi_hi - 2.0 * kPi / kScanPoints;
      double hi = psi_hi;
      const bool lo_negative = prev.mismatch <= 0.0;
      for (int it = 0; it < kBisections; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((candidate(bc, a, b, mid).mismatch <= 0.0) == lo_negative ? lo : hi) = mid;
      }
      const AxisCandidate root = candidate(bc, a, b, 0.5 * (lo + hi));
      const Vec3 perp = bc.w0 - root.gamma * root.k;
      const double beta = perp.norm();
      if (beta > tol && std::abs(root.mismatch) <= tol) {
        const Vec3 u = perp / beta;
        Eigen::Matrix3d M;
        M.col(0) = u.cross(root.k);
        M.col(1) = u;
        M.col(2) = root.k;
        const Quat Q = Quat(M).conjugate();  // Q̃ ∘ v ∘ Q maps the cone frame to body axes: R(Q̃) = M
        const Quat qT = bc.q0 * Q.conjugate() * exp_axis(1, beta) * exp_axis(2, root.gamma) * Q;
        const double J = beta * beta * root.gamma * root.gamma;
        if (attitude_residual(qT, bc.qT) <= tol && J < best_J) {
          const ConeFrameAngles f = decompose_cone_frame(Q);
          best.q0 = bc.q0;
          best.alpha1 = f.alpha1;
          best.alpha2 = f.alpha2;
          best.c = {0.0, 0.0, 0.0, 0.0, beta, 0.0, root.gamma, f.delta};
          best_J = J;
          found = true;
        }
      }
    }
    prev = next;
  }
  if (!found) {
    return Error(ErrorCode::not_applicable,
                 "the boundary conditions admit no regular precession ((5.13) and (5.17) do not hold)");
  }
  return best;
}

}  // namespace poinsot::solver
