// The JSON Lines contract of `poinsot solve` (and of `poinsot request`, which takes the same requests).
// Documented in README.md ("poinsot solve: the JSON Lines contract"); keep both in step.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "poinsot/solver/solver.hpp"

namespace poinsot::tools {

struct SolveRequest {
  solver::ManeuverSpec spec;
  solver::Method method = solver::Method::auto_select;
  std::vector<double> sample_times_s;
  std::optional<nlohmann::json> id;  ///< echoed back unchanged when present
  bool min_T = false;                ///< "T_s": "min": the shortest T meeting spec.actuator_limits
  double T_max_s = 3600.0;           ///< "T_max_s": longest T the minimum-T search considers
};

/// Parses one input line. Errors carry the codes the contract lists (bad_request, unknown_method, ...);
/// numeric validation of the spec itself is left to solver::validate (called by solve()).
[[nodiscard]] solver::Result<SolveRequest> parse_request(std::string_view line);

/// Same, from an already parsed JSON value.
[[nodiscard]] solver::Result<SolveRequest> request_from_json(const nlohmann::json& j);

/// The request as JSON (inverse of request_from_json), for tools that generate requests.
[[nodiscard]] nlohmann::json request_to_json(const SolveRequest& r);

/// {"status":"rejected"|"failed","error":{"code","message"}} for a failure.
[[nodiscard]] nlohmann::json error_to_json(const solver::Error& e);

/// The full "ok" answer: method, J, J_nd, parameters, residual, peaks, samples at the requested times.
[[nodiscard]] nlohmann::json profile_to_json(const solver::VerifiedProfile& p,
                                             const std::vector<double>& sample_times_s);

/// Adds what solve() reported besides the profile: "warnings" (when there are any) and, for `auto`, "candidates"
/// ([{"method","status","J_nd"|"code"}], in the order tried).
void add_report_to_json(nlohmann::json& answer, const solver::SolveReport& report, solver::Method requested);
/// With a vehicle: "J_torque" [N²·m²·s], "peak_torque_Nm" [3] (max |M_i| per body axis), "peak_torque_norm_Nm"
/// (max |M|), and "torque_Nm" [3] in each of answer["samples"] (M = I·ε + ω × Iω). Nothing without a vehicle.
void add_vehicle_fields(nlohmann::json& answer, const solver::Profile& p, const solver::Vehicle& vehicle);

/// The method's parameters: {"alpha1","alpha2","c":[c1..c8]} or {"eps0_nd","c_nd","w0_nd"}.
[[nodiscard]] nlohmann::json parameters_to_json(const solver::Profile& p);

}  // namespace poinsot::tools
