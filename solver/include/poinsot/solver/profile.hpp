// The answer of every method: a law that evaluates q(t), ω(t), ε(t) at any t ∈ [0, T] in physical units,
// with its cost and peaks. A Profile by itself is unverified (a law just solved, or decoded from the wire); the
// type that says it meets its boundary conditions is VerifiedProfile (verify.hpp), which only verify() makes.
//
// Contract: construction and evaluation are allocation-free; a Profile is a value type, const-thread-safe.
#pragma once

#include <array>
#include <variant>

#include "poinsot/solver/conical_law.hpp"
#include "poinsot/solver/error.hpp"
#include "poinsot/solver/extremal_law.hpp"
#include "poinsot/solver/method.hpp"
#include "poinsot/solver/torque_law.hpp"

namespace poinsot::solver {

using Law = std::variant<ConicalLaw, ExtremalLaw, TorqueLaw>;

/// Calls f with the law held. Unlike std::visit it has no throwing path: a Law is never valueless, since neither
/// alternative can throw while being copied.
template <class F>
decltype(auto) visit_law(const Law& law, F&& f) noexcept {
  if (const auto* conical = std::get_if<ConicalLaw>(&law)) return f(*conical);
  if (const auto* torque = std::get_if<TorqueLaw>(&law)) return f(*torque);
  return f(*std::get_if<ExtremalLaw>(&law));
}

/// The law in a compact, transport-friendly form (about a hundred bytes):
///  conical:  [λ0 (4), α1, α2, c1..c8]            (14 numbers)
///  extremal: [λ0 (4), ω0 (3), ε0 (3), c (3)]      (13 numbers, dimensionless)
///  torque:   does not fit (19 numbers, TorqueLaw::parameters()); parameters() gives kind torque and count 0.
enum class LawKind { conical = 0, extremal = 1, torque = 2 };
struct LawParameters {
  static constexpr std::size_t kMax = 16;
  LawKind kind = LawKind::conical;
  std::array<double, kMax> values{};
  std::size_t count = 0;
};

class Profile {
 public:
  static constexpr int kPeakSamples = 129;  ///< samples for peak |ε| and |ω|, refined by a parabola at the largest

  Profile(Method method, double T_s, const ConicalLaw& law) noexcept;
  Profile(Method method, double T_s, const ExtremalLaw& law) noexcept;
  /// A dynamic optimum; J, J_nd and the peaks are kinematic (∫|ε|², |ε|, |ω|) as for every law.
  Profile(Method method, double T_s, const TorqueLaw& law) noexcept;

  /// Rebuilds a profile from its compact form (as carried by a ReferenceProfile message).
  [[nodiscard]] static Result<Profile> from_parameters(Method method, double T_s, const LawParameters& p) noexcept;
  [[nodiscard]] LawParameters parameters() const noexcept;

  [[nodiscard]] Method method() const noexcept { return method_; }
  [[nodiscard]] double T_s() const noexcept { return T_s_; }
  [[nodiscard]] const Law& law() const noexcept { return law_; }

  /// State at physical time t_s (clamped to [0, T]): q, ω [rad/s], ε [rad/s²].
  [[nodiscard]] KinematicState at(double t_s) const noexcept;
  /// State at dimensionless time τ = t/T: q, ω·T, ε·T².
  [[nodiscard]] KinematicState at_nd(double tau) const noexcept;

  [[nodiscard]] double J_nd() const noexcept { return J_nd_; }                      ///< J·T³ (dimensionless)
  [[nodiscard]] double J() const noexcept { return J_nd_ / (T_s_ * T_s_ * T_s_); }  ///< [rad²/s³]
  [[nodiscard]] double peak_eps_rad_s2() const noexcept { return peak_eps_nd_ / (T_s_ * T_s_); }
  [[nodiscard]] double peak_w_rad_s() const noexcept { return peak_w_nd_ / T_s_; }
  /// Largest value of the paper's bound on |ε|² over [0, T]: (8.8) for conical laws, (4.11) for extremals.
  [[nodiscard]] double eps_sq_bound_rad2_s4() const noexcept { return eps_sq_bound_nd_ / (T_s_ * T_s_ * T_s_ * T_s_); }

 private:
  void compute_peaks() noexcept;

  Method method_;
  double T_s_;
  Law law_;
  double J_nd_ = 0.0;
  double peak_eps_nd_ = 0.0;
  double peak_w_nd_ = 0.0;
  double eps_sq_bound_nd_ = 0.0;
};

}  // namespace poinsot::solver
