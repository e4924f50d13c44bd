// Raw ping-pong side on the Cyclone DDS 0.10 C API. The project's config/cyclonedds.xml is given to
// dds_create_domain() before the participant exists (so CYCLONEDDS_URI plays no part); endpoint QoS as the
// Cyclone backend applies to the request topic: reliable (max blocking 1 s), volatile, keep-last 100, unlimited
// resources.
#include <dds/dds.h>

#include <atomic>
#include <iostream>

#include "bus.hpp"
#include "cyclonedds_raw/raw_pingpong.h"

namespace poinsot::bench {
namespace {

class CycloneBus final : public RawBus {
 public:
  ~CycloneBus() override {
    // The participant first: it takes its readers (and their listener calls into this object) with it.
    if (participant_ > 0) dds_delete(participant_);
    if (domain_ > 0) dds_delete(domain_);
  }

  bool init(const BusOptions& o) {
    on_sample_ = o.on_sample;
    const std::string uri = "file://" + o.config_dir + "/cyclonedds.xml";
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(o.domain_id), uri.c_str());
    if (domain_ < 0) return fail("Cyclone DDS rejected configuration " + uri + ": " + dds_strretcode(domain_));
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(o.domain_id), nullptr, nullptr);
    if (participant_ < 0) {
      return fail(std::string("Cyclone DDS refused a participant: ") + dds_strretcode(participant_));
    }
    const dds_entity_t wt =
        dds_create_topic(participant_, &poinsot_bench_RawSample_desc, o.write_topic.c_str(), nullptr, nullptr);
    const dds_entity_t rt =
        dds_create_topic(participant_, &poinsot_bench_RawSample_desc, o.read_topic.c_str(), nullptr, nullptr);
    if (wt < 0 || rt < 0) return fail("Cyclone DDS refused a topic");
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 100);
    dds_qset_resource_limits(qos, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneBus::on_data_available);
    reader_ = dds_create_reader(participant_, rt, qos, listener);
    writer_ = dds_create_writer(participant_, wt, qos, nullptr);
    dds_delete_listener(listener);
    dds_delete_qos(qos);
    if (reader_ < 0 || writer_ < 0) return fail("Cyclone DDS refused the reader or the writer");
    return true;
  }

  bool write(std::uint32_t seq, const std::vector<std::uint8_t>& payload) override {
    poinsot_bench_RawSample s{};
    s.seq = seq;
    s.payload._length = static_cast<std::uint32_t>(payload.size());
    s.payload._maximum = s.payload._length;
    s.payload._buffer = const_cast<std::uint8_t*>(payload.data());  // only read by dds_write
    s.payload._release = false;
    if (const dds_return_t rc = dds_write(writer_, &s); rc != DDS_RETCODE_OK) {
      std::cerr << "bench_raw_pingpong: Cyclone write of sample " << seq << " failed: " << dds_strretcode(rc) << "\n";
      return false;
    }
    return true;
  }
  int writer_matched() const override {
    dds_publication_matched_status_t st{};
    return dds_get_publication_matched_status(writer_, &st) == DDS_RETCODE_OK ? static_cast<int>(st.current_count) : 0;
  }
  int reader_matched() const override {
    dds_subscription_matched_status_t st{};
    return dds_get_subscription_matched_status(reader_, &st) == DDS_RETCODE_OK ? static_cast<int>(st.current_count) : 0;
  }

 private:
  static void on_data_available(dds_entity_t reader, void* arg) {
    auto* self = static_cast<CycloneBus*>(arg);
    // Bounded: the reader holds at most its history; take (loaned: a null buffer) until it is empty.
    for (;;) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info[1];
      if (dds_take(reader, samples, info, 1, 1) <= 0) break;
      const auto* s = static_cast<const poinsot_bench_RawSample*>(samples[0]);
      if (info[0].valid_data) self->on_sample_(s->seq, s->payload._length);
      dds_return_loan(reader, samples, 1);
    }
  }
  static bool fail(const std::string& why) {
    std::cerr << "bench_raw_pingpong: " << why << "\n";
    return false;
  }
  OnSample on_sample_;
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t reader_ = 0;
  dds_entity_t writer_ = 0;
};

}  // namespace

std::unique_ptr<RawBus> make_cyclonedds_bus(const BusOptions& options) {
  auto bus = std::make_unique<CycloneBus>();
  if (!bus->init(options)) return nullptr;
  return bus;
}

}  // namespace poinsot::bench
