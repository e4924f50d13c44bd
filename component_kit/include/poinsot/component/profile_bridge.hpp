// ReferenceProfile <-> poinsot::solver::Profile: the law's compact parameters travel, every consumer rebuilds the
// same law and evaluates it with the solver (samples are a convenience copy only).
//
// Stand-in for the codec planned in transport/ (poinsot::profile_codec); the components switch to it once it lands.
// Contract: allocates (strings, samples); thread-safe (no shared state).
#pragma once

#include <string>

#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/messages.hpp"

namespace poinsot::component {

/// The message for `profile`, with `sample_count` evenly spaced samples over [0, T] (0 = none; at most 1024).
[[nodiscard]] transport::ReferenceProfile make_reference_profile(const solver::Profile& profile,
                                                                 const std::string& spacecraft_id,
                                                                 const std::string& request_id, double epoch_s,
                                                                 std::size_t sample_count);

/// Rebuilds the law; errors when the method name, law kind or parameters are not a valid law.
[[nodiscard]] solver::Result<solver::Profile> to_solver_profile(const transport::ReferenceProfile& msg);

}  // namespace poinsot::component
