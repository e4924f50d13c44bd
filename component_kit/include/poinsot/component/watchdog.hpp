// Progress watchdog: makes a component's health honest. The worker says when it takes a piece of work and when it
// has finished it; another thread asks whether the piece in hand has been held longer than the period. The
// component turns that answer into its `degraded` state (ComponentBase::set_degraded) and back.
//
// Contract: begin()/end() from the worker thread, overdue()/held() from any thread; lock-free, no allocation. Times
// are steady_clock, passed in, so that tests decide them.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace poinsot::component {

class Watchdog {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Watchdog(Clock::duration period) : period_(period) {}

  /// The worker took a piece of work at `now`.
  void begin(Clock::time_point now) noexcept {
    since_ns_.store(now.time_since_epoch().count(), std::memory_order_release);
  }
  /// The worker finished it.
  void end() noexcept { since_ns_.store(kIdle, std::memory_order_release); }
  /// How long the piece in hand has been held at `now`; zero when idle.
  [[nodiscard]] Clock::duration held(Clock::time_point now) const noexcept {
    const auto since = since_ns_.load(std::memory_order_acquire);
    if (since == kIdle) return Clock::duration::zero();
    const Clock::duration d = now - Clock::time_point(Clock::duration(since));
    return d > Clock::duration::zero() ? d : Clock::duration::zero();
  }
  /// True when a piece of work has been held for more than the period (strictly: exactly the period is on time).
  [[nodiscard]] bool overdue(Clock::time_point now) const noexcept { return held(now) > period_; }
  [[nodiscard]] Clock::duration period() const noexcept { return period_; }

 private:
  static constexpr Clock::rep kIdle = INT64_MIN;
  Clock::duration period_;
  std::atomic<Clock::rep> since_ns_{kIdle};
};

}  // namespace poinsot::component
