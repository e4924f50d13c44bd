// ReferenceProfile <-> poinsot::solver::Profile: the one place where a published plan and the solver's law meet.
// The message carries the law's compact parameters, so every consumer evaluates q, ω, ε with the same solver code;
// the optional samples are a convenience copy computed here from that same law.
//
// Contract: both functions allocate (strings, the sample vector), do not block and are thread-safe.
// Library: poinsot::profile_codec (links poinsot::solver; poinsot::transport itself does not).
#pragma once

#include <string>

#include "poinsot/solver/profile.hpp"
#include "poinsot/solver/verify.hpp"
#include "poinsot/transport/error.hpp"
#include "poinsot/transport/messages.hpp"

namespace poinsot::transport {

/// The message for `profile` starting at epoch_s. sample_period_s > 0 adds samples at t = 0, p, 2p, ... and at T;
/// more than kMaxProfileSamples of them is bound_exceeded (never thinned or truncated); < 0 or non-finite is
/// invalid_argument. Cost and peaks come from the profile; bc_residual is the one its verification recorded. Only
/// a verified profile can be published.
[[nodiscard]] Result<ReferenceProfile> make_reference_profile(const solver::VerifiedProfile& profile,
                                                              std::string spacecraft_id, std::string request_id,
                                                              double epoch_s, double sample_period_s = 0.0);

/// Rebuilds the solver's profile from a received message (method name, T, law parameters). The result is
/// unverified: the message's bc_residual is the sender's claim, and a consumer that holds the request's boundary
/// conditions checks the law itself with solver::verify().
/// Errors are the solver's: unknown_method, bad_request (law kind or parameter count), bad_duration, non_finite.
[[nodiscard]] solver::Result<solver::Profile> to_solver_profile(const ReferenceProfile& msg);

}  // namespace poinsot::transport
