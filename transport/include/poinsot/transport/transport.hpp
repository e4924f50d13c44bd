// The transport interface components use, in the spirit of ROS 2's rmw: a Participant from a factory, typed
// writers and readers of the plain messages in messages.hpp, topics and QoS from the table in topics.hpp, and a
// hook for the middleware's status events. Backends: Fast DDS 2.9, Cyclone DDS 0.10 (both built into every binary,
// chosen at run time) and inproc (one process, unit tests only).
//
// Configuration: unless ParticipantOptions::config_file is set, a DDS backend uses the user's own vendor variable
// (FASTRTPS_DEFAULT_PROFILES_FILE / CYCLONEDDS_URI) when set, else the project's loopback-only files in config/
// (found by default_config_dir()). The configuration is applied before the participant is created.
//
// Threading: reader callbacks and event callbacks run on a middleware thread (inproc: on the writer's thread, inside
// write()). They must be quick and must not destroy the Reader/Participant that called them. A Writer, Reader or
// Participant is not thread-safe for concurrent non-const calls unless stated; write() is thread-safe.
//
// Lifetime: writers and readers keep their participant's middleware state alive, so destruction order is free;
// everything is deleted in destructors. After a Reader is destroyed its callback is never called again.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "poinsot/transport/error.hpp"
#include "poinsot/transport/messages.hpp"
#include "poinsot/transport/topics.hpp"

