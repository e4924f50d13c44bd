// What the accuracy studies (`poinsot compare`, with and without --inertia) share: the clock they time solver calls
// with and how they print their figures.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

namespace poinsot::tools {

/// Thread CPU time [µs]: on a shared, loaded machine wall time would mostly measure waiting for the CPU.
inline double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

/// Linear-interpolated quantile q ∈ [0, 1]; NaN for no values.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// A fraction as a percentage with two decimals; "–" for NaN.
inline std::string pct(double x) {
  if (std::isnan(x)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f%%", 100.0 * x);
  return b;
}

/// x printed with fmt; "–" for NaN.
inline std::string num(double x, const char* fmt) {
  if (std::isnan(x)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, fmt, x);
  return b;
}

}  // namespace poinsot::tools
