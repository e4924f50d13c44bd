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
      core_(std::move(config), [this] { return clock_.now_s(); }) {
  const auto period = std::chrono::duration_cast<component::Watchdog::Clock::duration>(
      std::chrono::duration<double>(core_.config().watchdog_period_s));
  // At least one: the parameter table bounds the flag and the key (1..16), a config built in code is not checked.
  const std::size_t workers = std::max<std::size_t>(1, core_.config().worker_threads);
  for (std::size_t i = 0; i < workers; ++i) lanes_.push_back(std::make_unique<Lane>(period));
}

std::size_t Planner::lane_of(std::string_view spacecraft_id, std::size_t workers) noexcept {
  if (workers <= 1) return 0;
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a, 64 bits: cheap, and the same shard in every run and build
  for (const char ch : spacecraft_id) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ULL;
  }
  return static_cast<std::size_t>(h % workers);
}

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
      "lead {} s, {} worker(s)",
      common().transport, common().domain_id, common().instance,
      core_.served_count() == 0 ? std::string("every spacecraft") : fmt::format("{}", core_.served_count()),
      clock_.use_sim_time() ? "poinsot/clock (use_sim_time)" : "UNIX time", core_.config().epoch_lead_s,
      core_.config().max_epoch_age_s, core_.config().max_epoch_lead_s, lanes_.size());
  return true;
}

bool Planner::on_activate() {
  for (auto& lane : lanes_) lane->thread = std::thread([this, l = lane.get()] { worker(*l); });
  spdlog::info("active");
  return true;
}

// Stop intake first, so nothing is enqueued after the worker is gone; pending requests are dropped on purpose
// (requesters re-send until they get a status, see docs/planner.md).
void Planner::on_stop_intake() {
  request_reader_.reset();
  command_reader_.reset();
  clock_reader_.reset();
  for (auto& lane : lanes_) {
    {
      std::lock_guard lock(lane->m);
      lane->stopping = true;
    }
    lane->cv.notify_all();
  }
  for (auto& lane : lanes_) {
    if (lane->thread.joinable()) lane->thread.join();
  }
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
  const auto tick = std::min<component::Watchdog::Clock::duration>(std::chrono::milliseconds(100),
                                                                   lanes_.front()->watchdog.period() / 10);
  while (!shutdown.wait_for(tick)) check_watchdog(component::Watchdog::Clock::now());
  return 0;
}

void Planner::check_watchdog(component::Watchdog::Clock::time_point now) {
  // The worker that has held its request longest decides: one stuck worker is a degraded planner, even while the
  // others keep answering (their spacecraft are served, the stuck one's are not).
  std::size_t worst = 0;
  auto longest = component::Watchdog::Clock::duration::zero();
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    const auto held = lanes_[i]->watchdog.held(now);
    if (held > longest) {
      longest = held;
      worst = i;
    }
  }
  Lane& lane = *lanes_[worst];
  const bool overdue = longest > lane.watchdog.period();
  if (overdue == (state() == component::LifecycleState::degraded)) return;
  std::string id;
  {
    std::lock_guard lock(lane.in_hand_m);
    id = lane.in_hand;
  }
  const std::string who = lanes_.size() > 1 ? fmt::format("worker {} of {}", worst + 1, lanes_.size()) : "worker";
  const double held_s = std::chrono::duration<double>(longest).count();
  set_degraded(overdue, overdue ? fmt::format("{} has held request {} for {:.3f} s (watchdog_period_s {:g})", who, id,
                                              held_s, core_.config().watchdog_period_s)
                                : "worker making progress again");
}

void Planner::on_request(const tp::ManeuverRequest& r) {
  const auto taken = StageTiming::Clock::now();
  received_.fetch_add(1, std::memory_order_relaxed);
  // queue_capacity bounds the requests pending over all workers: a slot is claimed before the lane's lock is taken,
  // and given back if there was none.
  const std::size_t capacity = core_.config().queue_capacity;
  if (pending_.fetch_add(1, std::memory_order_relaxed) >= capacity) {
    pending_.fetch_sub(1, std::memory_order_relaxed);
    // Dropped without an answer, so that a request id is never answered twice; the requester re-sends it.
    queue_dropped_.fetch_add(1, std::memory_order_relaxed);
    if (!dropping_.exchange(true, std::memory_order_relaxed)) {
      raise(EventId::request_dropped,
            fmt::format("queue full ({}): request {} ({}) dropped; further drops counted in the heartbeat until "
                        "the queue accepts again",
                        capacity, r.request_id, r.spacecraft_id));
    }
    return;
  }
  dropping_.store(false, std::memory_order_relaxed);
  Lane& lane = *lanes_[lane_of(r.spacecraft_id, lanes_.size())];
  {
    std::lock_guard lock(lane.m);
    lane.queue.push_back(r);
    lane.taken_at.push_back(taken);
  }
  timing_.add(Stage::take, taken, StageTiming::Clock::now());
  // Notified outside the lock: the worker it wakes need not block on the mutex at once.
  lane.cv.notify_one();
}

