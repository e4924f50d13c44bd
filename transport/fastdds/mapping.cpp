#include "mapping.hpp"

#include <string>

namespace poinsot::transport::fastdds {

static_assert(::poinsot::SCHEMA_VERSION == kSchemaVersion,
              "idl/poinsot.idl SCHEMA_VERSION != messages.hpp kSchemaVersion");

void to_wire(const ManeuverRequest& in, ::poinsot::ManeuverRequest& out) {
  out.schema_version() = in.schema_version;
  out.spacecraft_id() = in.spacecraft_id;
  out.request_id() = in.request_id;
  out.requester() = in.requester;
  out.q0() = in.q0;
  out.w0_rad_s() = in.w0_rad_s;
  out.qT() = in.qT;
  out.wT_rad_s() = in.wT_rad_s;
  out.T_s() = in.T_s;
  out.method() = in.method;
  out.epoch_s() = in.epoch_s;
  out.sample_period_s() = in.sample_period_s;
  out.inertia_kg_m2() = in.inertia_kg_m2;
  out.limit_torque_Nm() = in.limit_torque_Nm;
  out.limit_rate_rad_s() = in.limit_rate_rad_s;
  out.limit_accel_rad_s2() = in.limit_accel_rad_s2;
  out.min_T() = in.min_T;
  out.T_max_s() = in.T_max_s;
}

Status from_wire(const ::poinsot::ManeuverRequest& in, ManeuverRequest& out) {
  out.schema_version = in.schema_version();
  out.spacecraft_id = in.spacecraft_id().to_string();
  out.request_id = in.request_id().to_string();
  out.requester = in.requester().to_string();
  out.q0 = in.q0();
  out.w0_rad_s = in.w0_rad_s();
  out.qT = in.qT();
  out.wT_rad_s = in.wT_rad_s();
  out.T_s = in.T_s();
  out.method = in.method().to_string();
  out.epoch_s = in.epoch_s();
  out.sample_period_s = in.sample_period_s();
  out.inertia_kg_m2 = in.inertia_kg_m2();
  out.limit_torque_Nm = in.limit_torque_Nm();
  out.limit_rate_rad_s = in.limit_rate_rad_s();
  out.limit_accel_rad_s2 = in.limit_accel_rad_s2();
  out.min_T = in.min_T();
  out.T_max_s = in.T_max_s();
  return validate(out);
}

void to_wire(const ManeuverStatus& in, ::poinsot::ManeuverStatus& out) {
  out.schema_version() = in.schema_version;
  out.spacecraft_id() = in.spacecraft_id;
  out.request_id() = in.request_id;
  switch (in.code) {
    case StatusCode::ok:
      out.code() = ::poinsot::STATUS_OK;
      break;
    case StatusCode::rejected:
      out.code() = ::poinsot::STATUS_REJECTED;
      break;
    case StatusCode::failed:
      out.code() = ::poinsot::STATUS_FAILED;
      break;
    case StatusCode::accepted:
      out.code() = ::poinsot::STATUS_ACCEPTED;
      break;
    case StatusCode::cancelled:
      out.code() = ::poinsot::STATUS_CANCELLED;
      break;
  }
  out.error_code() = in.error_code;
  out.error_message() = in.error_message;
  out.solve_time_us() = in.solve_time_us;
}

Status from_wire(const ::poinsot::ManeuverStatus& in, ManeuverStatus& out) {
  out.schema_version = in.schema_version();
  out.spacecraft_id = in.spacecraft_id().to_string();
  out.request_id = in.request_id().to_string();
  switch (in.code()) {
    case ::poinsot::STATUS_OK:
      out.code = StatusCode::ok;
      break;
    case ::poinsot::STATUS_REJECTED:
      out.code = StatusCode::rejected;
      break;
    case ::poinsot::STATUS_FAILED:
      out.code = StatusCode::failed;
      break;
    case ::poinsot::STATUS_ACCEPTED:
      out.code = StatusCode::accepted;
      break;
    case ::poinsot::STATUS_CANCELLED:
      out.code = StatusCode::cancelled;
      break;
    default:
      return Error(ErrorCode::invalid_value, "unknown StatusCode " + std::to_string(static_cast<unsigned>(in.code())));
  }
  out.error_code = in.error_code().to_string();
  out.error_message = in.error_message().to_string();
  out.solve_time_us = in.solve_time_us();
  return validate(out);
}

void to_wire(const ReferenceProfile& in, ::poinsot::ReferenceProfile& out) {
  out.schema_version() = in.schema_version;
  out.spacecraft_id() = in.spacecraft_id;
  out.request_id() = in.request_id;
  out.method() = in.method;
  out.epoch_s() = in.epoch_s;
  out.T_s() = in.T_s;
  out.J_rad2_s3() = in.J_rad2_s3;
  out.J_nd() = in.J_nd;
  out.peak_eps_rad_s2() = in.peak_eps_rad_s2;
  out.peak_w_rad_s() = in.peak_w_rad_s;
  out.bc_residual() = in.bc_residual;
  out.law_kind() = in.law_kind;
  out.law_parameters() = in.law_parameters;
  out.law_parameter_count() = in.law_parameter_count;
  auto& samples = out.samples();
  samples.resize(in.samples.size());
  for (std::size_t i = 0; i < in.samples.size(); ++i) {
    samples[i].t_s() = in.samples[i].t_s;
    samples[i].q() = in.samples[i].q;
    samples[i].w_rad_s() = in.samples[i].w_rad_s;
    samples[i].eps_rad_s2() = in.samples[i].eps_rad_s2;
  }
  out.inertia_kg_m2() = in.inertia_kg_m2;
  out.J_torque_N2m2s() = in.J_torque_N2m2s;
  out.peak_torque_Nm() = in.peak_torque_Nm;
  out.peak_torque_norm_Nm() = in.peak_torque_norm_Nm;
  out.limit_torque_Nm() = in.limit_torque_Nm;
  out.limit_rate_rad_s() = in.limit_rate_rad_s;
  out.limit_accel_rad_s2() = in.limit_accel_rad_s2;
  out.min_T() = in.min_T;
  out.binding_limit() = in.binding_limit;
}

Status from_wire(const ::poinsot::ReferenceProfile& in, ReferenceProfile& out) {
  out.schema_version = in.schema_version();
  out.spacecraft_id = in.spacecraft_id().to_string();
  out.request_id = in.request_id().to_string();
  out.method = in.method().to_string();
  out.epoch_s = in.epoch_s();
  out.T_s = in.T_s();
  out.J_rad2_s3 = in.J_rad2_s3();
  out.J_nd = in.J_nd();
  out.peak_eps_rad_s2 = in.peak_eps_rad_s2();
  out.peak_w_rad_s = in.peak_w_rad_s();
  out.bc_residual = in.bc_residual();
  out.law_kind = in.law_kind();
  out.law_parameters = in.law_parameters();
  out.law_parameter_count = in.law_parameter_count();
  const auto& samples = in.samples();
  out.samples.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    out.samples[i].t_s = samples[i].t_s();
    out.samples[i].q = samples[i].q();
    out.samples[i].w_rad_s = samples[i].w_rad_s();
    out.samples[i].eps_rad_s2 = samples[i].eps_rad_s2();
  }
  out.inertia_kg_m2 = in.inertia_kg_m2();
  out.J_torque_N2m2s = in.J_torque_N2m2s();
  out.peak_torque_Nm = in.peak_torque_Nm();
  out.peak_torque_norm_Nm = in.peak_torque_norm_Nm();
  out.limit_torque_Nm = in.limit_torque_Nm();
  out.limit_rate_rad_s = in.limit_rate_rad_s();
  out.limit_accel_rad_s2 = in.limit_accel_rad_s2();
  out.min_T = in.min_T();
  out.binding_limit = in.binding_limit().to_string();
  return validate(out);
}

