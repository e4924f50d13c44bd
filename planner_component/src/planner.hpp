// The planner component: ManeuverRequest in; validation, solve and verification (the core, core.hpp);
// ReferenceProfile and exactly one ManeuverStatus per distinct request out. docs/planner.md describes topics, QoS,
// parameters and limits.
//
// Threading: the request and command callbacks (middleware threads) only enqueue. `worker_threads` workers run the
// core, each with its own queue: a request goes to worker lane_of(spacecraft_id), so one spacecraft's requests are
// solved, and its statuses leave, in arrival order, while other spacecraft's are solved beside them (the solver is
// re-entrant, solver.hpp; the core locks its shared state, core.hpp). With one worker (the default) that is the single
// queue in arrival order. A command goes to the worker of its spacecraft and is served before that worker's queued
// requests (a cancel must not wait; it waits at most for the request in hand). The main thread (run()) watches every
// worker: any request held longer than watchdog_period_s turns the planner `degraded` (docs/planner.md).
// Locks: each worker's queue under its own mutex; the pending-request count (queue_capacity bounds the sum over the
// workers) and the drop flag are atomics; the retained statuses under retention_m_, held while they are retired (an
// acknowledgement query and an unregistration per status); the stage histograms and counters are atomics. The writers
// are thread-safe (transport.hpp), so workers write statuses and profiles without a lock of ours.
// Lifecycle (component_kit/lifecycle.hpp): configure() creates every DDS entity, activate() starts the workers and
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
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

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
  /// One watchdog check at `now` over every worker (run() calls it; tests too).
  void check_watchdog(component::Watchdog::Clock::time_point now);
  /// The worker (0..workers-1) that serves `spacecraft_id`: FNV-1a of the id modulo `workers`, the same in every run.
  [[nodiscard]] static std::size_t lane_of(std::string_view spacecraft_id, std::size_t workers) noexcept;

 private:
  bool on_configure() override;
  bool on_activate() override;
  void on_stop_intake() override;
  void on_release() override;
  void fill_heartbeat(transport::Heartbeat& hb) const override;

  /// One worker: its queues, its thread, its watchdog.
  struct Lane {
    explicit Lane(component::Watchdog::Clock::duration period) : watchdog(period) {}
    std::mutex m;
    std::condition_variable cv;
    std::deque<transport::ManeuverRequest> queue;         ///< under m
    std::deque<StageTiming::Clock::time_point> taken_at;  ///< under m, parallel to queue: when the callback took each
    std::deque<transport::ManeuverCommand> commands;      ///< under m; served before queued requests
    bool stopping = false;                                ///< under m
    std::thread thread;
    component::Watchdog watchdog;
    std::mutex in_hand_m;
    std::string in_hand;  ///< under in_hand_m: the request this worker holds ("" when idle), for the event's text
  };

  void on_request(const transport::ManeuverRequest& r);
  void on_command(const transport::ManeuverCommand& c);
  void worker(Lane& lane);
  void serve_command(const transport::ManeuverCommand& c);
  void serve_request(Lane& lane, const transport::ManeuverRequest& r, StageTiming::Clock::time_point taken);
  void publish(const transport::ManeuverRequest& r, Outcome outcome, StageTiming::Clock::time_point taken);
  void answer(const transport::ManeuverStatus& s);
  void retire_acknowledged_statuses();
  void retire_acknowledged_statuses_locked();

  component::MissionClock clock_;  // before core_, which reads it
  Core core_;
  std::optional<transport::Writer<transport::ManeuverStatus>> status_writer_;
  std::optional<transport::Writer<transport::ReferenceProfile>> profile_writer_;
  std::optional<transport::Reader<transport::ManeuverRequest>> request_reader_;
  std::optional<transport::Reader<transport::ManeuverCommand>> command_reader_;
  std::optional<transport::Reader<transport::ClockTick>> clock_reader_;  ///< use_sim_time only

  std::vector<std::unique_ptr<Lane>> lanes_;  ///< worker_threads of them, made in the constructor
  std::atomic<std::size_t> pending_{0};       ///< requests queued over every lane (bounded by queue_capacity)
  std::atomic<bool> dropping_{false};         ///< the last request found the queues full (one event per run of drops)

  std::mutex retention_m_;
  std::deque<std::pair<std::string, std::string>> retained_statuses_;  ///< under retention_m_: (spacecraft, request)
  std::atomic<std::size_t> retained_count_{
      0};  ///< retained_statuses_.size(), for the idle workers' look without a lock

  StageTiming timing_;  // per-stage latency histograms (stage_timing.hpp)

  // Counters of what went out, read by the heartbeat thread (the core counts the rest).
  std::atomic<std::uint64_t> received_{0}, answered_{0}, rejected_{0}, failed_{0}, queue_dropped_{0};
};

}  // namespace poinsot::planner