void Planner::on_command(const tp::ManeuverCommand& c) {
  // To the worker of the command's spacecraft: the one that holds, or will take, that spacecraft's requests.
  Lane& lane = *lanes_[lane_of(c.spacecraft_id, lanes_.size())];
  {
    std::lock_guard lock(lane.m);
    if (lane.commands.size() >= core_.config().queue_capacity) {
      spdlog::warn("command queue full ({}): command {} dropped", lane.commands.size(), c.command_id);
      return;
    }
    lane.commands.push_back(c);
  }
  lane.cv.notify_one();
}

void Planner::worker(Lane& lane) {
  for (;;) {
    tp::ManeuverRequest r;
    std::optional<tp::ManeuverCommand> c;
    StageTiming::Clock::time_point taken;
    {
      std::unique_lock lock(lane.m);
      const auto ready = [&lane] { return lane.stopping || !lane.queue.empty() || !lane.commands.empty(); };
      const std::size_t retention = core_.config().status_retention;
      if (retention > 0 && retained_count_.load(std::memory_order_relaxed) > retention) {
        // Statuses wait for their acknowledgement to be retired: look again when idle, not only on the next answer.
        if (!lane.cv.wait_for(lock, std::chrono::milliseconds(100), ready)) {
          lock.unlock();
          retire_acknowledged_statuses();
          continue;
        }
      } else {
        lane.cv.wait(lock, ready);
      }
      if (lane.stopping) return;
      if (!lane.commands.empty()) {
        c = std::move(lane.commands.front());
        lane.commands.pop_front();
      } else {
        r = std::move(lane.queue.front());
        lane.queue.pop_front();
        taken = lane.taken_at.front();
        lane.taken_at.pop_front();
        pending_.fetch_sub(1, std::memory_order_relaxed);
      }
    }
    if (c) {
      serve_command(*c);
    } else {
      serve_request(lane, r, taken);
    }
  }
}

void Planner::serve_command(const tp::ManeuverCommand& c) {
  try {
    // Not answers: each replaces the request's earlier answer (same instance), already counted and retained.
    for (const tp::ManeuverStatus& s : core_.command(c)) {
      raise(EventId::request_cancelled,
            fmt::format("request {} ({}): {}: {}", s.request_id, s.spacecraft_id, s.error_code, s.error_message));
      if (auto st = status_writer_->write(s); !st) {
        spdlog::error("status for {} not written: {}", s.request_id, st.error().message());
      }
    }
  } catch (const std::exception& e) {
    spdlog::error("command {}: unexpected exception: {}", c.command_id, e.what());
  }
}

void Planner::serve_request(Lane& lane, const tp::ManeuverRequest& r, StageTiming::Clock::time_point taken) {
  {
    std::lock_guard lock(lane.in_hand_m);
    lane.in_hand = r.request_id;
  }
  lane.watchdog.begin(component::Watchdog::Clock::now());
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
  lane.watchdog.end();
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
    // Debug, not info: a synchronous line on every request was a measurable share of its time (issue 15); the
    // answer itself is on the bus, and the shutdown line counts them.
    spdlog::debug("request {} ({}): {} J={:.6g} rad^2/s^3 J_nd={:.6g} in {:.1f} us", r.request_id, r.spacecraft_id,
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
    std::lock_guard lock(retention_m_);
    retained_statuses_.emplace_back(s.spacecraft_id, s.request_id);
    retire_acknowledged_statuses_locked();
  }
  if (s.code == tp::StatusCode::rejected) rejected_.fetch_add(1, std::memory_order_relaxed);
  if (s.code == tp::StatusCode::failed) failed_.fetch_add(1, std::memory_order_relaxed);
}

// Beyond `status_retention`, the oldest statuses are unregistered, but only once every reader has acknowledged
// them: with keep-last 1 the unregistration replaces the answer, and a reader that lags more than the retention
// (a burst, a stalled requester) would otherwise never get it. Until then the queue grows past the retention; the
// next answer tries again. Bounded: at most the excess is examined, and it stops at the first unacknowledged one.
// Under retention_m_ (the workers share the list); a worker answering meanwhile waits for the lock.
void Planner::retire_acknowledged_statuses() {
  std::lock_guard lock(retention_m_);
  retire_acknowledged_statuses_locked();
}

void Planner::retire_acknowledged_statuses_locked() {
  while (retained_statuses_.size() > core_.config().status_retention) {
    tp::ManeuverStatus oldest;
    oldest.spacecraft_id = retained_statuses_.front().first;
    oldest.request_id = retained_statuses_.front().second;
    const tp::Acknowledgement ack = status_writer_->acknowledgement(oldest);
    // Policy where the vendor cannot tell (Cyclone 0.10): retire at once, as before acknowledgement() existed.
    // Waiting would never retire anything there (the whole-writer query never succeeds while a reader stays
    // matched), and Cyclone handles an immediate retirement correctly (docs/planner.md, docs/transport.md).
    if (ack == tp::Acknowledgement::pending) break;
    retained_statuses_.pop_front();
    if (auto st = status_writer_->unregister_instance(oldest); !st) {
      spdlog::warn("status for {} not retired: {}", oldest.request_id, st.error().message());
    }
  }
  retained_count_.store(retained_statuses_.size(), std::memory_order_relaxed);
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
