#include "sim.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "poinsot/component/mission_clock.hpp"
#include "poinsot/transport/profile_codec.hpp"

namespace poinsot::sim {

namespace tp = poinsot::transport;
using Clock = std::chrono::steady_clock;
using solver::Vec3;

namespace {
constexpr std::size_t kMaxCachedRequests = 1024;

Vec3 vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}
}  // namespace

Sim::Sim(component::CommonOptions common, SimConfig config)
    : ComponentBase("sim", std::move(common)),
      config_(std::move(config)),
      stepper_(config_, component::MissionClock::unix_now_s()) {
  if (config_.time_mode == "scaled") mode_ = TimeMode::scaled;
  if (config_.time_mode == "afap") mode_ = TimeMode::afap;
}

Sim::~Sim() {
  shutdown();
}

bool Sim::on_configure() {
  if (config_.time_mode != "realtime" && config_.time_mode != "scaled" && config_.time_mode != "afap") {
    spdlog::error("configure: time_mode '{}' is not realtime, scaled or afap", config_.time_mode);
    return false;
  }
  if (!(config_.integration_rate_hz > 0.0) || !(config_.telemetry_rate_hz > 0.0) || !(config_.time_scale > 0.0) ||
      config_.disturbance_rad_s2.size() != 3) {
    spdlog::error("configure: rates and time_scale must be > 0, disturbance_rad_s2 three numbers");
    return false;
  }
  if (config_.dynamics != "kinematic" && config_.dynamics != "rigid_body") {
    spdlog::error("configure: dynamics '{}' is not kinematic or rigid_body", config_.dynamics);
    return false;
  }
  if (const auto inertia = configured_inertia(config_); !inertia.ok()) {
    spdlog::error("configure: sim.inertia_kg_m2: {}", inertia.error().message());
    return false;
  }
  telemetry_writer_ = make_writer<tp::AttitudeTelemetry>();
  if (!telemetry_writer_) return false;
  if (mode_ != TimeMode::realtime) {
    clock_writer_ = make_writer<tp::ClockTick>();
    if (!clock_writer_) return false;
  }
  request_reader_ = make_reader<tp::ManeuverRequest>([this](const tp::ManeuverRequest& r) { on_request(r); });
  command_reader_ = make_reader<tp::ManeuverCommand>([this](const tp::ManeuverCommand& c) { on_command(c); });
  profile_reader_ = make_reader<tp::ReferenceProfile>([this](const tp::ReferenceProfile& m) { on_profile(m); });
  if (!request_reader_ || !profile_reader_ || !command_reader_) return false;
  spdlog::info(
      "configured: spacecraft {}, {} dynamics, {} time (x{}), RK4 {} Hz, telemetry {} Hz, feedback {}, transport {}, "
      "domain {}, clock t = {:.3f} s{}",
      config_.spacecraft, config_.dynamics, config_.time_mode, config_.time_scale, config_.integration_rate_hz,
      config_.telemetry_rate_hz, config_.feedback ? "on" : "off", common().transport, common().domain_id,
      stepper_.t_s(), clock_writer_ ? " (published on poinsot/clock)" : "");
  return true;
}

void Sim::on_stop_intake() {
  profile_reader_.reset();
  request_reader_.reset();
  command_reader_.reset();
}

void Sim::on_release() {
  telemetry_writer_.reset();
  clock_writer_.reset();
  spdlog::info("shutdown: profiles received {}, manoeuvres completed {}", profiles_received_.load(), completed_.load());
}

void Sim::on_request(const tp::ManeuverRequest& r) {
  if (r.spacecraft_id != config_.spacecraft) return;
  std::lock_guard lock(inbox_m_);
  if (requests_.size() >= kMaxCachedRequests) requests_.clear();  // only the newest few matter
  requests_[r.request_id] = r;
}

