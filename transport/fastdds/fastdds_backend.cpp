// Fast DDS 2.9 backend. Configuration is loaded before the participant is created (a profile copied before
// load_profiles() is silently ignored); endpoints take their QoS from the XML profile named in the topic table when
// it exists (so a user's XML can tune them), else from the table itself.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "../src/backend.hpp"
#include "fastdds_qos.hpp"
#include "fastdds_security.hpp"
#include "mapping.hpp"

namespace poinsot::transport::detail {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Fast DDS mixes signed and unsigned counters across its status structs; events carry int32.
template <class Total, class Change>
Event make_event(EventKind k, TopicId t, Total total, Change change, std::string detail = {}) {
  return {k, t, static_cast<std::int32_t>(total), static_cast<std::int32_t>(change), std::move(detail)};
}

constexpr const char* kParticipantProfile = "poinsot_participant";

std::string policy_name(dds::QosPolicyId_t id) {
  switch (id) {
    case dds::RELIABILITY_QOS_POLICY_ID:
      return "reliability";
    case dds::DURABILITY_QOS_POLICY_ID:
      return "durability";
    case dds::DEADLINE_QOS_POLICY_ID:
      return "deadline";
    case dds::LIVELINESS_QOS_POLICY_ID:
      return "liveliness";
    case dds::OWNERSHIP_QOS_POLICY_ID:
      return "ownership";
    case dds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "data_representation";
    default:
      return "policy " + std::to_string(static_cast<int>(id));
  }
}

// Loads each XML file once per process: Fast DDS refuses to load the same profile names twice.
Status load_config(const std::string& file) {
  static std::mutex m;
  static std::set<std::string> loaded;
  std::lock_guard lock(m);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->load_profiles() != ReturnCode_t::RETCODE_OK) {
    return Error(ErrorCode::config_error, "Fast DDS rejected FASTRTPS_DEFAULT_PROFILES_FILE / default profiles");
  }
  if (file.empty() || loaded.count(file) != 0) return {};
  if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    return Error(ErrorCode::config_error, "Fast DDS could not load profiles file '" + file + "'");
  }
  loaded.insert(file);
  return {};
}

// The middleware state of one participant; writers and readers share it, so it dies last.
struct Core {
  std::shared_ptr<EventSink> sink;
  dds::DomainParticipant* participant = nullptr;
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;
  std::mutex mutex;
  std::map<std::string, dds::Topic*, std::less<>> topics;

  ~Core() {
    if (participant == nullptr) return;
    participant->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }

  Result<dds::Topic*> topic(const TopicSpec& spec, const dds::TypeSupport& type) {
    std::lock_guard lock(mutex);
    if (auto it = topics.find(spec.topic_name); it != topics.end()) return it->second;
    if (participant->find_type(std::string(spec.type_name)).empty() &&
        type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
      return Error(ErrorCode::entity_creation_failed, "Fast DDS refused type " + std::string(spec.type_name));
    }
    dds::Topic* t =
        participant->create_topic(std::string(spec.topic_name), type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) {
      return Error(ErrorCode::entity_creation_failed, "Fast DDS refused topic " + std::string(spec.topic_name));
    }
    topics.emplace(std::string(spec.topic_name), t);
    return t;
  }
};

class WriterListener final : public dds::DataWriterListener {
 public:
  WriterListener(std::shared_ptr<EventSink> sink, TopicId topic) : sink_(std::move(sink)), topic_(topic) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    sink_->emit(make_event(EventKind::publication_matched, topic_, s.total_count, s.current_count_change, {}));
  }
  void on_offered_deadline_missed(dds::DataWriter*, const dds::OfferedDeadlineMissedStatus& s) override {
    sink_->emit(make_event(EventKind::offered_deadline_missed, topic_, s.total_count, s.total_count_change, {}));
  }
  void on_offered_incompatible_qos(dds::DataWriter*, const dds::OfferedIncompatibleQosStatus& s) override {
    sink_->emit(make_event(EventKind::offered_incompatible_qos, topic_, s.total_count, s.total_count_change,
                           policy_name(s.last_policy_id)));
  }
  void on_liveliness_lost(dds::DataWriter*, const dds::LivelinessLostStatus& s) override {
    sink_->emit(make_event(EventKind::liveliness_lost, topic_, s.total_count, s.total_count_change, {}));
  }

 private:
  std::shared_ptr<EventSink> sink_;
  TopicId topic_;
};

