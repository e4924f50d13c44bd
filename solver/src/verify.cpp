#include "poinsot/solver/verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace poinsot::solver {
namespace {

// RK4 on the kinematics alone, with the rate supplied by the law: the attitude is never taken from the law's own
// closed form. Global error ≈ (h·|ω|)^4. Measured on regular precessions with peak |ω| from 2 to 8: 60 steps per
// radian leave 7e-11 to 1.6e-10, 100 leave 9e-12 to 2e-11; 70 keeps the check's own error ten times below the
// 1e-9 tolerance at two thirds of the cost.
constexpr double kStepsPerRadian = 70.0;
constexpr int kMinSteps = 64;
constexpr int kMaxSteps = 40000;

Quat advance(const Quat& q, const Vec3& w1, const Vec3& wm, const Vec3& w2, double h) noexcept {
  const Eigen::Vector4d k1 = kinematics_rate(q, w1);
  auto shifted = [&q](const Eigen::Vector4d& k, double s) {
    return Quat{q.w() + s * k[0], q.x() + s * k[1], q.y() + s * k[2], q.z() + s * k[3]};
  };
  const Eigen::Vector4d k2 = kinematics_rate(shifted(k1, 0.5 * h), wm);
  const Eigen::Vector4d k3 = kinematics_rate(shifted(k2, 0.5 * h), wm);
  const Eigen::Vector4d k4 = kinematics_rate(shifted(k3, h), w2);
  return shifted((k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0, h);
}

// ω(τ) alone, the only thing the check takes from the law. For the conical law the frame Q is computed once.
template <class Law>
struct RateOf;

template <>
struct RateOf<ConicalLaw> {
  explicit RateOf(const ConicalLaw& law) : c(law.c), to_body(law.cone_frame().conjugate().toRotationMatrix()) {}
  Vec3 operator()(double t) const noexcept {
    const ConicalAngles a = conical_angles(c, t);
    return to_body * Vec3{a.B1 * std::sin(a.G), a.B1 * std::cos(a.G), a.G1};
  }
  const std::array<double, 8>& c;
  Eigen::Matrix3d to_body;  ///< v ↦ vect(Q̃ ∘ v ∘ Q), computed once
};

template <>
struct RateOf<ExtremalLaw> {
  explicit RateOf(const ExtremalLaw& l) : law(l) {}
  Vec3 operator()(double t) const noexcept { return law.at(t).w; }
  const ExtremalLaw& law;
};

template <>
struct RateOf<TorqueLaw> {
  explicit RateOf(const TorqueLaw& l) : law(l) {}
  Vec3 operator()(double t) const noexcept { return law.state(t).w; }
  const TorqueLaw& law;
};

}  // namespace

double BoundaryCheck::max() const noexcept {
  return std::max({attitude, w0, wT, norm, law_vs_integrated});
}

BoundaryCheck check_boundary(const Profile& profile, const BoundaryConditions& bc) noexcept {
  BoundaryCheck r;
  const double peak_w_nd = profile.peak_w_rad_s() * profile.T_s();
  const double wanted = std::ceil(kStepsPerRadian * std::max(1.0, peak_w_nd));
  const int n = static_cast<int>(std::clamp(wanted, static_cast<double>(kMinSteps), static_cast<double>(kMaxSteps)));
  const double h = 1.0 / n;

  const KinematicState start = profile.at_nd(0.0);
  const KinematicState end = profile.at_nd(1.0);
  Quat q = bc.q0;
  visit_law(profile.law(), [&](const auto& law) {
    const RateOf<std::decay_t<decltype(law)>> rate(law);
    Vec3 w_prev = rate(0.0);
    for (int i = 0; i < n; ++i) {
      const double t = i * h;
      const Vec3 wm = rate(t + 0.5 * h);
      const Vec3 w_next = rate(t + h);
      q = advance(q, w_prev, wm, w_next, h);
      w_prev = w_next;
    }
  });

  r.steps = n;
  r.attitude = attitude_residual(q.normalized(), bc.qT);
  r.w0 = (start.w - bc.w0).norm();
  r.wT = (end.w - bc.wT).norm();
  r.norm = std::abs(end.q.norm() - 1.0);
  r.law_vs_integrated = attitude_residual(end.q, q.normalized());
  if (!std::isfinite(r.attitude) || !std::isfinite(r.w0) || !std::isfinite(r.wT) || !std::isfinite(r.norm)) {
    r.attitude = r.w0 = r.wT = r.norm = std::numeric_limits<double>::infinity();
  }
  return r;
}

Result<VerifiedProfile> verify(const Profile& profile, const BoundaryConditions& bc, double tolerance) noexcept {
  const BoundaryCheck check = check_boundary(profile, bc);
  if (!(check.max() <= tolerance)) {
    return Error(ErrorCode::verification_failed,
                 "%s profile failed the independent boundary check: attitude %.3g, w0 %.3g, wT %.3g, "
                 "law vs integrated %.3g (tolerance %.1g)",
                 to_string(profile.method()).data(), check.attitude, check.w0, check.wT, check.law_vs_integrated,
                 tolerance);
  }
  return VerifiedProfile(profile, check);
}

}  // namespace poinsot::solver
