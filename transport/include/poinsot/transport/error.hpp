// Coded transport errors and the result types every transport call returns.
//
// Vendor failures (null handles, negative return codes, exceptions thrown inside vendor code) are turned into these
// values at the backend boundary; nothing from a vendor escapes into callers.
//
// Contract: Error carries a std::string, so producing one allocates. Transport calls are set-up or I/O calls, not
// part of the allocation-free solver hot path.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include "poinsot/result.hpp"

namespace poinsot::transport {

enum class ErrorCode {
  invalid_argument,        ///< a bad option: unknown backend name, domain id out of range, ...
  bound_exceeded,          ///< a string or sequence longer than the IDL bound (never truncated), or an embedded NUL
  invalid_value,           ///< a field outside its domain (enum value, law_parameter_count > 16, schema_version)
  backend_unavailable,     ///< the backend is not built into this binary
  config_error,            ///< the DDS configuration file is missing or was rejected by the vendor
  entity_creation_failed,  ///< the vendor refused to create a participant, topic, writer or reader
  write_failed,            ///< the vendor refused a write (timeout on a full reliable history, ...)
  timeout,                 ///< a wait did not complete in time
  wrong_topic,             ///< a topic id used with the wrong message type
};

/// Stable machine-readable name ("bound_exceeded", ...).
[[nodiscard]] std::string_view to_string(ErrorCode code) noexcept;

class Error {
 public:
  Error(ErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}
  [[nodiscard]] ErrorCode code() const noexcept { return code_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  ErrorCode code_;
  std::string message_;
};

/// Success or a coded error (poinsot/result.hpp).
using Status = poinsot::Status<Error>;

/// A value or a coded error (poinsot/result.hpp).
template <class T>
using Result = poinsot::Result<T, Error>;

}  // namespace poinsot::transport
