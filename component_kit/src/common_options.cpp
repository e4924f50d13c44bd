#include "poinsot/component/common_options.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace poinsot::component {

namespace fs = std::filesystem;

std::string config_dir() {
  return transport::default_config_dir();
}

YAML::Node load_component_config(int argc, char** argv, const std::string& default_name, CommonOptions& common) {
  std::string explicit_file;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--config" && i + 1 < argc) explicit_file = argv[i + 1];
    if (a.starts_with("--config=")) explicit_file = std::string(a.substr(9));
  }
  const std::string file = explicit_file.empty() ? (fs::path(config_dir()) / default_name).string() : explicit_file;
  common.config_file = file;
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    if (!explicit_file.empty()) throw std::runtime_error("configuration file not found: " + file);
    common.config_file.clear();
    return YAML::Node(YAML::NodeType::Map);
  }
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("cannot parse " + file + ": " + e.what());
  }
}

CLI::Validator bounded_name(std::size_t max_length) {
  return CLI::Validator(
      [max_length](std::string& v) -> std::string {
        if (v.empty() || v.size() > max_length) {
          return "'" + v + "' must have 1.." + std::to_string(max_length) + " characters";
        }
        return {};
      },
      "TEXT(1.." + std::to_string(max_length) + ")");
}

ParameterTable common_parameters(CommonOptions& common) {
  ParameterTable t("common");
  t.add("domain_id", "--domain", common.domain_id, "DDS domain id (0..232)", CLI::Range(0, 232))
      .add("transport", "--transport", common.transport,
           "fastdds | cyclonedds (default from file, then $POINSOT_TRANSPORT)",
           CLI::IsMember({"fastdds", "cyclonedds", "inproc", "fast", "cyclone"}))
      .add("dds_config_file", "--dds-config", common.dds_config_file,
           "vendor XML (default: the project's loopback-only config)")
      .add("instance", "--instance", common.instance, "instance name carried in heartbeats and events",
           bounded_name(transport::kMaxIdLength))
      .add("log_level", "--log-level", common.log_level, "trace | debug | info | warn | error",
           CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      .add("heartbeat_period_s", "--heartbeat-period", common.heartbeat_period_s, "heartbeat period [s]",
           CLI::Range(0.05, 60.0));
  return t;
}

ParameterTable security_parameters(CommonOptions& common) {
  ParameterTable t("security");
  transport::SecurityOptions& s = common.security;
  t.add("dir", "--security-dir", common.security_dir,
        "DDS Security credentials directory (as scripts/make-test-pki.sh makes it; default: security off)")
      .add("identity", "--security-identity", common.security_identity,
           "identity in --security-dir (default: the role)")
      .add("log_file", "--security-log", s.log_file, "Fast DDS security log file (refused handshakes)")
      .add("identity_ca", "", s.identity_ca, "CA of the identities we trust (PEM; overrides dir)")
      .add("identity_cert", "", s.identity_cert, "this participant's certificate (PEM; overrides dir)")
      .add("private_key", "", s.private_key, "its private key (PEM; overrides dir)")
      .add("permissions_ca", "", s.permissions_ca, "CA of governance and permissions (PEM; overrides dir)")
      .add("governance", "", s.governance, "signed governance document (.p7s; overrides dir)")
      .add("permissions", "", s.permissions, "signed permissions of this identity (.p7s; overrides dir)");
  return t;
}

void apply_transport_env(CommonOptions& common) {
  const char* env = std::getenv("POINSOT_TRANSPORT");  // NOLINT(concurrency-mt-unsafe): set-up code
  if (env != nullptr && *env != '\0') common.transport = env;
}

void add_config_flag(CLI::App& app, CommonOptions& common) {
  app.add_option("--config", common.config_file, "YAML configuration file (default: config/<component>.yaml)");
}

void setup_logging(const std::string& component, const std::string& level) {
  auto logger = spdlog::stderr_logger_mt(component);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(level));
  spdlog::flush_on(spdlog::level::info);
}

transport::Result<std::unique_ptr<transport::Participant>> make_participant(const CommonOptions& common,
                                                                            const std::string& component,
                                                                            transport::EventCallback on_event) {
  auto backend = transport::backend_from_string(common.transport);
  if (!backend) return backend.error();
  transport::ParticipantOptions po;
  po.domain_id = common.domain_id;
  po.name = "poinsot-" + component + "/" + common.instance;
  po.config_file = common.dds_config_file;
  po.on_event = std::move(on_event);
  po.security = security_options(common, component);
  if (po.security.enabled()) {
    spdlog::info("DDS Security: on (identity {}, permissions {}, governance {})", po.security.identity_cert,
                 po.security.permissions, po.security.governance);
  } else {
    spdlog::info("DDS Security: off");
  }
  return transport::make_participant(*backend, po);
}

transport::SecurityOptions security_options(const CommonOptions& common, const std::string& component) {
  transport::SecurityOptions s;
  if (!common.security_dir.empty()) {
    s = transport::security_from_dir(common.security_dir,
                                     common.security_identity.empty() ? component : common.security_identity);
  }
  const transport::SecurityOptions& e = common.security;
  for (auto [to, from] : {std::pair{&s.identity_ca, &e.identity_ca}, std::pair{&s.identity_cert, &e.identity_cert},
                          std::pair{&s.private_key, &e.private_key}, std::pair{&s.permissions_ca, &e.permissions_ca},
                          std::pair{&s.governance, &e.governance}, std::pair{&s.permissions, &e.permissions},
                          std::pair{&s.log_file, &e.log_file}}) {
    if (!from->empty()) *to = *from;
  }
  return s;
}

bool security_enabled(const CommonOptions& common) {
  return !common.security_dir.empty() || common.security.enabled();
}

int guarded_main(const char* name, int (*body)(int, char**), int argc, char** argv) noexcept {
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: fatal: %s\n", name, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: fatal: unknown exception\n", name);
  }
  return 1;
}

}  // namespace poinsot::component