namespace poinsot::transport {

enum class Backend : std::uint8_t { fastdds, cyclonedds, inproc };

[[nodiscard]] std::string_view to_string(Backend b) noexcept;  ///< "fastdds", "cyclonedds", "inproc"
/// Accepts "fastdds", "cyclonedds" and "inproc" (also "fast", "cyclone"); invalid_argument otherwise.
[[nodiscard]] Result<Backend> backend_from_string(std::string_view name);
/// The backend named by the environment variable POINSOT_TRANSPORT, or `fallback` when it is unset.
/// A set but unrecognised value is an error, not a silent fallback. Reads the environment: not thread-safe with setenv.
[[nodiscard]] Result<Backend> backend_from_env(Backend fallback = Backend::fastdds);

// ---- Events --------------------------------------------------------------------------------------------------------

enum class EventKind : std::uint8_t {
  publication_matched,         ///< a writer's matched reader count changed
  subscription_matched,        ///< a reader's matched writer count changed
  offered_incompatible_qos,    ///< a writer found a reader whose requested QoS it cannot offer
  requested_incompatible_qos,  ///< a reader found a writer that cannot offer its requested QoS
  offered_deadline_missed,     ///< a writer did not write an instance within its deadline
  requested_deadline_missed,   ///< a reader did not receive an instance within its deadline
  liveliness_lost,             ///< a writer failed to assert its liveliness
  liveliness_changed,          ///< a reader saw a writer become alive or not alive
  sample_lost,                 ///< the middleware reports a lost sample
  sample_rejected,             ///< the middleware rejected a sample (resource limits)
  invalid_sample,              ///< a received sample failed the mapping checks (schema_version, enum, bounds)
  callback_failed,             ///< a user callback threw; the exception was caught at the middleware boundary
  foreign_schema,  ///< a received sample had another schema_version (not delivered; invalid_sample no longer counts it)
};
inline constexpr std::size_t kEventKindCount = 13;
[[nodiscard]] std::string_view to_string(EventKind k) noexcept;

struct Event {
  EventKind kind;
  TopicId topic;
  std::int32_t total_count = 0;   ///< the middleware's cumulative count for this status, when it has one
  std::int32_t count_change = 0;  ///< change since the previous event of this kind on this endpoint
  std::string detail;             ///< e.g. the QoS policy at fault ("reliability", "deadline", ...)
};
using EventCallback = std::function<void(const Event&)>;

/// Cumulative event counts of one participant (all its endpoints), readable from any thread (for heartbeats).
class EventCounters {
 public:
  [[nodiscard]] std::uint64_t count(EventKind k) const noexcept {
    return counts_[static_cast<std::size_t>(k)].load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::uint64_t incompatible_qos() const noexcept {
    return count(EventKind::offered_incompatible_qos) + count(EventKind::requested_incompatible_qos);
  }
  [[nodiscard]] std::uint64_t deadline_missed() const noexcept {
    return count(EventKind::offered_deadline_missed) + count(EventKind::requested_deadline_missed);
  }
  void add(EventKind k, std::uint64_t n = 1) noexcept {
    counts_[static_cast<std::size_t>(k)].fetch_add(n, std::memory_order_relaxed);
  }

 private:
  std::array<std::atomic<std::uint64_t>, kEventKindCount> counts_{};
};

/// What a writer knows about its readers having a sample (Writer::acknowledgement).
enum class Acknowledgement : std::uint8_t {
  acknowledged,  ///< every matched reader has acknowledged it (or the writer does not know the instance)
  pending,       ///< some matched reader has not yet
  unknown,       ///< the vendor cannot tell (Cyclone DDS 0.10): the caller's policy decides
};
[[nodiscard]] std::string_view to_string(Acknowledgement a) noexcept;

// ---- Backend interface (implemented in transport/<backend>/; components never see these) ----------------------

namespace detail {
class EndpointImpl {
 public:
  virtual ~EndpointImpl() = default;
  [[nodiscard]] virtual int matched_count() const = 0;
};
class WriterImpl : public EndpointImpl {
 public:
  /// `msg` points to the domain message type of the writer's topic, already validated.
  [[nodiscard]] virtual Status write(const void* msg) = 0;
  /// Unregisters (and, by the default writer data lifecycle, disposes) the instance of `msg`'s key fields.
  [[nodiscard]] virtual Status unregister_instance(const void* msg) = 0;
  /// Whether every matched reader has acknowledged the newest sample of `msg`'s instance (Writer::acknowledgement).
  [[nodiscard]] virtual Acknowledgement acknowledgement(const void* msg) = 0;
};
class ReaderImpl : public EndpointImpl {
 public:
  /// Whether the middleware's reader history still holds the instance of `msg`'s key fields (Reader::holds_instance).
  [[nodiscard]] virtual bool holds_instance(const void* msg) const = 0;
};
/// Receives a pointer to the domain message type of the reader's topic.
using ErasedCallback = std::function<void(const void*)>;

struct EndpointOptions {
  std::optional<QosSpec> qos;  ///< overrides the table (and the XML profile); for tests and special deployments
};

class ParticipantImpl {
 public:
  virtual ~ParticipantImpl() = default;
  [[nodiscard]] virtual Result<std::unique_ptr<WriterImpl>> create_writer(const TopicSpec& topic,
                                                                          const EndpointOptions& options) = 0;
  [[nodiscard]] virtual Result<std::unique_ptr<ReaderImpl>> create_reader(const TopicSpec& topic,
                                                                          const EndpointOptions& options,
                                                                          ErasedCallback on_data) = 0;
};

/// Polls `matched` every 5 ms until it reaches n or the timeout expires.
[[nodiscard]] bool wait_until_matched(const EndpointImpl& e, int n, std::chrono::milliseconds timeout);
}  // namespace detail

using EndpointOptions = detail::EndpointOptions;

// ---- Writer / Reader ---------------------------------------------------------------------------------------------

template <class T>
class Writer {
 public:
  explicit Writer(std::unique_ptr<detail::WriterImpl> impl) : impl_(std::move(impl)) {}

