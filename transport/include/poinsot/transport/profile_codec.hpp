// ReferenceProfile <-> poinsot::solver::Profile, ManeuverRequest -> solver::ManeuverSpec: the one place where the
// bus messages and the solver meet. The message carries the law's compact parameters, so every consumer evaluates
// q, ω, ε with the same solver code; the optional samples are a convenience copy computed here from that same law.
//
// optimal_torque's law (solver::TorqueLawParameters) has 19 numbers and law_parameters holds 16: it travels as its
// 13 trajectory numbers (law_kind kLawTorque) plus the profile's inertia_kg_m2, from which the dimensionless inertia
// is rebuilt exactly as the solver made it (divided by trace/3). Nothing is dropped: a torque law without an
// inertia is an error on both sides.
//
// Contract: both functions allocate (strings, the sample vector), do not block and are thread-safe.
// Library: poinsot::profile_codec (links poinsot::solver; poinsot::transport itself does not).
#pragma once

#include <optional>
#include <string>

#include "poinsot/solver/maneuver_spec.hpp"
#include "poinsot/solver/profile.hpp"
#include "poinsot/solver/vehicle.hpp"
#include "poinsot/solver/verify.hpp"
#include "poinsot/transport/error.hpp"
#include "poinsot/transport/messages.hpp"

namespace poinsot::transport {

/// What a profile was planned for besides its boundary conditions; the default (nothing) leaves the message's
/// vehicle fields zero, as before.
struct PlanContext {
  std::optional<solver::Vehicle> vehicle;  ///< the request's vehicle (a torque law brings its own if absent)
  solver::ActuatorLimits limits{};         ///< the limits the profile was checked against
  bool min_T = false;                      ///< T chosen by the minimum-T search
  solver::LimitKind binding = solver::LimitKind::none;
};

/// The message for `profile` starting at epoch_s. sample_period_s > 0 adds samples at t = 0, p, 2p, ... and at T;
/// more than kMaxProfileSamples of them is bound_exceeded (never thinned or truncated); < 0 or non-finite is
/// invalid_argument. Cost and peaks come from the profile; bc_residual is the one its verification recorded. Only
/// a verified profile can be published.
/// With a vehicle (in `context`, or the torque law's own): inertia_kg_m2, J_torque_N2m2s and the torque peaks
/// (solver::torque_summary, over the whole profile).
[[nodiscard]] Result<ReferenceProfile> make_reference_profile(const solver::VerifiedProfile& profile,
                                                              std::string spacecraft_id, std::string request_id,
                                                              double epoch_s, double sample_period_s = 0.0,
                                                              const PlanContext& context = {});

/// The vehicle an inertia field names: all zero = none; otherwise the tensor as given (the solver validates it).
[[nodiscard]] std::optional<solver::Vehicle> vehicle_from(const Matrix3& inertia_kg_m2) noexcept;
[[nodiscard]] Matrix3 to_matrix3(const solver::Mat3& m) noexcept;
/// The limits a request or profile carries (0 = no limit).
[[nodiscard]] solver::ActuatorLimits limits_of(const ManeuverRequest& r) noexcept;
[[nodiscard]] solver::ActuatorLimits limits_of(const ReferenceProfile& p) noexcept;

/// The solver's problem for a request: boundary conditions, T (T_max for min-T, which ignores it), vehicle and
/// limits, as `poinsot solve` builds it from JSON. Not validated here: solve() does that.
[[nodiscard]] solver::ManeuverSpec spec_of(const ManeuverRequest& r) noexcept;
/// The minimum-T search's longest T for a request: T_max_s, or 3600 s when zero.
[[nodiscard]] double T_max_of(const ManeuverRequest& r) noexcept;

/// Rebuilds the solver's profile from a received message (method name, T, law parameters). The result is
/// unverified: the message's bc_residual is the sender's claim, and a consumer that holds the request's boundary
/// conditions checks the law itself with solver::verify().
/// Errors are the solver's: unknown_method, bad_request (law kind or parameter count, a torque law without an
/// inertia), bad_inertia, bad_duration, non_finite.
[[nodiscard]] solver::Result<solver::Profile> to_solver_profile(const ReferenceProfile& msg);

}  // namespace poinsot::transport