template <class Domain, class Wire>
class FastWriter final : public WriterImpl {
 public:
  FastWriter(std::shared_ptr<Core> core, dds::DataWriter* writer, std::unique_ptr<WriterListener> listener)
      : core_(std::move(core)),
        writer_(writer),
        listener_(std::move(listener)),
        volatile_(writer->get_qos().durability().kind == dds::VOLATILE_DURABILITY_QOS) {}
  ~FastWriter() override {
    writer_->set_listener(nullptr);
    core_->publisher->delete_datawriter(writer_);
  }
  Status write(const void* msg) override {
    Wire wire;
    fastdds::to_wire(*static_cast<const Domain*>(msg), wire);
    if (!writer_->write(&wire)) return Error(ErrorCode::write_failed, "Fast DDS DataWriter::write failed");
    return {};
  }
  Status unregister_instance(const void* msg) override {
    Wire wire;
    fastdds::to_wire(*static_cast<const Domain*>(msg), wire);
    // HANDLE_NIL: Fast DDS computes the instance from the key fields. Auto-dispose is on (the default lifecycle),
    // and once every reader acknowledged it the instance's samples leave the history.
    const ReturnCode_t rc = writer_->unregister_instance(&wire, dds::HANDLE_NIL);
    if (rc != ReturnCode_t::RETCODE_OK) {
      return Error(ErrorCode::write_failed,
                   "Fast DDS DataWriter::unregister_instance failed (code " + std::to_string(rc()) + ")");
    }
    return {};
  }
  Acknowledgement acknowledgement(const void* msg) override {
    if (volatile_) {
      // A volatile writer drops a sample from its history once every reader has acknowledged it, and 2.9's
      // per-instance query then reads the newest sample of an empty instance history (DataWriterHistory::
      // wait_for_acknowledgement_last_change: a segmentation fault, measured). So the whole writer instead:
      // everything written so far acknowledged implies this instance's newest sample is (conservative: pending
      // while any other sample is in flight). No matched reader: acknowledged.
      return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 0)) == ReturnCode_t::RETCODE_OK
                 ? Acknowledgement::acknowledged
                 : Acknowledgement::pending;
    }
    Wire wire;
    fastdds::to_wire(*static_cast<const Domain*>(msg), wire);
    // Zero wait: only asks. PRECONDITION_NOT_MET means the key is unknown to the writer: nothing to wait for.
    const ReturnCode_t rc =
        writer_->wait_for_acknowledgments(&wire, dds::HANDLE_NIL, eprosima::fastrtps::Duration_t(0, 0));
    return rc == ReturnCode_t::RETCODE_TIMEOUT ? Acknowledgement::pending : Acknowledgement::acknowledged;
  }
  int matched_count() const override {
    dds::PublicationMatchedStatus s;
    return writer_->get_publication_matched_status(s) == ReturnCode_t::RETCODE_OK ? s.current_count : 0;
  }

 private:
  std::shared_ptr<Core> core_;
  dds::DataWriter* writer_;
  std::unique_ptr<WriterListener> listener_;
  bool volatile_;
};

template <class Domain, class Wire>
class ReaderListener final : public dds::DataReaderListener {
 public:
  ReaderListener(std::shared_ptr<EventSink> sink, TopicId topic, ErasedCallback cb)
      : sink_(std::move(sink)), topic_(topic), callback_(std::move(cb)) {}

  void stop() {
    std::lock_guard lock(mutex_);
    alive_ = false;
  }
  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard lock(mutex_);
    Wire wire;
    dds::SampleInfo info;
    while (alive_ && reader->take_next_sample(&wire, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;  // dispose / unregister notifications carry no message
      Domain msg;
      if (Status s = fastdds::from_wire(wire, msg); !s) {
        sink_->emit(make_event(received_failure_kind(msg), topic_, 0, 1, s.error().message()));
        continue;
      }
      invoke_user_callback(callback_, &msg, *sink_, topic_);
    }
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    sink_->emit(make_event(EventKind::subscription_matched, topic_, s.total_count, s.current_count_change, {}));
  }
  void on_requested_deadline_missed(dds::DataReader*, const dds::RequestedDeadlineMissedStatus& s) override {
    sink_->emit(make_event(EventKind::requested_deadline_missed, topic_, s.total_count, s.total_count_change, {}));
  }
  void on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus& s) override {
    sink_->emit(make_event(
        EventKind::liveliness_changed, topic_, s.alive_count, s.alive_count_change + s.not_alive_count_change,
        "alive " + std::to_string(s.alive_count) + ", not alive " + std::to_string(s.not_alive_count)));
  }
  void on_sample_rejected(dds::DataReader*, const dds::SampleRejectedStatus& s) override {
    sink_->emit(make_event(EventKind::sample_rejected, topic_, static_cast<std::int32_t>(s.total_count),
                           static_cast<std::int32_t>(s.total_count_change), {}));
  }
  void on_requested_incompatible_qos(dds::DataReader*, const dds::RequestedIncompatibleQosStatus& s) override {
    sink_->emit(make_event(EventKind::requested_incompatible_qos, topic_, s.total_count, s.total_count_change,
                           policy_name(s.last_policy_id)));
  }
  void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& s) override {
    sink_->emit(make_event(EventKind::sample_lost, topic_, s.total_count, s.total_count_change, {}));
  }

 private:
  std::shared_ptr<EventSink> sink_;
  TopicId topic_;
  ErasedCallback callback_;
  std::mutex mutex_;  // held during callbacks, so stop() waits for a running one
  bool alive_ = true;
};

