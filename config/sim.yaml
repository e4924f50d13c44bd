# poinsot-sim defaults (docs/sim.md). Every key can be overridden by the flag of the same name.
common:
  domain_id: 0
  transport: fastdds          # fastdds | cyclonedds; $POINSOT_TRANSPORT overrides, --transport overrides both
  dds_config_file: ""         # empty: the project's loopback-only config
  instance: sim-1
  log_level: info
  heartbeat_period_s: 1.0
sim:
  spacecraft: sc-1
  time_mode: realtime         # realtime | scaled | afap (as fast as possible; tests)
  time_scale: 10.0            # scaled mode: sim seconds per wall second
  dynamics: kinematic         # kinematic (w' = eps) | rigid_body (I w' + w x I w = M, M = the profile's feedforward torque)
  inertia_kg_m2: []           # rigid_body: simulated inertia [kg m^2], [I1, I2, I3] or 9 row-major; [] = the profile's
  integration_rate_hz: 100.0  # fixed-step RK4
  telemetry_rate_hz: 10.0     # in sim time
  feedback: false             # open loop: ε straight from the profile
  kp_per_s2: 0.04             # feedback attitude gain [rad/s^2 per rad]
  kd_per_s: 0.4               # feedback rate gain [rad/s^2 per rad/s]
  rate_noise_rad_s: 0.0       # 1-sigma noise on the measured rate (seen by the feedback only)
  disturbance_rad_s2: [0.0, 0.0, 0.0]
  seed: 1
  exit_after: 0               # exit after N completed manoeuvres; 0 = until SIGINT/SIGTERM
  afap_publish_pause_us: 200  # afap: pause per telemetry sample so best-effort readers keep up
  final_sample_repeats: 3     # the terminal telemetry sample is sent this often (best effort)
