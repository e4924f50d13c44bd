#include "cyclonedds_security.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <string>

#include "../src/backend.hpp"

namespace poinsot::transport::cyclonedds {
namespace {

// Debian installs the plugins in a private directory next to libddsc (.../libddsc0debian/), which Cyclone's
// default bare name "dds_security_auth" does not reach unless LD_LIBRARY_PATH says so. Look beside the libddsc this
// process actually loaded; fall back to the bare name (LD_LIBRARY_PATH, or a from-source install in the linker path).
std::string plugin(const char* name) {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&dds_create_participant), &info) != 0 && info.dli_fname != nullptr) {
    const std::filesystem::path dir = std::filesystem::path(info.dli_fname).parent_path();
    const std::string file = std::string("lib") + name + ".so";
    std::error_code ec;
    for (const auto& candidate : {dir / "libddsc0debian" / file, dir / file}) {
      if (std::filesystem::is_regular_file(candidate, ec)) return candidate.string();
    }
  }
  return name;
}

}  // namespace

void apply_security(const SecurityOptions& s, dds_qos_t* qos) {
  if (!s.enabled()) return;
  dds_qset_prop(qos, "dds.sec.auth.library.path", plugin("dds_security_auth").c_str());
  dds_qset_prop(qos, "dds.sec.auth.library.init", "init_authentication");
  dds_qset_prop(qos, "dds.sec.auth.library.finalize", "finalize_authentication");
  dds_qset_prop(qos, "dds.sec.crypto.library.path", plugin("dds_security_crypto").c_str());
  dds_qset_prop(qos, "dds.sec.crypto.library.init", "init_crypto");
  dds_qset_prop(qos, "dds.sec.crypto.library.finalize", "finalize_crypto");
  dds_qset_prop(qos, "dds.sec.access.library.path", plugin("dds_security_ac").c_str());
  dds_qset_prop(qos, "dds.sec.access.library.init", "init_access_control");
  dds_qset_prop(qos, "dds.sec.access.library.finalize", "finalize_access_control");
  dds_qset_prop(qos, "dds.sec.auth.identity_ca", detail::file_uri(s.identity_ca, "file:").c_str());
  dds_qset_prop(qos, "dds.sec.auth.identity_certificate", detail::file_uri(s.identity_cert, "file:").c_str());
  dds_qset_prop(qos, "dds.sec.auth.private_key", detail::file_uri(s.private_key, "file:").c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions_ca", detail::file_uri(s.permissions_ca, "file:").c_str());
  dds_qset_prop(qos, "dds.sec.access.governance", detail::file_uri(s.governance, "file:").c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions", detail::file_uri(s.permissions, "file:").c_str());
}

}  // namespace poinsot::transport::cyclonedds
