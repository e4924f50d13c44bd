// The solution methods Poinsot offers.
#pragma once

#include <optional>
#include <string_view>

namespace poinsot::solver {

enum class Method {
  auto_select,         ///< "auto": the exact case where it applies, else quasi_optimal, else optimal
  eigenaxis,           ///< exact plane (eigen-axis) rotation, NOTES.md §3
  regular_precession,  ///< exact regular precession, paper §5
  quasi_optimal,       ///< the paper's generalised conical law, §7–8
  optimal,             ///< the true optimum: Pontryagin boundary-value problem by shooting, §4 and §6
  optimal_torque,      ///< the dynamic optimum, min ∫|M|² with Euler's equations (needs the inertia), NOTES.md §6
};

/// "auto", "eigenaxis", "regular_precession", "quasi_optimal", "optimal", "optimal_torque".
[[nodiscard]] std::string_view to_string(Method m) noexcept;
[[nodiscard]] std::optional<Method> method_from_string(std::string_view name) noexcept;

}  // namespace poinsot::solver
