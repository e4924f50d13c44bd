#!/usr/bin/env bash
# Where the planner's time goes (issue 15): one planner, one burst requester, then the planner's own per-stage
# histograms (planner_component/src/stage_timing.hpp; printed at shutdown) as a table. With PROFILE=callgrind the
# planner runs under valgrind's callgrind and the call graph of the burst is drawn as bench/planner_burst_profile.png
# (bench/callgrind_dot.py, rendered by graphviz; valgrind and graphviz are installed here: bench tooling only).
#
# Loopback only: the planner and the requester load the project's loopback-only configuration by default
# (config/fastdds_profiles.xml, config/cyclonedds.xml); the user's FASTRTPS_DEFAULT_PROFILES_FILE / CYCLONEDDS_URI
# are unset. Domain 151 (PROFILE=callgrind: 152). Every process started here is stopped by its pid (SIGTERM).
#
# Knobs: BUILD_DIR=build VENDOR=cyclonedds (planner and requester) N_BURST=2000 METHOD=quasi_optimal
#        N_SEQ=0 (> 0: that many sequential single requests, one requester process each, instead of the burst)
#        LOG_LEVEL=info (the planner's; its per-request answer line is debug: LOG_LEVEL=debug measures it) PROFILE= (or callgrind)
#        OUT= (a file to write the markdown table to; default stdout only) CALLGRIND_OUT= (keep the raw profile there)
#        RESULTS=1 (also put the table into bench/RESULTS.md as section planner-stages-<vendor>-<burst|seq>)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
BIN=$BUILD_DIR/bin
VENDOR=${VENDOR:-cyclonedds}
N_BURST=${N_BURST:-2000}
N_SEQ=${N_SEQ:-0}
METHOD=${METHOD:-quasi_optimal}
LOG_LEVEL=${LOG_LEVEL:-info}
PROFILE=${PROFILE:-}
OUT=${OUT:-}
DOMAIN=151
unset FASTRTPS_DEFAULT_PROFILES_FILE CYCLONEDDS_URI
for exe in poinsot poinsot-planner; do
  [ -x "$BIN/$exe" ] || { echo "missing $BIN/$exe (build first)" >&2; exit 2; }
done

WORK=$(mktemp -d)
PL=
cleanup() {
  [ -n "$PL" ] && kill -TERM "$PL" 2>/dev/null || true
  rm -rf "$WORK"
}
trap cleanup EXIT

