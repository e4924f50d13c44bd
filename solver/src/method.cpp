#include "poinsot/solver/method.hpp"

#include <array>
#include <utility>

namespace poinsot::solver {
namespace {
constexpr std::array<std::pair<Method, std::string_view>, 6> kNames{{
    {Method::auto_select, "auto"},
    {Method::eigenaxis, "eigenaxis"},
    {Method::regular_precession, "regular_precession"},
    {Method::quasi_optimal, "quasi_optimal"},
    {Method::optimal, "optimal"},
    {Method::optimal_torque, "optimal_torque"},
}};
}  // namespace

std::string_view to_string(Method m) noexcept {
  for (const auto& [method, name] : kNames) {
    if (method == m) return name;
  }
  return "unknown";
}

std::optional<Method> method_from_string(std::string_view name) noexcept {
  for (const auto& [method, n] : kNames) {
    if (n == name) return method;
  }
  return std::nullopt;
}

}  // namespace poinsot::solver
