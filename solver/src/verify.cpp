#include "poinsot/solver/verify.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "extremal_taylor.hpp"

namespace poinsot::solver {
namespace {

// RK4 on the kinematics alone, with the rate supplied by the law: the attitude is never taken from the law's own
// closed form. Global error ≈ (h·|ω|)^4. Measured on regular precessions with peak |ω| from 2 to 8: 60 steps per
// radian leave 7e-11 to 1.6e-10, 100 leave 9e-12 to 2e-11. The step count follows the faster of the peak rate and
// the square root of the peak acceleration (both dimensionless): by the rate alone, the solver's own answers with a
// slow rate and a large acceleration (|ω| ≈ 1.1, |ε| ≈ 6.5) left the check an error of up to 9.5e-10 of its own,
// next to the 1e-9 tolerance. Measured on the solver's answers to random manoeuvres of the bench's distribution
// (1,247 quasi_optimal, 1,500 optimal), this check against RK4 at 2,000 steps per radian of the same scale: an
// attitude error of at most 6.1e-11, over 16 times below the tolerance, for about 10 % more steps on average.
constexpr double kStepsPerRadian = 70.0;
constexpr int kMinSteps = 64;
constexpr int kMaxSteps = 40000;

// The quaternion as a plain array: the step below is the whole cost of the check, and Eigen's quaternion product
// through an out-of-line kinematics_rate() costs more than the arithmetic itself.
using Q4 = std::array<double, 4>;

/// ½ q ∘ (0, w), scaled by s (the step's fraction folded in).
inline Q4 rate_times(const Q4& q, const Vec3& w, double s) noexcept {
  const double p = s * w.x(), r = s * w.y(), u = s * w.z();
  return {-q[1] * p - q[2] * r - q[3] * u, q[0] * p + q[2] * u - q[3] * r, q[0] * r + q[3] * p - q[1] * u,
          q[0] * u + q[1] * r - q[2] * p};
}

inline Q4 shifted(const Q4& q, const Q4& k, double s) noexcept {
  return {q[0] + s * k[0], q[1] + s * k[1], q[2] + s * k[2], q[3] + s * k[3]};
}

/// One classical RK4 step of 2Λ' = Λ ∘ ω over h, with ω at the start, middle and end of the step.
inline Q4 advance(const Q4& q, const Vec3& w1, const Vec3& wm, const Vec3& w2, double h) noexcept {
  const Q4 k1 = rate_times(q, w1, 0.5);
  const Q4 k2 = rate_times(shifted(q, k1, 0.5 * h), wm, 0.5);
  const Q4 k3 = rate_times(shifted(q, k2, 0.5 * h), wm, 0.5);
  const Q4 k4 = rate_times(shifted(q, k3, h), w2, 0.5);
  const double s = h / 6.0;
  return {q[0] + s * (k1[0] + 2.0 * (k2[0] + k3[0]) + k4[0]), q[1] + s * (k1[1] + 2.0 * (k2[1] + k3[1]) + k4[1]),
          q[2] + s * (k1[2] + 2.0 * (k2[2] + k3[2]) + k4[2]), q[3] + s * (k1[3] + 2.0 * (k2[3] + k3[3]) + k4[3])};
}

// ω(τ) alone, the only thing the check takes from the law, in a frame of the law's choosing: operator() gives the
// rate in the frame F (frame()), and the check integrates p = q ∘ F̃, for which 2p' = p ∘ ω_F (F constant), then
// takes q = p ∘ F at the end. The conical law's rate is simplest in its cone frame Q; the others use the body.
template <class Law>
struct RateOf;

// The conical law's rate from its cubics (8.5), evaluated by Horner from coefficients taken once: B' and Γ' are
// quadratics and Γ a cubic in t (conical_angles() computes all six angles, with divisions, at every call).
// The check asks for increasing t, half a step apart, where Γ moves by |Γ'|·h/2 ≤ 1/140 rad: (cos Γ, sin Γ) is
// turned from the previous sample by the increment of Γ (itself from the cubic, so nothing accumulates but the
// rounding of the turns, ~1e-16 each), with sin and cos of that small angle by their series; every kResync samples,
// and whenever the increment is not small, std::sin and std::cos afresh. libm's sincos of a large Γ was half the
// check's cost. The rate is given in the cone frame (frame() = Q), which spares a rotation to body axes per sample.
template <>
struct RateOf<ConicalLaw> {
  static constexpr int kResync = 32;
  static constexpr double kSmallTurn = 0.05;  // rad: the series below are exact to rounding up to here
  explicit RateOf(const ConicalLaw& law)
      : b{law.c[4], 0.5 * law.c[2], -0.25 * law.c[0]},
        g{law.c[7], law.c[6], 0.25 * law.c[3], -law.c[1] / 12.0},
        g1{law.c[6], 0.5 * law.c[3], -0.25 * law.c[1]},
        cone_frame(law.cone_frame()) {}
  [[nodiscard]] Quat frame() const noexcept { return cone_frame; }
  Vec3 operator()(double t) noexcept {
    const double B1 = (b[2] * t + b[1]) * t + b[0];
    const double G = ((g[3] * t + g[2]) * t + g[1]) * t + g[0];
    const double G1 = (g1[2] * t + g1[1]) * t + g1[0];
    const double d = G - G_prev;
    if (samples % kResync == 0 || !(std::abs(d) < kSmallTurn)) {
      sin_G = std::sin(G);
      cos_G = std::cos(G);
    } else {
      // |d| < 0.05: the first terms left out, d⁹/9! and d¹⁰/10!, are below 6e-18.
      const double d2 = d * d;
      const double sd = d * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0) * (1.0 - d2 * (1.0 / 42.0))));
      const double cd =
          1.0 - d2 * 0.5 * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0) * (1.0 - d2 * (1.0 / 56.0))));
      const double s = sin_G * cd + cos_G * sd;
      cos_G = cos_G * cd - sin_G * sd;
      sin_G = s;
    }
    G_prev = G;
    ++samples;
    return Vec3{B1 * sin_G, B1 * cos_G, G1};
  }
  std::array<double, 3> b;   ///< B'(t), ascending powers
  std::array<double, 4> g;   ///< Γ(t)
  std::array<double, 3> g1;  ///< Γ'(t)
  Quat cone_frame;           ///< Q: the body rate is vect(Q̃ ∘ v ∘ Q) of the rate v given here
  double G_prev = 0.0, sin_G = 0.0, cos_G = 1.0;
  int samples = 0;
};

