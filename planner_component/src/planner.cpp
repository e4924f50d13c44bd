#include "planner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

namespace poinsot::planner {

namespace tp = poinsot::transport;

using component::EventId;

Planner::Planner(component::CommonOptions common, PlannerConfig config)
    : ComponentBase("planner", std::move(common)),
      clock_(config.use_sim_time),
      core_(std::move(config), [this] { return clock_.now_s(); }),
      watchdog_(std::chrono::duration_cast<component::Watchdog::Clock::duration>(
          std::chrono::duration<double>(core_.config().watchdog_period_s))) {}

Planner::~Planner() {
  shutdown();
}

bool Planner::on_configure() {
  status_writer_ = make_writer<tp::ManeuverStatus>();
  profile_writer_ = make_writer<tp::ReferenceProfile>();
  if (!status_writer_ || !profile_writer_) return false;
  // The reader comes last: a request can then always be answered. Requests that arrive before activate() wait in
  // the queue.
  if (clock_.use_sim_time()) {
    clock_reader_ = make_reader<tp::ClockTick>([this](const tp::ClockTick& t) { clock_.on_tick(t); });
    if (!clock_reader_) return false;
  }
  command_reader_ = make_reader<tp::ManeuverCommand>([this](const tp::ManeuverCommand& c) { on_command(c); });
  request_reader_ = make_reader<tp::ManeuverRequest>([this](const tp::ManeuverRequest& r) { on_request(r); });
  if (!request_reader_ || !command_reader_) return false;
  spdlog::info(
      "configured: transport {}, domain {}, instance {}, serving {}, clock {}, epoch lead {} s, max age {} s, max "
      "lead {} s",
      common().transport, common().domain_id, common().instance,
      core_.served_count() == 0 ? std::string("every spacecraft") : fmt::format("{}", core_.served_count()),
      clock_.use_sim_time() ? "poinsot/clock (use_sim_time)" : "UNIX time", core_.config().epoch_lead_s,
      core_.config().max_epoch_age_s, core_.config().max_epoch_lead_s);
  return true;
}

bool Planner::on_activate() {
  worker_ = std::thread([this] { worker(); });
  spdlog::info("active");
  return true;
}

// Stop intake first, so nothing is enqueued after the worker is gone; pending requests are dropped on purpose
// (requesters re-send until they get a status, see docs/planner.md).
void Planner::on_stop_intake() {
  request_reader_.reset();
  command_reader_.reset();
  clock_reader_.reset();
  {
    std::lock_guard lock(queue_m_);
    stopping_ = true;
  }
  queue_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void Planner::on_release() {
  spdlog::info(
      "shutdown: received {}, answered {} (rejected {}, failed {}), duplicates {}, solve time mean {:.1f} us "
      "max {:.1f} us",
      received_.load(), answered_.load(), rejected_.load(), failed_.load(), core_.duplicates(),
      core_.solve_time_mean_us(), core_.solve_time_max_us());
  timing_.log(spdlog::level::info);
  status_writer_.reset();
  profile_writer_.reset();
}

int Planner::run(component::Shutdown& shutdown) {
  const auto tick =
      std::min<component::Watchdog::Clock::duration>(std::chrono::milliseconds(100), watchdog_.period() / 10);
  while (!shutdown.wait_for(tick)) check_watchdog(component::Watchdog::Clock::now());
  return 0;
}

void Planner::check_watchdog(component::Watchdog::Clock::time_point now) {
  const bool overdue = watchdog_.overdue(now);
  if (overdue == (state() == component::LifecycleState::degraded)) return;
  std::string id;
  {
    std::lock_guard lock(in_hand_m_);
    id = in_hand_;
  }
  const double held_s = std::chrono::duration<double>(watchdog_.held(now)).count();
  set_degraded(overdue, overdue ? fmt::format("worker has held request {} for {:.3f} s (watchdog_period_s {:g})", id,
                                              held_s, core_.config().watchdog_period_s)
                                : "worker making progress again");
}

void Planner::on_request(const tp::ManeuverRequest& r) {
  const auto taken = StageTiming::Clock::now();
  received_.fetch_add(1, std::memory_order_relaxed);
  {
    std::lock_guard lock(queue_m_);
    if (queue_.size() >= core_.config().queue_capacity) {
      // Dropped without an answer, so that a request id is never answered twice; the requester re-sends it.
      queue_dropped_.fetch_add(1, std::memory_order_relaxed);
      if (!dropping_) {
        raise(EventId::request_dropped,
              fmt::format("queue full ({}): request {} ({}) dropped; further drops counted in the heartbeat until "
                          "the queue accepts again",
                          queue_.size(), r.request_id, r.spacecraft_id));
      }
      dropping_ = true;
      return;
    }
    dropping_ = false;
    queue_.push_back(r);
    taken_at_.push_back(taken);
    // Under the lock: the middleware may call back from more than one thread, and a histogram has one writer.
    timing_.add(Stage::take, taken, StageTiming::Clock::now());
  }
  // Notified outside the lock: the worker it wakes need not block on the mutex at once.
  queue_cv_.notify_one();
}

void Planner::on_command(const tp::ManeuverCommand& c) {
  std::lock_guard lock(queue_m_);
  if (commands_.size() >= core_.config().queue_capacity) {
    spdlog::warn("command queue full ({}): command {} dropped", commands_.size(), c.command_id);
    return;
  }
  commands_.push_back(c);
  queue_cv_.notify_one();
}

void Planner::worker() {
  for (;;) {
    tp::ManeuverRequest r;
    std::optional<tp::ManeuverCommand> c;
    StageTiming::Clock::time_point taken;
    {
      std::unique_lock lock(queue_m_);
      const auto ready = [this] { return stopping_ || !queue_.empty() || !commands_.empty(); };
      const std::size_t retention = core_.config().status_retention;
      if (retention > 0 && retained_statuses_.size() > retention) {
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
      if (!commands_.empty()) {
        c = std::move(commands_.front());
        commands_.pop_front();
      } else {
        r = std::move(queue_.front());
        queue_.pop_front();
        taken = taken_at_.front();
        taken_at_.pop_front();
      }
    }
    if (c) {
      try {
        // Not answers: each replaces the request's earlier answer (same instance), already counted and retained.
        for (const tp::ManeuverStatus& s : core_.command(*c)) {
          raise(EventId::request_cancelled,
                fmt::format("request {} ({}): {}: {}", s.request_id, s.spacecraft_id, s.error_code, s.error_message));
          if (auto st = status_writer_->write(s); !st) {
            spdlog::error("status for {} not written: {}", s.request_id, st.error().message());
          }
        }
      } catch (const std::exception& e) {
        spdlog::error("command {}: unexpected exception: {}", c->command_id, e.what());
      }
      continue;
    }
    {
      std::lock_guard lock(in_hand_m_);
      in_hand_ = r.request_id;
    }
    watchdog_.begin(component::Watchdog::Clock::now());
    try {
      const auto started = StageTiming::Clock::now();
      timing_.add(Stage::queue, taken, started);
      // The accepted status goes out before the solve; the final answer replaces it (same instance).
      Outcome outcome = core_.handle(r, [this](const tp::ManeuverStatus& s) {
        if (auto st = status_writer_->write(s); !st) {
          spdlog::warn("accepted status for {} not written: {}", s.request_id, st.error().message());
        }
      });
      const double handle_us = StageTiming::us_between(started, StageTiming::Clock::now());
      if (outcome.kind == Outcome::Kind::answered) {
        timing_.add(Stage::handle, handle_us);
        timing_.add(Stage::solve, outcome.status.solve_time_us);
        timing_.add(Stage::encode, std::max(0.0, handle_us - outcome.status.solve_time_us));
      }
      publish(r, std::move(outcome), taken);
    } catch (const std::exception& e) {
      // Bad input must never stop the planner: whatever went wrong, answer and carry on.
      spdlog::error("request {}: unexpected exception: {}", r.request_id, e.what());
      answer(Core::status_of(r, PlannerError::internal_error, e.what(), 0.0));
    }
    watchdog_.end();
  }
}

void Planner::publish(const tp::ManeuverRequest& r, Outcome outcome, StageTiming::Clock::time_point taken) {
  using Clock = StageTiming::Clock;
  if (outcome.kind != Outcome::Kind::answered) return;
  if (outcome.profile) {
    // Profile before status: a requester that sees "ok" can already read the profile (transient-local).
    const tp::ReferenceProfile& msg = *outcome.profile;
    const auto t0 = Clock::now();
    if (auto s = profile_writer_->write(msg); !s) {
      answer(Core::status_of(r, PlannerError::publish_failed, s.error().message().substr(0, 150),
                             outcome.status.solve_time_us));
      return;
    }
    const auto t1 = Clock::now();
    timing_.add(Stage::profile_write, t0, t1);
    answer(outcome.status);
    const auto t2 = Clock::now();
    timing_.add(Stage::status_write, t1, t2);
    timing_.add(Stage::total, taken, t2);
    spdlog::info("request {} ({}): {} J={:.6g} rad^2/s^3 J_nd={:.6g} in {:.1f} us", r.request_id, r.spacecraft_id,
                 msg.method, msg.J_rad2_s3, msg.J_nd, outcome.status.solve_time_us);
    if (!outcome.status.error_message.empty()) {
      spdlog::warn("request {} ({}): {}", r.request_id, r.spacecraft_id, outcome.status.error_message);
    }
    timing_.add(Stage::log, t2, Clock::now());
    return;
  }
  const auto t0 = Clock::now();
  answer(outcome.status);
  const auto t1 = Clock::now();
  timing_.add(Stage::status_write, t0, t1);
  timing_.add(Stage::total, taken, t1);
}

void Planner::answer(const tp::ManeuverStatus& s) {
  if (s.code != tp::StatusCode::ok) {
    raise(s.code == tp::StatusCode::rejected ? EventId::request_rejected : EventId::request_failed,
          fmt::format("request {} ({}): {}: {}", s.request_id, s.spacecraft_id, s.error_code, s.error_message));
  }
  if (auto st = status_writer_->write(s); !st) {
    raise(EventId::publish_failed, fmt::format("status for {} not written: {}", s.request_id, st.error().message()));
    return;
  }
  answered_.fetch_add(1, std::memory_order_relaxed);
  if (core_.config().status_retention > 0) {
    retained_statuses_.emplace_back(s.spacecraft_id, s.request_id);
    retire_acknowledged_statuses();
  }
  if (s.code == tp::StatusCode::rejected) rejected_.fetch_add(1, std::memory_order_relaxed);
  if (s.code == tp::StatusCode::failed) failed_.fetch_add(1, std::memory_order_relaxed);
}

// Beyond `status_retention`, the oldest statuses are unregistered, but only once every reader has acknowledged
// them: with keep-last 1 the unregistration replaces the answer, and a reader that lags more than the retention
// (a burst, a stalled requester) would otherwise never get it. Until then the queue grows past the retention; the
// next answer tries again. Bounded: at most the excess is examined, and it stops at the first unacknowledged one.
void Planner::retire_acknowledged_statuses() {
  while (retained_statuses_.size() > core_.config().status_retention) {
    tp::ManeuverStatus oldest;
    oldest.spacecraft_id = retained_statuses_.front().first;
    oldest.request_id = retained_statuses_.front().second;
    const tp::Acknowledgement ack = status_writer_->acknowledgement(oldest);
    // Policy where the vendor cannot tell (Cyclone 0.10): retire at once, as before acknowledgement() existed.
    // Waiting would never retire anything there (the whole-writer query never succeeds while a reader stays
    // matched), and Cyclone handles an immediate retirement correctly (docs/planner.md, docs/transport.md).
    if (ack == tp::Acknowledgement::pending) return;
    retained_statuses_.pop_front();
    if (auto st = status_writer_->unregister_instance(oldest); !st) {
      spdlog::warn("status for {} not retired: {}", oldest.request_id, st.error().message());
    }
  }
}

void Planner::fill_heartbeat(tp::Heartbeat& hb) const {
  hb.received = received_.load();
  hb.answered = answered_.load();
  hb.rejected = rejected_.load();
  hb.failed = failed_.load();
  hb.solves = core_.solves();
  hb.solve_time_mean_us = core_.solve_time_mean_us();
  hb.solve_time_max_us = core_.solve_time_max_us();
  hb.queue_dropped = queue_dropped_.load();
  hb.duplicates = core_.duplicates();
  spdlog::debug("heartbeat: received {} answered {} solves {} mean {:.1f} us max {:.1f} us", hb.received, hb.answered,
                hb.solves, hb.solve_time_mean_us, hb.solve_time_max_us);
  timing_.log(spdlog::level::debug);
}

}  // namespace poinsot::planner
