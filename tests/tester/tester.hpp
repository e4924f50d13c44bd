// The Tester harness (after F Prime's generated component Testers): a test drives a component's core with inputs,
// every output the core produces is recorded in order, and the test asserts on those histories rather than on a
// bus or on log text. One History per output port; the harness for each component lives in its test file.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "poinsot/solver/maneuver_spec.hpp"
#include "poinsot/solver/quaternion.hpp"
#include "poinsot/transport/messages.hpp"

namespace poinsot::tester {

/// Everything one output port emitted, oldest first.
template <class T>
class History {
 public:
  void push(T v) { items_.push_back(std::move(v)); }
  [[nodiscard]] std::size_t size() const noexcept { return items_.size(); }
  [[nodiscard]] bool empty() const noexcept { return items_.empty(); }
  [[nodiscard]] const T& at(std::size_t i) const { return items_.at(i); }
  [[nodiscard]] const T& last() const { return items_.back(); }
  [[nodiscard]] std::size_t count(const std::function<bool(const T&)>& pred) const {
    std::size_t n = 0;
    for (const T& v : items_) n += pred(v) ? 1 : 0;
    return n;
  }
  [[nodiscard]] const std::vector<T>& all() const noexcept { return items_; }
  void clear() { items_.clear(); }

 private:
  std::vector<T> items_;
};

/// The paper's manoeuvre (6.6)-(6.7) in physical units, T = 60 s (config/demo_maneuver.jsonl); method auto.
inline transport::ManeuverRequest paper_request(const std::string& id, const std::string& spacecraft = "sc-1",
                                                double epoch_s = 0.0) {
  transport::ManeuverRequest r;
  r.spacecraft_id = spacecraft;
  r.request_id = id;
  r.q0 = {0.79509256194387445, 0.2980972113136322, -0.39749628143968069, 0.34779674637665642};
  r.w0_rad_s = {0.0045649999999999996, -0.00398, -0.0050000000000000001};
  r.qT = {0.84436290552569382, 0.39839012480118052, -0.32601353643525854, 0.14849837135162386};
  r.wT_rad_s = {0.0, 0.0, -0.0098333333333333328};
  r.T_s = 60.0;
  r.epoch_s = epoch_s;
  return r;
}

/// Asserts the history's size, with its length in the message.
#define POINSOT_ASSERT_HISTORY_SIZE(history, n) ASSERT_EQ((history).size(), static_cast<std::size_t>(n))

}  // namespace poinsot::tester
