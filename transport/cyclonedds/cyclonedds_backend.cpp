// Cyclone DDS 0.10 backend: the C API behind C++ ownership. The configuration is given explicitly to
// dds_create_domain() before the first participant of a domain exists (so an unset CYCLONEDDS_URI can never mean
// "multicast on every interface"); endpoint QoS comes from the topic table, because Cyclone's XML has no QoS.
#include <dds/dds.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "../src/backend.hpp"
#include "cyclonedds_security.hpp"
#include "mapping.hpp"

namespace poinsot::transport::detail {
namespace {

std::string retcode(dds_return_t rc) {
  return std::string(dds_strretcode(rc)) + " (" + std::to_string(rc) + ")";
}

std::string policy_name(std::uint32_t id) {
  switch (id) {
    case DDS_RELIABILITY_QOS_POLICY_ID:
      return "reliability";
    case DDS_DURABILITY_QOS_POLICY_ID:
      return "durability";
    case DDS_DEADLINE_QOS_POLICY_ID:
      return "deadline";
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return "liveliness";
    case DDS_OWNERSHIP_QOS_POLICY_ID:
      return "ownership";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID:
      return "destination_order";
    case DDS_PRESENTATION_QOS_POLICY_ID:
      return "presentation";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID:
      return "latency_budget";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID:
      return "data_representation";
    default:
      return "policy " + std::to_string(id);
  }
}

dds_duration_t to_dds(std::chrono::milliseconds ms) {
  return DDS_MSECS(ms.count());
}

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr make_qos(const QosSpec& q) {
  QosPtr qos(dds_create_qos());
  dds_qset_reliability(qos.get(),
                       q.reliability == Reliability::reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_SECS(1));
  dds_qset_durability(qos.get(), q.durability == Durability::transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                                             : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, q.history_depth);
  dds_qset_resource_limits(qos.get(), DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  // Cyclone keeps transient-local data for late joiners according to the durability-service history.
  dds_qset_durability_service(qos.get(), 0, DDS_HISTORY_KEEP_LAST, q.history_depth, DDS_LENGTH_UNLIMITED,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  if (q.deadline) dds_qset_deadline(qos.get(), to_dds(*q.deadline));
  if (q.liveliness_lease) dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, to_dds(*q.liveliness_lease));
  return qos;
}

// A domain created with our configuration, shared by the participants of this process on that domain id and
// deleted after the last of them.
class Domain {
 public:
  static Result<std::shared_ptr<Domain>> acquire(int id, const std::string& config_file) {
    static std::mutex m;
    static std::map<int, std::weak_ptr<Domain>> domains;
    std::lock_guard lock(m);
    if (auto d = domains[id].lock()) return d;
    dds_entity_t handle = 0;
    if (!config_file.empty()) {
      const std::string uri = "file://" + config_file;
      handle = dds_create_domain(static_cast<dds_domainid_t>(id), uri.c_str());
      if (handle < 0 && handle != DDS_RETCODE_PRECONDITION_NOT_MET) {  // PRECONDITION: exists, created elsewhere
        return Error(ErrorCode::config_error, "Cyclone DDS rejected configuration " + uri + ": " + retcode(handle));
      }
    }
    auto d = std::shared_ptr<Domain>(new Domain(handle > 0 ? handle : 0));
    domains[id] = d;
    return d;
  }
  ~Domain() {
    if (handle_ > 0) dds_delete(handle_);
  }
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

 private:
  explicit Domain(dds_entity_t h) : handle_(h) {}
  dds_entity_t handle_;
};

struct Core {
  std::shared_ptr<Domain> domain;  // declared first: outlives the participant
  std::shared_ptr<EventSink> sink;
  dds_entity_t participant = 0;
  std::mutex mutex;
  std::map<std::string, dds_entity_t, std::less<>> topics;

  ~Core() {
    if (participant > 0) dds_delete(participant);
  }

  Result<dds_entity_t> topic(const TopicSpec& spec, const dds_topic_descriptor_t* desc) {
    std::lock_guard lock(mutex);
    if (auto it = topics.find(spec.topic_name); it != topics.end()) return it->second;
    dds_entity_t t = dds_create_topic(participant, desc, std::string(spec.topic_name).c_str(), nullptr, nullptr);
    if (t < 0) {
      return Error(ErrorCode::entity_creation_failed,
                   "Cyclone DDS refused topic " + std::string(spec.topic_name) + ": " + retcode(t));
    }
    topics.emplace(std::string(spec.topic_name), t);
    return t;
  }
};

// Listener context of one endpoint; the C callbacks get it as their argument.
struct EndpointContext {
  std::shared_ptr<EventSink> sink;
  TopicId topic = TopicId::heartbeat;  // always set by the endpoint's creator
  ErasedCallback callback;
  void (*take_all)(EndpointContext&, dds_entity_t) = nullptr;
  std::mutex mutex;  // held during a data callback, so stop() waits for a running one
  bool alive = true;

  void emit(EventKind k, std::int32_t total, std::int32_t change, std::string detail = {}) {
    sink->emit({k, topic, total, change, std::move(detail)});
  }
};

EndpointContext& ctx(void* arg) {
  return *static_cast<EndpointContext*>(arg);
}

template <class Domain_>
void take_all(EndpointContext& c, dds_entity_t reader) {
  using Wire = typename cyclonedds::Vendor<Domain_>::Wire;
  void* samples[1] = {nullptr};
  dds_sample_info_t info[1];
  while (c.alive) {
    const dds_return_t n = dds_take(reader, samples, info, 1, 1);  // loaned from Cyclone, returned below
    if (n <= 0) break;
    if (info[0].valid_data) {
      Domain_ msg;
      if (Status s = cyclonedds::from_wire(*static_cast<const Wire*>(samples[0]), msg); !s) {
        c.emit(received_failure_kind(msg), 0, 1, s.error().message());
      } else {
        invoke_user_callback(c.callback, &msg, *c.sink, c.topic);
      }
    }
    dds_return_loan(reader, samples, n);
  }
}

extern "C" {
static void on_data_available(dds_entity_t reader, void* arg) {
  EndpointContext& c = ctx(arg);
  std::lock_guard lock(c.mutex);
  if (c.alive && c.take_all != nullptr) c.take_all(c, reader);
}
static void on_publication_matched(dds_entity_t, const dds_publication_matched_status_t s, void* arg) {
  ctx(arg).emit(EventKind::publication_matched, static_cast<std::int32_t>(s.total_count), s.current_count_change);
}
static void on_subscription_matched(dds_entity_t, const dds_subscription_matched_status_t s, void* arg) {
  ctx(arg).emit(EventKind::subscription_matched, static_cast<std::int32_t>(s.total_count), s.current_count_change);
}
static void on_offered_incompatible_qos(dds_entity_t, const dds_offered_incompatible_qos_status_t s, void* arg) {
  ctx(arg).emit(EventKind::offered_incompatible_qos, static_cast<std::int32_t>(s.total_count), s.total_count_change,
                policy_name(s.last_policy_id));
}
static void on_requested_incompatible_qos(dds_entity_t, const dds_requested_incompatible_qos_status_t s, void* arg) {
  ctx(arg).emit(EventKind::requested_incompatible_qos, static_cast<std::int32_t>(s.total_count), s.total_count_change,
                policy_name(s.last_policy_id));
}
static void on_offered_deadline_missed(dds_entity_t, const dds_offered_deadline_missed_status_t s, void* arg) {
  ctx(arg).emit(EventKind::offered_deadline_missed, static_cast<std::int32_t>(s.total_count), s.total_count_change);
}
static void on_requested_deadline_missed(dds_entity_t, const dds_requested_deadline_missed_status_t s, void* arg) {
  ctx(arg).emit(EventKind::requested_deadline_missed, static_cast<std::int32_t>(s.total_count), s.total_count_change);
}
static void on_liveliness_lost(dds_entity_t, const dds_liveliness_lost_status_t s, void* arg) {
  ctx(arg).emit(EventKind::liveliness_lost, static_cast<std::int32_t>(s.total_count), s.total_count_change);
}
static void on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t s, void* arg) {
  ctx(arg).emit(EventKind::liveliness_changed, static_cast<std::int32_t>(s.alive_count),
                s.alive_count_change + s.not_alive_count_change,
                "alive " + std::to_string(s.alive_count) + ", not alive " + std::to_string(s.not_alive_count));
}
static void on_sample_lost(dds_entity_t, const dds_sample_lost_status_t s, void* arg) {
  ctx(arg).emit(EventKind::sample_lost, static_cast<std::int32_t>(s.total_count), s.total_count_change);
}
static void on_sample_rejected(dds_entity_t, const dds_sample_rejected_status_t s, void* arg) {
  ctx(arg).emit(EventKind::sample_rejected, static_cast<std::int32_t>(s.total_count), s.total_count_change);
}
}

struct ListenerDeleter {
  void operator()(dds_listener_t* l) const { dds_delete_listener(l); }
};
using ListenerPtr = std::unique_ptr<dds_listener_t, ListenerDeleter>;

ListenerPtr writer_listener(EndpointContext* c) {
  ListenerPtr l(dds_create_listener(c));
  dds_lset_publication_matched(l.get(), on_publication_matched);
  dds_lset_offered_incompatible_qos(l.get(), on_offered_incompatible_qos);
  dds_lset_offered_deadline_missed(l.get(), on_offered_deadline_missed);
  dds_lset_liveliness_lost(l.get(), on_liveliness_lost);
  return l;
}

ListenerPtr reader_listener(EndpointContext* c) {
  ListenerPtr l(dds_create_listener(c));
  dds_lset_data_available(l.get(), on_data_available);
  dds_lset_subscription_matched(l.get(), on_subscription_matched);
  dds_lset_requested_incompatible_qos(l.get(), on_requested_incompatible_qos);
  dds_lset_requested_deadline_missed(l.get(), on_requested_deadline_missed);
  dds_lset_liveliness_changed(l.get(), on_liveliness_changed);
  dds_lset_sample_lost(l.get(), on_sample_lost);
  dds_lset_sample_rejected(l.get(), on_sample_rejected);
  return l;
}

// A wire sample built from a domain message, with what its sequences point into (Vendor::Storage).
template <class Domain_>
struct OutgoingSample {
  using V = cyclonedds::Vendor<Domain_>;
  typename V::Wire wire{};
  typename V::Storage storage{};
  explicit OutgoingSample(const Domain_& msg) {
    if constexpr (std::is_same_v<typename V::Storage, cyclonedds::NoStorage>) {
      cyclonedds::to_wire(msg, wire);
    } else {
      cyclonedds::to_wire(msg, wire, storage);
    }
  }
};

template <class Domain_>
class CycloneWriter final : public WriterImpl {
 public:
  CycloneWriter(std::shared_ptr<Core> core, dds_entity_t w, std::unique_ptr<EndpointContext> c)
      : core_(std::move(core)), writer_(w), ctx_(std::move(c)) {}
  ~CycloneWriter() override { dds_delete(writer_); }  // waits for running listener callbacks
  Status write(const void* msg) override {
    const OutgoingSample<Domain_> out(*static_cast<const Domain_*>(msg));
    const dds_return_t rc = dds_write(writer_, &out.wire);
    if (rc < 0) return Error(ErrorCode::write_failed, "Cyclone DDS dds_write: " + retcode(rc));
    return {};
  }
  // Unregistering needs the key fields only, but the wire sample is built whole (simplest, and rare).
  Status unregister_instance(const void* msg) override {
    const OutgoingSample<Domain_> out(*static_cast<const Domain_*>(msg));
    const dds_return_t rc = dds_unregister_instance(writer_, &out.wire);
    if (rc < 0) return Error(ErrorCode::write_failed, "Cyclone DDS dds_unregister_instance: " + retcode(rc));
    return {};
  }
  // Cyclone 0.10 has no per-instance acknowledgement query, and dds_wait_for_acks (every sample of the writer) is
  // never satisfied while a reader stays matched, even idle (measured: retirement never happened). So: unknown,
  // and the caller's policy decides (the planner retires at once, which Cyclone handles correctly; the cost is that
  // a reader lagging more than the planner's retention behind can miss the oldest answers: docs/transport.md).
  Acknowledgement acknowledgement(const void* /*msg*/) override { return Acknowledgement::unknown; }
  int matched_count() const override {
    dds_publication_matched_status_t s{};
    return dds_get_publication_matched_status(writer_, &s) == DDS_RETCODE_OK ? static_cast<int>(s.current_count) : 0;
  }

