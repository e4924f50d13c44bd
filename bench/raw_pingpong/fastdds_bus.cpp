// Raw ping-pong side on the Fast DDS 2.9 DDS API. The project's profiles file is loaded before the participant is
// created (a profile loaded later is ignored), and the participant uses its loopback-only "poinsot_participant"
// profile; both endpoints use the request topic's profiles (reliable, volatile, keep-last 100, data sharing off,
// heartbeat 100 ms), so the raw path differs from the request path only by poinsot::transport and the planner.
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

#include <atomic>
#include <iostream>
#include <mutex>

#include "bus.hpp"
#include "fastdds_raw/raw_pingpongPubSubTypes.h"
#include "fastdds_types/poinsotPubSubTypes.h"

namespace poinsot::bench {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr const char* kParticipantProfile = "poinsot_participant";
constexpr const char* kWriterProfile = "poinsot.maneuver_request.writer";
constexpr const char* kReaderProfile = "poinsot.maneuver_request.reader";

class MatchCounter final : public dds::DataWriterListener {
 public:
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    current.store(s.current_count);
  }
  std::atomic<int> current{0};
};

class SampleListener final : public dds::DataReaderListener {
 public:
  explicit SampleListener(OnSample cb) : cb_(std::move(cb)) {}
  void on_data_available(dds::DataReader* reader) override {
    // A local sample: with two transports (SHM, UDP) the listener may be entered from more than one thread.
    poinsot_bench::RawSample sample;
    dds::SampleInfo info;
    // Bounded: a reader's queue holds at most its history; take until it is empty.
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) cb_(sample.seq(), sample.payload().size());
    }
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    current.store(s.current_count);
  }
  std::atomic<int> current{0};

 private:
  OnSample cb_;
};

class FastBus final : public RawBus {
 public:
  ~FastBus() override {
    if (participant_ == nullptr) return;
    // Deleting everything (never a kill) is what removes this process's Fast DDS files from /dev/shm.
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  bool init(const BusOptions& o) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    const std::string file = o.config_dir + "/fastdds_profiles.xml";
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
      return fail("Fast DDS could not load " + file);
    }
    dds::DomainParticipantQos pqos;
    if (factory->get_participant_qos_from_profile(kParticipantProfile, pqos) != ReturnCode_t::RETCODE_OK) {
      return fail(file + " has no participant profile " + kParticipantProfile);
    }
    pqos.name("bench_raw_pingpong");
    participant_ =
        factory->create_participant(static_cast<dds::DomainId_t>(o.domain_id), pqos, nullptr, dds::StatusMask::none());
    if (participant_ == nullptr) return fail("Fast DDS refused a participant on domain " + std::to_string(o.domain_id));
    dds::TypeSupport type(new poinsot_bench::RawSamplePubSubType());
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) return fail("Fast DDS refused the type");
    dds::Topic* wt = participant_->create_topic(o.write_topic, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    dds::Topic* rt = participant_->create_topic(o.read_topic, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    dds::Publisher* pub = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::Subscriber* sub = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (wt == nullptr || rt == nullptr || pub == nullptr || sub == nullptr) {
      return fail("Fast DDS refused a topic, publisher or subscriber");
    }
    dds::DataWriterQos wqos;
    dds::DataReaderQos rqos;
    if (pub->get_datawriter_qos_from_profile(kWriterProfile, wqos) != ReturnCode_t::RETCODE_OK ||
        sub->get_datareader_qos_from_profile(kReaderProfile, rqos) != ReturnCode_t::RETCODE_OK) {
      return fail(file + " lacks the profiles " + kWriterProfile + " / " + kReaderProfile);
    }
    reader_listener_ = std::make_unique<SampleListener>(o.on_sample);
    reader_ = sub->create_datareader(rt, rqos, reader_listener_.get(), dds::StatusMask::all());
    writer_ = pub->create_datawriter(wt, wqos, &writer_listener_, dds::StatusMask::all());
    if (reader_ == nullptr || writer_ == nullptr) return fail("Fast DDS refused the reader or the writer");
    return true;
  }

  bool write(std::uint32_t seq, const std::vector<std::uint8_t>& payload) override {
    std::lock_guard lock(out_mutex_);  // the pong side writes from listener threads
    out_.seq(seq);
    out_.payload() = payload;      // same length every time: no reallocation after the first copy
    if (!writer_->write(&out_)) {  // the bool overload: false when the sample was not accepted
      std::cerr << "bench_raw_pingpong: Fast DDS write of sample " << seq << " failed\n";
      return false;
    }
    return true;
  }
  int writer_matched() const override { return writer_listener_.current.load(); }
  int reader_matched() const override { return reader_listener_->current.load(); }

 private:
  static bool fail(const std::string& why) {
    std::cerr << "bench_raw_pingpong: " << why << "\n";
    return false;
  }
  dds::DomainParticipant* participant_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  MatchCounter writer_listener_;
  std::unique_ptr<SampleListener> reader_listener_;
  std::mutex out_mutex_;
  poinsot_bench::RawSample out_;
};

}  // namespace

std::unique_ptr<RawBus> make_fastdds_bus(const BusOptions& options) {
  auto bus = std::make_unique<FastBus>();
  if (!bus->init(options)) return nullptr;
  return bus;
}

std::size_t maneuver_request_wire_bytes() {
  // The sequential requests of run_bus_bench.sh: ids "seq-<n>", requester "poinsot-request-<pid>", method "auto".
  poinsot::ManeuverRequest r;
  r.schema_version(1);
  r.spacecraft_id() = "sc-1";
  r.request_id() = "seq-10";
  r.requester() = "poinsot-request-123456";
  r.method() = "auto";
  r.T_s(60.0);
  poinsot::ManeuverRequestPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&r)());
  if (!type.serialize(&r, &payload)) return 0;
  return payload.length;
}

std::size_t raw_sample_wire_bytes(std::size_t payload_length) {
  poinsot_bench::RawSample s;
  s.payload().assign(payload_length, 0);
  poinsot_bench::RawSamplePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&s)());
  if (!type.serialize(&s, &payload)) return 0;
  return payload.length;
}

}  // namespace poinsot::bench
