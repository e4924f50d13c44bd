#!/usr/bin/env bash
# Planner memory and speed under status retention: one planner, BURSTS bursts of N requests, each from a fresh
# `poinsot request` process (ids never repeat). Prints one line per burst: the planner's resident memory after it
# (the growth between the first and the last burst is what retention does not bound), the burst's answers per
# second after its probe, the probe's wait (a new requester is sent the retained statuses first) and the planner's
# CPU time per answer (docs/planner.md "Limits"). SIM_MONITOR=1 also runs a sim and a monitor, as in flight.
#
# Uses an existing build (BUILD_DIR, default build/) and the project's loopback-only DDS configuration.
#
#   VENDOR=fastdds REQUESTER_VENDOR=cyclonedds RETENTION=1000 BURSTS=6 N=3000 METHOD=quasi_optimal SIM_MONITOR=0 \
#     DOMAIN_ID=150 bench/run_retention_memory.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BIN=${BUILD_DIR:-$ROOT/build}/bin
VENDOR=${VENDOR:-fastdds}
REQUESTER_VENDOR=${REQUESTER_VENDOR:-$VENDOR}
SIM_MONITOR=${SIM_MONITOR:-0}
METHOD=${METHOD:-quasi_optimal}  # the requests' method (the bus bench's latency rows use quasi_optimal too)
RETENTION=${RETENTION:-1000}
BURSTS=${BURSTS:-6}
N=${N:-3000}
DOMAIN_ID=${DOMAIN_ID:-150}
unset FASTRTPS_DEFAULT_PROFILES_FILE CYCLONEDDS_URI
command -v jq >/dev/null || { echo "jq is needed" >&2; exit 2; }
for exe in poinsot poinsot-planner poinsot-sim poinsot-monitor; do
  [ -x "$BIN/$exe" ] || { echo "no $BIN/$exe (build first)" >&2; exit 2; }
done

WORK=$(mktemp -d)
PLANNER=""
OTHERS=()
cleanup() {
  for p in "${OTHERS[@]:-}"; do [ -n "$p" ] && kill -TERM "$p" 2>/dev/null || true; done
  if [ -n "$PLANNER" ] && kill -0 "$PLANNER" 2>/dev/null; then kill -TERM "$PLANNER"; wait "$PLANNER" || true; fi
  wait || true
  rm -rf "$WORK"
}
trap cleanup EXIT
rss_kb() { awk '/VmRSS/ {print $2}' "/proc/$1/status"; }
cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }  # user + system, in clock ticks
TICK_US=$((1000000 / $(getconf CLK_TCK)))

POINSOT_TRANSPORT=$VENDOR "$BIN/poinsot-planner" --domain "$DOMAIN_ID" --log-level warn \
  --status-retention "$RETENTION" >"$WORK/planner.out" 2>"$WORK/planner.err" &
PLANNER=$!
if [ "$SIM_MONITOR" = 1 ]; then
  POINSOT_TRANSPORT=$VENDOR "$BIN/poinsot-sim" --domain "$DOMAIN_ID" --log-level warn >/dev/null 2>&1 &
  OTHERS+=($!)
  POINSOT_TRANSPORT=$VENDOR "$BIN/poinsot-monitor" --domain "$DOMAIN_ID" --output-dir "" --log-level warn \
    >/dev/null 2>&1 &
  OTHERS+=($!)
fi
sleep 3
echo "planner $VENDOR, requester $REQUESTER_VENDOR, sim and monitor $([ "$SIM_MONITOR" = 1 ] && echo on || echo off)," \
  "retention $RETENTION, $BURSTS bursts of $N $METHOD requests; planner RSS idle $(rss_kb "$PLANNER") kB"
for b in $(seq 1 "$BURSTS"); do
  sed -e "s/paper-6.6-6.7/burst$b/" -e "s/\"method\":\"auto\"/\"method\":\"$METHOD\"/" config/demo_maneuver.jsonl | head -1 >"$WORK/request.jsonl"
  rc=0
  before=$(cpu_ticks "$PLANNER")
  POINSOT_TRANSPORT=$REQUESTER_VENDOR "$BIN/poinsot" request --domain "$DOMAIN_ID" --input "$WORK/request.jsonl" \
    --repeat "$N" --no-profile --timeout 120 --summary "$WORK/summary.json" >/dev/null 2>&1 || rc=$?
  ticks=$(($(cpu_ticks "$PLANNER") - before))
  sleep 1
  read -r ok timeouts rate probe_ms < <(jq -r '[.ok, .timeout, ((.ok - 1) / .burst_s | round), (.probe_s * 1000 | round)] | @tsv' \
    "$WORK/summary.json")
  echo "burst $b: planner RSS $(rss_kb "$PLANNER") kB; ok, timeouts: $ok $timeouts (exit $rc); $rate answers/s after" \
    "the probe, probe $probe_ms ms; planner CPU $((ticks * TICK_US / ok)) us per answer"
done
kill -TERM "$PLANNER"
wait "$PLANNER" && echo "planner exit 0" || echo "planner exit $?"
PLANNER=""
