// poinsot-monitor: see docs/monitor.md.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "monitor.hpp"
#include "poinsot/component/common_options.hpp"
#include "poinsot/component/shutdown.hpp"

namespace {

int run(int argc, char** argv) {
  poinsot::component::Shutdown shutdown;  // before any thread: see shutdown.hpp
  poinsot::component::CommonOptions common;
  poinsot::monitor::MonitorConfig c;
  try {
    const YAML::Node root = poinsot::component::load_component_config(argc, argv, "monitor.yaml", common);
    poinsot::component::apply_common_config(root, common);
    const YAML::Node m = root["monitor"];
    using poinsot::component::read;
    read(m, "status_timeout_s", c.status_timeout_s);
    read(m, "liveliness_timeout_s", c.liveliness_timeout_s);
    read(m, "terminal_error_bound_arcsec", c.terminal_error_bound_arcsec);
    read(m, "reference_tolerance_rad", c.reference_tolerance_rad);
    read(m, "output_dir", c.output_dir);
    read(m, "plot", c.plot);
    read(m, "exit_after", c.exit_after);
    read(m, "timeout_s", c.timeout_s);
    read(m, "summary_file", c.summary_file);
  } catch (const std::exception& e) {
    std::cerr << "poinsot-monitor: " << e.what() << "\n";
    return 2;
  }

  CLI::App app{"poinsot-monitor: follows every manoeuvre on the bus, checks it against its own reference, judges"};
  poinsot::component::add_common_flags(app, common);
  app.add_option("--status-timeout", c.status_timeout_s, "a request unanswered this long is an alarm [s]");
  app.add_option("--liveliness-timeout", c.liveliness_timeout_s, "a component silent this long is an alarm [s]");
  app.add_option("--bound", c.terminal_error_bound_arcsec, "PASS bound on the terminal attitude error [arcsec]");
  app.add_option("--output-dir", c.output_dir, "CSV and SVG per manoeuvre (empty: none)");
  app.add_option("--plot", c.plot, "svg | none")->check(CLI::IsMember({"svg", "none"}));
  app.add_option("--exit-after", c.exit_after, "exit after N verdicts (0 = until a signal)");
  app.add_option("--timeout", c.timeout_s, "give up after this many seconds (0 = never)");
  app.add_option("--summary", c.summary_file, "JSON summary written at exit");
  CLI11_PARSE(app, argc, argv);

  poinsot::component::setup_logging("monitor", common.log_level);
  poinsot::monitor::Monitor monitor(common, c);
  if (!monitor.configure() || !monitor.activate()) {
    monitor.shutdown();
    return 1;
  }
  while (!shutdown.wait_for(std::chrono::milliseconds(100)) && monitor.poll()) {
  }
  if (shutdown.requested()) spdlog::info("signal {}: shutting down", shutdown.signal_number());
  monitor.shutdown();
  return monitor.exit_code();
}

}  // namespace

int main(int argc, char** argv) {
  return poinsot::component::guarded_main("poinsot-monitor", run, argc, argv);
}
