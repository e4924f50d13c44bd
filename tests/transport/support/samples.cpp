#include "samples.hpp"

#include <cmath>
#include <string>

namespace poinsot::transport::testing {
namespace {

// A string of exactly `len` characters that encodes `tag` and `index` at the front.
std::string filled(const std::string& tag, int index, std::size_t len) {
  std::string s = tag + "-" + std::to_string(index) + "-";
  while (s.size() < len) s += static_cast<char>('a' + static_cast<int>(s.size() % 26));
  s.resize(len);
  return s;
}

double value(int index, int field) {
  // Irrational-looking values with varied exponents and signs: a swapped or rounded field cannot match.
  return std::sin(1.0 + index * 7.0 + field * 0.37) * std::pow(10.0, (field % 7) - 3);
}

Quaternion quat(int index, int field) {
  Quaternion q{value(index, field), value(index, field + 1), value(index, field + 2), value(index, field + 3)};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

Vector3 vec(int index, int field) {
  return {value(index, field), value(index, field + 1), value(index, field + 2)};
}

}  // namespace

template <>
ManeuverRequest make_sample<ManeuverRequest>(int i) {
  ManeuverRequest m;
  m.spacecraft_id = filled("sc", i % 2, kMaxIdLength);
  m.request_id = filled("req", i, kMaxIdLength);
  m.requester = filled("operator", i, 17);
  m.q0 = quat(i, 0);
  m.w0_rad_s = vec(i, 4);
  m.qT = quat(i, 7);
  m.wT_rad_s = vec(i, 11);
  m.T_s = 10.0 + value(i, 14);
  m.method = i % 2 == 0 ? "regular_precession" : filled("m", i, kMaxMethodLength);
  m.epoch_s = 1.0e9 + value(i, 15);
  m.sample_period_s = 0.125 * i;
  for (std::size_t k = 0; k < m.inertia_kg_m2.size(); ++k) m.inertia_kg_m2[k] = value(i, 16 + static_cast<int>(k));
  m.limit_torque_Nm = vec(i, 25);
  m.limit_rate_rad_s = value(i, 28);
  m.limit_accel_rad_s2 = value(i, 29);
  m.min_T = i % 2 == 1;
  m.T_max_s = 3600.0 + value(i, 30);
  return m;
}

template <>
ManeuverStatus make_sample<ManeuverStatus>(int i) {
  ManeuverStatus m;
  m.spacecraft_id = filled("sc", i % 2, kMaxIdLength);
  m.request_id = filled("req", i, kMaxIdLength);
  m.code = static_cast<StatusCode>(i % 5);
  m.error_code = filled("no_root", i, kMaxErrorCodeLength);
  m.error_message = filled("message", i, kMaxErrorMessageLength);
  m.solve_time_us = 1234.5 + value(i, 1);
  return m;
}

template <>
ReferenceProfile make_sample<ReferenceProfile>(int i) {
  ReferenceProfile m;
  m.spacecraft_id = filled("sc", i, kMaxIdLength);  // one instance per index, so a late joiner sees every one
  m.request_id = filled("req", i, kMaxIdLength);
  m.method = "quasi_optimal";
  m.epoch_s = 1.0e9 + value(i, 0);
  m.T_s = 20.0 + value(i, 1);
  m.J_rad2_s3 = value(i, 2);
  m.J_nd = value(i, 3);
  m.peak_eps_rad_s2 = value(i, 4);
  m.peak_w_rad_s = value(i, 5);
  m.bc_residual = 1e-13 * (1 + i);
  m.law_kind = static_cast<std::uint8_t>(i % 3);  // conical, extremal, torque
  m.law_parameter_count = static_cast<std::uint8_t>(i % 3 == 0 ? 14 : 13);
  for (std::size_t k = 0; k < kMaxLawParameters; ++k) m.law_parameters[k] = value(i, 10 + static_cast<int>(k));
  const std::size_t n = i == 0 ? kMaxProfileSamples : static_cast<std::size_t>(3 * i);
  m.samples.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int f = static_cast<int>(k);
    m.samples[k] = {0.01 * f, quat(i, f), vec(i, f + 4), vec(i, f + 8)};
  }
  for (std::size_t k = 0; k < m.inertia_kg_m2.size(); ++k) m.inertia_kg_m2[k] = value(i, 40 + static_cast<int>(k));
  m.J_torque_N2m2s = value(i, 49);
  m.peak_torque_Nm = vec(i, 50);
  m.peak_torque_norm_Nm = value(i, 53);
  m.limit_torque_Nm = vec(i, 54);
  m.limit_rate_rad_s = value(i, 57);
  m.limit_accel_rad_s2 = value(i, 58);
  m.min_T = i % 2 == 0;
  m.binding_limit = filled("torque", i, kMaxLimitNameLength);
  return m;
}

template <>
AttitudeTelemetry make_sample<AttitudeTelemetry>(int i) {
  AttitudeTelemetry m;
  m.spacecraft_id = filled("sc", i % 2, kMaxIdLength);
  m.request_id = filled("req", i, kMaxIdLength);
  m.t_s = 1.0e9 + 0.1 * i;
  m.q = quat(i, 0);
  m.w_rad_s = vec(i, 4);
  m.eps_cmd_rad_s2 = vec(i, 7);
  m.q_ref = quat(i, 10);
  m.w_ref_rad_s = vec(i, 14);
  m.attitude_error_rad = value(i, 17);
  m.torque_cmd_Nm = vec(i, 18);
  m.flight_t_s = 30.0 + value(i, 21);
  return m;
}

template <>
Heartbeat make_sample<Heartbeat>(int i) {
  Heartbeat m;
  m.component_name = filled("planner", i % 2, kMaxIdLength);
  m.instance_name = filled("inst", i, kMaxIdLength);
  m.lifecycle_state = "active";
  m.uptime_s = 3600.0 + value(i, 0);
  m.received = 1ULL << 40 | static_cast<std::uint64_t>(i);
  m.answered = 2 + static_cast<std::uint64_t>(i);
  m.rejected = 3;
  m.failed = 4;
  m.incompatible_qos = 5;
  m.deadline_missed = 6;
  m.liveliness_changed = 0xFFFFFFFFFFFFFFFFULL - static_cast<std::uint64_t>(i);
  m.solves = 7 + static_cast<std::uint64_t>(i);
  m.solve_time_mean_us = 31.25 + value(i, 1);
  m.solve_time_max_us = 419.5 + value(i, 2);
  m.transport = filled("cyclonedds", i, kMaxShortNameLength);
  m.security_enabled = i % 2 == 1;
  m.queue_dropped = 8 + static_cast<std::uint64_t>(i);
  m.duplicates = 1ULL << 50 | static_cast<std::uint64_t>(i);
  m.foreign_schema = 9;
  return m;
}

template <>
EventReport make_sample<EventReport>(int i) {
  EventReport m;
  m.component_name = filled("planner", i % 2, kMaxIdLength);
  m.instance_name = filled("inst", i, kMaxIdLength);
  m.severity = static_cast<EventSeverity>(i % 3);
  m.event_id = 0xFFFFFF00U + static_cast<std::uint32_t>(i);
  m.event_name = filled("request_rejected", i, kMaxIdLength);
  m.text = filled("text", i, kMaxEventTextLength);
  m.time_s = 1.7e9 + value(i, 0);
  m.event_sequence = 0xFFFFFFFFFFFFFFF0ULL + static_cast<std::uint64_t>(i);
  return m;
}

template <>
ManeuverCommand make_sample<ManeuverCommand>(int i) {
  ManeuverCommand m;
  m.spacecraft_id = filled("sc", i % 2, kMaxIdLength);
  m.command_id = filled("cmd", i, kMaxIdLength);
  m.requester = filled("operator", i, 17);
  m.kind = static_cast<CommandKind>(i % 2);
  m.target_request_id = i % 2 == 0 ? filled("req", i, kMaxIdLength) : std::string();
  m.issued_s = 1.0e9 + value(i, 0);
  return m;
}

template <>
ClockTick make_sample<ClockTick>(int i) {
  ClockTick m;
  m.source = filled("sim", i, kMaxIdLength);
  m.t_s = 1.7e9 + value(i, 0);
  m.rate = 20.0 + value(i, 1);
  return m;
}

nlohmann::json to_json(const ManeuverCommand& m) {
  return {{"schema_version", m.schema_version},
          {"spacecraft_id", m.spacecraft_id},
          {"command_id", m.command_id},
          {"requester", m.requester},
          {"kind", std::string(to_string(m.kind))},
          {"target_request_id", m.target_request_id},
          {"issued_s", m.issued_s}};
}

nlohmann::json to_json(const ClockTick& m) {
  return {{"schema_version", m.schema_version}, {"source", m.source}, {"t_s", m.t_s}, {"rate", m.rate}};
}

nlohmann::json to_json(const ManeuverRequest& m) {
  return {{"schema_version", m.schema_version},
          {"spacecraft_id", m.spacecraft_id},
          {"request_id", m.request_id},
          {"requester", m.requester},
          {"q0", m.q0},
          {"w0_rad_s", m.w0_rad_s},
          {"qT", m.qT},
          {"wT_rad_s", m.wT_rad_s},
          {"T_s", m.T_s},
          {"method", m.method},
          {"epoch_s", m.epoch_s},
          {"sample_period_s", m.sample_period_s},
          {"inertia_kg_m2", m.inertia_kg_m2},
          {"limit_torque_Nm", m.limit_torque_Nm},
          {"limit_rate_rad_s", m.limit_rate_rad_s},
          {"limit_accel_rad_s2", m.limit_accel_rad_s2},
          {"min_T", m.min_T},
          {"T_max_s", m.T_max_s}};
}

nlohmann::json to_json(const ManeuverStatus& m) {
  return {{"schema_version", m.schema_version}, {"spacecraft_id", m.spacecraft_id},
          {"request_id", m.request_id},         {"code", std::string(to_string(m.code))},
          {"error_code", m.error_code},         {"error_message", m.error_message},
          {"solve_time_us", m.solve_time_us}};
}

nlohmann::json to_json(const ReferenceProfile& m) {
  nlohmann::json samples = nlohmann::json::array();
  for (const auto& s : m.samples) {
    samples.push_back({{"t_s", s.t_s}, {"q", s.q}, {"w_rad_s", s.w_rad_s}, {"eps_rad_s2", s.eps_rad_s2}});
  }
  return {{"schema_version", m.schema_version},
          {"spacecraft_id", m.spacecraft_id},
          {"request_id", m.request_id},
          {"method", m.method},
          {"epoch_s", m.epoch_s},
          {"T_s", m.T_s},
          {"J_rad2_s3", m.J_rad2_s3},
          {"J_nd", m.J_nd},
          {"peak_eps_rad_s2", m.peak_eps_rad_s2},
          {"peak_w_rad_s", m.peak_w_rad_s},
          {"bc_residual", m.bc_residual},
          {"law_kind", m.law_kind},
          {"law_parameters", m.law_parameters},
          {"law_parameter_count", m.law_parameter_count},
          {"samples", samples},
          {"inertia_kg_m2", m.inertia_kg_m2},
          {"J_torque_N2m2s", m.J_torque_N2m2s},
          {"peak_torque_Nm", m.peak_torque_Nm},
          {"peak_torque_norm_Nm", m.peak_torque_norm_Nm},
          {"limit_torque_Nm", m.limit_torque_Nm},
          {"limit_rate_rad_s", m.limit_rate_rad_s},
          {"limit_accel_rad_s2", m.limit_accel_rad_s2},
          {"min_T", m.min_T},
          {"binding_limit", m.binding_limit}};
}

nlohmann::json to_json(const AttitudeTelemetry& m) {
  return {{"schema_version", m.schema_version},
          {"spacecraft_id", m.spacecraft_id},
          {"request_id", m.request_id},
          {"t_s", m.t_s},
          {"q", m.q},
          {"w_rad_s", m.w_rad_s},
          {"eps_cmd_rad_s2", m.eps_cmd_rad_s2},
          {"q_ref", m.q_ref},
          {"w_ref_rad_s", m.w_ref_rad_s},
          {"attitude_error_rad", m.attitude_error_rad},
          {"torque_cmd_Nm", m.torque_cmd_Nm},
          {"flight_t_s", m.flight_t_s}};
}

nlohmann::json to_json(const Heartbeat& m) {
  return {{"schema_version", m.schema_version},
          {"component_name", m.component_name},
          {"instance_name", m.instance_name},
          {"lifecycle_state", m.lifecycle_state},
          {"uptime_s", m.uptime_s},
          {"received", m.received},
          {"answered", m.answered},
          {"rejected", m.rejected},
          {"failed", m.failed},
          {"incompatible_qos", m.incompatible_qos},
          {"deadline_missed", m.deadline_missed},
          {"liveliness_changed", m.liveliness_changed},
          {"solves", m.solves},
          {"solve_time_mean_us", m.solve_time_mean_us},
          {"solve_time_max_us", m.solve_time_max_us},
          {"transport", m.transport},
          {"security_enabled", m.security_enabled},
          {"queue_dropped", m.queue_dropped},
          {"duplicates", m.duplicates},
          {"foreign_schema", m.foreign_schema}};
}

nlohmann::json to_json(const EventReport& m) {
  return {{"schema_version", m.schema_version},
          {"component_name", m.component_name},
          {"instance_name", m.instance_name},
          {"severity", std::string(to_string(m.severity))},
          {"event_id", m.event_id},
          {"event_name", m.event_name},
          {"text", m.text},
          {"time_s", m.time_s},
          {"event_sequence", m.event_sequence}};
}

nlohmann::json sample_json(TopicId topic, int index) {
  return visit_topic(
      topic, [&]<class T>(std::type_identity<T>) { return to_json(make_sample<T>(index)); }, nlohmann::json{});
}

}  // namespace poinsot::transport::testing
