// QosSpec (the topic table) <-> Fast DDS endpoint QoS. Private to the Fast DDS backend and its tests.
#pragma once

#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <optional>

#include "poinsot/transport/topics.hpp"

namespace poinsot::transport::fastdds {

/// none for an infinite duration.
[[nodiscard]] std::optional<std::chrono::milliseconds> from_duration(const eprosima::fastrtps::Duration_t& d);
[[nodiscard]] eprosima::fastdds::dds::DataWriterQos writer_qos_from_spec(const QosSpec& q);
[[nodiscard]] eprosima::fastdds::dds::DataReaderQos reader_qos_from_spec(const QosSpec& q);
/// The table-relevant part of a QoS, to compare an XML profile with the table.
[[nodiscard]] QosSpec spec_from(const eprosima::fastdds::dds::DataWriterQos& q);
[[nodiscard]] QosSpec spec_from(const eprosima::fastdds::dds::DataReaderQos& q);

/// The QoS an endpoint gets: `override` if set, else the XML profile "<profile_name>.writer|.reader" if loaded, else
/// the table. Data sharing is always off: it would put extra segments in /dev/shm, and our types are not plain.
[[nodiscard]] eprosima::fastdds::dds::DataWriterQos writer_qos(const TopicSpec& spec,
                                                               const std::optional<QosSpec>& override,
                                                               eprosima::fastdds::dds::Publisher& publisher);
[[nodiscard]] eprosima::fastdds::dds::DataReaderQos reader_qos(const TopicSpec& spec,
                                                               const std::optional<QosSpec>& override,
                                                               eprosima::fastdds::dds::Subscriber& subscriber);

}  // namespace poinsot::transport::fastdds
