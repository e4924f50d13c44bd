#include "planner.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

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

Planner::Planner(component::CommonOptions common, PlannerConfig config)
    : common_(std::move(common)),
      config_(std::move(config)),
      served_(config_.spacecraft.begin(), config_.spacecraft.end()),
      seen_(config_.dedup_capacity) {}

Planner::~Planner() {
  shutdown();
}

bool Planner::configure() {
  auto on_event = [](const tp::Event& e) {
    if (e.kind == tp::EventKind::offered_incompatible_qos || e.kind == tp::EventKind::requested_incompatible_qos) {
      spdlog::error("incompatible QoS on {}: {} ({})", tp::to_string(e.topic), tp::to_string(e.kind), e.detail);
    } else if (e.kind == tp::EventKind::invalid_sample || e.kind == tp::EventKind::callback_failed) {
      spdlog::warn("{} on {}: {}", tp::to_string(e.kind), tp::to_string(e.topic), e.detail);
    }
  };
  auto p = component::make_participant(common_, "planner", on_event);
  if (!p) {
    spdlog::error("configure: no participant: {}", p.error().message());
    return false;
  }
  participant_ = std::move(p).value();
  auto sw = participant_->create_writer<tp::ManeuverStatus>();
  auto pw = participant_->create_writer<tp::ReferenceProfile>();
  auto hw = participant_->create_writer<tp::Heartbeat>();
  if (!sw || !pw || !hw) {
    spdlog::error("configure: writer creation failed");
    return false;
  }
  status_writer_.emplace(std::move(sw).value());
  profile_writer_.emplace(std::move(pw).value());
  heartbeat_ = std::make_unique<component::HeartbeatPublisher>(
      std::move(hw).value(), [this] { return heartbeat(); },
      std::chrono::milliseconds(static_cast<int>(common_.heartbeat_period_s * 1000.0)));
  // The reader comes last: a request can then always be answered. Requests that arrive before activate() wait in
  // the queue.
  auto rr = participant_->create_reader<tp::ManeuverRequest>(tp::TopicId::maneuver_request,
                                                             [this](const tp::ManeuverRequest& r) { on_request(r); });
  if (!rr) {
    spdlog::error("configure: request reader: {}", rr.error().message());
    return false;
  }
  request_reader_.emplace(std::move(rr).value());
  state_ = "inactive";
  spdlog::info("configured: transport {}, domain {}, instance {}, serving {}", common_.transport, common_.domain_id,
               common_.instance, served_.empty() ? std::string("every spacecraft") : fmt::format("{}", served_.size()));
  return true;
}

bool Planner::activate() {
  if (!participant_) return false;
  worker_ = std::thread([this] { worker(); });
  state_ = "active";
  heartbeat_->start();
  spdlog::info("active");
  return true;
}

void Planner::shutdown() {
  if (!participant_) return;
  // Stop intake first, so nothing is enqueued after the worker is gone; pending requests are dropped on purpose
  // (requesters re-send until they get a status, see docs/planner.md).
  request_reader_.reset();
  {
    std::lock_guard lock(queue_m_);
    stopping_ = true;
  }
  queue_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  state_ = "finalized";
  if (heartbeat_) {
    heartbeat_->stop();
    heartbeat_->publish_now();
  }
  const auto n = solves_.load();
  spdlog::info(
      "shutdown: received {}, answered {} (rejected {}, failed {}), duplicates {}, solve time mean {:.1f} us "
      "max {:.1f} us",
      received_.load(), answered_.load(), rejected_.load(), failed_.load(), duplicates_.load(),
      n == 0 ? 0.0 : solve_time_sum_us_.load() / static_cast<double>(n), solve_time_max_us_.load());
  heartbeat_.reset();
  status_writer_.reset();
  profile_writer_.reset();
  participant_.reset();
}

