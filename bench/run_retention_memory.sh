#!/usr/bin/env bash
# Planner memory under status retention: one planner, BURSTS bursts of N requests, each from a fresh
# `poinsot request` process (ids never repeat), and the planner's resident memory after each burst. Prints one line
# per burst; the growth between the first and the last burst is what retention does not bound (docs/planner.md).
#
# Uses an existing build (BUILD_DIR, default build/) and the project's loopback-only DDS configuration.
#
#   VENDOR=fastdds RETENTION=1000 BURSTS=6 N=3000 DOMAIN_ID=150 bench/run_retention_memory.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BIN=${BUILD_DIR:-$ROOT/build}/bin
VENDOR=${VENDOR:-fastdds}
RETENTION=${RETENTION:-1000}
BURSTS=${BURSTS:-6}
N=${N:-3000}
DOMAIN_ID=${DOMAIN_ID:-150}
unset FASTRTPS_DEFAULT_PROFILES_FILE CYCLONEDDS_URI
for exe in poinsot poinsot-planner; do
  [ -x "$BIN/$exe" ] || { echo "no $BIN/$exe (build first)" >&2; exit 2; }
done

WORK=$(mktemp -d)
PLANNER=""
cleanup() {
  if [ -n "$PLANNER" ] && kill -0 "$PLANNER" 2>/dev/null; then kill -TERM "$PLANNER"; wait "$PLANNER" || true; fi
  rm -rf "$WORK"
}
trap cleanup EXIT
rss_kb() { awk '/VmRSS/ {print $2}' "/proc/$1/status"; }

POINSOT_TRANSPORT=$VENDOR "$BIN/poinsot-planner" --domain "$DOMAIN_ID" --log-level warn \
  --status-retention "$RETENTION" >"$WORK/planner.out" 2>"$WORK/planner.err" &
PLANNER=$!
sleep 3
echo "vendor $VENDOR, retention $RETENTION, $BURSTS bursts of $N; planner RSS idle $(rss_kb "$PLANNER") kB"
for b in $(seq 1 "$BURSTS"); do
  sed "s/paper-6.6-6.7/burst$b/" config/demo_maneuver.jsonl | head -1 >"$WORK/request.jsonl"
  rc=0
  POINSOT_TRANSPORT=$VENDOR "$BIN/poinsot" request --domain "$DOMAIN_ID" --input "$WORK/request.jsonl" \
    --repeat "$N" --no-profile --timeout 120 --summary "$WORK/summary.json" >/dev/null 2>&1 || rc=$?
  sleep 1
  answered=$(python3 -c "import json; d = json.load(open('$WORK/summary.json')); print(d['ok'], d['timeout'])")
  echo "burst $b: planner RSS $(rss_kb "$PLANNER") kB; ok, timeouts: $answered (exit $rc)"
done
kill -TERM "$PLANNER"
wait "$PLANNER" && echo "planner exit 0" || echo "planner exit $?"
PLANNER=""
