// Domain message <-> Cyclone DDS C type (idlc from idl/poinsot.idl), written once, used by the backend and
// unit-tested in both directions.
//
// Bounded strings are fixed char arrays in Cyclone's C mapping: to_wire() requires a validated message (it copies
// at most the bound and always terminates). from_wire() rejects unknown enum values and schema versions with
// invalid_value. Both allocate (strings, vectors); thread-safe on distinct objects.
#pragma once

#include <vector>

#include "cyclonedds_types/poinsot.h"  // generated into the build tree by idlc
#include "poinsot/transport/messages.hpp"

namespace poinsot::transport::cyclonedds {

/// What a message without sequences needs besides its wire sample while it is written: nothing.
struct NoStorage {};

/// The generated C type and topic descriptor of each topic's message, for the backend's generic code (idlc names
/// them after the IDL struct, which the domain struct shares), and `Storage`: what the wire sample's sequences point
/// into while it is written (to_wire takes it as a third argument when it is not NoStorage).
template <class T>
struct Vendor;
#define POINSOT_CYCLONE_VENDOR(Name, StorageType)                                                 \
  template <>                                                                                     \
  struct Vendor<Name> {                                                                           \
    using Wire = poinsot_##Name;                                                                  \
    using Storage = StorageType;                                                                  \
    static const dds_topic_descriptor_t* descriptor() noexcept { return &poinsot_##Name##_desc; } \
  }
POINSOT_CYCLONE_VENDOR(ManeuverRequest, NoStorage);
POINSOT_CYCLONE_VENDOR(ManeuverStatus, NoStorage);
POINSOT_CYCLONE_VENDOR(ReferenceProfile, std::vector<poinsot_ProfileSample>);
POINSOT_CYCLONE_VENDOR(AttitudeTelemetry, NoStorage);
POINSOT_CYCLONE_VENDOR(Heartbeat, NoStorage);
POINSOT_CYCLONE_VENDOR(ManeuverCommand, NoStorage);
POINSOT_CYCLONE_VENDOR(ClockTick, NoStorage);
POINSOT_CYCLONE_VENDOR(EventReport, NoStorage);
#undef POINSOT_CYCLONE_VENDOR

void to_wire(const ManeuverRequest& in, poinsot_ManeuverRequest& out);
void to_wire(const ManeuverStatus& in, poinsot_ManeuverStatus& out);
/// out.samples points into `storage` (not owned: _release = false); keep storage alive while `out` is used.
void to_wire(const ReferenceProfile& in, poinsot_ReferenceProfile& out, std::vector<poinsot_ProfileSample>& storage);
void to_wire(const AttitudeTelemetry& in, poinsot_AttitudeTelemetry& out);
void to_wire(const Heartbeat& in, poinsot_Heartbeat& out);
void to_wire(const ManeuverCommand& in, poinsot_ManeuverCommand& out);
void to_wire(const ClockTick& in, poinsot_ClockTick& out);
void to_wire(const EventReport& in, poinsot_EventReport& out);

[[nodiscard]] Status from_wire(const poinsot_ManeuverRequest& in, ManeuverRequest& out);
[[nodiscard]] Status from_wire(const poinsot_ManeuverStatus& in, ManeuverStatus& out);
[[nodiscard]] Status from_wire(const poinsot_ReferenceProfile& in, ReferenceProfile& out);
[[nodiscard]] Status from_wire(const poinsot_AttitudeTelemetry& in, AttitudeTelemetry& out);
[[nodiscard]] Status from_wire(const poinsot_Heartbeat& in, Heartbeat& out);
[[nodiscard]] Status from_wire(const poinsot_ManeuverCommand& in, ManeuverCommand& out);
[[nodiscard]] Status from_wire(const poinsot_ClockTick& in, ClockTick& out);
[[nodiscard]] Status from_wire(const poinsot_EventReport& in, EventReport& out);

}  // namespace poinsot::transport::cyclonedds