void Planner::on_request(const tp::ManeuverRequest& r) {
  received_.fetch_add(1, std::memory_order_relaxed);
  std::lock_guard lock(queue_m_);
  if (queue_.size() >= config_.queue_capacity) {
    // Dropped without an answer, so that a request id is never answered twice; the requester re-sends it.
    spdlog::warn("queue full ({}): request {} dropped", queue_.size(), r.request_id);
    return;
  }
  queue_.push_back(r);
  queue_cv_.notify_one();
}

void Planner::worker() {
  for (;;) {
    tp::ManeuverRequest r;
    {
      std::unique_lock lock(queue_m_);
      const auto ready = [this] { return stopping_ || !queue_.empty(); };
      if (config_.status_retention > 0 && retained_statuses_.size() > config_.status_retention) {
        // Statuses wait for their acknowledgement to be retired: look again when idle, not only on the next answer.
        if (!queue_cv_.wait_for(lock, std::chrono::milliseconds(100), ready)) {
          lock.unlock();
          retire_acknowledged_statuses();
          continue;
        }
      } else {
        queue_cv_.wait(lock, ready);
      }
      if (stopping_) return;
      r = std::move(queue_.front());
      queue_.pop_front();
    }
    try {
      handle(r);
    } catch (const std::exception& e) {
      // Bad input must never stop the planner: whatever went wrong, answer and carry on.
      spdlog::error("request {}: unexpected exception: {}", r.request_id, e.what());
      answer(r, tp::StatusCode::failed, "internal_error", e.what(), 0.0);
    }
  }
}

void Planner::handle(const tp::ManeuverRequest& r) {
  if (!served_.empty() && !served_.contains(r.spacecraft_id)) {
    ignored_.fetch_add(1, std::memory_order_relaxed);
    spdlog::debug("request {} for spacecraft {} not served here", r.request_id, r.spacecraft_id);
    return;
  }
  if (!seen_.insert(r.spacecraft_id + '\x1f' + r.request_id)) {
    duplicates_.fetch_add(1, std::memory_order_relaxed);
    spdlog::debug("duplicate request {} ignored (already answered)", r.request_id);
    return;
  }
  if (r.request_id.empty()) {
    answer(r, tp::StatusCode::rejected, "bad_request", "empty request_id", 0.0);
    return;
  }
  const std::string& method_name = r.method.empty() ? config_.default_method : r.method;
  const auto method = solver::method_from_string(method_name);
  if (!method) {
    answer(r, tp::StatusCode::rejected, "unknown_method", "unknown method '" + method_name.substr(0, 40) + "'", 0.0);
    return;
  }
  if (!std::isfinite(r.sample_period_s) || r.sample_period_s < 0.0 || !std::isfinite(r.epoch_s)) {
    answer(r, tp::StatusCode::rejected, "bad_request", "sample_period_s and epoch_s must be finite, period >= 0", 0.0);
    return;
  }

  solver::ManeuverSpec spec;
  spec.q0 = solver::from_wxyz(r.q0);
  spec.w0_rad_s = {r.w0_rad_s[0], r.w0_rad_s[1], r.w0_rad_s[2]};
  spec.qT = solver::from_wxyz(r.qT);
  spec.wT_rad_s = {r.wT_rad_s[0], r.wT_rad_s[1], r.wT_rad_s[2]};
  spec.T_s = r.T_s;
  solver::SolveOptions options;
  options.method = *method;

  if (config_.inject_delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(config_.inject_delay_ms));
  const auto t0 = Clock::now();
  const solver::Result<solver::Profile> result = solver::solve(spec, options);
  const double solve_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  solves_.fetch_add(1, std::memory_order_relaxed);
  solve_time_sum_us_.store(solve_time_sum_us_.load() + solve_us);
  if (solve_us > solve_time_max_us_.load()) solve_time_max_us_.store(solve_us);

  if (!result) {
    const auto code = result.error().code();
    answer(r, solver::is_rejection(code) ? tp::StatusCode::rejected : tp::StatusCode::failed, solver::to_string(code),
           result.error().message(), solve_us);
    return;
  }
  // Profile before status: a requester that sees "ok" can already read the profile (transient-local).
  auto encoded =
      tp::make_reference_profile(result.value(), r.spacecraft_id, r.request_id, r.epoch_s, r.sample_period_s);
  if (!encoded) {
    // Only the sampled copy can fail (too many samples for the IDL bound): the request asked for it.
    answer(r, tp::StatusCode::rejected, "bad_sample_time", encoded.error().message(), solve_us);
    return;
  }
  const tp::ReferenceProfile& msg = encoded.value();
  if (auto s = profile_writer_->write(msg); !s) {
    answer(r, tp::StatusCode::failed, "publish_failed", s.error().message().substr(0, 150), solve_us);
    return;
  }
  answer(r, tp::StatusCode::ok, "", "", solve_us);
  spdlog::info("request {} ({}): {} J={:.6g} rad^2/s^3 J_nd={:.6g} in {:.1f} us", r.request_id, r.spacecraft_id,
               msg.method, msg.J_rad2_s3, msg.J_nd, solve_us);
}

