#include "poinsot/solver/conical_law.hpp"

#include <cmath>

namespace poinsot::solver {
namespace {

// 5-node Gauss–Legendre on [0, 1]: exact for polynomials of degree ≤ 9, and (8.7) is of degree ≤ 8.
constexpr std::array<double, 5> kGaussNodes{0.046910077030668, 0.230765344947158, 0.5, 0.769234655052842,
                                            0.953089922969332};
constexpr std::array<double, 5> kGaussWeights{0.118463442528095, 0.239314335249683, 0.284444444444444,
                                              0.239314335249683, 0.118463442528095};

}  // namespace

std::array<double, 8> conical_coefficients(double B_end, double B1_0, double B1_end, double G_0, double G_end,
                                           double G1_0, double G1_end) noexcept {
  // Cubic through (0, v0, s0) and (1, v1, s1) written as −k1 t³/12 + k3 t²/4 + s0 t + v0:
  // with X = v1 − v0 − s0 and Y = s1 − s0, k3 = 12X − 4Y and k1 = 24X − 12Y.
  const double XB = B_end - B1_0;
  const double YB = B1_end - B1_0;
  const double XG = G_end - G_0 - G1_0;
  const double YG = G1_end - G1_0;
  return {
      24.0 * XB - 12.0 * YB, 24.0 * XG - 12.0 * YG, 12.0 * XB - 4.0 * YB, 12.0 * XG - 4.0 * YG, B1_0, 0.0, G1_0, G_0};
}

Quat ConicalLaw::cone_frame() const noexcept {
  return exp_axis(1, alpha2) * exp_axis(0, alpha1);
}

KinematicState ConicalLaw::at(double t) const noexcept {
  const ConicalAngles a = conical_angles(c, t);
  const ConicalAngles a0 = conical_angles(c, 0.0);
  const Quat Q = cone_frame();
  const double sG = std::sin(a.G);
  const double cG = std::cos(a.G);
  KinematicState s;
  s.w = conj_sandwich(Q, Vec3{a.B1 * sG, a.B1 * cG, a.G1});
  s.eps = conj_sandwich(Q, Vec3{a.u1 * sG + a.B1 * a.G1 * cG, a.u1 * cG - a.B1 * a.G1 * sG, a.u2});
  s.q = q0 * Q.conjugate() * exp_axis(2, -a0.G) * exp_axis(1, a.B - a0.B) * exp_axis(2, a.G) * Q;
  return s;
}

double ConicalLaw::eps_sq(double t) const noexcept {
  const ConicalAngles a = conical_angles(c, t);
  return a.u1 * a.u1 + a.B1 * a.B1 * a.G1 * a.G1 + a.u2 * a.u2;
}

double ConicalLaw::cost() const noexcept {
  double J = 0.0;
  for (std::size_t i = 0; i < kGaussNodes.size(); ++i) J += kGaussWeights[i] * eps_sq(kGaussNodes[i]);
  return J;
}

double ConicalLaw::eps_sq_bound(double t) const noexcept {
  const double c1 = c[0], c2 = c[1], c3 = c[2], c4 = c[3];
  return ((c1 * c1 + c2 * c2) * t * t + 2.0 * std::abs(c1 * c3 + c2 * c4) * t + c3 * c3 + c4 * c4) / 4.0;
}

ConeFrameAngles decompose_cone_frame(const Quat& Q) noexcept {
  // Q = exp{i3 δ/2} ∘ exp{i2 α2/2} ∘ exp{i1 α1/2} is the z-y-x sequence R = Rz(δ) Ry(α2) Rx(α1) of v ↦ Q v Q̃.
  const Eigen::Matrix3d R = Q.normalized().toRotationMatrix();
  ConeFrameAngles a{};
  a.alpha2 = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  a.alpha1 = std::atan2(R(2, 1), R(2, 2));
  a.delta = std::atan2(R(1, 0), R(0, 0));
  return a;
}

}  // namespace poinsot::solver
