// The planner's decisions, without DDS: which requests it serves, de-duplication, validation, solve and
// verification, the status and profile each request gets. The component (planner.hpp) is this core plus its ports
// (request reader, profile and status writers, status retention, heartbeat); tests drive the core directly
// (tests/tester, label `tester`).
//
// Time: every epoch is on the mission clock (component_kit/mission_clock.hpp), which the core reads through the
// function it is given (tests give it a fixed one). epoch_s = 0 means "as soon as possible": the core sets the epoch
// to its answer time plus epoch_lead_s. An epoch more than max_epoch_age_s in the past is rejected stale_epoch (an
// old command re-sent, or delayed, must not be flown part-way), one more than max_epoch_lead_s ahead bad_epoch.
// Commands (ManeuverCommand): cancel marks a planned request `cancelled` (or one not seen yet, which is then answered
// cancelled when it arrives), abort marks every planned request of the spacecraft that has not ended.
//
// Contract: handle() and command() allocate (profile, strings), handle() blocks for the solve (plus
// config.inject_delay_ms). Both are thread-safe, for the planner's worker pool: the state they share (the
// de-duplication memory, the command ids seen, the planned requests cancel/abort can reach, the cancels that came
// first) is under one mutex, held for those look-ups and updates only, never during the solve (the solver is
// re-entrant: solver.hpp); the counters are atomics, readable from any thread (the heartbeat). What the core does not
// order is requests of one spacecraft against each other: a caller with several threads keeps each spacecraft on one
// of them (the planner shards by spacecraft id, planner.hpp), so that a cancel and its request, and a spacecraft's
// answers, keep their order.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "poinsot/solver/error.hpp"
#include "poinsot/transport/messages.hpp"

namespace poinsot::planner {

struct PlannerConfig {
  std::vector<std::string> spacecraft;  ///< served spacecraft ids; empty = every spacecraft
  std::size_t queue_capacity = 10000;   ///< pending requests; beyond it a request is dropped unanswered
  std::size_t dedup_capacity = 100000;  ///< remembered request ids (oldest forgotten first)
  std::string default_method = "auto";  ///< used when a request's method is empty
  int inject_delay_ms = 0;              ///< fault injection, tests only: sleep before each solve (a stuck worker)
  /// A request in the worker's hands longer than this turns the planner `degraded` (component/watchdog.hpp); back
  /// to active when it is finished. Above the solver's 10 s wall-clock guard, so that a legitimate solve never trips.
  double watchdog_period_s = 15.0;
  /// Statuses kept in the status writer's transient-local history (newest first): each request is an instance of
  /// its own, so without a bound the planner's memory grows with every request it ever answered. Older statuses
  /// are unregistered (and disposed); a requester has its answer long before. 0 = keep all. 1,000: on Fast DDS 2.9
  /// every status write costs time linear in the writer's history (docs/planner.md "Limits").
  std::size_t status_retention = 1000;
  double epoch_lead_s = 0.5;          ///< epoch_s = 0: the epoch is the answer time plus this [s]
  double max_epoch_age_s = 1.0;       ///< an epoch further in the past is rejected stale_epoch [s]
  double max_epoch_lead_s = 86400.0;  ///< an epoch further ahead is rejected bad_epoch [s]
  bool use_sim_time = false;          ///< the mission clock is poinsot/clock (the ports read it), else UNIX time
  /// Worker threads of the planner (planner.hpp): requests are sharded by spacecraft id, one queue per worker. 1 is
  /// the single worker in arrival order. The core itself is thread-safe and does not read this.
  std::size_t worker_threads = 1;
};

/// Remembers the last `capacity` keys; storage reserved at construction. Not thread-safe (Core locks it).
class RecentKeys {
 public:
  explicit RecentKeys(std::size_t capacity);
  /// True when `key` was not seen yet (and remembers it).
  bool insert(const std::string& key);
  [[nodiscard]] bool contains(const std::string& key) const { return set_.contains(key); }