 private:
  std::shared_ptr<Core> core_;
  dds_entity_t writer_;
  std::unique_ptr<EndpointContext> ctx_;
};

template <class Domain_>
class CycloneReader final : public ReaderImpl {
 public:
  CycloneReader(std::shared_ptr<Core> core, dds_entity_t r, std::unique_ptr<EndpointContext> c)
      : core_(std::move(core)), reader_(r), ctx_(std::move(c)) {}
  ~CycloneReader() override {
    {
      std::lock_guard lock(ctx_->mutex);
      ctx_->alive = false;
    }
    dds_delete(reader_);
  }
  int matched_count() const override {
    dds_subscription_matched_status_t s{};
    return dds_get_subscription_matched_status(reader_, &s) == DDS_RETCODE_OK ? static_cast<int>(s.current_count) : 0;
  }
  // dds_lookup_instance answers from the domain's key map, which knows every key any entity of this process holds
  // (a writer's history too); whether this reader has the instance is what reading it says (PRECONDITION_NOT_MET:
  // not in this reader). Only already-read samples are asked for, so nothing changes state (the listener takes
  // every sample on arrival anyway).
  bool holds_instance(const void* msg) const override {
    const OutgoingSample<Domain_> key(*static_cast<const Domain_*>(msg));
    const dds_instance_handle_t ih = dds_lookup_instance(reader_, &key.wire);
    if (ih == DDS_HANDLE_NIL) return false;
    void* samples[1] = {nullptr};  // loaned by Cyclone when n > 0
    dds_sample_info_t info[1];
    const dds_return_t n = dds_read_instance_mask(reader_, samples, info, 1, 1, ih, DDS_READ_SAMPLE_STATE);
    if (n > 0) dds_return_loan(reader_, samples, n);
    return n >= 0;
  }

