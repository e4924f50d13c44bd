#include "poinsot/transport/error.hpp"

namespace poinsot::transport {

std::string_view to_string(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::invalid_argument:
      return "invalid_argument";
    case ErrorCode::bound_exceeded:
      return "bound_exceeded";
    case ErrorCode::invalid_value:
      return "invalid_value";
    case ErrorCode::backend_unavailable:
      return "backend_unavailable";
    case ErrorCode::config_error:
      return "config_error";
    case ErrorCode::entity_creation_failed:
      return "entity_creation_failed";
    case ErrorCode::write_failed:
      return "write_failed";
    case ErrorCode::timeout:
      return "timeout";
    case ErrorCode::wrong_topic:
      return "wrong_topic";
  }
  return "unknown";
}

}  // namespace poinsot::transport
