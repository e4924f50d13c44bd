// poinsot-sim: see docs/sim.md.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "poinsot/component/common_options.hpp"
#include "poinsot/component/shutdown.hpp"
#include "sim.hpp"

namespace {

int run(int argc, char** argv) {
  poinsot::component::Shutdown shutdown;  // before any thread: see shutdown.hpp
  poinsot::component::CommonOptions common;
  poinsot::sim::SimConfig c;
  try {
    const YAML::Node root = poinsot::component::load_component_config(argc, argv, "sim.yaml", common);
    poinsot::component::apply_common_config(root, common);
    const YAML::Node s = root["sim"];
    using poinsot::component::read;
    read(s, "spacecraft", c.spacecraft);
    read(s, "time_mode", c.time_mode);
    read(s, "time_scale", c.time_scale);
    read(s, "integration_rate_hz", c.integration_rate_hz);
    read(s, "telemetry_rate_hz", c.telemetry_rate_hz);
    read(s, "feedback", c.feedback);
    read(s, "kp_per_s2", c.kp_per_s2);
    read(s, "kd_per_s", c.kd_per_s);
    read(s, "rate_noise_rad_s", c.rate_noise_rad_s);
    read(s, "disturbance_rad_s2", c.disturbance_rad_s2);
    read(s, "seed", c.seed);
    read(s, "exit_after", c.exit_after);
    read(s, "afap_publish_pause_us", c.afap_publish_pause_us);
    read(s, "final_sample_repeats", c.final_sample_repeats);
  } catch (const std::exception& e) {
    std::cerr << "poinsot-sim: " << e.what() << "\n";
    return 2;
  }

  CLI::App app{"poinsot-sim: flies the current ReferenceProfile of one spacecraft and publishes AttitudeTelemetry"};
  poinsot::component::add_common_flags(app, common);
  app.add_option("--spacecraft", c.spacecraft, "spacecraft flown");
  app.add_option("--time-mode", c.time_mode, "realtime | scaled | afap")
      ->check(CLI::IsMember({"realtime", "scaled", "afap"}));
  app.add_option("--time-scale", c.time_scale, "scaled mode: sim seconds per wall second");
  app.add_option("--rate", c.integration_rate_hz, "RK4 rate [Hz]");
  app.add_option("--telemetry-rate", c.telemetry_rate_hz, "telemetry rate in sim time [Hz]");
  app.add_flag("--feedback,!--open-loop", c.feedback, "attitude-tracking feedback on top of the profile's ε");
  app.add_option("--kp", c.kp_per_s2, "feedback attitude gain [1/s^2]");
  app.add_option("--kd", c.kd_per_s, "feedback rate gain [1/s]");
  app.add_option("--rate-noise", c.rate_noise_rad_s, "1-sigma rate measurement noise [rad/s]");
  app.add_option("--disturbance", c.disturbance_rad_s2, "constant disturbance [rad/s^2] x y z")->expected(3);
  app.add_option("--seed", c.seed, "noise seed");
  app.add_option("--exit-after", c.exit_after, "exit after N completed manoeuvres (0 = until a signal)");
  CLI11_PARSE(app, argc, argv);

  poinsot::component::setup_logging("sim", common.log_level);
  poinsot::sim::Sim sim(common, c);
  if (!sim.configure() || !sim.activate()) {
    sim.shutdown();
    return 1;
  }
  sim.run(shutdown);
  if (shutdown.requested()) spdlog::info("signal {}: shutting down", shutdown.signal_number());
  sim.shutdown();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return poinsot::component::guarded_main("poinsot-sim", run, argc, argv);
}
