// Waiting on what a test needs to see rather than for a fixed time: state filled by middleware callbacks is polled
// under its mutex until a predicate holds. A deadline is only an upper bound, chosen generously: the processes and
// threads are several times slower under sanitizers and on a loaded machine.
#pragma once

#include <chrono>
#include <mutex>
#include <thread>

namespace poinsot::test {

/// Evaluates `pred` under `m` every `period` until it holds (true) or `timeout` has passed (false); the last look
/// is at or after the deadline, so a condition that became true just then still counts.
template <class Pred>
bool poll_under(std::mutex& m, Pred pred, std::chrono::milliseconds timeout,
                std::chrono::milliseconds period = std::chrono::milliseconds(5)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const bool past = std::chrono::steady_clock::now() >= end;
    {
      std::lock_guard lock(m);
      if (pred()) return true;
    }
    if (past) return false;
    std::this_thread::sleep_for(period);
  }
}

}  // namespace poinsot::test
