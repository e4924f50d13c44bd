// Domain message <-> Fast DDS generated type (fastddsgen from idl/poinsot.idl), written once, used by the backend
// and unit-tested in both directions.
//
// to_wire() assumes the message passed validate(): fixed_string would silently truncate an over-long string.
// from_wire() checks what the wire can carry but the domain cannot (unknown enum values, schema_version) and
// returns invalid_value for such a sample. Both allocate (strings, sample vector); thread-safe on distinct objects.
#pragma once

#include "fastdds_types/poinsot.h"  // generated into the build tree
#include "fastdds_types/poinsotPubSubTypes.h"
#include "poinsot/transport/messages.hpp"

namespace poinsot::transport::fastdds {

/// The generated type and type support of each topic's message, for the backend's generic code. fastddsgen names
/// them after the IDL struct, which the domain struct shares.
template <class T>
struct Vendor;
#define POINSOT_FASTDDS_VENDOR(Name)            \
  template <>                                   \
  struct Vendor<Name> {                         \
    using Wire = ::poinsot::Name;               \
    using PubSub = ::poinsot::Name##PubSubType; \
  }
POINSOT_FASTDDS_VENDOR(ManeuverRequest);
POINSOT_FASTDDS_VENDOR(ManeuverStatus);
POINSOT_FASTDDS_VENDOR(ReferenceProfile);
POINSOT_FASTDDS_VENDOR(AttitudeTelemetry);
POINSOT_FASTDDS_VENDOR(Heartbeat);
POINSOT_FASTDDS_VENDOR(ManeuverCommand);
POINSOT_FASTDDS_VENDOR(ClockTick);
POINSOT_FASTDDS_VENDOR(EventReport);
#undef POINSOT_FASTDDS_VENDOR

void to_wire(const ManeuverRequest& in, ::poinsot::ManeuverRequest& out);
void to_wire(const ManeuverStatus& in, ::poinsot::ManeuverStatus& out);
void to_wire(const ReferenceProfile& in, ::poinsot::ReferenceProfile& out);
void to_wire(const AttitudeTelemetry& in, ::poinsot::AttitudeTelemetry& out);
void to_wire(const Heartbeat& in, ::poinsot::Heartbeat& out);
void to_wire(const ManeuverCommand& in, ::poinsot::ManeuverCommand& out);
void to_wire(const ClockTick& in, ::poinsot::ClockTick& out);
void to_wire(const EventReport& in, ::poinsot::EventReport& out);

[[nodiscard]] Status from_wire(const ::poinsot::ManeuverRequest& in, ManeuverRequest& out);
[[nodiscard]] Status from_wire(const ::poinsot::ManeuverStatus& in, ManeuverStatus& out);
[[nodiscard]] Status from_wire(const ::poinsot::ReferenceProfile& in, ReferenceProfile& out);
[[nodiscard]] Status from_wire(const ::poinsot::AttitudeTelemetry& in, AttitudeTelemetry& out);
[[nodiscard]] Status from_wire(const ::poinsot::Heartbeat& in, Heartbeat& out);
[[nodiscard]] Status from_wire(const ::poinsot::ManeuverCommand& in, ManeuverCommand& out);
[[nodiscard]] Status from_wire(const ::poinsot::ClockTick& in, ClockTick& out);
[[nodiscard]] Status from_wire(const ::poinsot::EventReport& in, EventReport& out);

}  // namespace poinsot::transport::fastdds
