#include "fastdds_security.hpp"

#include <string>

#include "../src/backend.hpp"

namespace poinsot::transport::fastdds {

void apply_security(const SecurityOptions& s, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (!s.enabled()) return;
  auto& props = qos.properties().properties();
  const auto set = [&props](const std::string& name, const std::string& value) { props.emplace_back(name, value); };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", detail::file_uri(s.identity_ca, "file://"));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", detail::file_uri(s.identity_cert, "file://"));
  set("dds.sec.auth.builtin.PKI-DH.private_key", detail::file_uri(s.private_key, "file://"));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", detail::file_uri(s.permissions_ca, "file://"));
  set("dds.sec.access.builtin.Access-Permissions.governance", detail::file_uri(s.governance, "file://"));
  set("dds.sec.access.builtin.Access-Permissions.permissions", detail::file_uri(s.permissions, "file://"));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  if (!s.log_file.empty()) {
    // Fast DDS says nothing about a refused handshake at its default verbosity; its logging plugin is the only
    // place such events can surface, and only locally (distribute=false: no DDS log topic on the bus).
    set("dds.sec.log.plugin", "builtin.DDS_LogTopic");
    set("dds.sec.log.builtin.DDS_LogTopic.logging_level", "DEBUG_LEVEL");
    set("dds.sec.log.builtin.DDS_LogTopic.log_file", s.log_file);
    set("dds.sec.log.builtin.DDS_LogTopic.distribute", "false");
  }
}

}  // namespace poinsot::transport::fastdds