void Sim::on_profile(const tp::ReferenceProfile& m) {
  if (m.spacecraft_id != config_.spacecraft) return;
  profiles_received_.fetch_add(1, std::memory_order_relaxed);
  if (const std::string why = refusal(config_, m); !why.empty()) {
    profiles_rejected_.fetch_add(1, std::memory_order_relaxed);
    spdlog::error("profile {} refused: {}", m.request_id, why);
    return;
  }
  auto profile = tp::to_solver_profile(m);
  if (!profile) {
    profiles_rejected_.fetch_add(1, std::memory_order_relaxed);
    raise(component::EventId::profile_refused,
          "profile " + m.request_id + " refused: " + std::string(profile.error().message()));
    return;
  }
  Flight f{m, profile.value(), std::nullopt, std::nullopt, std::nullopt};
  std::lock_guard lock(inbox_m_);
  if (const auto it = requests_.find(m.request_id); it != requests_.end()) {
    const tp::ManeuverRequest& r = it->second;
    f.initial = State{solver::from_wxyz(r.q0).normalized(), vec(r.w0_rad_s)};
    f.qT = solver::from_wxyz(r.qT).normalized();
    f.wT = vec(r.wT_rad_s);
  }
  inbox_.push_back(std::move(f));
}

void Sim::on_command(const tp::ManeuverCommand& c) {
  if (c.spacecraft_id != config_.spacecraft) return;
  std::lock_guard lock(inbox_m_);
  if (command_ids_.size() >= kMaxCachedRequests) command_ids_.clear();
  if (!command_ids_.insert(c.command_id).second) return;  // a re-sent command
  commands_.push_back(c);
}

// A tick at most every 50 ms of wall time, and at once when a flight starts or ends (the rate changes then).
void Sim::publish_clock(bool now) {
  if (!clock_writer_) return;
  const auto wall = Clock::now();
  const bool flying = stepper_.flying();
  if (!now && flying == last_tick_flying_ && wall - last_tick_wall_ < std::chrono::milliseconds(50)) return;
  tp::ClockTick tick;
  tick.source = common().instance;
  tick.t_s = stepper_.t_s();
  tick.rate = 1.0;
  if (flying && mode_ == TimeMode::scaled) tick.rate = config_.time_scale;
  if (flying && mode_ == TimeMode::afap) {
    const double wall_s = std::chrono::duration<double>(wall - last_tick_wall_).count();
    tick.rate = (last_tick_flying_ && wall_s > 0.0) ? std::max(1.0, (tick.t_s - last_tick_t_s_) / wall_s) : 1.0;
  }
  last_tick_t_s_ = tick.t_s;
  last_tick_wall_ = wall;
  last_tick_flying_ = flying;
  if (auto s = clock_writer_->write(tick); !s) spdlog::warn("clock tick not written: {}", s.error().message());
}

void Sim::publish(const Telemetry& t) {
  for (int i = 0; i < t.repeats; ++i) {
    if (auto s = telemetry_writer_->write(t.msg); !s) spdlog::warn("telemetry not written: {}", s.error().message());
    if (mode_ == TimeMode::afap && config_.afap_publish_pause_us > 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(config_.afap_publish_pause_us));
    }
  }
}

