// Independent verification of a profile against its boundary conditions.
//
// The attitude is not taken from the law's own closed form: 2 Λ' = Λ ∘ ω(t) is integrated numerically (RK4 with
// a step count scaled to the peak rate, plus a Richardson correction) from Λ0 with ω(t) from the law, and Λ(1) is
// compared with ±ΛT. The rates are compared at both ends. All quantities dimensionless (T = 1).
#pragma once

#include "poinsot/solver/maneuver_spec.hpp"
#include "poinsot/solver/profile.hpp"

namespace poinsot::solver {

struct BoundaryCheck {
  double attitude = 0.0;           ///< |vect(Λ(1) ∘ Λ̃T)|, sign-free (sin of half the terminal angle error)
  double w0 = 0.0;                 ///< |ω(0) − ω0|
  double wT = 0.0;                 ///< |ω(1) − ωT|
  double norm = 0.0;               ///< | ‖Λ_law(1)‖ − 1 |
  double law_vs_integrated = 0.0;  ///< |vect(Λ_law(1) ∘ Λ̃_integrated(1))|
  int steps = 0;                   ///< RK4 steps used
  [[nodiscard]] double max() const noexcept;
};

/// Integrates the kinematics with the profile's ω(τ) and measures the boundary residuals. Allocation-free.
[[nodiscard]] BoundaryCheck check_boundary(const Profile& profile, const BoundaryConditions& bc) noexcept;

class VerifiedProfile;

/// The only way to a VerifiedProfile: check_boundary() within `tolerance` (dimensionless), else
/// verification_failed with the residuals in the message. Allocation-free.
[[nodiscard]] Result<VerifiedProfile> verify(const Profile& profile, const BoundaryConditions& bc,
                                             double tolerance) noexcept;

/// A profile that the independent check found to meet its boundary conditions. Every solver answer is one, and
/// only verified profiles are published (transport::make_reference_profile takes this type); a profile decoded
/// from the wire is a plain Profile until verify() is run on it against the request it answers.
class VerifiedProfile : public Profile {
 public:
  /// Largest dimensionless boundary residual found by the independent check.
  [[nodiscard]] double bc_residual() const noexcept { return check_.max(); }
  [[nodiscard]] const BoundaryCheck& boundary_check() const noexcept { return check_; }

 private:
  friend Result<VerifiedProfile> verify(const Profile& profile, const BoundaryConditions& bc,
                                        double tolerance) noexcept;
  VerifiedProfile(const Profile& profile, const BoundaryCheck& check) noexcept : Profile(profile), check_(check) {}

  BoundaryCheck check_;
};

}  // namespace poinsot::solver