void to_wire(const AttitudeTelemetry& in, ::poinsot::AttitudeTelemetry& out) {
  out.schema_version() = in.schema_version;
  out.spacecraft_id() = in.spacecraft_id;
  out.request_id() = in.request_id;
  out.t_s() = in.t_s;
  out.q() = in.q;
  out.w_rad_s() = in.w_rad_s;
  out.eps_cmd_rad_s2() = in.eps_cmd_rad_s2;
  out.q_ref() = in.q_ref;
  out.w_ref_rad_s() = in.w_ref_rad_s;
  out.attitude_error_rad() = in.attitude_error_rad;
  out.torque_cmd_Nm() = in.torque_cmd_Nm;
  out.flight_t_s() = in.flight_t_s;
}

Status from_wire(const ::poinsot::AttitudeTelemetry& in, AttitudeTelemetry& out) {
  out.schema_version = in.schema_version();
  out.spacecraft_id = in.spacecraft_id().to_string();
  out.request_id = in.request_id().to_string();
  out.t_s = in.t_s();
  out.q = in.q();
  out.w_rad_s = in.w_rad_s();
  out.eps_cmd_rad_s2 = in.eps_cmd_rad_s2();
  out.q_ref = in.q_ref();
  out.w_ref_rad_s = in.w_ref_rad_s();
  out.attitude_error_rad = in.attitude_error_rad();
  out.torque_cmd_Nm = in.torque_cmd_Nm();
  out.flight_t_s = in.flight_t_s();
  return validate(out);
}

void to_wire(const Heartbeat& in, ::poinsot::Heartbeat& out) {
  out.schema_version() = in.schema_version;
  out.component_name() = in.component_name;
  out.instance_name() = in.instance_name;
  out.lifecycle_state() = in.lifecycle_state;
  out.uptime_s() = in.uptime_s;
  out.received() = in.received;
  out.answered() = in.answered;
  out.rejected() = in.rejected;
  out.failed() = in.failed;
  out.incompatible_qos() = in.incompatible_qos;
  out.deadline_missed() = in.deadline_missed;
  out.liveliness_changed() = in.liveliness_changed;
  out.solves() = in.solves;
  out.solve_time_mean_us() = in.solve_time_mean_us;
  out.solve_time_max_us() = in.solve_time_max_us;
  out.transport() = in.transport;
  out.security_enabled() = in.security_enabled;
  out.queue_dropped() = in.queue_dropped;
  out.duplicates() = in.duplicates;
  out.foreign_schema() = in.foreign_schema;
}

