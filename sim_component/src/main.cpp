// poinsot-sim: see docs/sim.md. The parameters are declared once, here (key, flag, doc, check).
#include <memory>

#include "poinsot/component/main.hpp"
#include "sim.hpp"

namespace {

int run(int argc, char** argv) {
  using poinsot::component::ParameterTable;
  poinsot::sim::SimConfig c;
  ParameterTable t("sim");
  // Explicit ranges throughout: this CLI11's NonNegativeNumber names 1.8e308 in its message, and CLI11 prints a
  // range's bounds with %f (1e-9 would read 0.000000).
  const CLI::Range positive(1e-6, 1e9);
  t.add("spacecraft", "--spacecraft", c.spacecraft, "spacecraft flown",
        poinsot::component::bounded_name(poinsot::transport::kMaxIdLength))
      .add("time_mode", "--time-mode", c.time_mode, "realtime | scaled | afap",
           CLI::IsMember({"realtime", "scaled", "afap"}))
      .add("dynamics", "--dynamics", c.dynamics,
           "kinematic (w' = eps) | rigid_body (Euler's equations driven by the profile's feedforward torque)",
           CLI::IsMember({"kinematic", "rigid_body"}))
      .add("inertia_kg_m2", "--inertia", c.inertia_kg_m2,
           "rigid_body: simulated inertia [kg m^2], I1 I2 I3 or 9 numbers row-major (empty: the profile's)")
      .add("time_scale", "--time-scale", c.time_scale, "scaled mode: sim seconds per wall second", positive)
      .add("integration_rate_hz", "--rate", c.integration_rate_hz, "RK4 rate [Hz]", positive)
      .add("telemetry_rate_hz", "--telemetry-rate", c.telemetry_rate_hz, "telemetry rate in sim time [Hz]", positive)
      .add("feedback", "--feedback,!--open-loop", c.feedback, "attitude-tracking feedback on top of the profile's ε")
      .add("kp_per_s2", "--kp", c.kp_per_s2, "feedback attitude gain [1/s^2]", CLI::Range(0.0, 1e6))
      .add("kd_per_s", "--kd", c.kd_per_s, "feedback rate gain [1/s]", CLI::Range(0.0, 1e6))
      .add("rate_noise_rad_s", "--rate-noise", c.rate_noise_rad_s, "1-sigma rate measurement noise [rad/s]",
           CLI::Range(0.0, 10.0))
      .add("disturbance_rad_s2", "--disturbance", c.disturbance_rad_s2, "constant disturbance [rad/s^2] x y z",
           std::nullopt, 3)
      .add("seed", "--seed", c.seed, "noise seed")
      .add("exit_after", "--exit-after", c.exit_after,
           "exit after N manoeuvres completed or stopped by a command (0 = until a signal)",
           CLI::Range(0, 1'000'000'000))
      .add("afap_publish_pause_us", "", c.afap_publish_pause_us,
           "afap: pause per telemetry sample so best-effort readers keep up [us]", CLI::Range(0, 1'000'000))
      .add("final_sample_repeats", "", c.final_sample_repeats,
           "the terminal telemetry sample is sent this often (best effort)", CLI::Range(1, 1000));
  return poinsot::component::component_main(
      argc, argv,
      {"poinsot-sim", "sim",
       "poinsot-sim: flies the current ReferenceProfile of one spacecraft and publishes AttitudeTelemetry"},
      t, [&](poinsot::component::CommonOptions common) {
        return std::make_unique<poinsot::sim::Sim>(std::move(common), c);
      });
}

}  // namespace

int main(int argc, char** argv) {
  return poinsot::component::guarded_main("poinsot-sim", run, argc, argv);
}
