#include "mapping.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

namespace poinsot::transport::cyclonedds {

static_assert(poinsot_SCHEMA_VERSION == kSchemaVersion,
              "idl/poinsot.idl SCHEMA_VERSION != messages.hpp kSchemaVersion");

namespace {

template <std::size_t N>
void put(const std::string& s, char (&out)[N]) {
  const std::size_t n = std::min(s.size(), N - 1);  // validate() guarantees s.size() <= N - 1
  std::memcpy(out, s.data(), n);
  out[n] = '\0';
}

template <std::size_t N>
std::string get(const char (&in)[N]) {
  return {in, strnlen(in, N)};
}

template <std::size_t N>
void put(const std::array<double, N>& a, double (&out)[N]) {
  std::copy(a.begin(), a.end(), out);
}

template <std::size_t N>
std::array<double, N> get(const double (&in)[N]) {
  std::array<double, N> a{};
  std::copy(in, in + N, a.begin());
  return a;
}

// The wire may carry any 32-bit value in an enum field, but loading one outside a C enum's range is undefined
// behaviour in C++ (UBSan: "load of value 256"), so an enum is decoded from its raw bits, against the table of the
// values it may take.
template <class Wire, class Ours, std::size_t N>
Status get_enum(const Wire& in, const std::pair<Wire, Ours> (&table)[N], const char* type, Ours& out) {
  static_assert(sizeof(Wire) == sizeof(std::uint32_t));
  std::uint32_t raw = 0;
  std::memcpy(&raw, &in, sizeof raw);
  for (const auto& [wire, ours] : table) {
    if (raw == static_cast<std::uint32_t>(wire)) {
      out = ours;
      return {};
    }
  }
  return Error(ErrorCode::invalid_value, std::string("unknown ") + type + " " + std::to_string(raw));
}

}  // namespace

void to_wire(const ManeuverRequest& in, poinsot_ManeuverRequest& out) {
  out.schema_version = in.schema_version;
  put(in.spacecraft_id, out.spacecraft_id);
  put(in.request_id, out.request_id);
  put(in.requester, out.requester);
  put(in.q0, out.q0);
  put(in.w0_rad_s, out.w0_rad_s);
  put(in.qT, out.qT);
  put(in.wT_rad_s, out.wT_rad_s);
  out.T_s = in.T_s;
  put(in.method, out.method);
  out.epoch_s = in.epoch_s;
  out.sample_period_s = in.sample_period_s;
  put(in.inertia_kg_m2, out.inertia_kg_m2);
  put(in.limit_torque_Nm, out.limit_torque_Nm);
  out.limit_rate_rad_s = in.limit_rate_rad_s;
  out.limit_accel_rad_s2 = in.limit_accel_rad_s2;
  out.min_T = in.min_T;
  out.T_max_s = in.T_max_s;
}

Status from_wire(const poinsot_ManeuverRequest& in, ManeuverRequest& out) {
  out.schema_version = in.schema_version;
  out.spacecraft_id = get(in.spacecraft_id);
  out.request_id = get(in.request_id);
  out.requester = get(in.requester);
  out.q0 = get(in.q0);
  out.w0_rad_s = get(in.w0_rad_s);
  out.qT = get(in.qT);
  out.wT_rad_s = get(in.wT_rad_s);
  out.T_s = in.T_s;
  out.method = get(in.method);
  out.epoch_s = in.epoch_s;
  out.sample_period_s = in.sample_period_s;
  out.inertia_kg_m2 = get(in.inertia_kg_m2);
  out.limit_torque_Nm = get(in.limit_torque_Nm);
  out.limit_rate_rad_s = in.limit_rate_rad_s;
  out.limit_accel_rad_s2 = in.limit_accel_rad_s2;
  out.min_T = in.min_T;
  out.T_max_s = in.T_max_s;
  return validate(out);
}

void to_wire(const ManeuverStatus& in, poinsot_ManeuverStatus& out) {
  out.schema_version = in.schema_version;
  put(in.spacecraft_id, out.spacecraft_id);
  put(in.request_id, out.request_id);
  switch (in.code) {
    case StatusCode::ok:
      out.code = poinsot_STATUS_OK;
      break;
    case StatusCode::rejected:
      out.code = poinsot_STATUS_REJECTED;
      break;
    case StatusCode::failed:
      out.code = poinsot_STATUS_FAILED;
      break;
    case StatusCode::accepted:
      out.code = poinsot_STATUS_ACCEPTED;
      break;
    case StatusCode::cancelled:
      out.code = poinsot_STATUS_CANCELLED;
      break;
  }
  put(in.error_code, out.error_code);
  put(in.error_message, out.error_message);
  out.solve_time_us = in.solve_time_us;
}

Status from_wire(const poinsot_ManeuverStatus& in, ManeuverStatus& out) {
  out.schema_version = in.schema_version;
  out.spacecraft_id = get(in.spacecraft_id);
  out.request_id = get(in.request_id);
  constexpr std::pair<poinsot_StatusCode, StatusCode> kCodes[] = {{poinsot_STATUS_OK, StatusCode::ok},
                                                                  {poinsot_STATUS_REJECTED, StatusCode::rejected},
                                                                  {poinsot_STATUS_FAILED, StatusCode::failed},
                                                                  {poinsot_STATUS_ACCEPTED, StatusCode::accepted},
                                                                  {poinsot_STATUS_CANCELLED, StatusCode::cancelled}};
  if (Status st = get_enum(in.code, kCodes, "StatusCode", out.code); !st) return st;
  out.error_code = get(in.error_code);
  out.error_message = get(in.error_message);
  out.solve_time_us = in.solve_time_us;
  return validate(out);
}

void to_wire(const ReferenceProfile& in, poinsot_ReferenceProfile& out, std::vector<poinsot_ProfileSample>& storage) {
  out.schema_version = in.schema_version;
  put(in.spacecraft_id, out.spacecraft_id);
  put(in.request_id, out.request_id);
  put(in.method, out.method);
  out.epoch_s = in.epoch_s;
  out.T_s = in.T_s;
  out.J_rad2_s3 = in.J_rad2_s3;
  out.J_nd = in.J_nd;
  out.peak_eps_rad_s2 = in.peak_eps_rad_s2;
  out.peak_w_rad_s = in.peak_w_rad_s;
  out.bc_residual = in.bc_residual;
  out.law_kind = in.law_kind;
  put(in.law_parameters, out.law_parameters);
  out.law_parameter_count = in.law_parameter_count;
  storage.resize(in.samples.size());
  for (std::size_t i = 0; i < in.samples.size(); ++i) {
    storage[i].t_s = in.samples[i].t_s;
    put(in.samples[i].q, storage[i].q);
    put(in.samples[i].w_rad_s, storage[i].w_rad_s);
    put(in.samples[i].eps_rad_s2, storage[i].eps_rad_s2);
  }
  out.samples._length = static_cast<std::uint32_t>(storage.size());
  out.samples._maximum = static_cast<std::uint32_t>(storage.size());
  out.samples._buffer = storage.empty() ? nullptr : storage.data();
  out.samples._release = false;
  put(in.inertia_kg_m2, out.inertia_kg_m2);
  out.J_torque_N2m2s = in.J_torque_N2m2s;
  put(in.peak_torque_Nm, out.peak_torque_Nm);
  out.peak_torque_norm_Nm = in.peak_torque_norm_Nm;
  put(in.limit_torque_Nm, out.limit_torque_Nm);
  out.limit_rate_rad_s = in.limit_rate_rad_s;
  out.limit_accel_rad_s2 = in.limit_accel_rad_s2;
  out.min_T = in.min_T;
  put(in.binding_limit, out.binding_limit);
}

Status from_wire(const poinsot_ReferenceProfile& in, ReferenceProfile& out) {
  out.schema_version = in.schema_version;
  out.spacecraft_id = get(in.spacecraft_id);
  out.request_id = get(in.request_id);
  out.method = get(in.method);
  out.epoch_s = in.epoch_s;
  out.T_s = in.T_s;
  out.J_rad2_s3 = in.J_rad2_s3;
  out.J_nd = in.J_nd;
  out.peak_eps_rad_s2 = in.peak_eps_rad_s2;
  out.peak_w_rad_s = in.peak_w_rad_s;
  out.bc_residual = in.bc_residual;
  out.law_kind = in.law_kind;
  out.law_parameters = get(in.law_parameters);
  out.law_parameter_count = in.law_parameter_count;
  out.samples.resize(in.samples._length);
  for (std::size_t i = 0; i < in.samples._length; ++i) {
    const poinsot_ProfileSample& s = in.samples._buffer[i];
    out.samples[i] = {s.t_s, get(s.q), get(s.w_rad_s), get(s.eps_rad_s2)};
  }
  out.inertia_kg_m2 = get(in.inertia_kg_m2);
  out.J_torque_N2m2s = in.J_torque_N2m2s;
  out.peak_torque_Nm = get(in.peak_torque_Nm);
  out.peak_torque_norm_Nm = in.peak_torque_norm_Nm;
  out.limit_torque_Nm = get(in.limit_torque_Nm);
  out.limit_rate_rad_s = in.limit_rate_rad_s;
  out.limit_accel_rad_s2 = in.limit_accel_rad_s2;
  out.min_T = in.min_T;
  out.binding_limit = get(in.binding_limit);
  return validate(out);
}

void to_wire(const AttitudeTelemetry& in, poinsot_AttitudeTelemetry& out) {
  out.schema_version = in.schema_version;
  put(in.spacecraft_id, out.spacecraft_id);
  put(in.request_id, out.request_id);
  out.t_s = in.t_s;
  put(in.q, out.q);
  put(in.w_rad_s, out.w_rad_s);
  put(in.eps_cmd_rad_s2, out.eps_cmd_rad_s2);
  put(in.q_ref, out.q_ref);
  put(in.w_ref_rad_s, out.w_ref_rad_s);
  out.attitude_error_rad = in.attitude_error_rad;
  put(in.torque_cmd_Nm, out.torque_cmd_Nm);
  out.flight_t_s = in.flight_t_s;
}

Status from_wire(const poinsot_AttitudeTelemetry& in, AttitudeTelemetry& out) {
  out.schema_version = in.schema_version;
  out.spacecraft_id = get(in.spacecraft_id);
  out.request_id = get(in.request_id);
  out.t_s = in.t_s;
  out.q = get(in.q);
  out.w_rad_s = get(in.w_rad_s);
  out.eps_cmd_rad_s2 = get(in.eps_cmd_rad_s2);
  out.q_ref = get(in.q_ref);
  out.w_ref_rad_s = get(in.w_ref_rad_s);
  out.attitude_error_rad = in.attitude_error_rad;
  out.torque_cmd_Nm = get(in.torque_cmd_Nm);
  out.flight_t_s = in.flight_t_s;
  return validate(out);
}

void to_wire(const Heartbeat& in, poinsot_Heartbeat& out) {
  out.schema_version = in.schema_version;
  put(in.component_name, out.component_name);
  put(in.instance_name, out.instance_name);
  put(in.lifecycle_state, out.lifecycle_state);
  out.uptime_s = in.uptime_s;
  out.received = in.received;
  out.answered = in.answered;
  out.rejected = in.rejected;
  out.failed = in.failed;
  out.incompatible_qos = in.incompatible_qos;
  out.deadline_missed = in.deadline_missed;
  out.liveliness_changed = in.liveliness_changed;
  out.solves = in.solves;
  out.solve_time_mean_us = in.solve_time_mean_us;
  out.solve_time_max_us = in.solve_time_max_us;
  put(in.transport, out.transport);
  out.security_enabled = in.security_enabled;
  out.queue_dropped = in.queue_dropped;
  out.duplicates = in.duplicates;
  out.foreign_schema = in.foreign_schema;
}

Status from_wire(const poinsot_Heartbeat& in, Heartbeat& out) {
  out.schema_version = in.schema_version;
  out.component_name = get(in.component_name);
  out.instance_name = get(in.instance_name);
  out.lifecycle_state = get(in.lifecycle_state);
  out.uptime_s = in.uptime_s;
  out.received = in.received;
  out.answered = in.answered;
  out.rejected = in.rejected;
  out.failed = in.failed;
  out.incompatible_qos = in.incompatible_qos;
  out.deadline_missed = in.deadline_missed;
  out.liveliness_changed = in.liveliness_changed;
  out.solves = in.solves;
  out.solve_time_mean_us = in.solve_time_mean_us;
  out.solve_time_max_us = in.solve_time_max_us;
  out.transport = get(in.transport);
  out.security_enabled = in.security_enabled;
  out.queue_dropped = in.queue_dropped;
  out.duplicates = in.duplicates;
  out.foreign_schema = in.foreign_schema;
  return validate(out);
}

void to_wire(const EventReport& in, poinsot_EventReport& out) {
  out.schema_version = in.schema_version;
  put(in.component_name, out.component_name);
  put(in.instance_name, out.instance_name);
  switch (in.severity) {
    case EventSeverity::info:
      out.severity = poinsot_SEVERITY_INFO;
      break;
    case EventSeverity::warning:
      out.severity = poinsot_SEVERITY_WARNING;
      break;
    case EventSeverity::error:
      out.severity = poinsot_SEVERITY_ERROR;
      break;
  }
  out.event_id = in.event_id;
  put(in.event_name, out.event_name);
  put(in.text, out.text);
  out.time_s = in.time_s;
  out.event_sequence = in.event_sequence;
}

Status from_wire(const poinsot_EventReport& in, EventReport& out) {
  out.schema_version = in.schema_version;
  out.component_name = get(in.component_name);
  out.instance_name = get(in.instance_name);
  constexpr std::pair<poinsot_EventSeverity, EventSeverity> kSeverities[] = {
      {poinsot_SEVERITY_INFO, EventSeverity::info},
      {poinsot_SEVERITY_WARNING, EventSeverity::warning},
      {poinsot_SEVERITY_ERROR, EventSeverity::error}};
  if (Status st = get_enum(in.severity, kSeverities, "EventSeverity", out.severity); !st) return st;
  out.event_id = in.event_id;
  out.event_name = get(in.event_name);
  out.text = get(in.text);
  out.time_s = in.time_s;
  out.event_sequence = in.event_sequence;
  return validate(out);
}

void to_wire(const ManeuverCommand& in, poinsot_ManeuverCommand& out) {
  out.schema_version = in.schema_version;
  put(in.spacecraft_id, out.spacecraft_id);
  put(in.command_id, out.command_id);
  put(in.requester, out.requester);
  out.kind = in.kind == CommandKind::abort ? poinsot_COMMAND_ABORT : poinsot_COMMAND_CANCEL;
  put(in.target_request_id, out.target_request_id);
  out.issued_s = in.issued_s;
}

Status from_wire(const poinsot_ManeuverCommand& in, ManeuverCommand& out) {
  out.schema_version = in.schema_version;
  out.spacecraft_id = get(in.spacecraft_id);
  out.command_id = get(in.command_id);
  out.requester = get(in.requester);
  constexpr std::pair<poinsot_CommandKind, CommandKind> kKinds[] = {{poinsot_COMMAND_CANCEL, CommandKind::cancel},
                                                                    {poinsot_COMMAND_ABORT, CommandKind::abort}};
  if (Status st = get_enum(in.kind, kKinds, "CommandKind", out.kind); !st) return st;
  out.target_request_id = get(in.target_request_id);
  out.issued_s = in.issued_s;
  return validate(out);
}

void to_wire(const ClockTick& in, poinsot_ClockTick& out) {
  out.schema_version = in.schema_version;
  put(in.source, out.source);
  out.t_s = in.t_s;
  out.rate = in.rate;
}

Status from_wire(const poinsot_ClockTick& in, ClockTick& out) {
  out.schema_version = in.schema_version;
  out.source = get(in.source);
  out.t_s = in.t_s;
  out.rate = in.rate;
  return validate(out);
}

}  // namespace poinsot::transport::cyclonedds
