// Coded failures and the result type every solver entry point returns.
//
// Errors are values the caller cannot ignore ([[nodiscard]]). Messages live in a fixed buffer so that
// producing an error never allocates.
#pragma once

#include <array>
#include <cstdarg>
#include <string_view>
#include <utility>
#include <variant>

#include "poinsot/result.hpp"

namespace poinsot::solver {

enum class ErrorCode {
  // Bad input (answer "rejected").
  non_finite,           ///< a NaN or infinite number in the boundary conditions or T
  non_unit_quaternion,  ///< |‖q‖ − 1| > SpecLimits::quaternion_norm_tolerance (1e-3)
  bad_duration,         ///< T ≤ 0 or above the documented maximum
  rate_out_of_bounds,   ///< |ω| or |ω|·T above the documented sanity bound
  unknown_method,       ///< method name not recognised
  bad_sample_time,      ///< a requested sample time outside [0, T]
  bad_request,          ///< malformed request (unparseable, missing field, wrong shape)
  bad_inertia,          ///< inertia not finite, not symmetric, not positive definite or violating the triangle rule
  // Valid input the method cannot solve (answer "failed").
  not_applicable,       ///< an exact special case whose conditions the boundary values do not meet
  no_root,              ///< the closed-form equations have no root for these boundary conditions
  no_convergence,       ///< the iteration did not converge
  iteration_limit,      ///< the iteration cap was reached
  time_budget,          ///< the caller's time budget was exhausted
  verification_failed,  ///< a profile was found but failed the independent boundary check
  unsupported,          ///< the method is not available in this build
  limit_exceeded,       ///< the profile exceeds an actuator/sensor limit (or no T up to T_max meets them)
};

/// Stable machine-readable name ("non_finite", "no_root", ...), used on every interface.
[[nodiscard]] std::string_view to_string(ErrorCode code) noexcept;

/// True for the codes that mean the input itself is bad ("rejected"), false for "failed".
[[nodiscard]] bool is_rejection(ErrorCode code) noexcept;

class Error {
 public:
  static constexpr std::size_t kMaxMessage = 192;

  Error() = default;
  /// printf-style message, truncated to kMaxMessage − 1 characters.
  [[gnu::format(printf, 3, 4)]] Error(ErrorCode code, const char* fmt, ...) noexcept;

  [[nodiscard]] ErrorCode code() const noexcept { return code_; }
  [[nodiscard]] std::string_view message() const noexcept { return {message_.data()}; }

 private:
  ErrorCode code_ = ErrorCode::bad_request;
  std::array<char, kMaxMessage> message_{};
};

/// A value or a coded error (poinsot/result.hpp). Allocation-free when T is.
template <class T>
using Result = poinsot::Result<T, Error>;

}  // namespace poinsot::solver
