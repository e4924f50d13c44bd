// The planner component: ManeuverRequest in; validation, solve and verification (the core, core.hpp);
// ReferenceProfile and exactly one ManeuverStatus per distinct request out. docs/planner.md describes topics, QoS,
// parameters and limits.
//
// Threading: the request callback (a middleware thread) only enqueues; one worker thread runs the core in arrival
// order, so a slow solve never blocks the middleware and statuses leave in request order. The main thread (run())
// watches the worker: a request held longer than watchdog_period_s turns the planner `degraded` (docs/planner.md).
// Lifecycle (component_kit/lifecycle.hpp): configure() creates every DDS entity, activate() starts the worker and
// the heartbeat, shutdown() stops both and deletes the participant.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "core.hpp"
#include "poinsot/component/lifecycle.hpp"
#include "poinsot/component/mission_clock.hpp"
#include "poinsot/component/watchdog.hpp"
#include "poinsot/transport/transport.hpp"
#include "stage_timing.hpp"

namespace poinsot::planner {

class Planner final : public component::ComponentBase {
 public:
  Planner(component::CommonOptions common, PlannerConfig config);
  ~Planner() override;

  /// Until shutdown: checks the worker's watchdog every min(100 ms, period / 10) (degraded <-> active).
  int run(component::Shutdown& shutdown) override;
  /// One watchdog check at `now` (run() calls it; tests too).
  void check_watchdog(component::Watchdog::Clock::time_point now);

 private:
  bool on_configure() override;
  bool on_activate() override;
  void on_stop_intake() override;
  void on_release() override;
  void fill_heartbeat(transport::Heartbeat& hb) const override;

  void on_request(const transport::ManeuverRequest& r);
  void on_command(const transport::ManeuverCommand& c);
  void worker();
  void publish(const transport::ManeuverRequest& r, Outcome outcome, StageTiming::Clock::time_point taken);
  void answer(const transport::ManeuverStatus& s);
  void retire_acknowledged_statuses();

  component::MissionClock clock_;  // before core_, which reads it
  Core core_;
  std::optional<transport::Writer<transport::ManeuverStatus>> status_writer_;
  std::optional<transport::Writer<transport::ReferenceProfile>> profile_writer_;
  std::optional<transport::Reader<transport::ManeuverRequest>> request_reader_;
  std::optional<transport::Reader<transport::ManeuverCommand>> command_reader_;
  std::optional<transport::Reader<transport::ClockTick>> clock_reader_;  ///< use_sim_time only

  std::mutex queue_m_;
  std::condition_variable queue_cv_;
  std::deque<transport::ManeuverRequest> queue_;
  std::deque<transport::ManeuverCommand> commands_;      ///< served before queued requests (a cancel must not wait)
  std::deque<StageTiming::Clock::time_point> taken_at_;  // parallel to queue_: when the callback received each
  bool stopping_ = false;
  std::thread worker_;
  std::deque<std::pair<std::string, std::string>> retained_statuses_;  // (spacecraft, request) oldest first; worker

  StageTiming timing_;     // per-stage latency histograms (stage_timing.hpp)
  bool dropping_ = false;  ///< under queue_m_: the last request found the queue full (one event per run of drops)

  component::Watchdog watchdog_;
  std::mutex in_hand_m_;
  std::string in_hand_;  ///< under in_hand_m_: the request the worker holds ("" when idle), for the event's text

  // Counters of what went out, read by the heartbeat thread (the core counts the rest).
  std::atomic<std::uint64_t> received_{0}, answered_{0}, rejected_{0}, failed_{0}, queue_dropped_{0};
};

}  // namespace poinsot::planner
