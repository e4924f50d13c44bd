// Deterministic test messages: every field distinct and non-trivial, strings at their full bound, the profile's
// sample sequence at its full bound for index 0, so a field mapped to the wrong place or truncated shows up.
#pragma once

#include <nlohmann/json.hpp>

#include "poinsot/transport/messages.hpp"
#include "poinsot/transport/topics.hpp"

namespace poinsot::transport::testing {

template <class T>
[[nodiscard]] T make_sample(int index);

/// Field-by-field JSON of a message; doubles keep all 17 significant digits, so equal JSON means equal bits
/// (except NaN, which the samples never use).
[[nodiscard]] nlohmann::json to_json(const ManeuverRequest& m);
[[nodiscard]] nlohmann::json to_json(const ManeuverStatus& m);
[[nodiscard]] nlohmann::json to_json(const ReferenceProfile& m);
[[nodiscard]] nlohmann::json to_json(const AttitudeTelemetry& m);
[[nodiscard]] nlohmann::json to_json(const Heartbeat& m);
[[nodiscard]] nlohmann::json to_json(const ManeuverCommand& m);
[[nodiscard]] nlohmann::json to_json(const ClockTick& m);
[[nodiscard]] nlohmann::json to_json(const EventReport& m);

/// to_json(make_sample<T>(index)) for the message type of `topic`.
[[nodiscard]] nlohmann::json sample_json(TopicId topic, int index);

}  // namespace poinsot::transport::testing