Status from_wire(const ::poinsot::Heartbeat& in, Heartbeat& out) {
  out.schema_version = in.schema_version();
  out.component_name = in.component_name().to_string();
  out.instance_name = in.instance_name().to_string();
  out.lifecycle_state = in.lifecycle_state().to_string();
  out.uptime_s = in.uptime_s();
  out.received = in.received();
  out.answered = in.answered();
  out.rejected = in.rejected();
  out.failed = in.failed();
  out.incompatible_qos = in.incompatible_qos();
  out.deadline_missed = in.deadline_missed();
  out.liveliness_changed = in.liveliness_changed();
  out.solves = in.solves();
  out.solve_time_mean_us = in.solve_time_mean_us();
  out.solve_time_max_us = in.solve_time_max_us();
  out.transport = in.transport().to_string();
  out.security_enabled = in.security_enabled();
  out.queue_dropped = in.queue_dropped();
  out.duplicates = in.duplicates();
  out.foreign_schema = in.foreign_schema();
  return validate(out);
}

void to_wire(const EventReport& in, ::poinsot::EventReport& out) {
  out.schema_version() = in.schema_version;
  out.component_name() = in.component_name;
  out.instance_name() = in.instance_name;
  switch (in.severity) {
    case EventSeverity::info:
      out.severity() = ::poinsot::SEVERITY_INFO;
      break;
    case EventSeverity::warning:
      out.severity() = ::poinsot::SEVERITY_WARNING;
      break;
    case EventSeverity::error:
      out.severity() = ::poinsot::SEVERITY_ERROR;
      break;
  }
  out.event_id() = in.event_id;
  out.event_name() = in.event_name;
  out.text() = in.text;
  out.time_s() = in.time_s;
  out.event_sequence() = in.event_sequence;
}

Status from_wire(const ::poinsot::EventReport& in, EventReport& out) {
  out.schema_version = in.schema_version();
  out.component_name = in.component_name().to_string();
  out.instance_name = in.instance_name().to_string();
  switch (in.severity()) {
    case ::poinsot::SEVERITY_INFO:
      out.severity = EventSeverity::info;
      break;
    case ::poinsot::SEVERITY_WARNING:
      out.severity = EventSeverity::warning;
      break;
    case ::poinsot::SEVERITY_ERROR:
      out.severity = EventSeverity::error;
      break;
    default:
      return Error(ErrorCode::invalid_value,
                   "unknown EventSeverity " + std::to_string(static_cast<unsigned>(in.severity())));
  }
  out.event_id = in.event_id();
  out.event_name = in.event_name().to_string();
  out.text = in.text().to_string();
  out.time_s = in.time_s();
  out.event_sequence = in.event_sequence();
  return validate(out);
}

void to_wire(const ManeuverCommand& in, ::poinsot::ManeuverCommand& out) {
  out.schema_version() = in.schema_version;
  out.spacecraft_id() = in.spacecraft_id;
  out.command_id() = in.command_id;
  out.requester() = in.requester;
  out.kind() = in.kind == CommandKind::abort ? ::poinsot::COMMAND_ABORT : ::poinsot::COMMAND_CANCEL;
  out.target_request_id() = in.target_request_id;
  out.issued_s() = in.issued_s;
}

Status from_wire(const ::poinsot::ManeuverCommand& in, ManeuverCommand& out) {
  out.schema_version = in.schema_version();
  out.spacecraft_id = in.spacecraft_id().to_string();
  out.command_id = in.command_id().to_string();
  out.requester = in.requester().to_string();
  switch (in.kind()) {
    case ::poinsot::COMMAND_CANCEL:
      out.kind = CommandKind::cancel;
      break;
    case ::poinsot::COMMAND_ABORT:
      out.kind = CommandKind::abort;
      break;
    default:
      return Error(ErrorCode::invalid_value, "unknown CommandKind " + std::to_string(static_cast<unsigned>(in.kind())));
  }
  out.target_request_id = in.target_request_id().to_string();
  out.issued_s = in.issued_s();
  return validate(out);
}

void to_wire(const ClockTick& in, ::poinsot::ClockTick& out) {
  out.schema_version() = in.schema_version;
  out.source() = in.source;
  out.t_s() = in.t_s;
  out.rate() = in.rate;
}

Status from_wire(const ::poinsot::ClockTick& in, ClockTick& out) {
  out.schema_version = in.schema_version();
  out.source = in.source().to_string();
  out.t_s = in.t_s();
  out.rate = in.rate();
  return validate(out);
}

}  // namespace poinsot::transport::fastdds