 private:
  std::shared_ptr<Core> core_;
  dds_entity_t reader_;
  std::unique_ptr<EndpointContext> ctx_;
};

// make_writer<T> / make_reader<T> are called by TypedParticipant for the topic's message type; the type picks its
// vendor types (Vendor<T> in mapping.hpp).
class CycloneParticipant final : public TypedParticipant<CycloneParticipant> {
 public:
  explicit CycloneParticipant(std::shared_ptr<Core> core) : core_(std::move(core)) {}

  template <class Domain_>
  Result<std::unique_ptr<WriterImpl>> make_writer(const TopicSpec& spec, const EndpointOptions& options) {
    auto t = core_->topic(spec, cyclonedds::Vendor<Domain_>::descriptor());
    if (!t) return t.error();
    auto c = std::make_unique<EndpointContext>();
    c->sink = core_->sink;
    c->topic = spec.id;
    QosPtr qos = make_qos(options.qos.value_or(spec.qos));
    ListenerPtr l = writer_listener(c.get());
    const dds_entity_t w = dds_create_writer(core_->participant, *t, qos.get(), l.get());
    if (w < 0) {
      return Error(ErrorCode::entity_creation_failed,
                   "Cyclone DDS refused a writer on " + std::string(spec.topic_name) + ": " + retcode(w));
    }
    return std::unique_ptr<WriterImpl>(std::make_unique<CycloneWriter<Domain_>>(core_, w, std::move(c)));
  }

