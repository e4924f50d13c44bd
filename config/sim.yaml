# poinsot-sim defaults (docs/sim.md). Every key is declared once, in sim_component/src/main.cpp; an unknown key is
# an error (exit 2). The flag that overrides a key is in its comment ("YAML only": none); `poinsot-sim --help` lists
# every key with its flag.
common:
  domain_id: 0                # --domain
  transport: fastdds          # --transport: fastdds | cyclonedds; $POINSOT_TRANSPORT overrides the file, the flag both
  dds_config_file: ""         # --dds-config; empty: the project's loopback-only config/fastdds_profiles.xml or cyclonedds.xml
  instance: sim-1             # --instance (1..64 characters)
  log_level: info             # --log-level: trace | debug | info | warn | error | critical | off
  heartbeat_period_s: 1.0     # --heartbeat-period [s], 0.05..60
sim:
  spacecraft: sc-1            # --spacecraft
  time_mode: realtime         # --time-mode: realtime | scaled | afap (as fast as possible; tests)
  time_scale: 10.0            # --time-scale: scaled mode, sim seconds per wall second
  dynamics: kinematic         # --dynamics: kinematic (w' = eps) | rigid_body (I w' + w x I w = M, the profile's torque)
  inertia_kg_m2: []           # --inertia: rigid_body plant [kg m^2], [I1, I2, I3] or 9 row-major; [] = the profile's
  integration_rate_hz: 100.0  # --rate: fixed-step RK4
  telemetry_rate_hz: 10.0     # --telemetry-rate: in sim time
  feedback: false             # --feedback / --open-loop; false: open loop, ε straight from the profile
  kp_per_s2: 0.04             # --kp: feedback attitude gain [rad/s^2 per rad]
  kd_per_s: 0.4               # --kd: feedback rate gain [rad/s^2 per rad/s]
  rate_noise_rad_s: 0.0       # --rate-noise: 1-sigma noise on the measured rate (seen by the feedback only)
  disturbance_rad_s2: [0.0, 0.0, 0.0]  # --disturbance X Y Z
  seed: 1                     # --seed
  exit_after: 0               # --exit-after: exit after N manoeuvres completed or stopped by a command; 0 = until a signal
  afap_publish_pause_us: 200  # YAML only: afap, pause per telemetry sample so best-effort readers keep up
  final_sample_repeats: 3     # YAML only: the terminal telemetry sample is sent this often (best effort)
