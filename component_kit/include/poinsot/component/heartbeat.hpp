// The 1 Hz heartbeat every component publishes (cFS housekeeping style): its counters, read from outside.
//
// Contract: start() creates a thread that calls `fill` once per period and writes the result; fill runs on that
// thread and must be thread-safe with the component's own work (atomics). stop() joins it; the destructor stops.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "poinsot/component/common_options.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::component {

/// The part of a heartbeat every component fills alike: identity, lifecycle state, uptime, the participant's
/// event counts (participant may be null before configure: incompatible QoS, deadlines, liveliness, foreign-schema
/// samples), transport and security. The caller adds its counters.
[[nodiscard]] transport::Heartbeat base_heartbeat(const char* component_name, const CommonOptions& common,
                                                  std::string lifecycle_state,
                                                  std::chrono::steady_clock::time_point started,
                                                  const transport::Participant* participant);

class HeartbeatPublisher {
 public:
  using Fill = std::function<transport::Heartbeat()>;
  HeartbeatPublisher(transport::Writer<transport::Heartbeat> writer, Fill fill, std::chrono::milliseconds period);
  ~HeartbeatPublisher();
  HeartbeatPublisher(const HeartbeatPublisher&) = delete;
  HeartbeatPublisher& operator=(const HeartbeatPublisher&) = delete;

  void start();
  void stop();
  /// Writes one heartbeat now (e.g. the final "finalized" state). Thread-safe.
  void publish_now();

 private:
  void run();

  transport::Writer<transport::Heartbeat> writer_;
  Fill fill_;
  std::chrono::milliseconds period_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace poinsot::component