  template <class Domain_>
  Result<std::unique_ptr<ReaderImpl>> make_reader(const TopicSpec& spec, const EndpointOptions& options,
                                                  ErasedCallback cb) {
    auto t = core_->topic(spec, cyclonedds::Vendor<Domain_>::descriptor());
    if (!t) return t.error();
    auto c = std::make_unique<EndpointContext>();
    c->sink = core_->sink;
    c->topic = spec.id;
    c->callback = std::move(cb);
    c->take_all = &take_all<Domain_>;
    QosPtr qos = make_qos(options.qos.value_or(spec.qos));
    ListenerPtr l = reader_listener(c.get());
    const dds_entity_t r = dds_create_reader(core_->participant, *t, qos.get(), l.get());
    if (r < 0) {
      return Error(ErrorCode::entity_creation_failed,
                   "Cyclone DDS refused a reader on " + std::string(spec.topic_name) + ": " + retcode(r));
    }
    return std::unique_ptr<ReaderImpl>(std::make_unique<CycloneReader<Domain_>>(core_, r, std::move(c)));
  }

 private:
  std::shared_ptr<Core> core_;
};

}  // namespace

ImplResult make_cyclonedds_participant(const ParticipantOptions& options, std::shared_ptr<EventSink> sink) {
  auto domain = Domain::acquire(options.domain_id, resolve_config_file(Backend::cyclonedds, options));
  if (!domain) return domain.error();
  auto core = std::make_shared<Core>();
  core->domain = std::move(domain).value();
  core->sink = std::move(sink);
  QosPtr qos(dds_create_qos());
  dds_qset_entity_name(qos.get(), options.name.c_str());
  cyclonedds::apply_security(options.security, qos.get());
  core->participant = dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), qos.get(), nullptr);
  if (core->participant < 0) {
    const dds_entity_t rc = core->participant;
    core->participant = 0;
    return Error(ErrorCode::entity_creation_failed, "Cyclone DDS refused a participant on domain " +
                                                        std::to_string(options.domain_id) + ": " + retcode(rc));
  }
  return std::unique_ptr<ParticipantImpl>(std::make_unique<CycloneParticipant>(std::move(core)));
}

}  // namespace poinsot::transport::detail
