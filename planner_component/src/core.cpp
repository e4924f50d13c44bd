#include "core.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/profile_codec.hpp"

namespace poinsot::planner {

namespace tp = poinsot::transport;
using Clock = std::chrono::steady_clock;

RecentKeys::RecentKeys(std::size_t capacity) : capacity_(capacity) {
  set_.reserve(capacity);
}

bool RecentKeys::insert(const std::string& key) {
  if (!set_.insert(key).second) return false;
  order_.push_back(key);
  if (order_.size() > capacity_) {
    set_.erase(order_.front());
    order_.pop_front();
  }
  return true;
}

Core::Core(PlannerConfig config)
    : config_(std::move(config)),
      served_(config_.spacecraft.begin(), config_.spacecraft.end()),
      seen_(config_.dedup_capacity) {}

double Core::solve_time_mean_us() const noexcept {
  const auto n = solves_.load();
  return n == 0 ? 0.0 : solve_time_sum_us_.load() / static_cast<double>(n);
}

std::string_view to_string(PlannerError e) noexcept {
  switch (e) {
    case PlannerError::publish_failed:
      return "publish_failed";
    case PlannerError::internal_error:
      return "internal_error";
  }
  return "unknown";
}

namespace {
tp::ManeuverStatus make_status(const tp::ManeuverRequest& r, tp::StatusCode code, std::string_view error_code,
                               std::string_view message, double solve_time_us) {
  tp::ManeuverStatus s;
  s.spacecraft_id = r.spacecraft_id;
  s.request_id = r.request_id;
  s.code = code;
  s.error_code = std::string(error_code.substr(0, tp::kMaxErrorCodeLength));
  s.error_message = std::string(message.substr(0, tp::kMaxErrorMessageLength));
  s.solve_time_us = solve_time_us;
  return s;
}
}  // namespace

tp::ManeuverStatus Core::ok_status(const tp::ManeuverRequest& r, double solve_time_us) {
  return make_status(r, tp::StatusCode::ok, "", "", solve_time_us);
}

tp::ManeuverStatus Core::status_of(const tp::ManeuverRequest& r, solver::ErrorCode code, std::string_view message,
                                   double solve_time_us) {
  return make_status(r, solver::is_rejection(code) ? tp::StatusCode::rejected : tp::StatusCode::failed,
                     solver::to_string(code), message, solve_time_us);
}

tp::ManeuverStatus Core::status_of(const tp::ManeuverRequest& r, PlannerError code, std::string_view message,
                                   double solve_time_us) {
  return make_status(r, tp::StatusCode::failed, to_string(code), message, solve_time_us);
}

Outcome Core::handle(const tp::ManeuverRequest& r) {
  const auto answer = [&](solver::ErrorCode code, std::string_view message, double solve_us) {
    return Outcome{Outcome::Kind::answered, status_of(r, code, message, solve_us), std::nullopt};
  };
  if (!served_.empty() && !served_.contains(r.spacecraft_id)) {
    not_served_.fetch_add(1, std::memory_order_relaxed);
    spdlog::debug("request {} for spacecraft {} not served here", r.request_id, r.spacecraft_id);
    return {Outcome::Kind::not_served, {}, std::nullopt};
  }
  if (!seen_.insert(r.spacecraft_id + '\x1f' + r.request_id)) {
    duplicates_.fetch_add(1, std::memory_order_relaxed);
    spdlog::debug("duplicate request {} ignored (already answered)", r.request_id);
    return {Outcome::Kind::duplicate, {}, std::nullopt};
  }
  if (r.request_id.empty()) return answer(solver::ErrorCode::bad_request, "empty request_id", 0.0);
  const std::string& method_name = r.method.empty() ? config_.default_method : r.method;
  const auto method = solver::method_from_string(method_name);
  if (!method) {
    return answer(solver::ErrorCode::unknown_method, "unknown method '" + method_name.substr(0, 40) + "'", 0.0);
  }
  if (!std::isfinite(r.sample_period_s) || r.sample_period_s < 0.0 || !std::isfinite(r.epoch_s)) {
    return answer(solver::ErrorCode::bad_request, "sample_period_s and epoch_s must be finite, period >= 0", 0.0);
  }

  // On the bus a zero limit is "no limit" (the field's default); a negative one is a mistake, not a wish.
  const bool negative_limit = r.limit_torque_Nm[0] < 0.0 || r.limit_torque_Nm[1] < 0.0 || r.limit_torque_Nm[2] < 0.0 ||
                              r.limit_rate_rad_s < 0.0 || r.limit_accel_rad_s2 < 0.0 || r.T_max_s < 0.0;
  if (negative_limit) return answer(solver::ErrorCode::bad_request, "limits and T_max_s must be >= 0 (0 = none)", 0.0);

  // The same problem `poinsot solve` builds from its JSON (vehicle, limits, minimum T).
  const solver::ManeuverSpec spec = tp::spec_of(r);
  solver::SolveOptions options;
  options.method = *method;
  tp::PlanContext context{spec.vehicle, spec.actuator_limits, r.min_T, solver::LimitKind::none};

  if (config_.inject_delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(config_.inject_delay_ms));
  const auto t0 = Clock::now();
  solver::SolveReport report;
  const solver::Result<solver::VerifiedProfile> result = [&]() -> solver::Result<solver::VerifiedProfile> {
    if (!r.min_T) return solver::solve(spec, options, &report);
    auto found = solver::solve_min_T(spec, options, solver::MinTOptions{.T_max_s = tp::T_max_of(r)});
    if (!found.ok()) return found.error();
    context.binding = found->binding;
    return std::move(found->profile);
  }();
  const double solve_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  solves_.fetch_add(1, std::memory_order_relaxed);
  solve_time_sum_us_.store(solve_time_sum_us_.load() + solve_us);
  if (solve_us > solve_time_max_us_.load()) solve_time_max_us_.store(solve_us);

  if (!result) {
    return answer(result.error().code(), result.error().message(), solve_us);
  }
  auto encoded =
      tp::make_reference_profile(result.value(), r.spacecraft_id, r.request_id, r.epoch_s, r.sample_period_s, context);
  if (!encoded) {
    // Only the sampled copy can fail (too many samples for the IDL bound): the request asked for it.
    return answer(solver::ErrorCode::bad_sample_time, encoded.error().message(), solve_us);
  }
  Outcome out{Outcome::Kind::answered, ok_status(r, solve_us), std::nullopt};
  // What solve() changed in the input (a typed quaternion normalised) travels in the ok status's message.
  for (int i = 0; i < report.warning_count; ++i) {
    if (!out.status.error_message.empty()) out.status.error_message += "; ";
    out.status.error_message += report.warning(i);
  }
  out.profile = std::move(encoded).value();
  return out;
}

}  // namespace poinsot::planner
