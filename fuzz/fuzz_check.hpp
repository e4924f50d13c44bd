// What every fuzz target asserts about an `ok` answer: it verifies independently. abort() so libFuzzer reports it.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "poinsot/solver/solver.hpp"

namespace poinsot::fuzz {

inline void check_ok_profile(const solver::ManeuverSpec& raw, const solver::SolveOptions& options,
                             const solver::Profile& profile) {
  const solver::Result<solver::ManeuverSpec> spec = solver::validate(raw, options.limits);
  if (!spec.ok()) {
    std::fprintf(stderr, "solve() answered ok on a spec validate() rejects: %s\n", spec.error().message().data());
    std::abort();
  }
  const solver::BoundaryCheck check = solver::check_boundary(profile, solver::to_dimensionless(spec.value()));
  // Written so that a NaN residual fails too.
  if (!(check.max() <= 1e-9)) {
    std::fprintf(stderr,
                 "ok profile (%s) fails the independent check: attitude %.3g w0 %.3g wT %.3g norm %.3g law %.3g\n",
                 solver::to_string(profile.method()).data(), check.attitude, check.w0, check.wT, check.norm,
                 check.law_vs_integrated);
    std::abort();
  }
  if (!std::isfinite(profile.J_nd()) || profile.J_nd() < 0.0) {
    std::fprintf(stderr, "ok profile (%s) with J_nd = %g\n", solver::to_string(profile.method()).data(),
                 profile.J_nd());
    std::abort();
  }
}

}  // namespace poinsot::fuzz
