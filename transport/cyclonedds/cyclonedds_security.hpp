// DDS Security for the Cyclone DDS backend: the builtin plugins through participant QoS properties (Cyclone 0.10
// reads dds.sec.* properties at dds_create_participant, which leaves the loopback-only domain XML untouched).
#pragma once

#include <dds/dds.h>

#include "poinsot/transport/transport.hpp"

namespace poinsot::transport::cyclonedds {

/// Sets the dds.sec.* properties for `s` on a participant QoS; does nothing when security is off.
void apply_security(const SecurityOptions& s, dds_qos_t* qos);

}  // namespace poinsot::transport::cyclonedds
