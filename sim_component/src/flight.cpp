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

Stepper::Stepper(const SimConfig& config)
    : config_(config),
      h_nominal_s_(1.0 / config.integration_rate_hz),
      telemetry_period_s_(1.0 / config.telemetry_rate_hz),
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

bool Stepper::offer(Flight f) {
  if (!active_) {
    start(std::move(f), true);
    next_telemetry_s_ = t_s_;
    return true;
  }
  if (f.msg.epoch_s <= t_s_ + kTimeEps_s) {
    start(std::move(f), false);
  } else {
    next_ = std::move(f);
  }
  return false;
}

void Stepper::start(Flight f, bool idle) {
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
               f.msg.T_s, f.msg.J_rad2_s3, t_s_);
  active_ = std::move(f);
}

Vec3 Stepper::command(double t_s) {
  if (!active_ || !config_.feedback) return Vec3::Zero();
  const solver::KinematicState ref = active_->profile.at(t_s - active_->msg.epoch_s);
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
  m.t_s = t_s;
  m.q = solver::to_wxyz(s_.q);
  m.w_rad_s = arr(s_.w_rad_s);
  m.eps_cmd_rad_s2 = arr(eps_cmd);
  m.torque_cmd_Nm = arr(torque_cmd);
  if (active_) {
    const solver::KinematicState ref = active_->profile.at(t_s - active_->msg.epoch_s);
    m.request_id = active_->msg.request_id;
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
  active_.reset();
  return report_;
}

StepOutput Stepper::step() {
  StepOutput out;
  if (next_ && t_s_ + kTimeEps_s >= next_->msg.epoch_s) {
    start(std::move(*next_), !active_);
    next_.reset();
  }
  // The last step lands exactly on the end of the manoeuvre (and on a scheduled take-over), so the terminal
  // error is measured at t = T, not one step later.
  double h_s = h_nominal_s_;
  if (active_) h_s = std::min(h_s, active_->msg.epoch_s + active_->msg.T_s - t_s_);
  if (next_) h_s = std::min(h_s, next_->msg.epoch_s - t_s_);
  h_s = std::max(h_s, 0.0);
  const Vec3 feedback = command(t_s_);
  const auto eps = [&](double t) -> Vec3 {
    if (!active_) return Vec3::Zero();
    return active_->profile.at(t - active_->msg.epoch_s).eps + feedback + disturbance_;
  };
  // Rigid body: the profile's feedforward I·ε + ω × Iω at the reference state (the model's inertia), the feedback
  // acceleration and the disturbance as torques (model and plant inertia respectively). Idle: torque-free.
  const bool rigid = rigid_ && (flight_rigid_ || !active_);
  const auto torque = [&](double t) -> Vec3 {
    if (!active_ || !flight_rigid_) return Vec3::Zero();
    const solver::KinematicState ref = active_->profile.at(t - active_->msg.epoch_s);
    return solver::feedforward_torque(rigid_->model, ref.w, ref.eps) + rigid_->model * feedback +
           rigid_->plant * disturbance_;
  };
  // Telemetry shows the state at the start of the step, so a flight's first sample is its initial state.
  if (t_s_ + kTimeEps_s >= next_telemetry_s_) {
    out.sample = telemetry(t_s_, eps(t_s_), torque(t_s_), 1);
    while (next_telemetry_s_ <= t_s_ + kTimeEps_s) next_telemetry_s_ += telemetry_period_s_;
  }
  if (h_s > 0.0) {
    s_ = rigid ? rk4_rigid_step(s_, t_s_, h_s, rigid_->plant, rigid_->plant_inv, torque) : rk4_step(s_, t_s_, h_s, eps);
    t_s_ += h_s;
  }
  if (active_) {
    ++report_.steps;
    const double err = solver::attitude_error_angle_rad(s_.q, active_->profile.at(t_s_ - active_->msg.epoch_s).q);
    report_.peak_tracking_error_arcsec = std::max(report_.peak_tracking_error_arcsec, err * kArcsecPerRad);
    if (t_s_ + kTimeEps_s >= active_->msg.epoch_s + active_->msg.T_s) {
      out.final_sample = telemetry(t_s_, eps(t_s_), torque(t_s_), config_.final_sample_repeats);
      out.completed = finish();
      next_telemetry_s_ = t_s_ + telemetry_period_s_;
    }
  }
  return out;
}

}  // namespace poinsot::sim
