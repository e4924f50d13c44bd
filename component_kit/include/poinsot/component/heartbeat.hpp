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

#include "poinsot/transport/transport.hpp"

namespace poinsot::component {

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
