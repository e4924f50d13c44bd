#include "sim.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "poinsot/transport/profile_codec.hpp"

namespace poinsot::sim {

namespace tp = poinsot::transport;
using Clock = std::chrono::steady_clock;
using solver::Quat;
using solver::Vec3;

namespace {
constexpr std::size_t kMaxCachedRequests = 1024;
constexpr double kTimeEps_s = 1e-9;

Vec3 vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}
std::array<double, 3> arr(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace

Sim::Sim(component::CommonOptions common, SimConfig config)
    : ComponentBase("sim", std::move(common)), config_(std::move(config)), rng_(config_.seed) {
  if (config_.time_mode == "scaled") mode_ = TimeMode::scaled;
  if (config_.time_mode == "afap") mode_ = TimeMode::afap;
  if (config_.disturbance_rad_s2.size() == 3) {
    disturbance_ = {config_.disturbance_rad_s2[0], config_.disturbance_rad_s2[1], config_.disturbance_rad_s2[2]};
  }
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
    spdlog::error("profile {} refused: {}", m.request_id, profile.error().message());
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

void Sim::start(Flight f, bool idle) {
  if (idle) {
    // An idle simulator may set its clock: the manoeuvre starts at its epoch from the request's initial state
    // (or the profile's, identical to 1e-9 by the planner's verification when the request was not seen).
    t_s_ = f.msg.epoch_s;
    if (f.initial) {
      s_ = *f.initial;
    } else {
      const solver::KinematicState k = f.profile.at(0.0);
      s_ = State{k.q, k.w};
    }
  } else {
    spdlog::info("profile {} replaces {} at t = {:.3f} s", f.msg.request_id, active_->msg.request_id, t_s_);
  }
  if (!f.qT) f.qT = f.profile.at(f.profile.T_s()).q;
  if (!f.wT) f.wT = f.profile.at(f.profile.T_s()).w;
  report_ = ManeuverReport{};
  report_.request_id = f.msg.request_id;
  flight_wall_start_ = Clock::now();
  spdlog::info("flying {} ({}, T = {} s, J = {:.6g} rad^2/s^3) from t = {:.3f} s", f.msg.request_id, f.msg.method,
               f.msg.T_s, f.msg.J_rad2_s3, t_s_);
  active_ = std::move(f);
}

Vec3 Sim::command(double t_s) {
  held_feedback_ = Vec3::Zero();
  if (!active_ || !config_.feedback) return held_feedback_;
  const solver::KinematicState ref = active_->profile.at(t_s - active_->msg.epoch_s);
  Vec3 w_meas = s_.w_rad_s;
  if (config_.rate_noise_rad_s > 0.0) {
    w_meas += config_.rate_noise_rad_s * Vec3(noise_(rng_), noise_(rng_), noise_(rng_));
  }
  held_feedback_ = config_.kp_per_s2 * attitude_error_vector(s_.q, ref.q) + config_.kd_per_s * (ref.w - w_meas);
  return held_feedback_;
}

void Sim::publish(double t_s, const Vec3& eps_cmd, int repeats) {
  tp::AttitudeTelemetry m;
  m.spacecraft_id = config_.spacecraft;
  m.t_s = t_s;
  m.q = solver::to_wxyz(s_.q);
  m.w_rad_s = arr(s_.w_rad_s);
  m.eps_cmd_rad_s2 = arr(eps_cmd);
  if (active_) {
    const solver::KinematicState ref = active_->profile.at(t_s - active_->msg.epoch_s);
    m.request_id = active_->msg.request_id;
    m.q_ref = solver::to_wxyz(ref.q);
    m.w_ref_rad_s = arr(ref.w);
    m.attitude_error_rad = solver::attitude_error_angle_rad(s_.q, ref.q);
  } else {
    m.q_ref = m.q;
    m.w_ref_rad_s = m.w_rad_s;
  }
  for (int i = 0; i < repeats; ++i) {
    if (auto s = telemetry_writer_->write(m); !s) spdlog::warn("telemetry not written: {}", s.error().message());
    if (mode_ == TimeMode::afap && config_.afap_publish_pause_us > 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(config_.afap_publish_pause_us));
    }
  }
  if (active_) ++report_.telemetry_samples;
}

void Sim::finish() {
  const Flight& f = *active_;
  report_.terminal_attitude_error_arcsec = solver::attitude_error_angle_rad(s_.q, *f.qT) * kArcsecPerRad;
  report_.terminal_rate_error_rad_s = (s_.w_rad_s - *f.wT).norm();
  report_.wall_s = std::chrono::duration<double>(Clock::now() - flight_wall_start_).count();
  spdlog::info(
      "{} complete at t = {:.3f} s: terminal attitude error: {:.6g} arcsec, rate error {:.3g} rad/s, peak "
      "tracking error {:.6g} arcsec, {} steps in {:.3f} s wall",
      report_.request_id, t_s_, report_.terminal_attitude_error_arcsec, report_.terminal_rate_error_rad_s,
      report_.peak_tracking_error_arcsec, report_.steps, report_.wall_s);
  // One JSON line per manoeuvre on stdout: the machine-readable report test harnesses read.
  std::printf(
      "{\"request_id\":\"%s\",\"terminal_attitude_error_arcsec\":%.9g,\"terminal_rate_error_rad_s\":%.9g,"
      "\"peak_tracking_error_arcsec\":%.9g,\"steps\":%llu,\"telemetry_samples\":%llu,\"wall_s\":%.6f}\n",
      report_.request_id.c_str(), report_.terminal_attitude_error_arcsec, report_.terminal_rate_error_rad_s,
      report_.peak_tracking_error_arcsec, static_cast<unsigned long long>(report_.steps),
      static_cast<unsigned long long>(report_.telemetry_samples), report_.wall_s);
  std::fflush(stdout);
  completed_.fetch_add(1, std::memory_order_relaxed);
  active_.reset();
}

int Sim::run(component::Shutdown& shutdown) {
  const double h_nominal_s = 1.0 / config_.integration_rate_hz;
  const double telemetry_period_s = 1.0 / config_.telemetry_rate_hz;
  auto pace_wall = Clock::now();
  double pace_t_s = t_s_;
  double next_telemetry_s = t_s_;
  const auto restart_pacing = [&] {
    pace_wall = Clock::now();
    pace_t_s = t_s_;
    next_telemetry_s = t_s_;
  };
  int completed = 0;
  while (!shutdown.requested()) {
    std::optional<Flight> incoming;
    {
      std::lock_guard lock(inbox_m_);
      incoming.swap(inbox_);
    }
    if (incoming) {
      if (!active_) {
        start(std::move(*incoming), true);
        restart_pacing();
      } else if (incoming->msg.epoch_s <= t_s_ + kTimeEps_s) {
        start(std::move(*incoming), false);
      } else {
        next_ = std::move(incoming);
      }
    }
    if (next_ && t_s_ + kTimeEps_s >= next_->msg.epoch_s) {
      start(std::move(*next_), !active_);
      next_.reset();
    }

    // The last step lands exactly on the end of the manoeuvre (and on a scheduled take-over), so the terminal
    // error is measured at t = T, not one step later.
    double h_s = h_nominal_s;
    if (active_) h_s = std::min(h_s, active_->msg.epoch_s + active_->msg.T_s - t_s_);
    if (next_) h_s = std::min(h_s, next_->msg.epoch_s - t_s_);
    h_s = std::max(h_s, 0.0);
    const Vec3 feedback = command(t_s_);
    const auto eps = [&](double t) -> Vec3 {
      if (!active_) return Vec3::Zero();
      return active_->profile.at(t - active_->msg.epoch_s).eps + feedback + disturbance_;
    };
    const Vec3 eps_now = eps(t_s_);
    // Telemetry shows the state at the start of the step, so a flight's first sample is its initial state.
    if (t_s_ + kTimeEps_s >= next_telemetry_s) {
      publish(t_s_, eps_now, 1);
      while (next_telemetry_s <= t_s_ + kTimeEps_s) next_telemetry_s += telemetry_period_s;
    }
    if (h_s > 0.0) {
      s_ = rk4_step(s_, t_s_, h_s, eps);
      t_s_ += h_s;
    }
    if (active_) {
      ++report_.steps;
      const double err = solver::attitude_error_angle_rad(s_.q, active_->profile.at(t_s_ - active_->msg.epoch_s).q);
      report_.peak_tracking_error_arcsec = std::max(report_.peak_tracking_error_arcsec, err * kArcsecPerRad);
      if (t_s_ + kTimeEps_s >= active_->msg.epoch_s + active_->msg.T_s) {
        publish(t_s_, eps(t_s_), config_.final_sample_repeats);
        finish();
        restart_pacing();
        next_telemetry_s = t_s_ + telemetry_period_s;
        if (config_.exit_after > 0 && ++completed >= config_.exit_after) break;
        continue;
      }
    }
    // An idle sim always runs in real time: only flights are accelerated.
    if (!active_ || mode_ != TimeMode::afap) {
      const double scale = (active_ && mode_ == TimeMode::scaled) ? config_.time_scale : 1.0;
      const auto target = pace_wall + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>((t_s_ - pace_t_s) / scale));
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
