// The topics, each described once by its traits: DDS topic name, type name, QoS profile name, key fields and QoS.
// The backends dispatch on these traits (for_each_topic / visit_topic) instead of per-topic code; the in-process
// backend takes its instance keys from them. Adding a topic: docs/transport.md "Adding a topic".
// docs/transport.md shows the same table; config/fastdds_profiles.xml carries the Fast DDS profiles of the same
// names (a unit test checks they agree, another that the key fields are the IDL's @key fields), and the Cyclone
// backend applies the QoS from here in code (Cyclone 0.10 has no QoS in its XML).
//
// QoS choices, in one place:
//  - requests: each request is its own instance (key spacecraft_id + request_id), so keep-last never drops a
//    distinct request; depth 100 covers a re-sent request_id. Volatile: a planner that starts later must not
//    execute stale commands.
//  - statuses: transient-local, one instance per request, so a requester that (re)joins late still sees its answer.
//    Keep-last 1: the planner's retirement (unregistering old statuses to bound memory) replaces the answer in the
//    history, so the planner retires only what every reader has acknowledged (Writer::acknowledged). Depth 2 kept
//    the answer behind its unregistration, which Fast DDS 2.9 cannot clean up: notifying the unregistration
//    removes the older answer mid-loop, and StatefulWriter::check_acked_status then skips changes (the history
//    leaks) or spins forever holding the writer's mutex (planner wedged; docs/transport.md).
//  - profiles: transient-local keep-last 1 per spacecraft: a late joiner gets the current plan, never an old one.
//  - telemetry: best-effort, newest wins; a 1 s deadline makes a silent simulator visible.
//  - heartbeat: deadline 2 s for a 1 Hz heartbeat, automatic liveliness with a 3 s lease.
//  - commands: like requests (each command its own instance, volatile: a late planner or sim must not act on an
//    old cancel or abort).
//  - clock: reliable keep-last 1, volatile: only the newest tick matters, and a late joiner waits for the next one
//    (ticks come at least every 50 ms of wall time).
//  - events: reliable, transient-local, keep-last 100 per (component, instance): a monitor that starts later still
//    gets each component's recent events, including its configuration at start (raised before anyone listens).
//
// Contract: constant data; all functions are thread-safe, non-blocking and allocation-free (instance_key allocates).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "poinsot/transport/messages.hpp"

namespace poinsot::transport {

/// Index into the topic table; the order of TopicTypes below.
enum class TopicId : std::uint8_t {
  maneuver_request,
  maneuver_status,
  reference_profile,
  attitude_telemetry,
  heartbeat,
  maneuver_command,
  clock,
  event
};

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
  std::string_view name;          ///< short name for logs and tools, e.g. "maneuver_request"
  std::string_view topic_name;    ///< DDS topic name, e.g. "poinsot/maneuver_request"
  std::string_view type_name;     ///< "poinsot::ManeuverRequest", identical for both vendors
  std::string_view profile_name;  ///< Fast DDS data_writer/data_reader profile base name ("<name>.writer"/".reader")
  std::string_view key_fields;    ///< the IDL's @key fields, in order (checked against idl/poinsot.idl)
  QosSpec qos;
};

/// One specialization per topic: `spec` (the table row) and `key` (the key members, in the order of key_fields).
template <class T>
struct TopicTraits;

namespace qos_detail {
using std::chrono::milliseconds;
inline constexpr QosSpec kCommand{
    Reliability::reliable, Durability::volatile_durability, 100, std::nullopt, std::nullopt, milliseconds{100}};
// 10 ms: a late-joining Cyclone reader is sent the transient-local history only as it asks, one acknack (at most 256
// sequence numbers) per heartbeat (config/fastdds_profiles.xml).
inline constexpr QosSpec kState{Reliability::reliable, Durability::transient_local, 1, std::nullopt, std::nullopt,
                                milliseconds{10}};
inline constexpr QosSpec kStream{
    Reliability::best_effort, Durability::volatile_durability, 10, milliseconds{1000}, std::nullopt, milliseconds{100}};
inline constexpr QosSpec kHeartbeat{
    Reliability::reliable, Durability::volatile_durability, 1, milliseconds{2000}, milliseconds{3000},
    milliseconds{100}};
inline constexpr QosSpec kClock{Reliability::reliable, Durability::volatile_durability, 1, std::nullopt, std::nullopt,
                                milliseconds{100}};
inline constexpr QosSpec kEventLog{Reliability::reliable, Durability::transient_local, 100, std::nullopt, std::nullopt,
                                   milliseconds{100}};
}  // namespace qos_detail

