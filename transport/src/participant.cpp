#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <thread>

#include "backend.hpp"
#include "poinsot/transport/transport.hpp"

#ifndef POINSOT_SOURCE_CONFIG_DIR
#error "POINSOT_SOURCE_CONFIG_DIR must point to the project's config/ directory"
#endif

namespace poinsot::transport {

std::string_view to_string(Backend b) noexcept {
  switch (b) {
    case Backend::fastdds:
      return "fastdds";
    case Backend::cyclonedds:
      return "cyclonedds";
    case Backend::inproc:
      return "inproc";
  }
  return "unknown";
}

std::string_view to_string(Acknowledgement a) noexcept {
  switch (a) {
    case Acknowledgement::acknowledged:
      return "acknowledged";
    case Acknowledgement::pending:
      return "pending";
    case Acknowledgement::unknown:
      return "unknown";
  }
  return "invalid";
}

Result<Backend> backend_from_string(std::string_view name) {
  if (name == "fastdds" || name == "fast") return Backend::fastdds;
  if (name == "cyclonedds" || name == "cyclone") return Backend::cyclonedds;
  if (name == "inproc") return Backend::inproc;
  return Error(ErrorCode::invalid_argument,
               "unknown transport '" + std::string(name) + "' (expected fastdds, cyclonedds or inproc)");
}

Result<Backend> backend_from_env(Backend fallback) {
  const char* v = std::getenv("POINSOT_TRANSPORT");  // NOLINT(concurrency-mt-unsafe): documented
  if (v == nullptr || *v == '\0') return fallback;
  return backend_from_string(v);
}

std::string_view to_string(EventKind k) noexcept {
  switch (k) {
    case EventKind::publication_matched:
      return "publication_matched";
    case EventKind::subscription_matched:
      return "subscription_matched";
    case EventKind::offered_incompatible_qos:
      return "offered_incompatible_qos";
    case EventKind::requested_incompatible_qos:
      return "requested_incompatible_qos";
    case EventKind::offered_deadline_missed:
      return "offered_deadline_missed";
    case EventKind::requested_deadline_missed:
      return "requested_deadline_missed";
    case EventKind::liveliness_lost:
      return "liveliness_lost";
    case EventKind::liveliness_changed:
      return "liveliness_changed";
    case EventKind::sample_lost:
      return "sample_lost";
    case EventKind::sample_rejected:
      return "sample_rejected";
    case EventKind::invalid_sample:
      return "invalid_sample";
    case EventKind::callback_failed:
      return "callback_failed";
    case EventKind::foreign_schema:
      return "foreign_schema";
  }
  return "unknown";
}

Participant::Participant(Backend backend, std::shared_ptr<EventCounters> counters,
                         std::unique_ptr<detail::ParticipantImpl> impl)
    : backend_(backend), counters_(std::move(counters)), impl_(std::move(impl)) {}

Participant::~Participant() = default;

Error Participant::wrong_topic(TopicId topic) {
  return Error(ErrorCode::wrong_topic,
               "message type does not travel on topic " + std::string(topic_spec(topic).topic_name));
}

std::string default_config_dir() {
  const char* env = std::getenv("POINSOT_CONFIG_DIR");  // NOLINT(concurrency-mt-unsafe): set-up code
  if (env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const std::filesystem::path prefix = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path().parent_path();
  if (!ec && !prefix.empty()) {
    const std::filesystem::path installed = prefix == "/usr" ? "/etc/poinsot" : prefix / "etc" / "poinsot";
    if (std::filesystem::is_regular_file(installed / "fastdds_profiles.xml", ec)) return installed.string();
  }
  return POINSOT_SOURCE_CONFIG_DIR;
}

std::string default_config_file(Backend backend) {
  const std::filesystem::path base = default_config_dir();
  switch (backend) {
    case Backend::fastdds:
      return (base / "fastdds_profiles.xml").string();
    case Backend::cyclonedds:
      return (base / "cyclonedds.xml").string();
    case Backend::inproc:
      return {};
  }
  return {};
}

Result<std::unique_ptr<Participant>> make_participant(Backend backend, const ParticipantOptions& options) {
  // 232 is the largest domain id whose RTPS ports (7400 + 250·d + offsets) fit in 16 bits for both vendors.
  if (options.domain_id < 0 || options.domain_id > 232) {
    return Error(ErrorCode::invalid_argument, "domain id " + std::to_string(options.domain_id) + " not in 0..232");
  }
  if (Status s = detail::check_security(options.security); !s) return s.error();
  if (backend == Backend::inproc && options.security.enabled()) {
    return Error(ErrorCode::invalid_argument, "the inproc backend has no DDS Security");
  }
  auto counters = std::make_shared<EventCounters>();
  auto sink = std::make_shared<detail::EventSink>(counters, options.on_event);
  detail::ImplResult impl = [&]() -> detail::ImplResult {
    switch (backend) {
      case Backend::fastdds:
        return detail::make_fastdds_participant(options, sink);
      case Backend::cyclonedds:
        return detail::make_cyclonedds_participant(options, sink);
      case Backend::inproc:
        return detail::make_inproc_participant(options, sink);
    }
    return Error(ErrorCode::backend_unavailable, "unknown backend");
  }();
  if (!impl) return impl.error();
  return std::make_unique<Participant>(backend, std::move(counters), std::move(impl).value());
}

namespace detail {

void EventSink::emit(const Event& e) noexcept {
  counters_->add(e.kind, e.count_change > 0 ? static_cast<std::uint64_t>(e.count_change) : 1U);
  if (!callback_) return;
  try {
    callback_(e);
  } catch (...) {
    counters_->add(EventKind::callback_failed);
  }
}

void invoke_user_callback(const ErasedCallback& cb, const void* msg, EventSink& sink, TopicId topic) noexcept {
  try {
    cb(msg);
  } catch (const std::exception& ex) {
    sink.emit({EventKind::callback_failed, topic, 0, 1, ex.what()});
  } catch (...) {
    sink.emit({EventKind::callback_failed, topic, 0, 1, "non-standard exception"});
  }
}

std::string resolve_config_file(Backend backend, const ParticipantOptions& options) {
  if (!options.config_file.empty()) return options.config_file;
  const char* user = nullptr;
  if (backend == Backend::fastdds) user = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");  // NOLINT
  if (backend == Backend::cyclonedds) user = std::getenv("CYCLONEDDS_URI");               // NOLINT
  if (user != nullptr && *user != '\0') return {};
  return default_config_file(backend);
}

bool wait_until_matched(const EndpointImpl& e, int n, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (e.matched_count() < n) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace detail
}  // namespace poinsot::transport
