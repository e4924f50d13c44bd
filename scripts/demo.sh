#!/usr/bin/env bash
# The main job: builds Poinsot (installing missing Debian packages first), then flies the paper's manoeuvre
# (6.6)–(6.7) in physical units (T = 60 s) over DDS on localhost: planner, simulator and monitor as separate
# processes, the request sent with `poinsot request`, the flight at 20x real time. The monitor prints the verdict
# (including "terminal attitude error: ... arcsec") and writes build/demo/<request>.csv and .svg.
#
# Usage: scripts/demo.sh [--transport fastdds|cyclonedds] [--domain N] [--time-scale X]
#   POINSOT_TRANSPORT=cyclonedds switches the vendor too; the flag wins. Every process uses the project's
#   loopback-only DDS configuration (config/fastdds_profiles.xml, config/cyclonedds.xml).
#   POINSOT_DEMO_BIN=DIR runs already-built binaries from DIR instead of building (for development).
# Exit status: the monitor's (0 = verdict PASS), or 1 when a component did not shut down cleanly.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
if [ -z "${POINSOT_DEMO_BIN:-}" ]; then
  echo "demo: building (build/; the first build takes several minutes on 2 cores)"
  cmake --preset default >/dev/null
  cmake --build --preset default -j 2 >/dev/null
fi
BIN=${POINSOT_DEMO_BIN:-build/bin}

TRANSPORT=${POINSOT_TRANSPORT:-fastdds}
DOMAIN=77
SCALE=20
while [ $# -gt 0 ]; do
  case "$1" in
    --transport) TRANSPORT=$2; shift 2 ;;
    --domain) DOMAIN=$2; shift 2 ;;
    --time-scale) SCALE=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
export POINSOT_TRANSPORT=$TRANSPORT
OUT=build/demo
mkdir -p "$OUT"
rm -f "$OUT"/*.log "$OUT"/summary.json

PIDS=()
cleanup() {
  # Only our own children, by pid; SIGTERM lets each delete its participants (nothing left in /dev/shm).
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

echo "demo: transport $TRANSPORT, domain $DOMAIN, simulator at ${SCALE}x real time; logs in $OUT/"
# The sim runs faster than real time and publishes its clock (poinsot/clock): the planner plans on it.
"$BIN/poinsot-planner" --domain "$DOMAIN" --use-sim-time 2>"$OUT/planner.log" &
PLANNER=$!
"$BIN/poinsot-sim" --domain "$DOMAIN" --time-mode scaled --time-scale "$SCALE" >"$OUT/sim.jsonl" 2>"$OUT/sim.log" &
SIM=$!
"$BIN/poinsot-monitor" --domain "$DOMAIN" --exit-after 1 --timeout 40 --output-dir "$OUT" \
  --summary "$OUT/summary.json" 2>"$OUT/monitor.log" &
MONITOR=$!
PIDS=("$PLANNER" "$SIM" "$MONITOR")

echo "demo: requesting the paper's manoeuvre (config/demo_maneuver.jsonl)"
"$BIN/poinsot" request --domain "$DOMAIN" --input config/demo_maneuver.jsonl --timeout 20 --summary "$OUT/request-summary.json" \
  | tee "$OUT/request.jsonl"

set +e
wait "$MONITOR"
RC=$?
kill -TERM "$PLANNER" "$SIM" 2>/dev/null
wait "$PLANNER"; RC_PLANNER=$?
wait "$SIM"; RC_SIM=$?
set -e
PIDS=()
if [ "$RC_PLANNER" -ne 0 ] || [ "$RC_SIM" -ne 0 ]; then
  echo "demo: planner exited $RC_PLANNER, sim exited $RC_SIM (expected 0 after SIGTERM)" >&2
  RC=1
fi
grep -h "complete at" "$OUT/sim.log" | sed 's/^.*\] /sim: /' || true
echo "demo: files: $(ls "$OUT"/*.csv "$OUT"/*.svg 2>/dev/null | tr '\n' ' ')"
echo "demo: exit $RC"
exit "$RC"
