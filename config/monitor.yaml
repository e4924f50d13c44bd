# poinsot-monitor defaults (docs/monitor.md). Every key can be overridden by the flag of the same name.
common:
  domain_id: 0
  transport: fastdds          # fastdds | cyclonedds; $POINSOT_TRANSPORT overrides, --transport overrides both
  dds_config_file: ""         # empty: the project's loopback-only config
  instance: monitor-1
  log_level: info
  heartbeat_period_s: 1.0
monitor:
  status_timeout_s: 3.0       # a request unanswered this long raises "missing answer"
  liveliness_timeout_s: 3.0   # a component whose heartbeat stops this long raises "lost liveliness"
  terminal_error_bound_arcsec: 1.0
  reference_tolerance_rad: 1.0e-6   # the sim's q_ref against the monitor's own evaluation of the law
  output_dir: monitor-out     # CSV + SVG per manoeuvre, relative to the working directory; "" = none
  plot: svg                   # svg | none
  exit_after: 0               # exit after N verdicts; 0 = until SIGINT/SIGTERM
  timeout_s: 0                # give up after this long; 0 = never
  summary_file: ""            # JSON summary written at exit
