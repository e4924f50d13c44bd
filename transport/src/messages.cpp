#include "poinsot/transport/messages.hpp"

#include <string>

namespace poinsot::transport {
namespace {

// Cyclone maps bounded strings to NUL-terminated char arrays, so an embedded NUL would silently cut the string
// there; reject it like an over-long field.
Status check_string(const std::string& s, std::size_t bound, const char* field) {
  if (s.size() > bound) {
    return Error(ErrorCode::bound_exceeded, std::string(field) + " has " + std::to_string(s.size()) +
                                                " characters, bound is " + std::to_string(bound));
  }
  if (s.find('\0') != std::string::npos) {
    return Error(ErrorCode::bound_exceeded, std::string(field) + " contains a NUL character");
  }
  return {};
}

Status check_schema(std::uint16_t v) {
  if (v != kSchemaVersion) {
    return Error(ErrorCode::invalid_value,
                 "schema_version " + std::to_string(v) + ", this build speaks " + std::to_string(kSchemaVersion));
  }
  return {};
}

// First failure wins; keeps validate() bodies a flat list of fields.
template <class... S>
Status first_error(S&&... statuses) {
  Status result;
  ((result.ok() && !statuses.ok() ? (result = std::move(statuses), 0) : 0), ...);
  return result;
}

}  // namespace

std::string_view to_string(StatusCode code) noexcept {
  switch (code) {
    case StatusCode::ok:
      return "ok";
    case StatusCode::rejected:
      return "rejected";
    case StatusCode::failed:
      return "failed";
    case StatusCode::accepted:
      return "accepted";
    case StatusCode::cancelled:
      return "cancelled";
  }
  return "unknown";
}

std::string_view to_string(CommandKind kind) noexcept {
  switch (kind) {
    case CommandKind::cancel:
      return "cancel";
    case CommandKind::abort:
      return "abort";
  }
  return "unknown";
}

std::string_view to_string(EventSeverity s) noexcept {
  switch (s) {
    case EventSeverity::info:
      return "info";
    case EventSeverity::warning:
      return "warning";
    case EventSeverity::error:
      return "error";
  }
  return "unknown";
}

Status validate(const ManeuverRequest& m) {
  return first_error(check_schema(m.schema_version), check_string(m.spacecraft_id, kMaxIdLength, "spacecraft_id"),
                     check_string(m.request_id, kMaxIdLength, "request_id"),
                     check_string(m.requester, kMaxIdLength, "requester"),
                     check_string(m.method, kMaxMethodLength, "method"));
}

Status validate(const ManeuverStatus& m) {
  Status s = first_error(check_schema(m.schema_version), check_string(m.spacecraft_id, kMaxIdLength, "spacecraft_id"),
                         check_string(m.request_id, kMaxIdLength, "request_id"),
                         check_string(m.error_code, kMaxErrorCodeLength, "error_code"),
                         check_string(m.error_message, kMaxErrorMessageLength, "error_message"));
  if (s && static_cast<unsigned>(m.code) > static_cast<unsigned>(StatusCode::cancelled)) {
    return Error(ErrorCode::invalid_value, "code " + std::to_string(static_cast<unsigned>(m.code)));
  }
  return s;
}

Status validate(const ReferenceProfile& m) {
  Status s = first_error(check_schema(m.schema_version), check_string(m.spacecraft_id, kMaxIdLength, "spacecraft_id"),
                         check_string(m.request_id, kMaxIdLength, "request_id"),
                         check_string(m.method, kMaxMethodLength, "method"),
                         check_string(m.binding_limit, kMaxLimitNameLength, "binding_limit"));
  if (!s) return s;
  if (m.samples.size() > kMaxProfileSamples) {
    return Error(ErrorCode::bound_exceeded, "samples has " + std::to_string(m.samples.size()) + " elements, bound is " +
                                                std::to_string(kMaxProfileSamples));
  }
  if (m.law_parameter_count > kMaxLawParameters) {
    return Error(ErrorCode::invalid_value, "law_parameter_count " + std::to_string(m.law_parameter_count) + " > " +
                                               std::to_string(kMaxLawParameters));
  }
  if (m.law_kind != kLawConical && m.law_kind != kLawExtremal && m.law_kind != kLawTorque) {
    return Error(ErrorCode::invalid_value, "law_kind " + std::to_string(m.law_kind));
  }
  return {};
}

Status validate(const AttitudeTelemetry& m) {
  return first_error(check_schema(m.schema_version), check_string(m.spacecraft_id, kMaxIdLength, "spacecraft_id"),
                     check_string(m.request_id, kMaxIdLength, "request_id"));
}

Status validate(const Heartbeat& m) {
  return first_error(check_schema(m.schema_version), check_string(m.component_name, kMaxIdLength, "component_name"),
                     check_string(m.instance_name, kMaxIdLength, "instance_name"),
                     check_string(m.lifecycle_state, kMaxShortNameLength, "lifecycle_state"),
                     check_string(m.transport, kMaxShortNameLength, "transport"));
}

Status validate(const ManeuverCommand& m) {
  Status s = first_error(check_schema(m.schema_version), check_string(m.spacecraft_id, kMaxIdLength, "spacecraft_id"),
                         check_string(m.command_id, kMaxIdLength, "command_id"),
                         check_string(m.requester, kMaxIdLength, "requester"),
                         check_string(m.target_request_id, kMaxIdLength, "target_request_id"));
  if (s && static_cast<unsigned>(m.kind) > static_cast<unsigned>(CommandKind::abort)) {
    return Error(ErrorCode::invalid_value, "kind " + std::to_string(static_cast<unsigned>(m.kind)));
  }
  return s;
}

Status validate(const EventReport& m) {
  Status s = first_error(check_schema(m.schema_version), check_string(m.component_name, kMaxIdLength, "component_name"),
                         check_string(m.instance_name, kMaxIdLength, "instance_name"),
                         check_string(m.event_name, kMaxIdLength, "event_name"),
                         check_string(m.text, kMaxEventTextLength, "text"));
  if (s && static_cast<unsigned>(m.severity) > static_cast<unsigned>(EventSeverity::error)) {
    return Error(ErrorCode::invalid_value, "severity " + std::to_string(static_cast<unsigned>(m.severity)));
  }
  return s;
}

Status validate(const ClockTick& m) {
  return first_error(check_schema(m.schema_version), check_string(m.source, kMaxIdLength, "source"));
}

}  // namespace poinsot::transport