WRAP=()
if [ "$PROFILE" = callgrind ]; then
  DOMAIN=152
  for pkg in valgrind graphviz; do
    dpkg -s "$pkg" >/dev/null 2>&1 || { sudo apt-get install -y "$pkg" >/dev/null 2>&1 || apt-get install -y "$pkg" >/dev/null; }
  done
  # Instrumentation starts off and is switched on for the burst only (callgrind_control -i), so the picture is the
  # request path, not discovery and start-up.
  WRAP=(valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$WORK/callgrind.out")
fi

# The request: the paper's case (6.6)-(6.7), as in bench/run_bus_bench.sh.
REQ='{"id":"stages","q0":[0.79509256194387445,0.2980972113136322,-0.39749628143968069,0.34779674637665642],"w0_rad_s":[0.0045649999999999996,-0.00398,-0.0050000000000000001],"qT":[0.84436290552569382,0.39839012480118052,-0.32601353643525854,0.14849837135162386],"wT_rad_s":[0,0,-0.0098333333333333328],"T_s":60,"method":"'$METHOD'"}'

POINSOT_TRANSPORT=$VENDOR "${WRAP[@]}" "$BIN/poinsot-planner" --domain "$DOMAIN" --log-level "$LOG_LEVEL" \
  >"$WORK/planner.out" 2>"$WORK/planner.err" &
PL=$!
sleep "$([ "$PROFILE" = callgrind ] && echo 15 || echo 3)"
[ "$PROFILE" = callgrind ] && callgrind_control -i on "$PL" >/dev/null
start=$(date +%s.%N)
if [ "$N_SEQ" -gt 0 ]; then
  # Sequential: one `poinsot request` process per request (discovery excluded: it waits for the planner to match);
  # the requester's latency_ms next to the planner's own hold time (stage `total`).
  for i in $(seq 1 "$N_SEQ"); do
    POINSOT_TRANSPORT=$VENDOR timeout 60 "$BIN/poinsot" request --domain "$DOMAIN" --timeout 20 --no-profile \
      --json "${REQ/\"stages\"/\"seq-$i\"}" 2>/dev/null | jq -r '.latency_ms // empty' >>"$WORK/seq.lat" || true
  done
else
  POINSOT_TRANSPORT=$VENDOR timeout 600 "$BIN/poinsot" request --domain "$DOMAIN" --timeout 300 --no-profile \
    --repeat "$N_BURST" --json "$REQ" --summary "$WORK/burst.json" >"$WORK/burst.out" 2>&1 || true
fi
end=$(date +%s.%N)
[ "$PROFILE" = callgrind ] && callgrind_control -i off "$PL" >/dev/null
kill -TERM "$PL"
wait "$PL" || true
PL=

{
  if [ "$N_SEQ" -gt 0 ]; then
    echo "Planner stages, $VENDOR planner and requester, $N_SEQ sequential \`$METHOD\` requests (paper case, one requester"
    echo "process each; requester's latency_ms median / max: $(sort -g "$WORK/seq.lat" | awk '{v[NR]=$1} END {if (NR) printf "%.3f / %.3f ms over %d answers", v[int((NR+1)/2)], v[NR], NR}')),"
  else
    echo "Planner stages, $VENDOR planner and requester, burst of $N_BURST \`$METHOD\` requests (paper case),"
  fi
  echo "planner log level $LOG_LEVEL${PROFILE:+, under $PROFILE}; $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "at the end; Poinsot $(git rev-parse --short HEAD), $(date -u +%Y-%m-%dT%H:%MZ). Command: \`VENDOR=$VENDOR N_BURST=$N_BURST"
  echo "N_SEQ=$N_SEQ METHOD=$METHOD LOG_LEVEL=$LOG_LEVEL${PROFILE:+ PROFILE=$PROFILE} bench/run_planner_stages.sh\`. Wall clock $(echo "$end - $start" | bc) s for the requester process;"
  if [ -s "$WORK/burst.json" ]; then
    echo "requester's summary: $(jq -c '{requests, ok, timeout, resends, duplicate_statuses, latency_ms_p50, latency_ms_p99, elapsed_s}' "$WORK/burst.json" 2>/dev/null || cat "$WORK/burst.json")."
  fi
  echo "Quantiles are the upper edge of a 2^(1/4) bin (≤ 19 % high)."
  echo
  echo "| stage | n | mean µs | p50 µs | p90 µs | p99 µs | max µs |"
  echo "|---|---|---|---|---|---|---|"
  grep -o 'stage .*' "$WORK/planner.err" |
    awk '{printf "| %s | %s | %s | %s | %s | %s | %s |\n", $2, $4, $6, $8, $10, $12, $14}'
} >"$WORK/table.md"
cat "$WORK/table.md"
[ -n "$OUT" ] && cp "$WORK/table.md" "$OUT"
if [ "${RESULTS:-0}" = 1 ]; then
  name=planner-stages-$VENDOR-$([ "$N_SEQ" -gt 0 ] && echo seq || echo burst)
  {
    echo "<!-- $name:begin (generated by bench/run_planner_stages.sh; do not edit by hand) -->"
    echo "### Planner stages: $VENDOR, $([ "$N_SEQ" -gt 0 ] && echo "sequential" || echo "burst")"
    echo
    cat "$WORK/table.md"
    echo "<!-- $name:end -->"
  } >"$WORK/section.md"
  bench/results_section.py bench/RESULTS.md "$WORK/section.md" "$name"
fi

if [ "$PROFILE" = callgrind ]; then
  bench/callgrind_dot.py "$WORK/callgrind.out" --node-threshold "${NODE_THRESHOLD:-1.5}" --edge-threshold 0.5 |
    dot -Tpng -Gdpi="${DPI:-70}" -o bench/planner_burst_profile.png
  callgrind_annotate --inclusive=yes "$WORK/callgrind.out" 2>/dev/null | sed -n '/file:function/,+30p' | cut -c1-160
  [ -n "${CALLGRIND_OUT:-}" ] && cp "$WORK/callgrind.out" "$CALLGRIND_OUT"
  echo "wrote bench/planner_burst_profile.png"
fi
