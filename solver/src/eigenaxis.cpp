#include "poinsot/solver/eigenaxis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace poinsot::solver {
namespace {

// α1, α2 of a cone frame whose axis Q̃ ∘ i3 ∘ Q is e: that axis is (−sin α2, sin α1 cos α2, cos α1 cos α2).
void axis_to_cone_angles(const Vec3& e, double& alpha1, double& alpha2) noexcept {
  alpha2 = -std::asin(std::clamp(e.x(), -1.0, 1.0));
  alpha1 = std::atan2(e.y(), e.z());
}

}  // namespace

double eigenaxis_cost(double a, double b, double phi) noexcept {
  return 4.0 * (a * a + a * b + b * b) - 12.0 * phi * (a + b) + 12.0 * phi * phi;
}

Result<ConicalLaw> solve_eigenaxis(const BoundaryConditions& bc, const EigenaxisOptions& opt) noexcept {
  const Quat rel = bc.q0.conjugate() * bc.qT;
  const double s = rel.vec().norm();
  Vec3 e;
  double phi = 0.0;
  if (s > 1e-12) {
    e = rel.vec() / s;
    phi = 2.0 * std::atan2(s, rel.w());  // in [0, 2π]
  } else if (bc.w0.norm() > opt.alignment_tolerance) {
    e = bc.w0.normalized();  // no net rotation: the axis is the rates' own direction
  } else if (bc.wT.norm() > opt.alignment_tolerance) {
    e = bc.wT.normalized();
  } else {
    e = Vec3::UnitZ();  // rest to rest at the same attitude: J = 0 about any axis
  }

  const double a = bc.w0.dot(e);
  const double b = bc.wT.dot(e);
  const double off0 = (bc.w0 - a * e).norm();
  const double offT = (bc.wT - b * e).norm();
  if (off0 > opt.alignment_tolerance * (1.0 + std::abs(a)) || offT > opt.alignment_tolerance * (1.0 + std::abs(b))) {
    return Error(ErrorCode::not_applicable,
                 "eigenaxis needs w0 and wT along the rotation axis; off-axis parts %.3g and %.3g (dimensionless)",
                 off0, offT);
  }

  // ΛT and −ΛT: rotating by Φ or by Φ − 2π about the same axis; keep the cheaper.
  const double phi_alt = phi - 2.0 * std::numbers::pi;
  if (eigenaxis_cost(a, b, phi_alt) < eigenaxis_cost(a, b, phi)) phi = phi_alt;

  ConicalLaw law;
  law.q0 = bc.q0;
  axis_to_cone_angles(e, law.alpha1, law.alpha2);
  law.c = conical_coefficients(0.0, 0.0, 0.0, 0.0, phi, a, b);
  return law;
}

}  // namespace poinsot::solver
