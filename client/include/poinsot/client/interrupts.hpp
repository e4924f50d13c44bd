// SIGINT/SIGTERM for a requester process: taken synchronously and polled, so that an interrupted requester still
// deletes its participant (a killed DDS process leaves files in /dev/shm).
//
// Contract: construct first thing, before any thread exists (threads inherit the blocked mask; a thread created
// earlier could take the signal and kill the process). One instance per process; not thread-safe.
#pragma once

#include <signal.h>

#include <chrono>

namespace poinsot::client {

class Interrupts {
 public:
  Interrupts();  ///< blocks SIGINT and SIGTERM in the calling thread (and so in every thread created afterwards)
  Interrupts(const Interrupts&) = delete;
  Interrupts& operator=(const Interrupts&) = delete;

  /// Sleeps up to `d` (0 or negative: only looks); true when SIGINT/SIGTERM arrived, now or earlier.
  bool wait(std::chrono::steady_clock::duration d);
  [[nodiscard]] bool interrupted() const noexcept { return interrupted_; }

 private:
  sigset_t signals_{};
  bool interrupted_ = false;
};

}  // namespace poinsot::client
