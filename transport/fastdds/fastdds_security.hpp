// DDS Security for the Fast DDS backend: the builtin plugins switched on through participant properties (Fast DDS
// 2.9 has no other way short of an XML profile, and a profile would tie the files to one path per process).
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "poinsot/transport/transport.hpp"

namespace poinsot::transport::fastdds {

/// Adds the dds.sec.* properties for `s` to `qos`; does nothing when security is off.
void apply_security(const SecurityOptions& s, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace poinsot::transport::fastdds
