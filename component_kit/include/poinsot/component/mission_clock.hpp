// The mission clock every component reads its time from: `epoch_s`, telemetry `t_s` and command times are seconds on
// it. By default UNIX time (CLOCK_REALTIME). With use_sim_time (the idea of ROS 2's /clock), the simulated clock a
// faster-than-real-time simulator publishes on `poinsot/clock`: the newest tick, extrapolated at the tick's rate
// since it arrived; UNIX time until the first tick (a simulator's clock starts at UNIX time, docs/sim.md).
//
// Contract: now_s() never goes backwards for one MissionClock (a tick that would move it back, e.g. when the sim
// drops from 20x to real time, holds it instead). Thread-safe: on_tick() from the middleware thread, now_s() from any.
#pragma once

#include <chrono>
#include <mutex>
#include <optional>

#include "poinsot/transport/messages.hpp"

namespace poinsot::component {

class MissionClock {
 public:
  /// UNIX time in seconds (CLOCK_REALTIME).
  [[nodiscard]] static double unix_now_s() noexcept;

  explicit MissionClock(bool use_sim_time = false) : use_sim_time_(use_sim_time) {}

  /// A tick from `poinsot/clock`; ignored unless use_sim_time, or when not finite.
  void on_tick(const transport::ClockTick& tick);
  /// Seconds on the mission clock.
  [[nodiscard]] double now_s() const;
  [[nodiscard]] bool use_sim_time() const noexcept { return use_sim_time_; }
  /// True once a tick arrived (use_sim_time only).
  [[nodiscard]] bool has_tick() const;

 private:
  bool use_sim_time_;
  mutable std::mutex m_;
  std::optional<transport::ClockTick> tick_;
  std::chrono::steady_clock::time_point tick_wall_{};
  mutable double last_s_ = 0.0;
};

}  // namespace poinsot::component