void Planner::answer(const tp::ManeuverRequest& r, tp::StatusCode code, std::string_view error_code,
                     std::string_view message, double solve_time_us) {
  tp::ManeuverStatus s;
  s.spacecraft_id = r.spacecraft_id;
  s.request_id = r.request_id;
  s.code = code;
  s.error_code = std::string(error_code.substr(0, tp::kMaxErrorCodeLength));
  s.error_message = std::string(message.substr(0, tp::kMaxErrorMessageLength));
  s.solve_time_us = solve_time_us;
  if (code != tp::StatusCode::ok) {
    spdlog::info("request {} ({}): {} {}: {}", r.request_id, r.spacecraft_id, tp::to_string(code), s.error_code,
                 s.error_message);
  }
  if (auto st = status_writer_->write(s); !st) {
    spdlog::error("status for {} not written: {}", r.request_id, st.error().message());
    return;
  }
  answered_.fetch_add(1, std::memory_order_relaxed);
  if (config_.status_retention > 0) {
    retained_statuses_.emplace_back(s.spacecraft_id, s.request_id);
    retire_acknowledged_statuses();
  }
  if (code == tp::StatusCode::rejected) rejected_.fetch_add(1, std::memory_order_relaxed);
  if (code == tp::StatusCode::failed) failed_.fetch_add(1, std::memory_order_relaxed);
}

// Beyond `status_retention`, the oldest statuses are unregistered, but only once every reader has acknowledged
// them: with keep-last 1 the unregistration replaces the answer, and a reader that lags more than the retention
// (a burst, a stalled requester) would otherwise never get it. Until then the queue grows past the retention; the
// next answer tries again. Bounded: at most the excess is examined, and it stops at the first unacknowledged one.
void Planner::retire_acknowledged_statuses() {
  while (retained_statuses_.size() > config_.status_retention) {
    tp::ManeuverStatus oldest;
    oldest.spacecraft_id = retained_statuses_.front().first;
    oldest.request_id = retained_statuses_.front().second;
    if (!status_writer_->acknowledged(oldest)) return;
    retained_statuses_.pop_front();
    if (auto st = status_writer_->unregister_instance(oldest); !st) {
      spdlog::warn("status for {} not retired: {}", oldest.request_id, st.error().message());
    }
  }
}

tp::Heartbeat Planner::heartbeat() const {
  tp::Heartbeat hb = component::base_heartbeat("planner", common_, state_.load(), started_, participant_.get());
  hb.received = received_.load();
  hb.answered = answered_.load();
  hb.rejected = rejected_.load();
  hb.failed = failed_.load();
  const auto n = solves_.load();
  hb.solves = n;
  hb.solve_time_mean_us = n == 0 ? 0.0 : solve_time_sum_us_.load() / static_cast<double>(n);
  hb.solve_time_max_us = solve_time_max_us_.load();
  spdlog::debug("heartbeat: received {} answered {} solves {} mean {:.1f} us max {:.1f} us", hb.received, hb.answered,
                n, hb.solve_time_mean_us, hb.solve_time_max_us);
  return hb;
}

}  // namespace poinsot::planner