template <>
struct TopicTraits<ManeuverRequest> {
  static constexpr TopicSpec spec{TopicId::maneuver_request,  "maneuver_request",         "poinsot/maneuver_request",
                                  "poinsot::ManeuverRequest", "poinsot.maneuver_request", "spacecraft_id, request_id",
                                  qos_detail::kCommand};
  static constexpr auto key = std::tuple{&ManeuverRequest::spacecraft_id, &ManeuverRequest::request_id};
};
template <>
struct TopicTraits<ManeuverStatus> {
  static constexpr TopicSpec spec{TopicId::maneuver_status,  "maneuver_status",         "poinsot/maneuver_status",
                                  "poinsot::ManeuverStatus", "poinsot.maneuver_status", "spacecraft_id, request_id",
                                  qos_detail::kState};
  static constexpr auto key = std::tuple{&ManeuverStatus::spacecraft_id, &ManeuverStatus::request_id};
};
template <>
struct TopicTraits<ReferenceProfile> {
  static constexpr TopicSpec spec{TopicId::reference_profile,  "reference_profile",         "poinsot/reference_profile",
                                  "poinsot::ReferenceProfile", "poinsot.reference_profile", "spacecraft_id",
                                  qos_detail::kState};
  static constexpr auto key = std::tuple{&ReferenceProfile::spacecraft_id};
};
template <>
struct TopicTraits<AttitudeTelemetry> {
  static constexpr TopicSpec spec{
      TopicId::attitude_telemetry,  "attitude_telemetry", "poinsot/attitude_telemetry", "poinsot::AttitudeTelemetry",
      "poinsot.attitude_telemetry", "spacecraft_id",      qos_detail::kStream};
  static constexpr auto key = std::tuple{&AttitudeTelemetry::spacecraft_id};
};
template <>
struct TopicTraits<Heartbeat> {
  static constexpr TopicSpec spec{TopicId::heartbeat,    "heartbeat",         "poinsot/heartbeat",
                                  "poinsot::Heartbeat",  "poinsot.heartbeat", "component_name, instance_name",
                                  qos_detail::kHeartbeat};
  static constexpr auto key = std::tuple{&Heartbeat::component_name, &Heartbeat::instance_name};
};
template <>
struct TopicTraits<EventReport> {
  static constexpr TopicSpec spec{TopicId::event,         "event",         "poinsot/event",
                                  "poinsot::EventReport", "poinsot.event", "component_name, instance_name",
                                  qos_detail::kEventLog};
  static constexpr auto key = std::tuple{&EventReport::component_name, &EventReport::instance_name};
};

template <>
struct TopicTraits<ManeuverCommand> {
  static constexpr TopicSpec spec{TopicId::maneuver_command,  "maneuver_command",         "poinsot/maneuver_command",
                                  "poinsot::ManeuverCommand", "poinsot.maneuver_command", "spacecraft_id, command_id",
                                  qos_detail::kCommand};
  static constexpr auto key = std::tuple{&ManeuverCommand::spacecraft_id, &ManeuverCommand::command_id};
};
template <>
struct TopicTraits<ClockTick> {
  static constexpr TopicSpec spec{TopicId::clock,  "clock",  "poinsot/clock",   "poinsot::ClockTick",
                                  "poinsot.clock", "source", qos_detail::kClock};
  static constexpr auto key = std::tuple{&ClockTick::source};
};

template <class... Ts>
struct TypeList {};
/// Every topic's message type, in TopicId order: what the backends instantiate their generic code for.
using TopicTypes = TypeList<ManeuverRequest, ManeuverStatus, ReferenceProfile, AttitudeTelemetry, Heartbeat,
                            ManeuverCommand, ClockTick, EventReport>;

namespace detail {
template <class... Ts>
constexpr std::array<TopicSpec, sizeof...(Ts)> table(TypeList<Ts...> /*types*/) {
  return {TopicTraits<Ts>::spec...};
}
template <class... Ts>
constexpr bool in_id_order(TypeList<Ts...> /*types*/) {
  std::size_t i = 0;
  return ((static_cast<std::size_t>(TopicTraits<Ts>::spec.id) == i++) && ...);
}
}  // namespace detail

inline constexpr auto kTopicTable = detail::table(TopicTypes{});
inline constexpr std::size_t kTopicCount = kTopicTable.size();
static_assert(detail::in_id_order(TopicTypes{}), "TopicTypes must list the topics in TopicId order");

/// The topic each message type travels on.
template <class T>
inline constexpr TopicId topic_of_v = TopicTraits<T>::spec.id;
template <class T>
struct DefaultTopic {  // older spelling of topic_of_v
  static constexpr TopicId value = topic_of_v<T>;
};

[[nodiscard]] constexpr const TopicSpec& topic_spec(TopicId id) noexcept {
  return kTopicTable[static_cast<std::size_t>(id)];
}
[[nodiscard]] constexpr std::span<const TopicSpec> all_topics() noexcept {
  return kTopicTable;
}
[[nodiscard]] constexpr std::string_view to_string(TopicId id) noexcept {
  return static_cast<std::size_t>(id) < kTopicCount ? topic_spec(id).name : "unknown";
}
[[nodiscard]] std::optional<TopicId> topic_from_string(std::string_view name) noexcept;

/// Calls `f(std::type_identity<T>{})` for the message type T of topic `id` and returns its result; `otherwise`
/// when no topic has that id. This is how generic code reaches the typed world from a TopicId.
template <class R, class F>
R visit_topic(TopicId id, F&& f, R otherwise) {
  return [&]<class... Ts>(TypeList<Ts...> /*types*/) {
    std::optional<R> out;
    (void)((topic_of_v<Ts> == id ? (out.emplace(f(std::type_identity<Ts>{})), true) : false) || ...);
    return out ? std::move(*out) : std::move(otherwise);
  }(TopicTypes{});
}

/// The instance a sample belongs to: its key fields joined by '\n' (which no bounded id contains in practice; only
/// the in-process backend uses it, DDS computes its own key hash). Allocates.
template <class T>
[[nodiscard]] std::string instance_key(const T& msg) {
  return std::apply(
      [&](auto... member) {
        std::string k;
        ((k.append(msg.*member).push_back('\n')), ...);
        return k;
      },
      TopicTraits<T>::key);
}

}  // namespace poinsot::transport
