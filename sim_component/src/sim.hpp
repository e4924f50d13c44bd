// The kinematic simulator component (docs/sim.md). For one spacecraft it flies the current ReferenceProfile:
// fixed-step RK4 of 2Λ' = Λ∘ω, ω' = ε from the request's initial state, ε from the profile (open loop), optionally
// plus attitude-tracking feedback on noisy rate measurements and a constant disturbance.
//
// Clock: the sim keeps its own mission clock t_s. An idle sim sets it to the epoch of the profile it starts
// (a late-starting sim flies the current profile from its start); a profile that arrives while another is flown
// takes over at its epoch (at once when the epoch is past), from the state the spacecraft is in.
// The flight itself is the stepper (flight.hpp); this is its ports and the pacing against the wall clock.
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

  std::mutex inbox_m_;
  std::optional<Flight> inbox_;                                 ///< newest profile not yet taken by run()
  std::map<std::string, transport::ManeuverRequest> requests_;  ///< recent requests by request_id (bounded)

  Stepper stepper_;  ///< the flight (run() thread only)

  std::atomic<std::uint64_t> profiles_received_{0}, completed_{0}, profiles_rejected_{0};
};

}  // namespace poinsot::sim
