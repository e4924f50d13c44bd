// Clean exit on SIGINT/SIGTERM without async-signal-safety traps: the signals are blocked in every thread and a
// dedicated thread collects them with sigtimedwait(), so shutdown work runs in ordinary code.
//
// Contract: construct first thing in main(), before any thread exists (DDS threads inherit the blocked mask; a
// thread created earlier could take the signal and kill the process with files left in /dev/shm). One instance per
// process. requested()/wait_for()/request() are thread-safe and non-allocating.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace poinsot::component {

class Shutdown {
 public:
  Shutdown();
  ~Shutdown();
  Shutdown(const Shutdown&) = delete;
  Shutdown& operator=(const Shutdown&) = delete;

  [[nodiscard]] bool requested() const noexcept { return requested_.load(std::memory_order_acquire); }
  /// Blocks until shutdown is requested or `d` elapses; true when shutdown was requested.
  bool wait_for(std::chrono::steady_clock::duration d);
  /// Programmatic shutdown (e.g. "exit after N manoeuvres").
  void request() noexcept;
  /// The signal that requested shutdown, 0 when none did.
  [[nodiscard]] int signal_number() const noexcept { return signal_.load(); }

 private:
  void run();

  std::atomic<bool> requested_{false};
  std::atomic<bool> stop_thread_{false};
  std::atomic<int> signal_{0};
  std::mutex m_;
  std::condition_variable cv_;
  std::thread thread_;
};

}  // namespace poinsot::component