template <class Domain, class Wire>
class FastReader final : public ReaderImpl {
 public:
  FastReader(std::shared_ptr<Core> core, dds::DataReader* reader, std::unique_ptr<ReaderListener<Domain, Wire>> l)
      : core_(std::move(core)), reader_(reader), listener_(std::move(l)) {}
  ~FastReader() override {
    listener_->stop();
    reader_->set_listener(nullptr);
    core_->subscriber->delete_datareader(reader_);
  }
  int matched_count() const override {
    dds::SubscriptionMatchedStatus s;
    return reader_->get_subscription_matched_status(s) == ReturnCode_t::RETCODE_OK ? s.current_count : 0;
  }
  bool holds_instance(const void* msg) const override {
    Wire wire;
    fastdds::to_wire(*static_cast<const Domain*>(msg), wire);
    return reader_->lookup_instance(&wire) != dds::HANDLE_NIL;
  }

 private:
  std::shared_ptr<Core> core_;
  dds::DataReader* reader_;
  std::unique_ptr<ReaderListener<Domain, Wire>> listener_;
};

// make_writer<T> / make_reader<T> are called by TypedParticipant for the topic's message type; the type picks its
// vendor types (Vendor<T> in mapping.hpp).
class FastParticipant final : public TypedParticipant<FastParticipant> {
 public:
  explicit FastParticipant(std::shared_ptr<Core> core) : core_(std::move(core)) {}

  template <class Domain>
  Result<std::unique_ptr<WriterImpl>> make_writer(const TopicSpec& spec, const EndpointOptions& options) {
    using Wire = typename fastdds::Vendor<Domain>::Wire;
    auto t = core_->topic(spec, dds::TypeSupport(new typename fastdds::Vendor<Domain>::PubSub()));
    if (!t) return t.error();
    dds::DataWriterQos qos = fastdds::writer_qos(spec, options.qos, *core_->publisher);
    auto listener = std::make_unique<WriterListener>(core_->sink, spec.id);
    dds::DataWriter* w = core_->publisher->create_datawriter(*t, qos, listener.get(), dds::StatusMask::all());
    if (w == nullptr) {
      return Error(ErrorCode::entity_creation_failed, "Fast DDS refused a writer on " + std::string(spec.topic_name));
    }
    return std::unique_ptr<WriterImpl>(std::make_unique<FastWriter<Domain, Wire>>(core_, w, std::move(listener)));
  }

  template <class Domain>
  Result<std::unique_ptr<ReaderImpl>> make_reader(const TopicSpec& spec, const EndpointOptions& options,
                                                  ErasedCallback cb) {
    using Wire = typename fastdds::Vendor<Domain>::Wire;
    auto t = core_->topic(spec, dds::TypeSupport(new typename fastdds::Vendor<Domain>::PubSub()));
    if (!t) return t.error();
    dds::DataReaderQos qos = fastdds::reader_qos(spec, options.qos, *core_->subscriber);
    auto listener = std::make_unique<ReaderListener<Domain, Wire>>(core_->sink, spec.id, std::move(cb));
    dds::DataReader* r = core_->subscriber->create_datareader(*t, qos, listener.get(), dds::StatusMask::all());
    if (r == nullptr) {
      return Error(ErrorCode::entity_creation_failed, "Fast DDS refused a reader on " + std::string(spec.topic_name));
    }
    return std::unique_ptr<ReaderImpl>(std::make_unique<FastReader<Domain, Wire>>(core_, r, std::move(listener)));
  }

 private:
  std::shared_ptr<Core> core_;
};

}  // namespace

ImplResult make_fastdds_participant(const ParticipantOptions& options, std::shared_ptr<EventSink> sink) {
  const std::string file = resolve_config_file(Backend::fastdds, options);
  if (Status s = load_config(file); !s) return s.error();
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) != ReturnCode_t::RETCODE_OK) {
    if (file == default_config_file(Backend::fastdds)) {
      return Error(ErrorCode::config_error, file + " has no participant profile '" + kParticipantProfile + "'");
    }
    qos = factory->get_default_participant_qos();  // the user's file; its default profile applies
  }
  qos.name(options.name);
  fastdds::apply_security(options.security, qos);
  auto core = std::make_shared<Core>();
  core->sink = std::move(sink);
  core->participant = factory->create_participant(static_cast<dds::DomainId_t>(options.domain_id), qos, nullptr,
                                                  dds::StatusMask::none());
  if (core->participant == nullptr) {
    return Error(ErrorCode::entity_creation_failed,
                 "Fast DDS refused a participant on domain " + std::to_string(options.domain_id));
  }
  core->publisher = core->participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  core->subscriber = core->participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (core->publisher == nullptr || core->subscriber == nullptr) {
    return Error(ErrorCode::entity_creation_failed, "Fast DDS refused a publisher or subscriber");
  }
  return std::unique_ptr<ParticipantImpl>(std::make_unique<FastParticipant>(std::move(core)));
}

}  // namespace poinsot::transport::detail
