// The kinematic simulator component (docs/sim.md). For one spacecraft it flies the current ReferenceProfile:
// fixed-step RK4 of 2Λ' = Λ∘ω, ω' = ε from the request's initial state, ε from the profile (open loop), optionally
// plus attitude-tracking feedback on noisy rate measurements and a constant disturbance.
//
// Clock: the sim keeps its own mission clock t_s, started at UNIX time and only ever moving forward; idle it runs
// in real time, flights at the time mode's pace. When it runs faster than real time (scaled, afap) it publishes
// that clock on poinsot/clock, for components with use_sim_time. Profiles queue by epoch (flight.hpp: sequencing,
// take-over, late start); ManeuverCommand cancel / abort stop them, and the spacecraft holds.
// The flight itself is the stepper (flight.hpp); this is its ports and the pacing against the wall clock.
// Threading: DDS callbacks only hand profiles and requests over under a mutex; run() integrates on the caller's
// thread. Lifecycle: configure() creates every entity, activate() starts the heartbeat, run() flies until
// shutdown or --exit-after manoeuvres, shutdown() deletes the participant.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <string>

#include "flight.hpp"
#include "poinsot/component/lifecycle.hpp"
#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::sim {

enum class TimeMode { realtime, scaled, afap };

class Sim final : public component::ComponentBase {
 public:
  Sim(component::CommonOptions common, SimConfig config);
  ~Sim() override;

  /// Flies until shutdown is requested (or exit_after manoeuvres completed). Returns the number completed.
  int run(component::Shutdown& shutdown) override;
  /// The process exits 0 however many manoeuvres it flew.
  [[nodiscard]] int exit_status(int /*run_result*/) const override { return 0; }

 private:
  void on_profile(const transport::ReferenceProfile& m);
  void on_request(const transport::ManeuverRequest& r);
  void on_command(const transport::ManeuverCommand& c);
  void publish_clock(bool now);
  void publish(const Telemetry& t);
  void report(const ManeuverReport& r);
  bool on_configure() override;
  void on_stop_intake() override;
  void on_release() override;
  void fill_heartbeat(transport::Heartbeat& hb) const override;

  SimConfig config_;
  TimeMode mode_ = TimeMode::realtime;

  std::optional<transport::Writer<transport::AttitudeTelemetry>> telemetry_writer_;
  std::optional<transport::Reader<transport::ReferenceProfile>> profile_reader_;
  std::optional<transport::Reader<transport::ManeuverRequest>> request_reader_;
  std::optional<transport::Reader<transport::ManeuverCommand>> command_reader_;
  std::optional<transport::Writer<transport::ClockTick>> clock_writer_;  ///< scaled and afap only

  std::mutex inbox_m_;
  std::deque<Flight> inbox_;                                    ///< profiles not yet taken by run(), in arrival order
  std::deque<transport::ManeuverCommand> commands_;             ///< commands not yet applied by run()
  std::set<std::string> command_ids_;                           ///< seen command ids (a requester re-sends; bounded)
  std::map<std::string, transport::ManeuverRequest> requests_;  ///< recent requests by request_id (bounded)

  Stepper stepper_;  ///< the flight (run() thread only)
  // Clock publication (run() thread only): the last tick's mission and wall time, for the measured rate.
  double last_tick_t_s_ = 0.0;
  std::chrono::steady_clock::time_point last_tick_wall_{};
  bool last_tick_flying_ = false;

  std::atomic<std::uint64_t> profiles_received_{0}, completed_{0}, profiles_rejected_{0};
};

}  // namespace poinsot::sim
