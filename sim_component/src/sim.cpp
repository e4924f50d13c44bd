#include "sim.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <thread>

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
    : ComponentBase("sim", std::move(common)), config_(std::move(config)), stepper_(config_) {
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
  telemetry_writer_ = make_writer<tp::AttitudeTelemetry>();
  if (!telemetry_writer_) return false;
  request_reader_ = make_reader<tp::ManeuverRequest>([this](const tp::ManeuverRequest& r) { on_request(r); });
  profile_reader_ = make_reader<tp::ReferenceProfile>([this](const tp::ReferenceProfile& m) { on_profile(m); });
  if (!request_reader_ || !profile_reader_) return false;
  spdlog::info(
      "configured: spacecraft {}, {} time (x{}), RK4 {} Hz, telemetry {} Hz, feedback {}, transport {}, "
      "domain {}",
      config_.spacecraft, config_.time_mode, config_.time_scale, config_.integration_rate_hz, config_.telemetry_rate_hz,
      config_.feedback ? "on" : "off", common().transport, common().domain_id);
  return true;
}

void Sim::on_stop_intake() {
  profile_reader_.reset();
  request_reader_.reset();
}

void Sim::on_release() {
  telemetry_writer_.reset();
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
  inbox_ = std::move(f);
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
  spdlog::info(
      "{} complete at t = {:.3f} s: terminal attitude error: {:.6g} arcsec, rate error {:.3g} rad/s, peak "
      "tracking error {:.6g} arcsec, {} steps in {:.3f} s wall",
      r.request_id, stepper_.t_s(), r.terminal_attitude_error_arcsec, r.terminal_rate_error_rad_s,
      r.peak_tracking_error_arcsec, r.steps, r.wall_s);
  // One JSON line per manoeuvre on stdout: the machine-readable report test harnesses read.
  std::printf(
      "{\"request_id\":\"%s\",\"terminal_attitude_error_arcsec\":%.9g,\"terminal_rate_error_rad_s\":%.9g,"
      "\"peak_tracking_error_arcsec\":%.9g,\"steps\":%llu,\"telemetry_samples\":%llu,\"wall_s\":%.6f}\n",
      r.request_id.c_str(), r.terminal_attitude_error_arcsec, r.terminal_rate_error_rad_s, r.peak_tracking_error_arcsec,
      static_cast<unsigned long long>(r.steps), static_cast<unsigned long long>(r.telemetry_samples), r.wall_s);
  std::fflush(stdout);
  completed_.fetch_add(1, std::memory_order_relaxed);
}

int Sim::run(component::Shutdown& shutdown) {
  auto pace_wall = Clock::now();
  double pace_t_s = stepper_.t_s();
  const auto restart_pacing = [&] {
    pace_wall = Clock::now();
    pace_t_s = stepper_.t_s();
  };
  int completed = 0;
  while (!shutdown.requested()) {
    std::optional<Flight> incoming;
    {
      std::lock_guard lock(inbox_m_);
      incoming.swap(inbox_);
    }
    if (incoming && stepper_.offer(std::move(*incoming))) restart_pacing();
    const StepOutput out = stepper_.step();
    if (out.sample) publish(*out.sample);
    if (out.final_sample) publish(*out.final_sample);
    if (out.completed) {
      report(*out.completed);
      restart_pacing();
      if (config_.exit_after > 0 && ++completed >= config_.exit_after) break;
      continue;
    }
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
