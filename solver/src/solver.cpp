#include "poinsot/solver/solver.hpp"

namespace poinsot::solver {
namespace {

Result<Profile> verified(Profile profile, const BoundaryConditions& bc, double tolerance) noexcept {
  const BoundaryCheck check = check_boundary(profile, bc);
  if (!(check.max() <= tolerance)) {
    return Error(ErrorCode::verification_failed,
                 "%s profile failed the independent boundary check: attitude %.3g, w0 %.3g, wT %.3g, "
                 "law vs integrated %.3g (tolerance %.1g)",
                 to_string(profile.method()).data(), check.attitude, check.w0, check.wT, check.law_vs_integrated,
                 tolerance);
  }
  profile.set_bc_residual(check.max());
  return profile;
}

template <class Law>
Result<Profile> finish(Method method, const Result<Law>& law, const ManeuverSpec& spec, const BoundaryConditions& bc,
                       double tolerance) noexcept {
  if (!law.ok()) return law.error();
  return verified(Profile(method, spec.T_s, law.value()), bc, tolerance);
}

// optimal_torque needs the vehicle; the law is solved with the inertia scaled by trace/3 (vehicle.hpp).
Result<Profile> solve_optimal_torque_profile(const ManeuverSpec& spec, const BoundaryConditions& bc,
                                             const SolveOptions& o) noexcept {
  if (!spec.vehicle) return Error(ErrorCode::bad_request, "optimal_torque needs the vehicle's inertia_kg_m2");
  const double scale = inertia_scale_kg_m2(*spec.vehicle);
  Result<TorqueLaw> law = solve_optimal_torque(bc, spec.vehicle->inertia_kg_m2 / scale, o.optimal_torque);
  if (!law.ok()) return law.error();
  TorqueLaw l = law.value();
  l.scale_kg_m2 = scale;
  return verified(Profile(Method::optimal_torque, spec.T_s, l), bc, o.verify_tolerance);
}

Result<Profile> solve_with(Method method, const ManeuverSpec& spec, const BoundaryConditions& bc,
                           const SolveOptions& o) noexcept {
  const double tol = o.verify_tolerance;
  switch (method) {
    case Method::eigenaxis:
      return finish(method, solve_eigenaxis(bc, o.eigenaxis), spec, bc, tol);
    case Method::regular_precession:
      return finish(method, solve_regular_precession(bc, o.regular_precession), spec, bc, tol);
    case Method::quasi_optimal:
      return finish(method, solve_quasi_optimal(bc, o.quasi_optimal), spec, bc, tol);
    case Method::optimal:
      return finish(method, solve_optimal(bc, o.optimal), spec, bc, tol);
    case Method::optimal_torque:
      return solve_optimal_torque_profile(spec, bc, o);
    case Method::auto_select:
      break;
  }
  return Error(ErrorCode::unknown_method, "auto is not a concrete method");
}

}  // namespace

Result<Profile> solve(const ManeuverSpec& raw, const SolveOptions& options) noexcept {
  if (raw.vehicle || raw.actuator_limits.any()) return solve_for_vehicle(raw, options);
  const Result<ManeuverSpec> spec = validate(raw, options.limits);
  if (!spec.ok()) return spec.error();
  const BoundaryConditions bc = to_dimensionless(spec.value());
  if (options.method != Method::auto_select) return solve_with(options.method, spec.value(), bc, options);

  // auto: the exact cases first (they are the optimum where they apply), then the closed form, then the optimum.
  for (Method m : {Method::eigenaxis, Method::regular_precession}) {
    Result<Profile> r = solve_with(m, spec.value(), bc, options);
    if (r.ok()) return r;
  }
  Result<Profile> quasi = solve_with(Method::quasi_optimal, spec.value(), bc, options);
  if (quasi.ok()) return quasi;
  Result<Profile> opt = solve_with(Method::optimal, spec.value(), bc, options);
  if (opt.ok()) return opt;
  return Error(opt.error().code() == ErrorCode::unsupported ? quasi.error().code() : opt.error().code(),
               "no method solved it: quasi_optimal: %.80s; optimal: %.80s", quasi.error().message().data(),
               opt.error().message().data());
}

// ---- With a vehicle or limits (issue 11) ------------------------------------------------------------------------

Result<Profile> solve_for_vehicle(const ManeuverSpec& raw, const SolveOptions& options) noexcept {
  const Result<ManeuverSpec> spec = validate(raw, options.limits);
  if (!spec.ok()) return spec.error();
  const BoundaryConditions bc = to_dimensionless(spec.value());
  const Vehicle* vehicle = spec->vehicle ? &*spec->vehicle : nullptr;
  Result<Profile> result = Error(ErrorCode::unknown_method, "no method");
  if (options.method != Method::auto_select) {
    result = solve_with(options.method, spec.value(), bc, options);
  } else if (!vehicle) {
    ManeuverSpec kinematic = spec.value();
    kinematic.actuator_limits = {};
    result = solve(kinematic, options);
  } else {
    // auto with an inertia: the kinematic choice and the dynamic optimum, judged by ∫|M|² (torque_cost).
    ManeuverSpec kinematic = spec.value();
    kinematic.vehicle.reset();
    kinematic.actuator_limits = {};
    result = solve(kinematic, options);
    Result<Profile> dynamic = solve_with(Method::optimal_torque, spec.value(), bc, options);
    if (dynamic.ok() &&
        (!result.ok() || torque_cost(dynamic.value(), *vehicle) <= torque_cost(result.value(), *vehicle))) {
      result = std::move(dynamic);
    }
  }
  if (!result.ok() || !spec->actuator_limits.any()) return result;
  const Result<LimitCheck> limits = enforce_limits(result.value(), vehicle, spec->actuator_limits);
  if (!limits.ok()) return limits.error();
  return result;
}

}  // namespace poinsot::solver
