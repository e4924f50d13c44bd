#include "fastdds_qos.hpp"

#include <cmath>
#include <string>

namespace poinsot::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using std::chrono::milliseconds;

Duration_t to_duration(milliseconds ms) {
  return Duration_t(static_cast<double>(ms.count()) / 1000.0);
}

// The policies both endpoint kinds share.
template <class Qos>
void apply_common(const QosSpec& q, Qos& out) {
  out.reliability().kind =
      q.reliability == Reliability::reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  out.durability().kind =
      q.durability == Durability::transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  out.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = q.history_depth;
  // Fast DDS defaults to 10 instances; requests and statuses have one instance per request. <= 0 is unlimited.
  out.resource_limits().max_samples = 0;
  out.resource_limits().max_instances = 0;
  out.resource_limits().max_samples_per_instance = 0;
  if (q.deadline) out.deadline().period = to_duration(*q.deadline);
  if (q.liveliness_lease) {
    out.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    out.liveliness().lease_duration = to_duration(*q.liveliness_lease);
    out.liveliness().announcement_period = to_duration(*q.liveliness_lease / 3);
  }
  out.data_sharing().off();
}

template <class Qos>
QosSpec spec_common(const Qos& q) {
  QosSpec s;
  s.reliability =
      q.reliability().kind == dds::RELIABLE_RELIABILITY_QOS ? Reliability::reliable : Reliability::best_effort;
  s.durability = q.durability().kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS ? Durability::transient_local
                                                                            : Durability::volatile_durability;
  s.history_depth = q.history().depth;
  s.deadline = from_duration(q.deadline().period);
  s.liveliness_lease = from_duration(q.liveliness().lease_duration);
  return s;
}

}  // namespace

std::optional<milliseconds> from_duration(const Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return std::nullopt;
  return milliseconds(static_cast<std::int64_t>(std::llround(static_cast<double>(d.to_ns()) / 1'000'000.0)));
}

dds::DataWriterQos writer_qos_from_spec(const QosSpec& q) {
  dds::DataWriterQos w;
  apply_common(q, w);
  w.reliable_writer_qos().times.heartbeatPeriod = to_duration(q.heartbeat_period);
  return w;
}

dds::DataReaderQos reader_qos_from_spec(const QosSpec& q) {
  dds::DataReaderQos r;
  apply_common(q, r);
  return r;
}

QosSpec spec_from(const dds::DataWriterQos& q) {
  QosSpec s = spec_common(q);
  s.heartbeat_period = from_duration(q.reliable_writer_qos().times.heartbeatPeriod).value_or(milliseconds::max());
  return s;
}

QosSpec spec_from(const dds::DataReaderQos& q) {
  return spec_common(q);
}

dds::DataWriterQos writer_qos(const TopicSpec& spec, const std::optional<QosSpec>& override, dds::Publisher& pub) {
  if (override) return writer_qos_from_spec(*override);
  dds::DataWriterQos qos;
  if (pub.get_datawriter_qos_from_profile(std::string(spec.profile_name) + ".writer", qos) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    return writer_qos_from_spec(spec.qos);
  }
  qos.data_sharing().off();
  return qos;
}

dds::DataReaderQos reader_qos(const TopicSpec& spec, const std::optional<QosSpec>& override, dds::Subscriber& sub) {
  if (override) return reader_qos_from_spec(*override);
  dds::DataReaderQos qos;
  if (sub.get_datareader_qos_from_profile(std::string(spec.profile_name) + ".reader", qos) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    return reader_qos_from_spec(spec.qos);
  }
  qos.data_sharing().off();
  return qos;
}

}  // namespace poinsot::transport::fastdds
