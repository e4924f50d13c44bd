// The simulator's flight, without DDS or wall clock: a stepper that flies the current profile from its epoch on
// the sim's own mission clock (fixed-step RK4 of 2Λ' = Λ∘ω, ω' = ε; ε from the profile, optionally plus feedback on
// noisy rates and a constant disturbance; or, in rigid-body mode, Euler's equations I·ω' + ω × Iω = M driven by the
// profile's feedforward torque plus the same feedback and disturbance as torques), schedules a take-over profile at its
// epoch, and says what the ports must publish after each step (telemetry samples, the completed manoeuvre's report).
// The component (sim.hpp) adds the readers, the telemetry writer and the pacing against the wall clock; tests drive the
// stepper directly (tests/tester, label `tester`).
//
// Contract: one thread; offer() and step() allocate only when a flight starts (the Flight is moved in).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kinematics.hpp"
#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/messages.hpp"

namespace poinsot::sim {

struct SimConfig {
  std::string spacecraft = "sc-1";
  std::string time_mode = "realtime";  ///< realtime | scaled | afap (as fast as possible)
  std::string dynamics = "kinematic";  ///< kinematic (ω' = ε) | rigid_body (Euler's equations, torque-driven)
  /// rigid_body: the simulated vehicle [kg·m²], [I1, I2, I3] or 9 numbers row-major; empty = the profile's inertia
  std::vector<double> inertia_kg_m2{};
  double time_scale = 10.0;  ///< scaled mode: sim seconds per wall second
  double integration_rate_hz = 100.0;
  double telemetry_rate_hz = 10.0;
  bool feedback = false;
  double kp_per_s2 = 0.04;        ///< attitude gain [rad/s² per rad]
  double kd_per_s = 0.4;          ///< rate gain [rad/s² per rad/s]
  double rate_noise_rad_s = 0.0;  ///< 1-σ white noise on the measured rate (feedback only sees it)
  std::vector<double> disturbance_rad_s2{0.0, 0.0, 0.0};  ///< constant, added to the commanded ε
  std::uint32_t seed = 1;
  int exit_after = 0;               ///< exit after this many completed manoeuvres (0 = run until a signal)
  int afap_publish_pause_us = 200;  ///< afap: pause after each telemetry sample so best-effort readers keep up
  int final_sample_repeats = 3;     ///< the terminal sample is sent this often (best effort)
};

struct ManeuverReport {
  std::string request_id;
  double terminal_attitude_error_arcsec = 0.0;
  double terminal_rate_error_rad_s = 0.0;
  double peak_tracking_error_arcsec = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t telemetry_samples = 0;
  double wall_s = 0.0;
};

/// One profile to fly, with the request's end state when the sim saw the request.
struct Flight {
  transport::ReferenceProfile msg;
  solver::Profile profile;
  std::optional<State> initial;  ///< the request's initial state when the sim saw the request
  std::optional<solver::Quat> qT;
  std::optional<solver::Vec3> wT;
};

/// rigid_body: the configured vehicle, if any (nullopt for an empty inertia_kg_m2); an error for a malformed one.
[[nodiscard]] solver::Result<std::optional<solver::Mat3>> configured_inertia(const SimConfig& config);
/// Why this sim cannot fly a profile (rigid_body without any inertia: neither configured nor in the profile), or
/// empty. Reads only the config: callable from any thread.
[[nodiscard]] std::string refusal(const SimConfig& config, const transport::ReferenceProfile& profile);

struct Telemetry {
  transport::AttitudeTelemetry msg;
  int repeats = 1;  ///< how often to send it (the terminal sample is repeated: best effort)
};

/// What one step asks the ports to do, in this order.
struct StepOutput {
  std::optional<Telemetry> sample;        ///< the state at the start of the step, when telemetry is due
  std::optional<Telemetry> final_sample;  ///< the terminal state, when the manoeuvre ended in this step
  std::optional<ManeuverReport> completed;
};

class Stepper {
 public:
  explicit Stepper(const SimConfig& config);

  /// A new profile. Idle: flown at once from its epoch (the clock is set to it; returns true: restart pacing).
  /// Flying: takes over now when its epoch is past, else at its epoch.
  bool offer(Flight f);
  /// One integration step (shortened to land on the manoeuvre's end and on a scheduled take-over).
  StepOutput step();

  [[nodiscard]] double t_s() const noexcept { return t_s_; }
  [[nodiscard]] bool flying() const noexcept { return active_.has_value(); }
  [[nodiscard]] const State& state() const noexcept { return s_; }

 private:
  void start(Flight f, bool idle);
  [[nodiscard]] ManeuverReport finish();
  [[nodiscard]] Telemetry telemetry(double t_s, const solver::Vec3& eps_cmd, const solver::Vec3& torque_cmd,
                                    int repeats);
  [[nodiscard]] solver::Vec3 command(double t_s);
  /// rigid_body: the plant (simulated) inertia and the model the feedforward and feedback torques are computed with.
  struct Rigid {
    solver::Mat3 plant, plant_inv, model;
  };

  SimConfig config_;
  double h_nominal_s_;
  double telemetry_period_s_;
  State s_;
  double t_s_ = 0.0;
  double next_telemetry_s_ = 0.0;
  std::optional<Flight> active_;
  std::optional<Flight> next_;  ///< takes over at its epoch
  ManeuverReport report_;
  std::chrono::steady_clock::time_point flight_wall_start_{};
  solver::Vec3 disturbance_{0.0, 0.0, 0.0};
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  bool rigid_mode_ = false;
  std::optional<solver::Mat3> configured_;  ///< rigid_body: the configured vehicle
  std::optional<Rigid> rigid_;              ///< rigid_body: the current (or last flown) vehicle; coasts torque-free
  bool flight_rigid_ = false;               ///< the active flight is torque-driven
};

}  // namespace poinsot::sim
