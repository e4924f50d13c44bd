// `poinsot compare --inertia`: torque energy of the kinematic optimum against the dynamic optimum (issue 11).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "poinsot/solver/solver.hpp"

namespace poinsot::tools {

/// Solves every spec with optimal and optimal_torque for the body of principal moments inertia_kg_m2 and prints
/// the torque-energy savings (Markdown). Writes one row per manoeuvre to csv when not empty. Returns the exit status.
int run_compare_torque(std::ostream& out, std::vector<solver::ManeuverSpec> specs, const solver::Vec3& inertia_kg_m2,
                       const std::string& csv);

}  // namespace poinsot::tools
