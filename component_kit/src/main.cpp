#include "poinsot/component/main.hpp"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

namespace poinsot::component {

int component_main(int argc, char** argv, const ComponentInfo& info, const ParameterTable& params,
                   const MakeComponent& make) {
  Shutdown shutdown;  // before any thread: see shutdown.hpp
  CommonOptions common;
  const ParameterTable common_params = common_parameters(common);
  const ParameterTable security_params = security_parameters(common);
  try {
    const YAML::Node root = load_component_config(argc, argv, std::string(info.role) + ".yaml", common);
    check_known_keys(root, {&common_params, &security_params, &params});
    common_params.read_yaml(root);
    security_params.read_yaml(root);
    params.read_yaml(root);
    apply_transport_env(common);
  } catch (const std::exception& e) {
    std::cerr << info.process << ": " << (common.config_file.empty() ? "" : common.config_file + ": ") << e.what()
              << "\n";
    return 2;
  }

  CLI::App app{info.description};
  add_config_flag(app, common);
  common_params.add_flags(app);
  security_params.add_flags(app);
  params.add_flags(app);
  // Every key, also those without a flag, so that --help lists exactly what the file may contain.
  app.footer("\nConfiguration keys (" + std::string(info.role) + ".yaml; an unknown key is an error):\n" +
             common_params.help_text() + security_params.help_text() + params.help_text());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError with exit code 0; anything else is a command-line error: 2, as a bad file is (CLI11's
    // own codes, 105 for a failed check, would say otherwise for the same value given as a flag).
    return app.exit(e) == 0 ? 0 : 2;
  }

  setup_logging(info.role, common.log_level);
  // Read before make() moves `common` (the tables are bound to it).
  std::vector<std::string> configuration{common_params.effective(),
                                         security_enabled(common) ? security_params.effective() : "security: off",
                                         params.effective()};
  std::unique_ptr<ComponentBase> c = make(std::move(common));
  c->set_configuration(std::move(configuration));
  if (!c->configure() || !c->activate()) {
    c->shutdown();
    return 1;
  }
  const int rc = c->run(shutdown);
  if (shutdown.requested()) spdlog::info("signal {}: shutting down", shutdown.signal_number());
  c->shutdown();
  return c->exit_status(rc);
}

}  // namespace poinsot::component
