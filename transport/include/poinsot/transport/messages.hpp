// The domain messages components publish and receive: plain C++ mirrors of idl/poinsot.idl.
//
// No vendor type appears here. Every backend maps these to and from its generated types in one place
// (transport/<backend>/mapping.*). The bounds are the IDL's; validate() enforces them before every write because
// Fast DDS does not, and Cyclone silently drops an over-long sample on the reader side.
//
// Conventions: quaternions are scalar-first {q0, q1, q2, q3}, body relative to inertial, unit norm; units are in
// the field names; times are seconds on the agreed mission clock.
//
// Contract: value types; validate() does not allocate unless it fails (the Error message allocates) and is
// thread-safe on distinct or const objects.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "poinsot/transport/error.hpp"

namespace poinsot::transport {

/// idl/poinsot.idl's SCHEMA_VERSION (both vendors' mappings static_assert that they agree), incremented on any change
/// to the IDL. Readers do not deliver samples with another value: counted as EventKind::foreign_schema.
/// 2: Heartbeat solve-time statistics; 3: vehicle, limits and minimum T (issue 11); ManeuverCommand, ClockTick,
/// accepted/cancelled, AttitudeTelemetry::flight_t_s, Heartbeat queue_dropped / duplicates / foreign_schema,
/// EventReport (issue 13).
inline constexpr std::uint16_t kSchemaVersion = 3;

// Bounds, identical to idl/poinsot.idl (string bounds count characters, without the terminating NUL).
inline constexpr std::size_t kMaxIdLength = 64;         ///< spacecraft_id, request_id, requester, component, instance
inline constexpr std::size_t kMaxMethodLength = 32;     ///< method names
inline constexpr std::size_t kMaxErrorCodeLength = 32;  ///< ManeuverStatus::error_code
inline constexpr std::size_t kMaxErrorMessageLength = 192;  ///< ManeuverStatus::error_message
inline constexpr std::size_t kMaxShortNameLength = 16;      ///< Heartbeat::lifecycle_state, Heartbeat::transport
inline constexpr std::size_t kMaxLawParameters = 16;        ///< ReferenceProfile::law_parameters
inline constexpr std::size_t kMaxProfileSamples = 1024;     ///< ReferenceProfile::samples
inline constexpr std::size_t kMaxLimitNameLength = 16;      ///< ReferenceProfile::binding_limit
inline constexpr std::size_t kMaxEventTextLength = 512;     ///< EventReport::text

using Quaternion = std::array<double, 4>;  ///< scalar-first
using Vector3 = std::array<double, 3>;
using Matrix3 = std::array<double, 9>;  ///< row-major 3×3

/// accepted is never a final answer (it precedes one); cancelled replaces an ok answer after a ManeuverCommand.
enum class StatusCode : std::uint8_t { ok = 0, rejected = 1, failed = 2, accepted = 3, cancelled = 4 };
/// True for the codes that answer a request (everything but accepted).
[[nodiscard]] constexpr bool is_final(StatusCode c) noexcept {
  return c != StatusCode::accepted;
}

enum class CommandKind : std::uint8_t { cancel = 0, abort = 1 };

/// ReferenceProfile::law_kind values (poinsot::solver::LawKind).
inline constexpr std::uint8_t kLawConical = 0;
inline constexpr std::uint8_t kLawExtremal = 1;
/// optimal_torque's law: 13 parameters [λ0 (4), ω0 (3), M0 (3), c (3)], the inertia in ReferenceProfile::inertia_kg_m2.
inline constexpr std::uint8_t kLawTorque = 2;

struct ManeuverRequest {
  std::uint16_t schema_version = kSchemaVersion;
  std::string spacecraft_id;  ///< key
  std::string request_id;     ///< key
  std::string requester;
  Quaternion q0{1.0, 0.0, 0.0, 0.0};
  Vector3 w0_rad_s{};
  Quaternion qT{1.0, 0.0, 0.0, 0.0};
  Vector3 wT_rad_s{};
  double T_s = 0.0;
  std::string method = "auto";
  double epoch_s = 0.0;          ///< start time of the manoeuvre on the mission clock
  double sample_period_s = 0.0;  ///< 0 = no sampled copy in the profile
  // Vehicle, limits and minimum T: zero means "as before" (no vehicle, no limit, fixed T).
  Matrix3 inertia_kg_m2{};          ///< body-axes inertia tensor [kg·m²], row-major; all zero = no vehicle
  Vector3 limit_torque_Nm{};        ///< per body axis [N·m]; 0 = no limit on that axis
  double limit_rate_rad_s = 0.0;    ///< |ω| bound [rad/s]; 0 = none
  double limit_accel_rad_s2 = 0.0;  ///< |ε| bound [rad/s²]; 0 = none
  bool min_T = false;               ///< plan the shortest T meeting the limits (T_s ignored)
  double T_max_s = 0.0;             ///< longest T the minimum-T search considers [s]; 0 = 3600
  bool operator==(const ManeuverRequest&) const = default;
};

struct ManeuverStatus {
  std::uint16_t schema_version = kSchemaVersion;
  std::string spacecraft_id;  ///< key
  std::string request_id;     ///< key
  StatusCode code = StatusCode::ok;
  std::string error_code;     ///< solver error name; empty when ok
  std::string error_message;  ///< empty when ok
  double solve_time_us = 0.0;
  bool operator==(const ManeuverStatus&) const = default;
};

struct ProfileSample {
  double t_s = 0.0;  ///< since the profile's epoch_s
  Quaternion q{1.0, 0.0, 0.0, 0.0};
  Vector3 w_rad_s{};
  Vector3 eps_rad_s2{};
  bool operator==(const ProfileSample&) const = default;
};

struct ReferenceProfile {
  std::uint16_t schema_version = kSchemaVersion;
  std::string spacecraft_id;  ///< key: one current profile per spacecraft
  std::string request_id;
  std::string method;
  double epoch_s = 0.0;
  double T_s = 0.0;
  double J_rad2_s3 = 0.0;
  double J_nd = 0.0;  ///< J·T³
  double peak_eps_rad_s2 = 0.0;
  double peak_w_rad_s = 0.0;
  double bc_residual = 0.0;
  std::uint8_t law_kind = kLawConical;
  std::array<double, kMaxLawParameters> law_parameters{};
  std::uint8_t law_parameter_count = 0;  ///< <= kMaxLawParameters
  std::vector<ProfileSample> samples;    ///< <= kMaxProfileSamples; convenience copy, not a source of truth
  // Vehicle and limits; all zero when the request named none.
  Matrix3 inertia_kg_m2{};           ///< the vehicle planned for [kg·m²], row-major; all zero = none
  double J_torque_N2m2s = 0.0;       ///< ∫|M|² dt over [0, T]
  Vector3 peak_torque_Nm{};          ///< max |M_i| per body axis
  double peak_torque_norm_Nm = 0.0;  ///< max |M|
  Vector3 limit_torque_Nm{};         ///< the limits the profile was checked against; 0 = none
  double limit_rate_rad_s = 0.0;
  double limit_accel_rad_s2 = 0.0;
  bool min_T = false;         ///< T_s chosen by the minimum-T search
  std::string binding_limit;  ///< min_T: the limit violated just below T_s; <= kMaxLimitNameLength
  bool operator==(const ReferenceProfile&) const = default;
};

struct AttitudeTelemetry {
  std::uint16_t schema_version = kSchemaVersion;
  std::string spacecraft_id;  ///< key
  std::string request_id;     ///< the profile being flown; empty when idle
  double t_s = 0.0;
  Quaternion q{1.0, 0.0, 0.0, 0.0};
  Vector3 w_rad_s{};
  Vector3 eps_cmd_rad_s2{};
  Quaternion q_ref{1.0, 0.0, 0.0, 0.0};
  Vector3 w_ref_rad_s{};
  double attitude_error_rad = 0.0;
  Vector3 torque_cmd_Nm{};  ///< commanded body torque (rigid-body sim); zero in the kinematic sim
  double flight_t_s = 0.0;  ///< since the flown profile's epoch (exact; t_s resolves 0.24 us); 0 when idle
  bool operator==(const AttitudeTelemetry&) const = default;
};

struct Heartbeat {
  std::uint16_t schema_version = kSchemaVersion;
  std::string component_name;  ///< key
  std::string instance_name;   ///< key
  std::string lifecycle_state;
  double uptime_s = 0.0;
  std::uint64_t received = 0;
  std::uint64_t answered = 0;
  std::uint64_t rejected = 0;
  std::uint64_t failed = 0;
  std::uint64_t incompatible_qos = 0;
  std::uint64_t deadline_missed = 0;
  std::uint64_t liveliness_changed = 0;
  std::uint64_t solves = 0;         ///< planner: solver calls so far; 0 elsewhere
  double solve_time_mean_us = 0.0;  ///< planner: mean whole solver call [µs]
  double solve_time_max_us = 0.0;   ///< planner: slowest solver call [µs]
  std::string transport;
  bool security_enabled = false;
  std::uint64_t queue_dropped = 0;   ///< planner: requests dropped unanswered, queue full
  std::uint64_t duplicates = 0;      ///< planner: re-sent request ids not answered again
  std::uint64_t foreign_schema = 0;  ///< samples received with another schema_version (not delivered)
  bool operator==(const Heartbeat&) const = default;
};

struct ManeuverCommand {
  std::uint16_t schema_version = kSchemaVersion;
  std::string spacecraft_id;  ///< key
  std::string command_id;     ///< key
  std::string requester;
  CommandKind kind = CommandKind::cancel;
  std::string target_request_id;  ///< cancel: the request to drop; abort: empty
  double issued_s = 0.0;          ///< sender's mission clock [s]; 0 = unknown
  bool operator==(const ManeuverCommand&) const = default;
};

struct ClockTick {
  std::uint16_t schema_version = kSchemaVersion;
  std::string source;  ///< key: the publishing simulator's instance
  double t_s = 0.0;    ///< mission clock [s]
  double rate = 1.0;   ///< sim seconds per wall second (for extrapolation between ticks)
  bool operator==(const ClockTick&) const = default;
};

/// EventReport::severity (IDL enum EventSeverity).
enum class EventSeverity : std::uint8_t { info = 0, warning = 1, error = 2 };

/// One operator event (topic poinsot/event); ids and names: docs/events.md (poinsot::component::EventId).
struct EventReport {
  std::uint16_t schema_version = kSchemaVersion;
  std::string component_name;  ///< key
  std::string instance_name;   ///< key
  EventSeverity severity = EventSeverity::info;
  std::uint32_t event_id = 0;
  std::string event_name;            ///< <= kMaxIdLength
  std::string text;                  ///< <= kMaxEventTextLength
  double time_s = 0.0;               ///< [s] UNIX time when raised
  std::uint64_t event_sequence = 0;  ///< 1, 2, ... per component instance
  bool operator==(const EventReport&) const = default;
};

/// Checks every bound and enumerated value; an over-long field is an error (bound_exceeded), never truncated.
[[nodiscard]] Status validate(const ManeuverRequest& m);
[[nodiscard]] Status validate(const ManeuverStatus& m);
[[nodiscard]] Status validate(const ReferenceProfile& m);
[[nodiscard]] Status validate(const AttitudeTelemetry& m);
[[nodiscard]] Status validate(const Heartbeat& m);
[[nodiscard]] Status validate(const ManeuverCommand& m);
[[nodiscard]] Status validate(const ClockTick& m);
[[nodiscard]] Status validate(const EventReport& m);

[[nodiscard]] std::string_view to_string(StatusCode code) noexcept;
[[nodiscard]] std::string_view to_string(CommandKind kind) noexcept;
[[nodiscard]] std::string_view to_string(EventSeverity s) noexcept;  ///< "info", "warning", "error"

}  // namespace poinsot::transport