// ExtremalLaw::at(t) runs a Taylor series from the nearest knot at every call. The check asks for the rate at
// increasing t, several times per knot interval, so the series of the current knot is kept and ω(t) is its
// Horner sum: the same series from the same knot state, taken once to reach the whole half interval at rounding
// level. Where one step cannot (rates near the validation bound), at() as before.
template <>
struct RateOf<ExtremalLaw> {
  static constexpr double kHalfInterval = 0.5 / (ExtremalLaw::kKnots - 1);
  explicit RateOf(const ExtremalLaw& l) : law(l) {}
  [[nodiscard]] static Quat frame() noexcept { return Quat::Identity(); }
  Vec3 operator()(double t) noexcept {
    t = std::clamp(t, 0.0, 1.0);
    const auto k = static_cast<int>(std::lround(t * (ExtremalLaw::kKnots - 1)));
    if (k != knot) expand(k);
    const double h = t - k * (2.0 * kHalfInterval);
    if (order <= 0) return law.at(t).w;
    using namespace taylor;
    Vec3 w = Vec3{series[static_cast<std::size_t>(order)][kW], series[static_cast<std::size_t>(order)][kW + 1],
                  series[static_cast<std::size_t>(order)][kW + 2]};
    for (int i = order - 1; i >= 0; --i) {
      const State<double>& c = series[static_cast<std::size_t>(i)];
      w = h * w + Vec3{c[kW], c[kW + 1], c[kW + 2]};
    }
    return w;
  }
  void expand(int k) noexcept {
    using namespace taylor;
    knot = k;
    const ExtremalState& s = law.knots[static_cast<std::size_t>(k)];
    const Vec3 p = conj_sandwich(s.q, law.c);
    State<double> x{s.q.w(),   s.q.x(),   s.q.y(),   s.q.z(), s.w.x(), s.w.y(), s.w.z(),
                    s.eps.x(), s.eps.y(), s.eps.z(), p.x(),   p.y(),   p.z(),   0.0};
    // step() stops the series once its last terms at kHalfInterval are at rounding level; the bound is in |h|, so
    // the same series serves both sides of the knot.
    const StepResult r = step<double, false>(x, kHalfInterval, 1e-16, series);
    order = r.h == kHalfInterval ? r.order : 0;
  }
  const ExtremalLaw& law;
  int knot = -1;
  int order = 0;
  taylor::Series<double> series{};
};

template <>
struct RateOf<TorqueLaw> {
  explicit RateOf(const TorqueLaw& l) : law(l) {}
  [[nodiscard]] static Quat frame() noexcept { return Quat::Identity(); }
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
  const double peak_eps_nd = profile.peak_eps_rad_s2() * profile.T_s() * profile.T_s();
  const double wanted = std::ceil(kStepsPerRadian * std::max({1.0, peak_w_nd, std::sqrt(peak_eps_nd)}));
  const int n = static_cast<int>(std::clamp(wanted, static_cast<double>(kMinSteps), static_cast<double>(kMaxSteps)));
  const double h = 1.0 / n;

  const KinematicState start = profile.at_nd(0.0);
  const KinematicState end = profile.at_nd(1.0);
  Quat q_end;
  visit_law(profile.law(), [&](const auto& law) {
    RateOf<std::decay_t<decltype(law)>> rate(law);
    const Quat frame = rate.frame();
    const Quat p0 = bc.q0 * frame.conjugate();
    Q4 p{p0.w(), p0.x(), p0.y(), p0.z()};
    Vec3 w_prev = rate(0.0);
    for (int i = 0; i < n; ++i) {
      const double t = i * h;
      const Vec3 wm = rate(t + 0.5 * h);
      const Vec3 w_next = rate(t + h);
      p = advance(p, w_prev, wm, w_next, h);
      w_prev = w_next;
    }
    q_end = (Quat{p[0], p[1], p[2], p[3]} * frame).normalized();
  });

  r.steps = n;
  r.attitude = attitude_residual(q_end, bc.qT);
  r.w0 = (start.w - bc.w0).norm();
  r.wT = (end.w - bc.wT).norm();
  r.norm = std::abs(end.q.norm() - 1.0);
  r.law_vs_integrated = attitude_residual(end.q, q_end);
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
