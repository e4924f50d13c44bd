#include "poinsot/solver/error.hpp"

#include <cstdio>

namespace poinsot::solver {

std::string_view to_string(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::non_finite:
      return "non_finite";
    case ErrorCode::non_unit_quaternion:
      return "non_unit_quaternion";
    case ErrorCode::bad_duration:
      return "bad_duration";
    case ErrorCode::rate_out_of_bounds:
      return "rate_out_of_bounds";
    case ErrorCode::unknown_method:
      return "unknown_method";
    case ErrorCode::bad_sample_time:
      return "bad_sample_time";
    case ErrorCode::bad_request:
      return "bad_request";
    case ErrorCode::not_applicable:
      return "not_applicable";
    case ErrorCode::no_root:
      return "no_root";
    case ErrorCode::no_convergence:
      return "no_convergence";
    case ErrorCode::iteration_limit:
      return "iteration_limit";
    case ErrorCode::time_budget:
      return "time_budget";
    case ErrorCode::verification_failed:
      return "verification_failed";
    case ErrorCode::unsupported:
      return "unsupported";
    case ErrorCode::bad_inertia:
      return "bad_inertia";
    case ErrorCode::limit_exceeded:
      return "limit_exceeded";
  }
  return "unknown";
}

bool is_rejection(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::non_finite:
    case ErrorCode::non_unit_quaternion:
    case ErrorCode::bad_duration:
    case ErrorCode::rate_out_of_bounds:
    case ErrorCode::unknown_method:
    case ErrorCode::bad_sample_time:
    case ErrorCode::bad_request:
    case ErrorCode::bad_inertia:
      return true;
    default:
      return false;
  }
}

Error::Error(ErrorCode code, const char* fmt, ...) noexcept : code_(code) {
  va_list args;
  va_start(args, fmt);
  // The analyzer does not see va_start through the format attribute.
  std::vsnprintf(message_.data(), message_.size(), fmt, args);  // NOLINT(clang-analyzer-valist.Uninitialized)
  va_end(args);
}

}  // namespace poinsot::solver
