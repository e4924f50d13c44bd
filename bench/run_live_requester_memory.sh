#!/usr/bin/env bash
# Planner memory under one requester that stays alive (a ground station connected for days): one planner, one
# bench_fleet_load process sending SPACECRAFT x RATE_HZ requests per second for DURATION_S, and the planner's
# resident memory sampled every second. Status retention and de-duplication are set small (RETENTION, DEDUP) so
# that they plateau within the first seconds: what still grows afterwards is what the planner keeps per request
# answered (docs/planner.md "Limits"). Prints the samples and the growth per request between 25 % and 100 % of the
# sending time.
#
# Uses an existing build (BUILD_DIR, default build/; needs bin/poinsot-planner and bin/bench_fleet_load) and the
# project's loopback-only DDS configuration (both load config/*.xml by default; the user's vendor variables are unset).
#
#   VENDOR=cyclonedds [REQUESTER_VENDOR=fastdds] SPACECRAFT=100 RATE_HZ=10 DURATION_S=30 DOMAIN_ID=141 bench/run_live_requester_memory.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BIN=${BUILD_DIR:-$ROOT/build}/bin
VENDOR=${VENDOR:-fastdds}
REQUESTER_VENDOR=${REQUESTER_VENDOR:-$VENDOR}
SPACECRAFT=${SPACECRAFT:-100}
RATE_HZ=${RATE_HZ:-10}
DURATION_S=${DURATION_S:-30}
RETENTION=${RETENTION:-1000}
DEDUP=${DEDUP:-1000}
DOMAIN_ID=${DOMAIN_ID:-141}
unset FASTRTPS_DEFAULT_PROFILES_FILE CYCLONEDDS_URI
for exe in bench_fleet_load poinsot-planner; do
  [ -x "$BIN/$exe" ] || { echo "no $BIN/$exe (build first)" >&2; exit 2; }
done

WORK=$(mktemp -d)
PLANNER=""
LOAD=""
cleanup() {
  for p in $LOAD $PLANNER; do
    if kill -0 "$p" 2>/dev/null; then kill -TERM "$p"; wait "$p" || true; fi
  done
  rm -rf "$WORK"
}
trap cleanup EXIT
rss_kb() { awk '/VmRSS/ {print $2}' "/proc/$1/status"; }

POINSOT_TRANSPORT=$VENDOR "$BIN/poinsot-planner" --domain "$DOMAIN_ID" --log-level warn \
  --status-retention "$RETENTION" --dedup-capacity "$DEDUP" ${PLANNER_DDS_CONFIG:+--dds-config "$PLANNER_DDS_CONFIG"} >"$WORK/planner.out" 2>"$WORK/planner.err" &
PLANNER=$!
sleep 2
POINSOT_TRANSPORT=$REQUESTER_VENDOR "$BIN/bench_fleet_load" --domain "$DOMAIN_ID" --spacecraft "$SPACECRAFT" \
  --rate-hz "$RATE_HZ" --duration "$DURATION_S" --settle 1 >"$WORK/load.json" 2>"$WORK/load.err" &
LOAD=$!
# bench_fleet_load starts sending about 1 s (match) + 1 s (--settle) after it starts; sample from there.
sleep 2
rate=$(awk -v s="$SPACECRAFT" -v r="$RATE_HZ" 'BEGIN {print s * r}')
echo "planner $VENDOR, requester $REQUESTER_VENDOR, $SPACECRAFT spacecraft x $RATE_HZ Hz for $DURATION_S s ($rate requests/s), retention $RETENTION, dedup $DEDUP"
: >"$WORK/rss"
for t in $(seq 0 "$DURATION_S"); do
  kb=$(rss_kb "$PLANNER")
  echo "$t $kb" >>"$WORK/rss"
  [ $((t % 5)) = 0 ] && echo "t $t s (~$((t * ${rate%.*})) requests): planner RSS $kb kB"
  sleep 1
done
rc=0
wait "$LOAD" || rc=$?
LOAD=""
echo "load: $(cat "$WORK/load.json") (exit $rc)"
awk -v d="$DURATION_S" -v r="$rate" '
  {rss[$1] = $2}
  END {a = int(d / 4); b = d; per = (rss[b] - rss[a]) * 1024 / ((b - a) * r);
       printf "growth t %d..%d s: %d -> %d kB, %.0f bytes per request\n", a, b, rss[a], rss[b], per}' "$WORK/rss"
kill -TERM "$PLANNER"
wait "$PLANNER" && echo "planner exit 0" || echo "planner exit $?"
PLANNER=""