  /// Validates the bounds (bound_exceeded / invalid_value: nothing is sent), then writes.
  /// Allocates (mapping); blocks at most the reliable writer's max blocking time; thread-safe.
  [[nodiscard]] Status write(const T& msg) {
    if (Status s = validate(msg); !s) return s;
    return impl_->write(&msg);
  }
  /// Ends the instance that `msg`'s key fields name (only they matter): disposed and unregistered, so it leaves
  /// this writer's transient-local history once every matched reader has acknowledged that (a reader joining
  /// before then may still receive it); readers see no callback (dispose notifications carry no message). For
  /// keyed topics whose instances would otherwise pile up (one ManeuverStatus per request). With keep-last 1 the
  /// unregistration replaces the instance's sample: call it only once acknowledged() is true, or a reader that
  /// has not received the sample yet never will. Same checks, blocking and thread-safety as write().
  [[nodiscard]] Status unregister_instance(const T& msg) {
    if (Status s = validate(msg); !s) return s;
    return impl_->unregister_instance(&msg);
  }
  /// Whether every currently matched reader has acknowledged the newest sample of the instance that `msg`'s key
  /// fields name (acknowledged also for an instance this writer does not know). Fast DDS answers per instance;
  /// Cyclone DDS 0.10 cannot (its whole-writer query never succeeds while a reader stays matched): unknown there,
  /// and the caller decides (the planner's retirement policy, docs/planner.md). inproc delivers synchronously:
  /// acknowledged. An invalid `msg` (bounds) is pending. Non-blocking, thread-safe.
  [[nodiscard]] Acknowledgement acknowledgement(const T& msg) {
    return validate(msg).ok() ? impl_->acknowledgement(&msg) : Acknowledgement::pending;
  }
  /// acknowledgement() with "unknown" taken as acknowledged (the behaviour before acknowledgement() existed).
  [[nodiscard]] bool acknowledged(const T& msg) { return acknowledgement(msg) != Acknowledgement::pending; }
  /// Readers currently matched. Non-blocking, thread-safe.
  [[nodiscard]] int matched_count() const { return impl_->matched_count(); }
  /// Blocks (polling) until at least n readers matched; false on timeout.
  [[nodiscard]] bool wait_for_matched(int n, std::chrono::milliseconds timeout) const {
    return detail::wait_until_matched(*impl_, n, timeout);
  }

 private:
  std::unique_ptr<detail::WriterImpl> impl_;
};

template <class T>
class Reader {
 public:
  explicit Reader(std::unique_ptr<detail::ReaderImpl> impl) : impl_(std::move(impl)) {}
  /// Writers currently matched. Non-blocking, thread-safe.
  [[nodiscard]] int matched_count() const { return impl_->matched_count(); }
  /// Blocks (polling) until at least n writers matched; false on timeout.
  [[nodiscard]] bool wait_for_matched(int n, std::chrono::milliseconds timeout) const {
    return detail::wait_until_matched(*impl_, n, timeout);
  }
  /// Whether the middleware still keeps the instance that `msg`'s key fields name in this reader (only they
  /// matter): an instance stays while any writer has it registered, even after its samples were taken, so on a
  /// keyed topic with one instance per message (requests, statuses) this shows whether the writers end them (the
  /// reader's memory grows by one instance per message otherwise). Fast DDS and Cyclone DDS look the key up in the
  /// reader; inproc keeps no instances (false). An invalid `msg` (bounds) is false. Non-blocking, thread-safe.
  [[nodiscard]] bool holds_instance(const T& msg) const { return validate(msg).ok() && impl_->holds_instance(&msg); }

