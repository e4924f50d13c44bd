// What every multi-process DDS test shares: the /dev/shm leak check as a fixture, and small helpers for the
// processes' environment, arguments and JSON Lines output.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "process.hpp"

namespace poinsot::itest {

/// The environment that selects a transport backend for a spawned process.
inline std::map<std::string, std::string> on(const std::string& backend) {
  return {{"POINSOT_TRANSPORT", backend}};
}

/// Appends --domain N (at the end: `poinsot` takes its options after the subcommand).
inline std::vector<std::string> with_domain(int domain, std::vector<std::string> args) {
  args.insert(args.end(), {"--domain", std::to_string(domain)});
  return args;
}

/// The lines of text that parse as JSON.
inline std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  for (const auto& l : lines(text)) {
    nlohmann::json j = nlohmann::json::parse(l, nullptr, false);
    if (!j.is_discarded()) out.push_back(j);
  }
  return out;
}

/// Waits until `text` occurs at least `n` times in the process' stdout (or stderr); false at the deadline. Tests wait
/// on what they need to see rather than for a fixed time: the processes are several times slower under sanitizers
/// and on a loaded machine, so a deadline is an upper bound only, chosen generously.
inline bool wait_for_count(const Process& p, const std::string& text, int n, std::chrono::milliseconds timeout,
                           bool in_stdout = true) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const std::string out = in_stdout ? p.stdout_text() : p.stderr_text();
    int count = 0;
    for (auto pos = out.find(text); pos != std::string::npos && count < n; pos = out.find(text, pos + 1)) ++count;
    if (count >= n) return true;
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

inline bool wait_for_text(const Process& p, const std::string& text, std::chrono::milliseconds timeout,
                          bool in_stdout) {
  return wait_for_count(p, text, 1, timeout, in_stdout);
}

/// Fails a test whose processes left files in /dev/shm. Only files orphaned during the test count, so DDS tests
/// running in parallel do not disturb the check; a short grace period lets exiting processes finish their cleanup.
class DdsTest : public ::testing::Test {
 protected:
  void SetUp() override { shm_before_ = orphaned_shm_files(); }
  void TearDown() override {
    std::set<std::string> leaked;
    for (int attempt = 0; attempt < 10; ++attempt) {
      leaked.clear();
      for (const auto& f : orphaned_shm_files()) {
        if (!shm_before_.contains(f)) leaked.insert(f);
      }
      if (leaked.empty()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    std::string names;
    for (const auto& f : leaked) names += f + " ";
    EXPECT_TRUE(leaked.empty()) << "left in /dev/shm: " << names;
  }

 private:
  std::set<std::string> shm_before_;
};

}  // namespace poinsot::itest
