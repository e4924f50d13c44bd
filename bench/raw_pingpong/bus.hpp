// One side of a raw ping-pong: a writer on one topic and a reader on the other, straight on a vendor's API
// (fastdds_bus.cpp, cyclonedds_bus.cpp), with the project's loopback-only configuration loaded before the participant.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace poinsot::bench {

/// Called on a middleware thread for every valid sample received: be quick.
using OnSample = std::function<void(std::uint32_t seq, std::size_t payload_length)>;

struct BusOptions {
  int domain_id = 0;
  std::string config_dir;   ///< holds fastdds_profiles.xml and cyclonedds.xml
  std::string write_topic;  ///< e.g. "poinsot_bench/raw_ping"
  std::string read_topic;
  OnSample on_sample;
};

class RawBus {
 public:
  virtual ~RawBus() = default;
  /// Writes one sample; false (after printing why) when the vendor refused it.
  virtual bool write(std::uint32_t seq, const std::vector<std::uint8_t>& payload) = 0;
  virtual int writer_matched() const = 0;
  virtual int reader_matched() const = 0;
};

/// nullptr after printing the reason on stderr.
std::unique_ptr<RawBus> make_fastdds_bus(const BusOptions& options);
std::unique_ptr<RawBus> make_cyclonedds_bus(const BusOptions& options);

/// Serialized size in bytes (XCDR1, 4-byte encapsulation header included) of a representative
/// poinsot::ManeuverRequest as bench/run_bus_bench.sh sends it, by the project's Fast DDS type; 0 on failure.
std::size_t maneuver_request_wire_bytes();
/// Serialized size of a RawSample whose payload has `payload_length` octets (same encoding); 0 on failure.
std::size_t raw_sample_wire_bytes(std::size_t payload_length);

}  // namespace poinsot::bench
