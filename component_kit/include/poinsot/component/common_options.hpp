// Options every component shares, and the order in which they are decided:
//   built-in default < config/<component>.yaml (or --config FILE) < POINSOT_TRANSPORT (transport only) < flags.
// The environment variable sits below the flags so that test harnesses can switch a whole process tree's vendor
// while an explicit --transport still wins.
//
// Contract: set-up code only (allocates, reads files and the environment; not thread-safe).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "poinsot/component/parameters.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::component {

struct CommonOptions {
  std::string config_file;  ///< the component's YAML file (resolved by load_component_config)
  int domain_id = 0;
  std::string transport = "fastdds";
  std::string dds_config_file;  ///< vendor XML; empty = the project's loopback-only config/*.xml
  std::string instance = "default";
  std::string log_level = "info";
  double heartbeat_period_s = 1.0;
  /// DDS Security (docs/security.md); all empty = off. security_dir + security_identity (default: the component's
  /// role) name files laid out as scripts/make-test-pki.sh makes them; the explicit paths in `security` win over
  /// those, one by one (for credentials kept elsewhere).
  std::string security_dir;
  std::string security_identity;
  transport::SecurityOptions security;
};

/// Where the project's default configuration files live (the component YAML and the vendor XML alike):
/// transport::default_config_dir(), so that a component and its transport always read the same directory.
[[nodiscard]] std::string config_dir();

/// Loads the YAML file named by `--config FILE` in argv (pre-scanned, so flags can override it), else
/// config_dir()/<default_name>. A missing default file gives an empty node; a missing explicit file or a parse
/// error throws std::runtime_error with the reason.
[[nodiscard]] YAML::Node load_component_config(int argc, char** argv, const std::string& default_name,
                                               CommonOptions& common);

/// The `common:` section (domain_id, transport, dds_config_file, instance, log_level, heartbeat_period_s) and its
/// flags (--domain, --transport, --dds-config, --instance, --log-level, --heartbeat-period), bound to `common`.
[[nodiscard]] ParameterTable common_parameters(CommonOptions& common);
/// The `security:` section (dir, identity, log_file, identity_ca, identity_cert, private_key, permissions_ca,
/// governance, permissions) and its flags (--security-dir, --security-identity, --security-log).
[[nodiscard]] ParameterTable security_parameters(CommonOptions& common);
/// A check for names carried in bounded IDL strings (instance, spacecraft ids): 1..max_length characters.
[[nodiscard]] CLI::Validator bounded_name(std::size_t max_length);
/// POINSOT_TRANSPORT, when set, over the file's transport (flags come later and win).
void apply_transport_env(CommonOptions& common);
/// Registers --config (already consumed by load_component_config; registered so that --help lists it).
void add_config_flag(CLI::App& app, CommonOptions& common);

/// The security files the component's participant will use (empty = off): see CommonOptions::security_dir.
[[nodiscard]] transport::SecurityOptions security_options(const CommonOptions& common, const std::string& component);
/// Whether the component runs with DDS Security (for its heartbeat's security_enabled).
[[nodiscard]] bool security_enabled(const CommonOptions& common);

/// Sets up spdlog (stderr, "[time] [component] [level] message").
void setup_logging(const std::string& component, const std::string& level);

/// What a component's main() returns: `body(argc, argv)`, or 1 when an exception escapes it, printed as
/// "<name>: fatal: <what>". The exception has unwound the stack by then, so the participant was deleted (nothing
/// left in /dev/shm), which std::terminate would have skipped.
[[nodiscard]] int guarded_main(const char* name, int (*body)(int, char**), int argc, char** argv) noexcept;

/// Participant on the chosen transport, with the project's configuration.
[[nodiscard]] transport::Result<std::unique_ptr<transport::Participant>> make_participant(
    const CommonOptions& common, const std::string& component, transport::EventCallback on_event);

}  // namespace poinsot::component
