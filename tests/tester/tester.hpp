// The Tester harness (after F Prime's generated component Testers): a test drives a component's core with inputs,
// every output the core produces is recorded in order, and the test asserts on those histories rather than on a
// bus or on log text. One History per output port; the harness for each component lives in its test file.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <vector>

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

/// Asserts the history's size, with its length in the message.
#define POINSOT_ASSERT_HISTORY_SIZE(history, n) ASSERT_EQ((history).size(), static_cast<std::size_t>(n))

}  // namespace poinsot::tester
