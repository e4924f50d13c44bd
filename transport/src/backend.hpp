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

using ImplResult = Result<std::unique_ptr<ParticipantImpl>>;
[[nodiscard]] ImplResult make_inproc_participant(const ParticipantOptions& options, std::shared_ptr<EventSink> sink);
[[nodiscard]] ImplResult make_fastdds_participant(const ParticipantOptions& options, std::shared_ptr<EventSink> sink);
[[nodiscard]] ImplResult make_cyclonedds_participant(const ParticipantOptions& options,
                                                     std::shared_ptr<EventSink> sink);

}  // namespace poinsot::transport::detail
