// Shared pieces of the backends (private to transport/): the event sink and the backend factories.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "poinsot/transport/transport.hpp"

namespace poinsot::transport::detail {

/// Where every endpoint of a participant reports its middleware events: counted first, then the user callback.
/// Thread-safe; never throws into the middleware.
class EventSink {
 public:
  EventSink(std::shared_ptr<EventCounters> counters, EventCallback callback)
      : counters_(std::move(counters)), callback_(std::move(callback)) {}

  void emit(const Event& e) noexcept;
  [[nodiscard]] const std::shared_ptr<EventCounters>& counters() const noexcept { return counters_; }

 private:
  std::shared_ptr<EventCounters> counters_;
  EventCallback callback_;
};

/// The first policy that makes `offered` (a writer) unable to serve `requested` (a reader), or "" when compatible
/// (DDS request-vs-offered rules for the policies the topic table sets). Used where the middleware does not tell.
[[nodiscard]] inline std::string incompatible_policy(const QosSpec& offered, const QosSpec& requested) {
  if (offered.reliability < requested.reliability) return "reliability";
  if (offered.durability < requested.durability) return "durability";
  const auto inf = std::chrono::milliseconds::max();
  if (offered.deadline.value_or(inf) > requested.deadline.value_or(inf)) return "deadline";
  if (offered.liveliness_lease.value_or(inf) > requested.liveliness_lease.value_or(inf)) return "liveliness";
  return {};
}

/// What a received sample that failed from_wire() is: foreign_schema when its schema_version is not this build's
/// (from_wire sets schema_version before anything else), else invalid_sample (an enum value, a bound, a NUL).
template <class T>
[[nodiscard]] EventKind received_failure_kind(const T& msg) noexcept {
  return msg.schema_version != kSchemaVersion ? EventKind::foreign_schema : EventKind::invalid_sample;
}

/// Calls a user data callback; an exception is caught and reported as callback_failed (never into vendor code).
void invoke_user_callback(const ErasedCallback& cb, const void* msg, EventSink& sink, TopicId topic) noexcept;

/// The configuration file a backend must load for these options: options.config_file, else "" when the user's own
/// vendor variable is set (the vendor then reads it itself), else the project default.
[[nodiscard]] std::string resolve_config_file(Backend backend, const ParticipantOptions& options);

/// OK when security is off or all six files are set and exist (transport/src/security.cpp).
[[nodiscard]] Status check_security(const SecurityOptions& s);
/// `scheme` + the absolute path. Fast DDS 2.9 takes only "file://" + path ("file:/x" is an "unsupported URI
/// format"); Cyclone 0.10 takes "file:" + path.
[[nodiscard]] std::string file_uri(const std::string& path, const char* scheme);

/// A DDS backend's participant, generic over the topic traits: create_writer / create_reader reach the topic's
/// message type through visit_topic and call Derived::make_writer<T> / make_reader<T> (CRTP), so no backend has
/// per-topic code.
template <class Derived>
class TypedParticipant : public ParticipantImpl {
 public:
  Result<std::unique_ptr<WriterImpl>> create_writer(const TopicSpec& topic, const EndpointOptions& options) final {
    return visit_topic(
        topic.id,
        [&]<class T>(std::type_identity<T>) {
          return static_cast<Derived*>(this)->template make_writer<T>(topic, options);
        },
        Result<std::unique_ptr<WriterImpl>>(Error(ErrorCode::invalid_argument, "unknown topic")));
  }
  Result<std::unique_ptr<ReaderImpl>> create_reader(const TopicSpec& topic, const EndpointOptions& options,
                                                    ErasedCallback cb) final {
    return visit_topic(
        topic.id,
        [&]<class T>(std::type_identity<T>) {
          return static_cast<Derived*>(this)->template make_reader<T>(topic, options, std::move(cb));
        },
        Result<std::unique_ptr<ReaderImpl>>(Error(ErrorCode::invalid_argument, "unknown topic")));
  }
};

using ImplResult = Result<std::unique_ptr<ParticipantImpl>>;
[[nodiscard]] ImplResult make_inproc_participant(const ParticipantOptions& options, std::shared_ptr<EventSink> sink);
[[nodiscard]] ImplResult make_fastdds_participant(const ParticipantOptions& options, std::shared_ptr<EventSink> sink);
[[nodiscard]] ImplResult make_cyclonedds_participant(const ParticipantOptions& options,
                                                     std::shared_ptr<EventSink> sink);

}  // namespace poinsot::transport::detail
