// The one result template of the libraries: a value or a coded error (std::expected-like; C++20 has none), and a
// success-or-error Status. Each library keeps its own Error (the solver's never allocates; the transport's carries
// a std::string) and its own names: poinsot::solver::Result<T> and poinsot::transport::Result<T> are aliases of
// this template. Header-only, no dependencies, so the solver may use it without reaching the transport.
//
// Contract: allocation-free when T and E are; not thread-safe for concurrent writes (value type).
#pragma once

#include <optional>
#include <utility>
#include <variant>

namespace poinsot {

template <class T, class E>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(E error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const noexcept { return std::holds_alternative<T>(v_); }
  explicit operator bool() const noexcept { return ok(); }
  /// Precondition: ok() (std::bad_variant_access otherwise).
  [[nodiscard]] const T& value() const& { return std::get<T>(v_); }
  [[nodiscard]] T& value() & { return std::get<T>(v_); }
  [[nodiscard]] T&& value() && { return std::get<T>(std::move(v_)); }
  [[nodiscard]] T& operator*() & { return value(); }
  [[nodiscard]] const T& operator*() const& { return value(); }
  [[nodiscard]] T* operator->() { return &value(); }
  [[nodiscard]] const T* operator->() const { return &value(); }
  /// Precondition: !ok().
  [[nodiscard]] const E& error() const& { return std::get<E>(v_); }

 private:
  std::variant<T, E> v_;
};

template <class E>
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(E error) : error_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
  [[nodiscard]] bool ok() const noexcept { return !error_.has_value(); }
  explicit operator bool() const noexcept { return ok(); }
  /// Precondition: !ok().
  [[nodiscard]] const E& error() const& { return *error_; }

 private:
  std::optional<E> error_;
};

}  // namespace poinsot
