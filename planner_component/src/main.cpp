// poinsot-planner: see docs/planner.md.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "planner.hpp"
#include "poinsot/component/common_options.hpp"
#include "poinsot/component/shutdown.hpp"

namespace {

int run(int argc, char** argv) {
  poinsot::component::Shutdown shutdown;  // before any thread: see shutdown.hpp
  poinsot::component::CommonOptions common;
  poinsot::planner::PlannerConfig config;
  try {
    const YAML::Node root = poinsot::component::load_component_config(argc, argv, "planner.yaml", common);
    poinsot::component::apply_common_config(root, common);
    const YAML::Node p = root["planner"];
    poinsot::component::read(p, "spacecraft", config.spacecraft);
    poinsot::component::read(p, "queue_capacity", config.queue_capacity);
    poinsot::component::read(p, "dedup_capacity", config.dedup_capacity);
    poinsot::component::read(p, "default_method", config.default_method);
    poinsot::component::read(p, "inject_delay_ms", config.inject_delay_ms);
    poinsot::component::read(p, "status_retention", config.status_retention);
  } catch (const std::exception& e) {
    std::cerr << "poinsot-planner: " << e.what() << "\n";
    return 2;
  }

  CLI::App app{"poinsot-planner: answers ManeuverRequests with a ReferenceProfile and one ManeuverStatus each"};
  poinsot::component::add_common_flags(app, common);
  app.add_option("--spacecraft", config.spacecraft, "served spacecraft ids (default: every spacecraft)");
  app.add_option("--queue-capacity", config.queue_capacity, "pending requests kept");
  app.add_option("--dedup-capacity", config.dedup_capacity, "request ids remembered for de-duplication");
  app.add_option("--default-method", config.default_method, "method when a request names none");
  app.add_option("--status-retention", config.status_retention,
                 "newest statuses kept for late joiners; older ones are unregistered (0 = keep all)");
  app.add_option("--inject-delay-ms", config.inject_delay_ms,
                 "fault injection: sleep this long before each solve (tests of a slow or killed planner)");
  CLI11_PARSE(app, argc, argv);

  poinsot::component::setup_logging("planner", common.log_level);
  poinsot::planner::Planner planner(common, config);
  if (!planner.configure() || !planner.activate()) {
    planner.shutdown();
    return 1;
  }
  while (!shutdown.wait_for(std::chrono::seconds(1))) {
  }
  spdlog::info("signal {}: shutting down", shutdown.signal_number());
  planner.shutdown();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return poinsot::component::guarded_main("poinsot-planner", run, argc, argv);
}