 private:
  std::unique_ptr<detail::ReaderImpl> impl_;
};

// ---- Participant -------------------------------------------------------------------------------------------------

/// DDS Security with the builtin plugins (PKI-DH authentication, permissions access control, AES-GCM-GMAC crypto):
/// docs/security.md. Paths of PEM files and S/MIME-signed (.p7s) documents; all empty = security off (the default).
/// Either all six are set or none: make_participant refuses a partial set (invalid_argument) and missing files
/// (config_error), because a half-secured participant would silently talk plain DDS.
struct SecurityOptions {
  std::string identity_ca;     ///< CA that signs the identity certificates of every participant we trust
  std::string identity_cert;   ///< this participant's certificate
  std::string private_key;     ///< its private key (unencrypted PEM)
  std::string permissions_ca;  ///< CA that signs governance and permissions
  std::string governance;      ///< signed governance document (domain-wide protection rules)
  std::string permissions;     ///< signed permissions document of this identity (its grants)
  /// Fast DDS only: where its security logging plugin writes (refused handshakes, denied endpoints); empty = none.
  /// Cyclone reports these through its own tracing (stderr at the project's default verbosity).
  std::string log_file;
  [[nodiscard]] bool enabled() const noexcept {
    return !(identity_ca.empty() && identity_cert.empty() && private_key.empty() && permissions_ca.empty() &&
             governance.empty() && permissions.empty());
  }
};

/// The files of `identity` in a directory laid out as scripts/make-test-pki.sh makes it: identity_ca.pem,
/// permissions_ca.pem, governance.p7s and <identity>.cert.pem, <identity>.key.pem, <identity>.permissions.p7s.
/// Does not touch the file system (make_participant checks the files).
[[nodiscard]] SecurityOptions security_from_dir(const std::string& dir, const std::string& identity);

struct ParticipantOptions {
  int domain_id = 0;             ///< 0..232 (RTPS port mapping); each test uses its own
  std::string name = "poinsot";  ///< participant name seen by DDS tools
  std::string config_file;       ///< vendor XML; empty = user's vendor env variable, else the project's config/
  EventCallback on_event;        ///< optional; events are counted whether or not it is set
  SecurityOptions security;      ///< empty = plain DDS; inproc refuses a non-empty one (invalid_argument)
};

class Participant {
 public:
  Participant(Backend backend, std::shared_ptr<EventCounters> counters, std::unique_ptr<detail::ParticipantImpl> impl);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  [[nodiscard]] Backend backend() const noexcept { return backend_; }
  [[nodiscard]] const EventCounters& events() const noexcept { return *counters_; }

  /// Creates a writer on `topic` (QoS from the table / XML profile, or options.qos). wrong_topic if T does not
  /// travel on `topic`. Allocates; blocks briefly on middleware locks; not thread-safe.
  template <class T>
  [[nodiscard]] Result<Writer<T>> create_writer(TopicId topic = topic_of_v<T>, const EndpointOptions& options = {}) {
    if (topic != topic_of_v<T>) return wrong_topic(topic);
    auto impl = impl_->create_writer(topic_spec(topic), options);
    if (!impl) return impl.error();
    return Writer<T>(std::move(impl).value());
  }

  /// Creates a reader on `topic`; on_data is called once per valid received sample (see Threading above).
  template <class T>
  [[nodiscard]] Result<Reader<T>> create_reader(TopicId topic, std::function<void(const T&)> on_data,
                                                const EndpointOptions& options = {}) {
    if (topic != topic_of_v<T>) return wrong_topic(topic);
    auto erased = [cb = std::move(on_data)](const void* p) { cb(*static_cast<const T*>(p)); };
    auto impl = impl_->create_reader(topic_spec(topic), options, std::move(erased));
    if (!impl) return impl.error();
    return Reader<T>(std::move(impl).value());
  }
  template <class T>
  [[nodiscard]] Result<Reader<T>> create_reader(std::function<void(const T&)> on_data) {
    return create_reader<T>(topic_of_v<T>, std::move(on_data));
  }

 private:
  [[nodiscard]] static Error wrong_topic(TopicId topic);

  Backend backend_;
  std::shared_ptr<EventCounters> counters_;
  std::unique_ptr<detail::ParticipantImpl> impl_;
};

/// Creates a participant on the chosen backend with the configuration applied first (see the top of this file).
/// Errors: backend_unavailable, invalid_argument (domain id), config_error, entity_creation_failed.
/// Allocates; blocks during middleware start-up (tens of ms); thread-safe.
[[nodiscard]] Result<std::unique_ptr<Participant>> make_participant(Backend backend, const ParticipantOptions& options);

/// Where the project's default configuration lives: $POINSOT_CONFIG_DIR when set; else, for an executable installed
/// in <prefix>/bin, <prefix>/etc/poinsot (/etc/poinsot when the prefix is /usr, as GNUInstallDirs puts it) when that
/// directory exists; else the source tree's config/ (build trees). The installed tree comes before the source tree
/// so that an installed binary never reads the checkout it was built from.
[[nodiscard]] std::string default_config_dir();

/// The project's default configuration file for a DDS backend (fastdds_profiles.xml or cyclonedds.xml in
/// default_config_dir()).
[[nodiscard]] std::string default_config_file(Backend backend);

}  // namespace poinsot::transport
