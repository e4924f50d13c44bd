# poinsot-planner defaults (docs/planner.md). Every key can be overridden by the flag of the same name.
common:
  domain_id: 0
  transport: fastdds          # fastdds | cyclonedds; $POINSOT_TRANSPORT overrides, --transport overrides both
  dds_config_file: ""         # empty: the project's loopback-only config/fastdds_profiles.xml or config/cyclonedds.xml
  instance: planner-1
  log_level: info
  heartbeat_period_s: 1.0
planner:
  spacecraft: []              # served spacecraft ids; empty = every spacecraft
  queue_capacity: 10000       # pending requests; beyond it a request is dropped unanswered (the requester re-sends)
  dedup_capacity: 100000      # request ids remembered; a duplicate id is never answered twice
  default_method: auto
  status_retention: 10000     # newest statuses kept for late joiners (memory bound); older ones unregistered
  epoch_lead_s: 0.5           # epoch_s = 0 (as soon as possible): epoch = answer time + this [s]
  max_epoch_age_s: 1.0        # an epoch further in the past is rejected stale_epoch [s]
  max_epoch_lead_s: 86400.0   # an epoch further ahead is rejected bad_epoch [s]
  use_sim_time: false         # mission clock from poinsot/clock (sim faster than real time), else UNIX time
  inject_delay_ms: 0         # fault injection for tests: sleep before each solve
