#include "poinsot/solver/maneuver_spec.hpp"

#include <cmath>

namespace poinsot::solver {
namespace {

bool finite(const Quat& q) {
  return std::isfinite(q.w()) && q.vec().allFinite();
}

}  // namespace

Result<ManeuverSpec> validate(const ManeuverSpec& spec, const SpecLimits& limits) noexcept {
  if (!finite(spec.q0)) return Error(ErrorCode::non_finite, "q0 has a non-finite component");
  if (!finite(spec.qT)) return Error(ErrorCode::non_finite, "qT has a non-finite component");
  if (!spec.w0_rad_s.allFinite()) return Error(ErrorCode::non_finite, "w0_rad_s has a non-finite component");
  if (!spec.wT_rad_s.allFinite()) return Error(ErrorCode::non_finite, "wT_rad_s has a non-finite component");
  if (!std::isfinite(spec.T_s)) return Error(ErrorCode::non_finite, "T_s is not finite");

  if (!(spec.T_s > 0.0)) return Error(ErrorCode::bad_duration, "T_s must be > 0, got %g", spec.T_s);
  if (spec.T_s > limits.max_T_s) {
    return Error(ErrorCode::bad_duration, "T_s = %g exceeds the maximum %g s", spec.T_s, limits.max_T_s);
  }

  ManeuverSpec out = spec;
  const std::pair<const char*, Quat*> quats[] = {{"q0", &out.q0}, {"qT", &out.qT}};
  for (const auto& [name, q] : quats) {
    const double n = q->norm();
    if (std::abs(n - 1.0) > limits.quaternion_norm_tolerance) {
      return Error(ErrorCode::non_unit_quaternion, "%s has norm %.9g; |norm - 1| must be <= %g", name, n,
                   limits.quaternion_norm_tolerance);
    }
    q->normalize();
  }

  const std::pair<const char*, const Vec3*> rates[] = {{"w0_rad_s", &out.w0_rad_s}, {"wT_rad_s", &out.wT_rad_s}};
  for (const auto& [name, w] : rates) {
    const double r = w->norm();
    if (r > limits.max_rate_rad_s) {
      return Error(ErrorCode::rate_out_of_bounds, "|%s| = %g rad/s exceeds the bound %g rad/s", name, r,
                   limits.max_rate_rad_s);
    }
    if (r * out.T_s > limits.max_rate_times_T_rad) {
      return Error(ErrorCode::rate_out_of_bounds, "|%s|*T_s = %g rad exceeds the bound %g rad", name, r * out.T_s,
                   limits.max_rate_times_T_rad);
    }
  }
  if (out.vehicle) {
    const Result<Vehicle> v = validate_vehicle(*out.vehicle);
    if (!v.ok()) return v.error();
    out.vehicle = v.value();
  }
  if (const Result<ActuatorLimits> l = validate_limits(out.actuator_limits, out.vehicle.has_value()); !l.ok()) {
    return l.error();
  }
  return out;
}

BoundaryConditions to_dimensionless(const ManeuverSpec& spec) noexcept {
  return {spec.q0, spec.w0_rad_s * spec.T_s, spec.qT, spec.wT_rad_s * spec.T_s};
}

}  // namespace poinsot::solver
