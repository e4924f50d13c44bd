#include <filesystem>
#include <string>
#include <utility>

#include "backend.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::transport {

SecurityOptions security_from_dir(const std::string& dir, const std::string& identity) {
  const std::filesystem::path d(dir);
  SecurityOptions s;
  s.identity_ca = (d / "identity_ca.pem").string();
  s.permissions_ca = (d / "permissions_ca.pem").string();
  s.governance = (d / "governance.p7s").string();
  s.identity_cert = (d / (identity + ".cert.pem")).string();
  s.private_key = (d / (identity + ".key.pem")).string();
  s.permissions = (d / (identity + ".permissions.p7s")).string();
  return s;
}

namespace detail {

Status check_security(const SecurityOptions& s) {
  if (!s.enabled()) return {};
  const std::pair<const char*, const std::string*> files[] = {
      {"identity_ca", &s.identity_ca},       {"identity_cert", &s.identity_cert}, {"private_key", &s.private_key},
      {"permissions_ca", &s.permissions_ca}, {"governance", &s.governance},       {"permissions", &s.permissions}};
  for (const auto& [what, path] : files) {
    if (path->empty()) {
      return Error(ErrorCode::invalid_argument, std::string("security: ") + what + " not set (all six files or none)");
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(*path, ec)) {
      return Error(ErrorCode::config_error, std::string("security: ") + what + " file not found: " + *path);
    }
  }
  return {};
}

std::string file_uri(const std::string& path, const char* scheme) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  return scheme + (ec ? path : abs.string());
}

}  // namespace detail
}  // namespace poinsot::transport
