// Operator events (cFS EVS, F Prime events): what an operator must see, said once when it happens, on the topic
// poinsot/event (transport::EventReport) and in the component's log. Every id is declared once, in kEventTable below;
// docs/events.md shows the same table (a test checks that they agree).
//
// Raising one is one line from any component: `raise(EventId::request_rejected, "request r-1: ...")` in a
// ComponentBase subclass (lifecycle.hpp), or `log.raise(...)` on an EventLog.
//
// Contract: raise() is thread-safe, never blocks on the middleware and never throws (it may be called from middleware
// callbacks): it logs, then queues the event for a writer thread. The queue is bounded (kEventQueueCapacity); an
// event that finds it full is counted in dropped() and logged, not sent.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "poinsot/transport/transport.hpp"

namespace poinsot::component {

/// Event ids. Numbers are stable: a new event gets a new number, an old number is never reused.
enum class EventId : std::uint32_t {
  configuration = 1,       ///< the effective parameters at start, one event per section
  activated = 2,           ///< the component is active
  finalized = 3,           ///< the component is shutting down cleanly
  request_rejected = 10,   ///< planner: a request answered rejected (code and message)
  request_failed = 11,     ///< planner: a request answered failed
  request_dropped = 12,    ///< planner: the queue was full, requests dropped unanswered (first drop of a run of drops)
  publish_failed = 13,     ///< a profile, status or telemetry sample could not be written
  profile_refused = 20,    ///< sim: a profile whose law cannot be flown
  foreign_schema = 30,     ///< the first sample on a topic with another schema_version (all are counted)
  invalid_sample = 31,     ///< the first sample on a topic that failed the mapping checks (enum value, bound)
  incompatible_qos = 32,   ///< an endpoint met a peer with incompatible QoS
  callback_failed = 33,    ///< the first exception thrown by a reader callback on a topic
  liveliness_lost = 34,    ///< one of this component's writers failed to assert its liveliness
  sample_lost = 35,        ///< the first sample the middleware reports lost or rejected on a topic (all are counted)
  degraded = 40,           ///< the watchdog: work pending and not finished within the watchdog period
  recovered = 41,          ///< back to active after degraded
  peer_lost = 50,          ///< monitor: a component's heartbeat stopped without "finalized"
  peer_alive = 51,         ///< monitor: that component is heard again
  missing_answer = 52,     ///< monitor: a request without a status after status_timeout_s
  peer_degraded = 53,      ///< monitor: a component's heartbeat says "degraded"
  request_cancelled = 60,  ///< planner: a planned request marked cancelled by a cancel or abort command
  flight_stopped = 61,     ///< sim: a flight stopped by a command; the spacecraft holds its attitude
};

struct EventInfo {
  EventId id;
  std::string_view name;  ///< EventReport::event_name
  transport::EventSeverity severity;
  std::string_view meaning;  ///< one line, as in docs/events.md
};

using transport::EventSeverity;
inline constexpr std::array<EventInfo, 22> kEventTable{{
    {EventId::configuration, "configuration", EventSeverity::info, "effective parameters at start, one per section"},
    {EventId::activated, "activated", EventSeverity::info, "the component is active"},
    {EventId::finalized, "finalized", EventSeverity::info, "the component is shutting down cleanly"},
    {EventId::request_rejected, "request_rejected", EventSeverity::warning, "a request answered rejected"},
    {EventId::request_failed, "request_failed", EventSeverity::error, "a request answered failed"},
    {EventId::request_dropped, "request_dropped", EventSeverity::warning,
     "queue full: requests dropped unanswered (once per run of drops)"},
    {EventId::publish_failed, "publish_failed", EventSeverity::error, "a sample could not be written"},
    {EventId::profile_refused, "profile_refused", EventSeverity::error, "a profile whose law cannot be flown"},
    {EventId::foreign_schema, "foreign_schema", EventSeverity::error,
     "first sample on a topic with another schema_version"},
    {EventId::invalid_sample, "invalid_sample", EventSeverity::warning,
     "first sample on a topic failing the mapping checks"},
    {EventId::incompatible_qos, "incompatible_qos", EventSeverity::error, "an endpoint met incompatible QoS"},
    {EventId::callback_failed, "callback_failed", EventSeverity::error, "first exception of a reader callback"},
    {EventId::liveliness_lost, "liveliness_lost", EventSeverity::error, "a writer failed to assert liveliness"},
    {EventId::sample_lost, "sample_lost", EventSeverity::warning,
     "first sample reported lost or rejected by the middleware on a topic"},
    {EventId::degraded, "degraded", EventSeverity::error, "pending work not finished within the watchdog period"},
    {EventId::recovered, "recovered", EventSeverity::info, "back to active after degraded"},
    {EventId::peer_lost, "peer_lost", EventSeverity::error, "monitor: a component's heartbeat stopped"},
    {EventId::peer_alive, "peer_alive", EventSeverity::info, "monitor: that component is heard again"},
    {EventId::missing_answer, "missing_answer", EventSeverity::warning, "monitor: a request without a status"},
    {EventId::peer_degraded, "peer_degraded", EventSeverity::warning, "monitor: a heartbeat says degraded"},
    {EventId::request_cancelled, "request_cancelled", EventSeverity::warning,
     "planner: a planned request cancelled by a command"},
    {EventId::flight_stopped, "flight_stopped", EventSeverity::warning,
     "sim: a flight stopped by a command, attitude held"},
}};

/// The table row of `id` (a row exists for every enumerator; checked by a test).
[[nodiscard]] const EventInfo& event_info(EventId id) noexcept;
/// The row whose number is `id`, if any (for readers: the number arrives on the wire).
[[nodiscard]] const EventInfo* find_event(std::uint32_t id) noexcept;
[[nodiscard]] inline std::string_view to_string(EventId id) noexcept {
  return event_info(id).name;
}

/// Seconds since the UNIX epoch (CLOCK_REALTIME): EventReport::time_s.
[[nodiscard]] double unix_time_s() noexcept;

/// The message raise() sends (pure: tests build the expected one with it). `text` is cut to the IDL bound.
[[nodiscard]] transport::EventReport make_event(std::string_view component, std::string_view instance, EventId id,
                                                std::string_view text, std::uint64_t sequence, double time_s);

inline constexpr std::size_t kEventQueueCapacity = 1000;

/// One component instance's events: numbered, logged, queued, written by its own thread once start() gave it the
/// writer (events raised before are kept, up to the capacity, and sent then).
class EventLog {
 public:
  EventLog(std::string component, std::string instance);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  /// Thread-safe, non-blocking, noexcept (see the top of this file).
  void raise(EventId id, std::string_view text) noexcept;
  /// Starts the writer thread.
  void start(transport::Writer<transport::EventReport> writer);
  /// Writes what is queued, then stops the thread (idempotent). The writer is released.
  void stop();

  [[nodiscard]] std::uint64_t raised() const noexcept { return sequence_.load(); }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_.load(); }

 private:
  void run();

  std::string component_, instance_;
  std::atomic<std::uint64_t> sequence_{0}, dropped_{0};
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<transport::EventReport> queue_;
  bool stop_ = false;
  std::optional<transport::Writer<transport::EventReport>> writer_;
  std::thread thread_;
};

}  // namespace poinsot::component
