// The lifecycle every component shares (ROS 2 lifecycle nodes; cFS apps' linear init): unconfigured --configure-->
// inactive --activate--> active --deactivate--> inactive, and shutdown from any state to finalized. Each transition
// returns success or failure; a failed transition leaves the state where it was.
//
// ComponentBase adds what the three components wired alike: the participant with the event log, the heartbeat
// (identity, lifecycle state, uptime, event counts; the component adds its counters), the operator events
// (events.hpp: raise(), the configuration at start, the middleware's foreign-schema / invalid samples, incompatible
// QoS, failed callbacks) and the shutdown order (intake first, then the final "finalized" heartbeat, then writers and
// participant).
//
// Health: `degraded` is active but not making progress (a watchdog, watchdog.hpp, decides): set_degraded(true)
// moves active -> degraded, raises EventId::degraded and publishes a heartbeat at once; set_degraded(false) moves
// back to active (EventId::recovered). The heartbeat's lifecycle_state says which.
//
// Contract: transitions are called from one thread (main); state() is thread-safe (the heartbeat reads it);
// raise() and set_degraded() are thread-safe.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "poinsot/component/common_options.hpp"
#include "poinsot/component/events.hpp"
#include "poinsot/component/heartbeat.hpp"
#include "poinsot/component/shutdown.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::component {

enum class LifecycleState : std::uint8_t { unconfigured, inactive, active, finalized, degraded };
/// "unconfigured", "inactive", "active", "finalized", "degraded" (the heartbeat's lifecycle_state).
[[nodiscard]] std::string_view to_string(LifecycleState s) noexcept;

class ComponentBase {
 public:
  virtual ~ComponentBase() = default;
  ComponentBase(const ComponentBase&) = delete;
  ComponentBase& operator=(const ComponentBase&) = delete;

  /// Creates the participant, the heartbeat writer, then the component's endpoints (on_configure). False with a
  /// log line on failure; shutdown() then releases what was created.
  [[nodiscard]] bool configure();
  /// Starts the component's threads (on_activate), then the heartbeat.
  [[nodiscard]] bool activate();
  /// Back to inactive (on_deactivate); the heartbeat goes on and says so.
  [[nodiscard]] bool deactivate();
  /// Stops intake (on_stop_intake), publishes the final "finalized" heartbeat, releases the component's writers
  /// (on_release), deletes the participant. Idempotent; a no-op before configure created the participant.
  void shutdown();
  /// The component's main loop until `shutdown` is requested (default: just wait). Its result is the exit status.
  virtual int run(Shutdown& shutdown);
  /// The process' exit status after shutdown(), given run()'s result (default: that result).
  [[nodiscard]] virtual int exit_status(int run_result) const { return run_result; }

  [[nodiscard]] LifecycleState state() const noexcept { return state_.load(std::memory_order_acquire); }

  /// Raises an operator event (events.hpp): logged, and sent on poinsot/event once configure() made the writer.
  /// Thread-safe, non-blocking, noexcept.
  void raise(EventId id, std::string_view text) noexcept { events_.raise(id, text); }
  [[nodiscard]] const EventLog& events() const noexcept { return events_; }
  /// The effective parameters, one line per section ("common: domain_id=0, ..."), raised as EventId::configuration
  /// events by configure(). component_main sets them; call before configure().
  void set_configuration(std::vector<std::string> lines) { configuration_ = std::move(lines); }
  /// active <-> degraded (see the top of this file); a no-op in any other state or when already there. `why` is the
  /// event's text. Thread-safe.
  void set_degraded(bool degraded, std::string_view why);

 protected:
  /// `role`: "planner", "sim", "monitor" (heartbeat component_name, participant name, security identity).
  ComponentBase(const char* role, CommonOptions common);

  virtual bool on_configure() = 0;
  virtual bool on_activate() { return true; }
  virtual bool on_deactivate() { return true; }
  virtual void on_stop_intake() {}
  virtual void on_release() {}
  /// Adds the component's counters to a heartbeat already filled with the common part. Heartbeat thread.
  virtual void fill_heartbeat(transport::Heartbeat& hb) const = 0;
  /// Participant events (middleware thread), after the base has raised what an operator must see (foreign-schema,
  /// invalid and lost samples and failed callbacks the first time per topic, every incompatible QoS and lost
  /// liveliness).
  /// The default logs nothing more.
  virtual void on_event(const transport::Event& e);

  [[nodiscard]] transport::Participant& participant() { return *participant_; }
  [[nodiscard]] const CommonOptions& common() const noexcept { return common_; }
  [[nodiscard]] const char* role() const noexcept { return role_; }
  /// Creates a writer/reader and logs what failed; empty on failure (configure() then fails).
  template <class T>
  [[nodiscard]] std::optional<transport::Writer<T>> make_writer() {
    auto w = participant_->create_writer<T>();
    if (!w) return log_failure(transport::topic_of_v<T>, "writer", w.error());
    return std::move(w).value();
  }
  template <class T, class F>
  [[nodiscard]] std::optional<transport::Reader<T>> make_reader(F on_data) {
    auto r =
        participant_->create_reader<T>(transport::topic_of_v<T>, std::function<void(const T&)>(std::move(on_data)));
    if (!r) return log_failure(transport::topic_of_v<T>, "reader", r.error());
    return std::move(r).value();
  }

 private:
  static std::nullopt_t log_failure(transport::TopicId topic, const char* what, const transport::Error& e);
  [[nodiscard]] transport::Heartbeat heartbeat() const;
  /// The base's part of a participant event (middleware thread), then on_event().
  void dispatch_event(const transport::Event& e);

  const char* role_;
  CommonOptions common_;
  std::atomic<LifecycleState> state_{LifecycleState::unconfigured};
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::unique_ptr<transport::Participant> participant_;
  std::unique_ptr<HeartbeatPublisher> heartbeat_;
  EventLog events_;
  std::vector<std::string> configuration_;
  std::mutex health_m_;  ///< serialises set_degraded()
  /// Per topic: whether the first foreign-schema / invalid sample / failed callback was already raised.
  std::array<std::atomic<bool>, transport::kTopicCount> foreign_raised_{}, invalid_raised_{}, callback_raised_{},
      lost_raised_{};
};

}  // namespace poinsot::component