void Sim::report(const ManeuverReport& r) {
  if (!r.stopped_by.empty()) {
    raise(component::EventId::flight_stopped,
          fmt::format("{} stopped by {} at t = {:.3f} s after {} steps; holding q = [{:.9f}, {:.9f}, {:.9f}, {:.9f}]",
                      r.request_id, r.stopped_by, r.t_end_s, r.steps, r.hold_q.w(), r.hold_q.x(), r.hold_q.y(),
                      r.hold_q.z()));
    std::printf(
        "{\"request_id\":\"%s\",\"stopped_by\":\"%s\",\"t_end_s\":%.6f,\"hold_q\":[%.12f,%.12f,%.12f,%.12f],"
        "\"steps\":%llu,\"telemetry_samples\":%llu,\"wall_s\":%.6f}\n",
        r.request_id.c_str(), r.stopped_by.c_str(), r.t_end_s, r.hold_q.w(), r.hold_q.x(), r.hold_q.y(), r.hold_q.z(),
        static_cast<unsigned long long>(r.steps), static_cast<unsigned long long>(r.telemetry_samples), r.wall_s);
    std::fflush(stdout);
    completed_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  spdlog::info(
      "{} complete at t = {:.3f} s: terminal attitude error: {:.6g} arcsec, rate error {:.3g} rad/s, peak "
      "tracking error {:.6g} arcsec, {} steps in {:.3f} s wall",
      r.request_id, stepper_.t_s(), r.terminal_attitude_error_arcsec, r.terminal_rate_error_rad_s,
      r.peak_tracking_error_arcsec, r.steps, r.wall_s);
  // One JSON line per manoeuvre on stdout: the machine-readable report test harnesses read.
  std::printf(
      "{\"request_id\":\"%s\",\"terminal_attitude_error_arcsec\":%.9g,\"terminal_rate_error_rad_s\":%.9g,"
      "\"peak_tracking_error_arcsec\":%.9g,\"steps\":%llu,\"telemetry_samples\":%llu,\"wall_s\":%.6f,"
      "\"t_end_s\":%.6f}\n",
      r.request_id.c_str(), r.terminal_attitude_error_arcsec, r.terminal_rate_error_rad_s, r.peak_tracking_error_arcsec,
      static_cast<unsigned long long>(r.steps), static_cast<unsigned long long>(r.telemetry_samples), r.wall_s,
      r.t_end_s);
  std::fflush(stdout);
  completed_.fetch_add(1, std::memory_order_relaxed);
}

int Sim::run(component::Shutdown& shutdown) {
  stepper_.advance_idle_to(component::MissionClock::unix_now_s());  // configure and activate took a while
  auto pace_wall = Clock::now();
  double pace_t_s = stepper_.t_s();
  const auto restart_pacing = [&] {
    pace_wall = Clock::now();
    pace_t_s = stepper_.t_s();
  };
  int completed = 0;
  publish_clock(true);
  while (!shutdown.requested()) {
    std::deque<Flight> incoming;
    std::deque<tp::ManeuverCommand> commands;
    {
      std::lock_guard lock(inbox_m_);
      incoming.swap(inbox_);
      commands.swap(commands_);
    }
    for (Flight& f : incoming) (void)stepper_.offer(std::move(f));
    bool stopped = false;
    for (const tp::ManeuverCommand& c : commands) {
      spdlog::info("command {} from {}: {} {}", c.command_id, c.requester, tp::to_string(c.kind), c.target_request_id);
      const auto r = c.kind == tp::CommandKind::abort ? stepper_.abort() : stepper_.cancel(c.target_request_id);
      if (r) {
        report(*r);
        stopped = true;
        ++completed;
      }
    }
    if (stopped) {
      restart_pacing();
      publish_clock(true);
      if (config_.exit_after > 0 && completed >= config_.exit_after) break;
    }
    const StepOutput out = stepper_.step();
    if (out.started) {
      restart_pacing();
      publish_clock(true);
    }
    if (out.sample) publish(*out.sample);
    if (out.final_sample) publish(*out.final_sample);
    if (out.completed) {
      report(*out.completed);
      restart_pacing();
      publish_clock(true);
      if (config_.exit_after > 0 && ++completed >= config_.exit_after) break;
      continue;
    }
    publish_clock(false);
    // An idle sim always runs in real time: only flights are accelerated.
    if (!stepper_.flying() || mode_ != TimeMode::afap) {
      const double scale = (stepper_.flying() && mode_ == TimeMode::scaled) ? config_.time_scale : 1.0;
      const auto target = pace_wall + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>((stepper_.t_s() - pace_t_s) / scale));
      std::this_thread::sleep_until(target);
    }
  }
  return completed;
}

void Sim::fill_heartbeat(tp::Heartbeat& hb) const {
  hb.received = profiles_received_.load();
  hb.answered = completed_.load();
  hb.rejected = profiles_rejected_.load();
}

}  // namespace poinsot::sim
