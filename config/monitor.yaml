# poinsot-monitor defaults (docs/monitor.md). Every key is declared once, in monitor_component/src/main.cpp; an
# unknown key is an error (exit 2). The flag that overrides a key is in its comment ("YAML only": none);
# `poinsot-monitor --help` lists every key with its flag.
common:
  domain_id: 0                # --domain
  transport: fastdds          # --transport: fastdds | cyclonedds; $POINSOT_TRANSPORT overrides the file, the flag both
  dds_config_file: ""         # --dds-config; empty: the project's loopback-only config/fastdds_profiles.xml or cyclonedds.xml
  instance: monitor-1         # --instance (1..64 characters)
  log_level: info             # --log-level: trace | debug | info | warn | error | critical | off
  heartbeat_period_s: 1.0     # --heartbeat-period [s], 0.05..60
monitor:
  status_timeout_s: 3.0       # --status-timeout: a request unanswered this long raises "missing answer"
  liveliness_timeout_s: 3.0   # --liveliness-timeout: a component whose heartbeat stops this long raises "lost liveliness"
  terminal_error_bound_arcsec: 1.0  # --bound
  reference_tolerance_rad: 1.0e-6   # YAML only: the sim's q_ref against the monitor's own evaluation of the law
  output_dir: monitor-out     # --output-dir: CSV + SVG per manoeuvre, relative to the working directory; "" = none
  plot: svg                   # --plot: svg | none
  exit_after: 0               # --exit-after: exit after N verdicts; 0 = until SIGINT/SIGTERM
  timeout_s: 0                # --timeout: give up after this long; 0 = never
  summary_file: ""            # --summary: JSON summary written at exit
