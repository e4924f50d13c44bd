// Where a request's time goes inside the planner (issue 15): steady_clock stamps at each hand-off, folded into one
// fixed-size log-binned histogram per stage. No allocation and no lock on the request path: every field is a relaxed
// atomic, updated by any number of writers at once (the middleware callbacks and every worker of the pool), and read
// by the heartbeat and shutdown threads at any time. Printed at shutdown (info) and each heartbeat (debug).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <spdlog/spdlog.h>

namespace poinsot::planner {

/// A latency histogram: bins of 2^(1/4) from 0.25 µs to ~70 s (the last bin holds everything beyond). Quantiles are
/// the upper edge of the bin they fall in: ≤ 19 % above the true value, which is enough to see where time goes.
class LatencyHistogram {
 public:
  static constexpr int kBins = 128;
  static constexpr double kFirstEdgeUs = 0.25;

  void add(double us) noexcept {
    const double ratio = us / kFirstEdgeUs;
    const int bin = ratio <= 1.0 ? 0 : std::min(kBins - 1, 1 + static_cast<int>(4.0 * std::log2(ratio)));
    bins_[static_cast<std::size_t>(bin)].fetch_add(1, std::memory_order_relaxed);
    count_.fetch_add(1, std::memory_order_relaxed);
    // Several writers (worker pool): a read-modify-write for the sum, a compare-exchange for the max.
    sum_us_.fetch_add(us, std::memory_order_relaxed);
    double max = max_us_.load(std::memory_order_relaxed);
    while (us > max && !max_us_.compare_exchange_weak(max, us, std::memory_order_relaxed)) {
    }
  }
  [[nodiscard]] std::uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }
  [[nodiscard]] double mean_us() const noexcept {
    const auto n = count();
    return n == 0 ? 0.0 : sum_us_.load(std::memory_order_relaxed) / static_cast<double>(n);
  }
  [[nodiscard]] double max_us() const noexcept { return max_us_.load(std::memory_order_relaxed); }
  /// Upper edge of the bin holding quantile q (0..1).
  [[nodiscard]] double quantile_us(double q) const noexcept {
    const auto n = count();
    if (n == 0) return 0.0;
    const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(n)));
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
      seen += bins_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
      if (seen >= rank && seen > 0) return std::min(max_us(), kFirstEdgeUs * std::exp2(i / 4.0));
    }
    return max_us();
  }

 private:
  std::array<std::atomic<std::uint64_t>, kBins> bins_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<double> sum_us_{0.0}, max_us_{0.0};
};

/// The planner's stages, in the order a request meets them.
enum class Stage : std::uint8_t {
  take,           ///< middleware callback: copy into the queue (lock included)
  queue,          ///< enqueued → the worker takes it
  handle,         ///< Core::handle: validation, the accepted status write, solve with its verification, encoding
  solve,          ///< the solver call alone (the status's solve_time_us)
  encode,         ///< handle − solve: validation, the accepted status write, ReferenceProfile encoding, strings
  profile_write,  ///< ReferenceProfile written
  status_write,   ///< ManeuverStatus written (and statuses retired)
  log,            ///< the per-request log lines
  total,          ///< take → status written
};
inline constexpr std::array<const char*, 9> kStageNames{"take",          "queue",        "handle", "solve", "encode",
                                                        "profile_write", "status_write", "log",    "total"};

class StageTiming {
 public:
  using Clock = std::chrono::steady_clock;
  static double us_between(Clock::time_point a, Clock::time_point b) noexcept {
    return std::chrono::duration<double, std::micro>(b - a).count();
  }
  void add(Stage s, double us) noexcept { stages_[static_cast<std::size_t>(s)].add(us); }
  void add(Stage s, Clock::time_point a, Clock::time_point b) noexcept { add(s, us_between(a, b)); }
  [[nodiscard]] const LatencyHistogram& operator[](Stage s) const noexcept {
    return stages_[static_cast<std::size_t>(s)];
  }

  /// One line per stage: count, mean, p50, p90, p99, max (µs).
  void log(spdlog::level::level_enum level) const {
    if (!spdlog::should_log(level)) return;
    for (std::size_t i = 0; i < stages_.size(); ++i) {
      const LatencyHistogram& h = stages_[i];
      if (h.count() == 0) continue;
      spdlog::log(level, "stage {:<13} n {:>7} mean {:>9.1f} p50 {:>9.1f} p90 {:>9.1f} p99 {:>9.1f} max {:>9.1f} us",
                  kStageNames[i], h.count(), h.mean_us(), h.quantile_us(0.5), h.quantile_us(0.9), h.quantile_us(0.99),
                  h.max_us());
    }
  }

 private:
  std::array<LatencyHistogram, kStageNames.size()> stages_{};
};

}  // namespace poinsot::planner
