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
