// A component process, written once: signals, configuration file, parameter tables, flags, logging, lifecycle.
//   1. Shutdown first (blocks SIGINT/SIGTERM before any thread exists);
//   2. config/<role>.yaml or --config FILE; every key must be declared (common, security, the component's table);
//   3. the tables read the file (with their checks), then POINSOT_TRANSPORT, then the flags (--help lists them all);
//   4. logging; make(common) builds the component; configure, activate, run until a signal; shutdown.
// Exit status: 2 for a configuration or command-line error, 1 when configure/activate fails (or an exception
// escapes, through guarded_main), else the component's exit_status(run()).
#pragma once

#include <functional>
#include <memory>

#include "poinsot/component/common_options.hpp"
#include "poinsot/component/lifecycle.hpp"
#include "poinsot/component/parameters.hpp"

namespace poinsot::component {

struct ComponentInfo {
  const char* process;      ///< "poinsot-planner": messages and fatal errors
  const char* role;         ///< "planner": config/<role>.yaml, logger name
  const char* description;  ///< first line of --help
};

using MakeComponent = std::function<std::unique_ptr<ComponentBase>(CommonOptions)>;

/// The whole main() of a component (see the top of this file); `params` is bound to the component's config.
[[nodiscard]] int component_main(int argc, char** argv, const ComponentInfo& info, const ParameterTable& params,
                                 const MakeComponent& make);

}  // namespace poinsot::component