 private:
  std::size_t capacity_;
  std::unordered_set<std::string> set_;
  std::deque<std::string> order_;
};

/// The planner's own failure codes in ManeuverStatus::error_code (status failed), besides the solver's
/// (solver::ErrorCode names: rejected when solver::is_rejection, else failed). Every code on the wire is one of
/// these two enums' names.
enum class PlannerError : std::uint8_t {
  publish_failed,  ///< the profile could not be written
  internal_error,  ///< an unexpected exception while handling the request
  stale_epoch,     ///< rejected: epoch_s more than max_epoch_age_s in the past
  bad_epoch,       ///< rejected: epoch_s more than max_epoch_lead_s ahead
  cancelled,       ///< status cancelled: a cancel command named the request
  aborted,         ///< status cancelled: an abort command stopped the spacecraft
};
[[nodiscard]] std::string_view to_string(PlannerError e) noexcept;

/// What one request comes to.
struct Outcome {
  enum class Kind : std::uint8_t {
    not_served,  ///< another planner's spacecraft: no answer at all
    duplicate,   ///< already answered (a re-send): no second answer
    answered,    ///< `status` (and, when ok, `profile`, to be published first) must go out
  };
  Kind kind = Kind::answered;
  transport::ManeuverStatus status;
  std::optional<transport::ReferenceProfile> profile;  ///< only with an ok status
};

class Core {
 public:
  using ClockFn = std::function<double()>;
  /// `clock`: seconds on the mission clock; empty = UNIX time.
  explicit Core(PlannerConfig config, ClockFn clock = {});

  /// Decides what `r` gets. Never throws for bad input (it is answered rejected or failed). `on_accepted` (may be
  /// empty) is called with the `accepted` status once the request passed validation, before the solve.
  [[nodiscard]] Outcome handle(const transport::ManeuverRequest& r,
                               const std::function<void(const transport::ManeuverStatus&)>& on_accepted = {});
  /// The statuses a command changes (each `cancelled`), to be published; empty for another planner's spacecraft, a
  /// repeated command_id or nothing to cancel.
  [[nodiscard]] std::vector<transport::ManeuverStatus> command(const transport::ManeuverCommand& c);
  /// Seconds on the mission clock.
  [[nodiscard]] double now_s() const { return clock_(); }

  /// The ok status of `r`.
  [[nodiscard]] static transport::ManeuverStatus ok_status(const transport::ManeuverRequest& r, double solve_time_us);
  /// The status of `r` failing with a solver code (rejected or failed by solver::is_rejection); the message is cut
  /// to the IDL bound.
  [[nodiscard]] static transport::ManeuverStatus status_of(const transport::ManeuverRequest& r, solver::ErrorCode code,
                                                           std::string_view message, double solve_time_us);
  /// The status of `r` failing with one of the planner's own codes (failed).
  [[nodiscard]] static transport::ManeuverStatus status_of(const transport::ManeuverRequest& r, PlannerError code,
                                                           std::string_view message, double solve_time_us);

  [[nodiscard]] const PlannerConfig& config() const noexcept { return config_; }
  [[nodiscard]] std::size_t served_count() const noexcept { return served_.size(); }
  [[nodiscard]] std::uint64_t duplicates() const noexcept { return duplicates_.load(); }
  [[nodiscard]] std::uint64_t not_served() const noexcept { return not_served_.load(); }
  [[nodiscard]] std::uint64_t solves() const noexcept { return solves_.load(); }
  [[nodiscard]] std::uint64_t cancelled() const noexcept { return cancelled_.load(); }
  [[nodiscard]] double solve_time_mean_us() const noexcept;
  [[nodiscard]] double solve_time_max_us() const noexcept { return solve_time_max_us_.load(); }

 private:
  /// An ok answer whose profile has not ended yet: what cancel and abort can still stop.
  struct Planned {
    transport::ManeuverRequest request;
    double end_s = 0.0;  ///< epoch + T on the mission clock
  };
  [[nodiscard]] transport::ManeuverStatus cancelled_status(const transport::ManeuverRequest& r, PlannerError why,
                                                           const transport::ManeuverCommand& c, double now_s);

  PlannerConfig config_;
  ClockFn clock_;
  std::set<std::string> served_;  ///< read-only after construction: no lock
  std::mutex m_;                  ///< guards the four below, never held during a solve
  RecentKeys seen_;
  RecentKeys commands_seen_;
  std::deque<Planned> planned_;                      ///< oldest first; pruned when ended
  std::map<std::string, std::string> precancelled_;  ///< request key -> why, for cancels that came first (bounded)
  std::atomic<std::uint64_t> duplicates_{0}, not_served_{0}, solves_{0}, cancelled_{0};
  std::atomic<double> solve_time_sum_us_{0.0}, solve_time_max_us_{0.0};
};

}  // namespace poinsot::planner
