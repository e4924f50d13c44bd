#include "core.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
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

namespace {
constexpr std::size_t kMaxPlanned = 10000;         // profiles not yet ended that cancel/abort can reach
constexpr std::size_t kMaxPrecancelled = 1024;     // cancels of requests not seen yet
constexpr std::size_t kCommandsRemembered = 4096;  // command ids (a requester re-sends a command)

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string key_of(const std::string& spacecraft, const std::string& request_id) {
  return spacecraft + '\x1f' + request_id;
}
}  // namespace

Core::Core(PlannerConfig config, ClockFn clock)
    : config_(std::move(config)),
      clock_(clock ? std::move(clock) : ClockFn(unix_now_s)),
      served_(config_.spacecraft.begin(), config_.spacecraft.end()),
      seen_(config_.dedup_capacity),
      commands_seen_(kCommandsRemembered) {}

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
    case PlannerError::stale_epoch:
      return "stale_epoch";
    case PlannerError::bad_epoch:
      return "bad_epoch";
    case PlannerError::cancelled:
      return "cancelled";
    case PlannerError::aborted:
      return "aborted";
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
  tp::StatusCode status = tp::StatusCode::failed;
  if (code == PlannerError::stale_epoch || code == PlannerError::bad_epoch) status = tp::StatusCode::rejected;
  if (code == PlannerError::cancelled || code == PlannerError::aborted) status = tp::StatusCode::cancelled;
  return make_status(r, status, to_string(code), message, solve_time_us);
}

tp::ManeuverStatus Core::cancelled_status(const tp::ManeuverRequest& r, PlannerError why, const tp::ManeuverCommand& c,
                                          double now_s) {
  cancelled_.fetch_add(1, std::memory_order_relaxed);
  return status_of(r, why,
                   fmt::format("{} {} by {} at t = {:.3f} s", why == PlannerError::aborted ? "aborted" : "cancelled",
                               c.command_id.substr(0, 64), c.requester.substr(0, 64), now_s),
                   0.0);
}

std::vector<tp::ManeuverStatus> Core::command(const tp::ManeuverCommand& c) {
  std::vector<tp::ManeuverStatus> out;
  if (!served_.empty() && !served_.contains(c.spacecraft_id)) return out;
  // All of it under the lock: a command is rare and short (no solve), and it reads and changes every shared set.
  std::lock_guard lock(m_);
  if (!commands_seen_.insert(key_of(c.spacecraft_id, c.command_id))) return out;  // a re-sent command
  const double now = clock_();
  std::erase_if(planned_, [&](const Planned& p) { return p.end_s <= now; });
  if (c.kind == tp::CommandKind::abort) {
    for (const Planned& p : planned_) {
      if (p.request.spacecraft_id == c.spacecraft_id) {
        out.push_back(cancelled_status(p.request, PlannerError::aborted, c, now));
      }
    }
    std::erase_if(planned_, [&](const Planned& p) { return p.request.spacecraft_id == c.spacecraft_id; });
    spdlog::info("abort {} ({}): {} planned request(s) cancelled", c.command_id, c.spacecraft_id, out.size());
    return out;
  }
  const auto it = std::find_if(planned_.begin(), planned_.end(), [&](const Planned& p) {
    return p.request.spacecraft_id == c.spacecraft_id && p.request.request_id == c.target_request_id;
  });
  if (it != planned_.end()) {
    out.push_back(cancelled_status(it->request, PlannerError::cancelled, c, now));
    planned_.erase(it);
  } else if (!seen_.contains(key_of(c.spacecraft_id, c.target_request_id))) {
    // The cancel overtook its request: answer the request cancelled when it comes.
    if (precancelled_.size() >= kMaxPrecancelled) precancelled_.erase(precancelled_.begin());
    precancelled_[key_of(c.spacecraft_id, c.target_request_id)] =
        fmt::format("cancelled {} by {} before it was planned", c.command_id.substr(0, 64), c.requester.substr(0, 64));
  } else {
    spdlog::info("cancel {}: request {} has no profile still to fly (answered, ended or cancelled)", c.command_id,
                 c.target_request_id);
  }
  return out;
}

Outcome Core::handle(const tp::ManeuverRequest& r, const std::function<void(const tp::ManeuverStatus&)>& on_accepted) {
  const auto answer = [&](solver::ErrorCode code, std::string_view message, double solve_us) {
    return Outcome{Outcome::Kind::answered, status_of(r, code, message, solve_us), std::nullopt};
  };
  if (!served_.empty() && !served_.contains(r.spacecraft_id)) {
    not_served_.fetch_add(1, std::memory_order_relaxed);
    spdlog::debug("request {} for spacecraft {} not served here", r.request_id, r.spacecraft_id);
    return {Outcome::Kind::not_served, {}, std::nullopt};
  }
  const std::string key = key_of(r.spacecraft_id, r.request_id);
  bool fresh = false;
  {
    std::lock_guard lock(m_);
    fresh = seen_.insert(key);
  }
  if (!fresh) {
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
  {
    std::unique_lock lock(m_);
    if (const auto pc = precancelled_.find(key); pc != precancelled_.end()) {
      const std::string why = std::move(pc->second);
      precancelled_.erase(pc);
      lock.unlock();
      cancelled_.fetch_add(1, std::memory_order_relaxed);
      return {Outcome::Kind::answered, status_of(r, PlannerError::cancelled, why, 0.0), std::nullopt};
    }
  }
  // epoch_s = 0 is "as soon as possible" (set after the solve); any other epoch is checked against the clock.
  if (r.epoch_s != 0.0) {
    const double now = clock_();
    const auto reject = [&](PlannerError e, std::string_view what, double limit_s) {
      return Outcome{Outcome::Kind::answered,
                     status_of(r, e,
                               fmt::format("epoch_s {:.3f} is {:.3f} s {} the mission clock ({:.3f} s; limit {} s)",
                                           r.epoch_s, std::abs(r.epoch_s - now), what, now, limit_s),
                               0.0),
                     std::nullopt};
    };
    if (now - r.epoch_s > config_.max_epoch_age_s) {
      return reject(PlannerError::stale_epoch, "behind", config_.max_epoch_age_s);
    }
    if (r.epoch_s - now > config_.max_epoch_lead_s) {
      return reject(PlannerError::bad_epoch, "ahead of", config_.max_epoch_lead_s);
    }
  }
  if (on_accepted) on_accepted(make_status(r, tp::StatusCode::accepted, "", "", 0.0));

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
  // Several workers at once: a read-modify-write for the sum, a compare-exchange for the max.
  solve_time_sum_us_.fetch_add(solve_us, std::memory_order_relaxed);
  double max_us = solve_time_max_us_.load(std::memory_order_relaxed);
  while (solve_us > max_us && !solve_time_max_us_.compare_exchange_weak(max_us, solve_us, std::memory_order_relaxed)) {
  }

  if (!result) {
    return answer(result.error().code(), result.error().message(), solve_us);
  }
  // As soon as possible: the answer time plus the lead, so that the profile reaches the sim before its epoch.
  const double epoch_s = r.epoch_s == 0.0 ? clock_() + config_.epoch_lead_s : r.epoch_s;
  auto encoded =
      tp::make_reference_profile(result.value(), r.spacecraft_id, r.request_id, epoch_s, r.sample_period_s, context);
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
  std::lock_guard lock(m_);
  if (planned_.size() >= kMaxPlanned) planned_.pop_front();
  planned_.push_back(Planned{r, epoch_s + r.T_s});
  return out;
}

}  // namespace poinsot::planner
