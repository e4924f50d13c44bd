// The kinematic simulator component (docs/sim.md). For one spacecraft it flies the current ReferenceProfile:
// fixed-step RK4 of 2Λ' = Λ∘ω, ω' = ε from the request's initial state, ε from the profile (open loop), optionally
// plus attitude-tracking feedback on noisy rate measurements and a constant disturbance.
//
// Clock: the sim keeps its own mission clock t_s. An idle sim sets it to the epoch of the profile it starts
// (a late-starting sim flies the current profile from its start); a profile that arrives while another is flown
// takes over at its epoch (at once when the epoch is past), from the state the spacecraft is in.
// Threading: DDS callbacks only hand profiles and requests over under a mutex; run() integrates on the caller's
// thread. Lifecycle: configure() creates every entity, activate() starts the heartbeat, run() flies until
// shutdown or --exit-after manoeuvres, shutdown() deletes the participant.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>

#include "kinematics.hpp"
#include "poinsot/component/lifecycle.hpp"
#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::sim {

enum class TimeMode { realtime, scaled, afap };

struct SimConfig {
  std::string spacecraft = "sc-1";
  std::string time_mode = "realtime";  ///< realtime | scaled | afap (as fast as possible)
  double time_scale = 10.0;            ///< scaled mode: sim seconds per wall second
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

class Sim final : public component::ComponentBase {
 public:
  Sim(component::CommonOptions common, SimConfig config);
  ~Sim() override;

  /// Flies until shutdown is requested (or exit_after manoeuvres completed). Returns the number completed.
  int run(component::Shutdown& shutdown) override;
  /// The process exits 0 however many manoeuvres it flew.
  [[nodiscard]] int exit_status(int /*run_result*/) const override { return 0; }

 private:
  struct Flight {
    transport::ReferenceProfile msg;
    solver::Profile profile;
    std::optional<State> initial;  ///< the request's initial state when the sim saw the request
    std::optional<solver::Quat> qT;
    std::optional<solver::Vec3> wT;
  };

  void on_profile(const transport::ReferenceProfile& m);
  void on_request(const transport::ManeuverRequest& r);
  void start(Flight f, bool idle);
  void finish();
  void publish(double t_s, const solver::Vec3& eps_cmd, int repeats);
  [[nodiscard]] solver::Vec3 command(double t_s);
  bool on_configure() override;
  void on_stop_intake() override;
  void on_release() override;
  void fill_heartbeat(transport::Heartbeat& hb) const override;

  SimConfig config_;
  TimeMode mode_ = TimeMode::realtime;

  std::optional<transport::Writer<transport::AttitudeTelemetry>> telemetry_writer_;
  std::optional<transport::Reader<transport::ReferenceProfile>> profile_reader_;
  std::optional<transport::Reader<transport::ManeuverRequest>> request_reader_;

  std::mutex inbox_m_;
  std::optional<Flight> inbox_;                                 ///< newest profile not yet taken by run()
  std::map<std::string, transport::ManeuverRequest> requests_;  ///< recent requests by request_id (bounded)

  // Integration state (run() thread only).
  State s_;
  double t_s_ = 0.0;
  std::optional<Flight> active_;
  std::optional<Flight> next_;  ///< takes over at its epoch
  ManeuverReport report_;
  std::chrono::steady_clock::time_point flight_wall_start_{};
  solver::Vec3 held_feedback_{0.0, 0.0, 0.0};
  solver::Vec3 disturbance_{0.0, 0.0, 0.0};
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};

  std::atomic<std::uint64_t> profiles_received_{0}, completed_{0}, profiles_rejected_{0};
};

}  // namespace poinsot::sim
