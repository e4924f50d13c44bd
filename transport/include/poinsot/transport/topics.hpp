// The one table of topics: name, type, QoS profile name and QoS. docs/transport.md shows the same table;
// config/fastdds_profiles.xml carries the Fast DDS profiles of the same names (a unit test checks they agree), and
// the Cyclone backend applies the QoS from this table in code (Cyclone 0.10 has no QoS in its XML).
//
// Contract: constant data; all functions are thread-safe, non-blocking and allocation-free.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "poinsot/transport/messages.hpp"

namespace poinsot::transport {

enum class TopicId : std::uint8_t {
  maneuver_request,
  maneuver_status,
  reference_profile,
  attitude_telemetry,
  heartbeat
};
inline constexpr std::size_t kTopicCount = 5;

enum class Reliability : std::uint8_t { best_effort, reliable };
enum class Durability : std::uint8_t { volatile_durability, transient_local };

struct QosSpec {
  Reliability reliability = Reliability::reliable;
  Durability durability = Durability::volatile_durability;
  std::int32_t history_depth = 1;                             ///< keep-last depth per instance
  std::optional<std::chrono::milliseconds> deadline;          ///< none = infinite
  std::optional<std::chrono::milliseconds> liveliness_lease;  ///< automatic liveliness; none = infinite
  /// Reliable writers: the heartbeat period (Fast DDS's 3 s default stalls acknowledgements from Cyclone readers).
  std::chrono::milliseconds heartbeat_period{100};
  bool operator==(const QosSpec&) const = default;
};

struct TopicSpec {
  TopicId id;
  std::string_view topic_name;    ///< DDS topic name, e.g. "poinsot/maneuver_request"
  std::string_view type_name;     ///< "poinsot::ManeuverRequest", identical for both vendors
  std::string_view profile_name;  ///< Fast DDS data_writer/data_reader profile base name ("<name>.writer"/".reader")
  std::string_view key_fields;    ///< for documentation and logs
  QosSpec qos;
};

[[nodiscard]] const TopicSpec& topic_spec(TopicId id) noexcept;
[[nodiscard]] std::span<const TopicSpec> all_topics() noexcept;
[[nodiscard]] std::string_view to_string(TopicId id) noexcept;  ///< "maneuver_request", ...
[[nodiscard]] std::optional<TopicId> topic_from_string(std::string_view name) noexcept;

/// The topic each message type travels on by default.
template <class T>
struct DefaultTopic;
template <>
struct DefaultTopic<ManeuverRequest> {
  static constexpr TopicId value = TopicId::maneuver_request;
};
template <>
struct DefaultTopic<ManeuverStatus> {
  static constexpr TopicId value = TopicId::maneuver_status;
};
template <>
struct DefaultTopic<ReferenceProfile> {
  static constexpr TopicId value = TopicId::reference_profile;
};
template <>
struct DefaultTopic<AttitudeTelemetry> {
  static constexpr TopicId value = TopicId::attitude_telemetry;
};
template <>
struct DefaultTopic<Heartbeat> {
  static constexpr TopicId value = TopicId::heartbeat;
};
template <class T>
inline constexpr TopicId topic_of_v = DefaultTopic<T>::value;

}  // namespace poinsot::transport
