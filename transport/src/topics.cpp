#include "poinsot/transport/topics.hpp"

#include <array>

namespace poinsot::transport {
namespace {

using std::chrono::milliseconds;

// The QoS table. docs/transport.md and config/fastdds_profiles.xml must say the same (tests/transport checks the XML).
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
constexpr std::array<TopicSpec, kTopicCount> kTopics{{
    {TopicId::maneuver_request,
     "poinsot/maneuver_request",
     "poinsot::ManeuverRequest",
     "poinsot.maneuver_request",
     "spacecraft_id, request_id",
     {Reliability::reliable, Durability::volatile_durability, 100, std::nullopt, std::nullopt, milliseconds{100}}},
    {TopicId::maneuver_status,
     "poinsot/maneuver_status",
     "poinsot::ManeuverStatus",
     "poinsot.maneuver_status",
     "spacecraft_id, request_id",
     {Reliability::reliable, Durability::transient_local, 1, std::nullopt, std::nullopt, milliseconds{100}}},
    {TopicId::reference_profile,
     "poinsot/reference_profile",
     "poinsot::ReferenceProfile",
     "poinsot.reference_profile",
     "spacecraft_id",
     {Reliability::reliable, Durability::transient_local, 1, std::nullopt, std::nullopt, milliseconds{100}}},
    {TopicId::attitude_telemetry,
     "poinsot/attitude_telemetry",
     "poinsot::AttitudeTelemetry",
     "poinsot.attitude_telemetry",
     "spacecraft_id",
     {Reliability::best_effort, Durability::volatile_durability, 10, milliseconds{1000}, std::nullopt,
      milliseconds{100}}},
    {TopicId::heartbeat,
     "poinsot/heartbeat",
     "poinsot::Heartbeat",
     "poinsot.heartbeat",
     "component_name, instance_name",
     {Reliability::reliable, Durability::volatile_durability, 1, milliseconds{2000}, milliseconds{3000},
      milliseconds{100}}},
}};

}  // namespace

const TopicSpec& topic_spec(TopicId id) noexcept {
  return kTopics[static_cast<std::size_t>(id)];
}

std::span<const TopicSpec> all_topics() noexcept {
  return kTopics;
}

std::string_view to_string(TopicId id) noexcept {
  switch (id) {
    case TopicId::maneuver_request:
      return "maneuver_request";
    case TopicId::maneuver_status:
      return "maneuver_status";
    case TopicId::reference_profile:
      return "reference_profile";
    case TopicId::attitude_telemetry:
      return "attitude_telemetry";
    case TopicId::heartbeat:
      return "heartbeat";
  }
  return "unknown";
}

std::optional<TopicId> topic_from_string(std::string_view name) noexcept {
  for (const auto& t : kTopics) {
    if (to_string(t.id) == name) return t.id;
  }
  return std::nullopt;
}

}  // namespace poinsot::transport
