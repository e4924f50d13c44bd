#include "flight.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "poinsot/transport/profile_codec.hpp"

namespace poinsot::sim {

namespace tp = poinsot::transport;
using Clock = std::chrono::steady_clock;
using solver::Quat;
using solver::Vec3;

namespace {
constexpr double kTimeEps_s = 1e-9;

std::array<double, 3> arr(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace

solver::Result<std::optional<solver::Mat3>> configured_inertia(const SimConfig& config) {
  const std::vector<double>& v = config.inertia_kg_m2;
  if (v.empty()) return std::optional<solver::Mat3>{};
  solver::Vehicle vehicle;
  if (v.size() == 3) {
    vehicle.inertia_kg_m2 = Vec3(v[0], v[1], v[2]).asDiagonal();
  } else if (v.size() == 9) {
    for (int k = 0; k < 9; ++k) vehicle.inertia_kg_m2(k / 3, k % 3) = v[static_cast<std::size_t>(k)];
  } else {
    return solver::Error(solver::ErrorCode::bad_inertia,
                         "inertia_kg_m2 needs 3 principal moments or 9 numbers, got %zu", v.size());
  }
  const auto valid = solver::validate_vehicle(vehicle);
  if (!valid.ok()) return valid.error();
  return std::optional<solver::Mat3>{valid->inertia_kg_m2};
}

std::string refusal(const SimConfig& config, const tp::ReferenceProfile& profile) {
  if (config.dynamics != "rigid_body" || !config.inertia_kg_m2.empty()) return {};
  if (tp::vehicle_from(profile.inertia_kg_m2)) return {};
  return "rigid_body dynamics need an inertia: the profile has none and sim.inertia_kg_m2 is empty";
}

Stepper::Stepper(const SimConfig& config, double t0_s)
    : config_(config),
      h_nominal_s_(1.0 / config.integration_rate_hz),
      telemetry_period_s_(1.0 / config.telemetry_rate_hz),
      base_s_(t0_s),
      rng_(config.seed),
      rigid_mode_(config.dynamics == "rigid_body") {
  if (config_.disturbance_rad_s2.size() == 3) {
    disturbance_ = {config_.disturbance_rad_s2[0], config_.disturbance_rad_s2[1], config_.disturbance_rad_s2[2]};
  }
  if (rigid_mode_) {
    // The component checked it in on_configure (configured_inertia); a malformed one here means "none".
    const auto configured = configured_inertia(config_);
    if (configured.ok()) configured_ = configured.value();
    if (configured_) rigid_ = Rigid{*configured_, configured_->inverse(), *configured_};
  }
}

void Stepper::remember(const std::string& request_id) {
  constexpr std::size_t kRemembered = 1024;
  if (!done_.insert(request_id).second) return;
  done_order_.push_back(request_id);
  if (done_order_.size() > kRemembered) {
    done_.erase(done_order_.front());
    done_order_.pop_front();
  }
}

bool Stepper::offer(Flight f) {
  const std::string& id = f.msg.request_id;
  if (done_.contains(id) || (active_ && active_->msg.request_id == id) ||
      std::any_of(queue_.begin(), queue_.end(), [&](const Flight& q) { return q.msg.request_id == id; })) {
    spdlog::debug("profile {} refused: already flown, cancelled or queued", id);
    return false;
  }
  if (rel(f.msg.epoch_s) + f.msg.T_s <= off_s_ + kTimeEps_s) {
    spdlog::warn("profile {} refused: it ended at t = {:.3f} s, the clock is at {:.3f} s", id,
                 f.msg.epoch_s + f.msg.T_s, t_s());
    remember(id);
    return false;
  }
  const auto at = std::upper_bound(queue_.begin(), queue_.end(), f.msg.epoch_s,
                                   [](double e, const Flight& q) { return e < q.msg.epoch_s; });
  spdlog::info("profile {} queued for t = {:.3f} s ({:.3f} s from now, {} queued before it)", id, f.msg.epoch_s,
               rel(f.msg.epoch_s) - off_s_, at - queue_.begin());
  queue_.insert(at, std::move(f));
  return true;
}

void Stepper::start(Flight f) {
  const double into_s = off_s_ - rel(f.msg.epoch_s);  // > 0: started late, part-way in
  // Re-based on the epoch: from here the clock's offset is the profile's own time, exactly (t_s() ~ 1.8e9 s of
  // UNIX time resolves only 0.24 us, and 6000 steps added to it drifted by 57 us).
  next_telemetry_s_ -= rel(f.msg.epoch_s);
  base_s_ = f.msg.epoch_s;
  off_s_ = std::max(into_s, 0.0);
  if (active_) {
    // A re-plan: the new profile takes over from the state the spacecraft is in.
    spdlog::info("profile {} replaces {} at t = {:.3f} s", f.msg.request_id, active_->msg.request_id, t_s());
    remember(active_->msg.request_id);
  } else if (into_s > kTimeEps_s) {
    // Idle and late (a sim that started after the epoch): from the reference where the profile is now.
    const solver::KinematicState k = f.profile.at(into_s);
    s_ = State{k.q, k.w};
    spdlog::warn("profile {} starts {:.3f} s late, part-way in, from its reference state", f.msg.request_id, into_s);
  } else if (f.initial) {
    // Idle: from the request's initial state (or the profile's, identical to 1e-9 by the planner's verification
    // when the request was not seen).
    s_ = *f.initial;
  } else {
    const solver::KinematicState k = f.profile.at(0.0);
    s_ = State{k.q, k.w};
  }
  if (!f.qT) f.qT = f.profile.at(f.profile.T_s()).q;
  if (!f.wT) f.wT = f.profile.at(f.profile.T_s()).w;
  flight_rigid_ = false;
  if (rigid_mode_) {
    // The feedforward is the torque the profile was planned with (its inertia); the plant is the configured vehicle,
    // or that same inertia when none is configured (then open loop reproduces the profile).
    const auto planned = tp::vehicle_from(f.msg.inertia_kg_m2);
    const std::optional<solver::Mat3> model = planned ? std::optional(planned->inertia_kg_m2) : configured_;
    if (model) {
      const solver::Mat3 plant = configured_ ? *configured_ : *model;
      rigid_ = Rigid{plant, plant.inverse(), *model};
      flight_rigid_ = true;
    } else {
      spdlog::warn("profile {} has no inertia and none is configured: flown kinematically", f.msg.request_id);
    }
  }
  report_ = ManeuverReport{};
  report_.request_id = f.msg.request_id;
  flight_wall_start_ = Clock::now();
  spdlog::info("flying {} ({}, T = {} s, J = {:.6g} rad^2/s^3) from t = {:.3f} s", f.msg.request_id, f.msg.method,
               f.msg.T_s, f.msg.J_rad2_s3, t_s());
  active_ = std::move(f);
}

ManeuverReport Stepper::stop(const char* by) {
  ManeuverReport r = finish();
  r.stopped_by = by;
  r.hold_q = s_.q;
  // Hold: a kinematic sim can stop the rotation at once; ε = 0 from here on (idle), so the attitude stays.
  s_.w_rad_s = Vec3::Zero();
  spdlog::info("{} {} at t = {:.3f} s: holding q = [{:.9f}, {:.9f}, {:.9f}, {:.9f}]", by, r.request_id, t_s(), s_.q.w(),
               s_.q.x(), s_.q.y(), s_.q.z());
  return r;
}

std::optional<ManeuverReport> Stepper::cancel(const std::string& request_id) {
  remember(request_id);
  if (active_ && active_->msg.request_id == request_id) return stop("cancel");
  const auto n = std::erase_if(queue_, [&](const Flight& q) { return q.msg.request_id == request_id; });
  if (n > 0) spdlog::info("cancel {}: dropped from the queue before its epoch", request_id);
  return std::nullopt;
}

void Stepper::advance_idle_to(double to_s) {
  if (active_ || to_s <= t_s()) return;
  base_s_ = to_s;
  off_s_ = 0.0;
  next_telemetry_s_ = 0.0;
}

std::optional<ManeuverReport> Stepper::abort() {
  for (const Flight& q : queue_) remember(q.msg.request_id);
  if (!queue_.empty()) spdlog::info("abort: {} queued profile(s) dropped", queue_.size());
  queue_.clear();
  if (active_) return stop("abort");
  return std::nullopt;
}

Vec3 Stepper::command(double t_s) {
  if (!active_ || !config_.feedback) return Vec3::Zero();
  const solver::KinematicState ref = active_->profile.at(t_s);
  Vec3 w_meas = s_.w_rad_s;
  if (config_.rate_noise_rad_s > 0.0) {
    w_meas += config_.rate_noise_rad_s * Vec3(noise_(rng_), noise_(rng_), noise_(rng_));
  }
  return config_.kp_per_s2 * attitude_error_vector(s_.q, ref.q) + config_.kd_per_s * (ref.w - w_meas);
}

Telemetry Stepper::telemetry(double t_s, const Vec3& eps_cmd, const Vec3& torque_cmd, int repeats) {
  Telemetry out;
  out.repeats = repeats;
  tp::AttitudeTelemetry& m = out.msg;
  m.spacecraft_id = config_.spacecraft;
  m.t_s = base_s_ + t_s;
  m.q = solver::to_wxyz(s_.q);
  m.w_rad_s = arr(s_.w_rad_s);
  m.eps_cmd_rad_s2 = arr(eps_cmd);
  m.torque_cmd_Nm = arr(torque_cmd);
  if (active_) {
    const solver::KinematicState ref = active_->profile.at(t_s);
    m.request_id = active_->msg.request_id;
    m.flight_t_s = t_s;
    m.q_ref = solver::to_wxyz(ref.q);
    m.w_ref_rad_s = arr(ref.w);
    m.attitude_error_rad = solver::attitude_error_angle_rad(s_.q, ref.q);
    ++report_.telemetry_samples;
  } else {
    m.q_ref = m.q;
    m.w_ref_rad_s = m.w_rad_s;
  }
  return out;
}

ManeuverReport Stepper::finish() {
  const Flight& f = *active_;
  report_.terminal_attitude_error_arcsec = solver::attitude_error_angle_rad(s_.q, *f.qT) * kArcsecPerRad;
  report_.terminal_rate_error_rad_s = (s_.w_rad_s - *f.wT).norm();
  report_.wall_s = std::chrono::duration<double>(Clock::now() - flight_wall_start_).count();
  report_.t_end_s = t_s();
  remember(f.msg.request_id);
  active_.reset();
  return report_;
}

StepOutput Stepper::step() {
  StepOutput out;
  // Every due profile in epoch order; a later due one takes over from an earlier (only the newest plan flies).
  while (!queue_.empty() && off_s_ + kTimeEps_s >= rel(queue_.front().msg.epoch_s)) {
    Flight f = std::move(queue_.front());
    queue_.pop_front();
    if (rel(f.msg.epoch_s) + f.msg.T_s <= off_s_ + kTimeEps_s) {
      spdlog::warn("profile {} dropped: it ended at t = {:.3f} s, before it could be flown", f.msg.request_id,
                   f.msg.epoch_s + f.msg.T_s);
      remember(f.msg.request_id);
      continue;
    }
    start(std::move(f));
    out.started = true;
  }
  if (out.started) next_telemetry_s_ = std::min(next_telemetry_s_, off_s_);
  // The last step lands exactly on the end of the manoeuvre (and on the next queued epoch), so the terminal
  // error is measured at t = T, not one step later.
  double h_s = h_nominal_s_;
  if (active_) h_s = std::min(h_s, active_->msg.T_s - off_s_);  // flying: the offset is the profile's time
  if (!queue_.empty()) h_s = std::min(h_s, rel(queue_.front().msg.epoch_s) - off_s_);
  h_s = std::max(h_s, 0.0);
  const Vec3 feedback = command(off_s_);
  const auto eps = [&](double t) -> Vec3 {
    if (!active_) return Vec3::Zero();
    return active_->profile.at(t).eps + feedback + disturbance_;
  };
  // Rigid body: the profile's feedforward I·ε + ω × Iω at the reference state (the model's inertia), the feedback
  // acceleration and the disturbance as torques (model and plant inertia respectively). Idle: torque-free.
  const bool rigid = rigid_ && (flight_rigid_ || !active_);
  const auto torque = [&](double t) -> Vec3 {
    if (!active_ || !flight_rigid_) return Vec3::Zero();
    const solver::KinematicState ref = active_->profile.at(t);
    return solver::feedforward_torque(rigid_->model, ref.w, ref.eps) + rigid_->model * feedback +
           rigid_->plant * disturbance_;
  };
  // Telemetry shows the state at the start of the step, so a flight's first sample is its initial state.
  if (off_s_ + kTimeEps_s >= next_telemetry_s_) {
    out.sample = telemetry(off_s_, eps(off_s_), torque(off_s_), 1);
    while (next_telemetry_s_ <= off_s_ + kTimeEps_s) next_telemetry_s_ += telemetry_period_s_;
  }
  if (h_s > 0.0) {
    s_ = rigid ? rk4_rigid_step(s_, off_s_, h_s, rigid_->plant, rigid_->plant_inv, torque)
               : rk4_step(s_, off_s_, h_s, eps);
    off_s_ += h_s;
  }
  if (active_) {
    ++report_.steps;
    const double err = solver::attitude_error_angle_rad(s_.q, active_->profile.at(off_s_).q);
    report_.peak_tracking_error_arcsec = std::max(report_.peak_tracking_error_arcsec, err * kArcsecPerRad);
    if (off_s_ + kTimeEps_s >= active_->msg.T_s) {
      out.final_sample = telemetry(off_s_, eps(off_s_), torque(off_s_), config_.final_sample_repeats);
      out.completed = finish();
      next_telemetry_s_ = off_s_ + telemetry_period_s_;
    }
  }
  return out;
}

}  // namespace poinsot::sim
