// The planner component: ManeuverRequest in; validation, solve and verification; ReferenceProfile and exactly one
// ManeuverStatus per distinct request out. docs/planner.md describes topics, QoS, parameters and limits.
//
// Threading: the request callback (a middleware thread) only enqueues; one worker thread validates and solves in
// arrival order, so a slow solve never blocks the middleware and statuses leave in request order.
// Lifecycle: configure() creates every DDS entity, activate() starts the worker and the heartbeat, shutdown() stops
// both and deletes the participant. Each returns false (with a log line) on failure.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <unordered_set>
#include <vector>

#include "poinsot/component/common_options.hpp"
#include "poinsot/component/heartbeat.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::planner {

struct PlannerConfig {
  std::vector<std::string> spacecraft;  ///< served spacecraft ids; empty = every spacecraft
  std::size_t queue_capacity = 10000;   ///< pending requests; beyond it a request is answered failed/overloaded
  std::size_t dedup_capacity = 100000;  ///< remembered request ids (oldest forgotten first)
  std::string default_method = "auto";  ///< used when a request's method is empty
  int inject_delay_ms = 0;              ///< fault injection: sleep before each solve (a slow planner, for tests)
  /// Statuses kept in the status writer's transient-local history (newest first): each request is an instance of
  /// its own, so without a bound the planner's memory grows with every request it ever answered. Older statuses
  /// are unregistered (and disposed); a requester has its answer long before. 0 = keep all.
  std::size_t status_retention = 10000;
};

/// Remembers the last `capacity` keys; storage reserved at construction. Not thread-safe (worker thread only).
class RecentKeys {
 public:
  explicit RecentKeys(std::size_t capacity);
  /// True when `key` was not seen yet (and remembers it).
  bool insert(const std::string& key);

 private:
  std::size_t capacity_;
  std::unordered_set<std::string> set_;
  std::deque<std::string> order_;
};

class Planner {
 public:
  Planner(component::CommonOptions common, PlannerConfig config);
  ~Planner();

  [[nodiscard]] bool configure();
  [[nodiscard]] bool activate();
  void shutdown();

 private:
  void on_request(const transport::ManeuverRequest& r);
  void worker();
  void handle(const transport::ManeuverRequest& r);
  void retire_acknowledged_statuses();
  void answer(const transport::ManeuverRequest& r, transport::StatusCode code, std::string_view error_code,
              std::string_view message, double solve_time_us);
  [[nodiscard]] transport::Heartbeat heartbeat() const;

  component::CommonOptions common_;
  PlannerConfig config_;
  std::set<std::string> served_;
  std::atomic<const char*> state_{"unconfigured"};
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();

  std::unique_ptr<transport::Participant> participant_;
  std::optional<transport::Writer<transport::ManeuverStatus>> status_writer_;
  std::optional<transport::Writer<transport::ReferenceProfile>> profile_writer_;
  std::optional<transport::Reader<transport::ManeuverRequest>> request_reader_;
  std::unique_ptr<component::HeartbeatPublisher> heartbeat_;

  std::mutex queue_m_;
  std::condition_variable queue_cv_;
  std::deque<transport::ManeuverRequest> queue_;
  bool stopping_ = false;
  std::thread worker_;
  RecentKeys seen_;
  std::deque<std::pair<std::string, std::string>> retained_statuses_;  // (spacecraft, request) oldest first; worker

  // Counters, read by the heartbeat thread.
  std::atomic<std::uint64_t> received_{0}, answered_{0}, rejected_{0}, failed_{0}, duplicates_{0}, ignored_{0};
  std::atomic<std::uint64_t> solves_{0};
  std::atomic<double> solve_time_sum_us_{0.0}, solve_time_max_us_{0.0};
};

}  // namespace poinsot::planner
