# poinsot-planner defaults (docs/planner.md). Every key is declared once, in planner_component/src/main.cpp; an
# unknown key is an error (exit 2). The flag that overrides a key is in its comment; `poinsot-planner --help` lists
# every key with its flag (or "YAML only").
common:
  domain_id: 0                # --domain
  transport: fastdds          # --transport: fastdds | cyclonedds; $POINSOT_TRANSPORT overrides the file, the flag both
  dds_config_file: ""         # --dds-config; empty: the project's loopback-only config/fastdds_profiles.xml or cyclonedds.xml
  instance: planner-1         # --instance (1..64 characters)
  log_level: info             # --log-level: trace | debug | info | warn | error | critical | off
  heartbeat_period_s: 1.0     # --heartbeat-period [s], 0.05..60
planner:
  spacecraft: []              # --spacecraft (repeat): served spacecraft ids; empty = every spacecraft
  queue_capacity: 10000       # --queue-capacity: pending requests; beyond it a request is dropped unanswered (re-sent)
  dedup_capacity: 100000      # --dedup-capacity: request ids remembered; a duplicate id is never answered twice
  default_method: auto        # --default-method
  status_retention: 1000      # --status-retention: newest statuses kept for late joiners; older ones unregistered
  epoch_lead_s: 0.5           # --epoch-lead [s]: epoch_s = 0 (as soon as possible): epoch = answer time + this
  max_epoch_age_s: 1.0        # --max-epoch-age [s]: an epoch further in the past is rejected stale_epoch
  max_epoch_lead_s: 86400.0   # --max-epoch-lead [s]: an epoch further ahead is rejected bad_epoch
  use_sim_time: false         # --use-sim-time / --no-use-sim-time: mission clock from poinsot/clock, else UNIX time
  worker_threads: 1           # --worker-threads: 1..16; requests sharded by spacecraft id (one spacecraft keeps its order)
  watchdog_period_s: 15.0     # --watchdog-period [s]: a request held longer turns the planner degraded (docs/events.md)
  inject_delay_ms: 0          # --inject-delay-ms: fault injection, tests only: sleep before each solve
