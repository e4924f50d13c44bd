#!/usr/bin/env bash
# Regenerates the "Bus" section of bench/RESULTS.md (issue 6, item 2): request -> status latency through the real
# planner for each vendor pairing, a raw Cyclone ping-pong (ddsperf) of a similar payload in the same run,
# sustained requests per second with zero loss, and resident memory of each component. Other sections are kept.
#
# Uses an existing build (BUILD_DIR, default build/; needs bin/poinsot, poinsot-planner, poinsot-sim,
# poinsot-monitor). Every DDS process uses the project's loopback-only configuration: the components load
# config/fastdds_profiles.xml / config/cyclonedds.xml by default (the user's FASTRTPS_DEFAULT_PROFILES_FILE /
# CYCLONEDDS_URI are unset here), ddsperf gets CYCLONEDDS_URI=file://config/cyclonedds.xml. Domains 196..199.
# Every process started here is stopped by its pid (SIGTERM, so that Fast DDS cleans /dev/shm).
#
#   BUILD_DIR=... N_SEQ=30 N_BURST=2000 bench/run_bus_bench.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
BIN=$BUILD_DIR/bin
N_SEQ=${N_SEQ:-30}        # sequential single requests (one `poinsot request` process each): unloaded latency
N_BURST=${N_BURST:-2000}  # one requester, all at once: throughput and latency under load
OUT=${OUT:-$ROOT/bench/RESULTS.md}
unset FASTRTPS_DEFAULT_PROFILES_FILE CYCLONEDDS_URI
for exe in poinsot poinsot-planner poinsot-sim poinsot-monitor; do
  [ -x "$BIN/$exe" ] || { echo "missing $BIN/$exe (build first)" >&2; exit 2; }
done
command -v jq >/dev/null || { echo "jq is needed" >&2; exit 2; }

WORK=$(mktemp -d)
PIDS=()
cleanup() {
  for p in "${PIDS[@]:-}"; do
    [ -n "$p" ] && kill -TERM "$p" 2>/dev/null || true
  done
  for p in "${PIDS[@]:-}"; do
    [ -n "$p" ] && timeout 15 tail --pid="$p" -f /dev/null 2>/dev/null || true
  done
  rm -rf "$WORK"
}
trap cleanup EXIT

REQ_BASE='"q0":[0.79509256194387445,0.2980972113136322,-0.39749628143968069,0.34779674637665642],"w0_rad_s":[0.0045649999999999996,-0.00398,-0.0050000000000000001],"qT":[0.84436290552569382,0.39839012480118052,-0.32601353643525854,0.14849837135162386],"wT_rad_s":[0,0,-0.0098333333333333328],"T_s":60,"method":"auto"'

rss_kb() { awk '/^VmRSS/ {print $2}' "/proc/$1/status" 2>/dev/null || echo "?"; }
stop() {  # stop one pid (SIGTERM, bounded wait)
  kill -TERM "$1" 2>/dev/null || true
  timeout 15 tail --pid="$1" -f /dev/null 2>/dev/null || kill -KILL "$1" 2>/dev/null || true
}
# median / p99 / max of numbers on stdin, one per line
stats() { sort -g | awk '{v[NR]=$1} END {if (NR==0) {print "- - -"; exit} m=v[int((NR+1)/2)]; i=int(0.99*(NR-1)+0.5)+1; printf "%.2f %.2f %.2f\n", m, v[i], v[NR]}'; }

ROWS=$WORK/rows.md
RSS_ROWS=$WORK/rss.md
run_pair() {  # name planner_backend requester_backend domain
  local name=$1 pb=$2 rb=$3 dom=$4 dir=$WORK/$1
  mkdir -p "$dir"
  POINSOT_TRANSPORT=$pb "$BIN/poinsot-planner" --domain "$dom" --log-level warn >"$dir/planner.out" 2>"$dir/planner.err" &
  local pl=$!; PIDS+=("$pl")
  POINSOT_TRANSPORT=$pb "$BIN/poinsot-sim" --domain "$dom" --log-level warn >"$dir/sim.out" 2>"$dir/sim.err" &
  local sim=$!; PIDS+=("$sim")
  POINSOT_TRANSPORT=$pb "$BIN/poinsot-monitor" --domain "$dom" --output-dir "" --log-level warn \
    >"$dir/monitor.out" 2>"$dir/monitor.err" &
  local mon=$!; PIDS+=("$mon")
  sleep 3
  local rss_idle_pl; rss_idle_pl=$(rss_kb "$pl")
  : >"$dir/seq.lat"; : >"$dir/seq1.lat"
  local multi=0
  for i in $(seq 1 "$N_SEQ"); do
    POINSOT_TRANSPORT=$rb timeout 60 "$BIN/poinsot" request --domain "$dom" --timeout 20 \
      --json "{\"id\":\"seq-$i\",$REQ_BASE}" >"$dir/seq.out" 2>/dev/null || true
    jq -r 'select(.status=="ok") | .latency_ms' "$dir/seq.out" >>"$dir/seq.lat"
    jq -r 'select(.status=="ok" and .sends==1) | .latency_ms' "$dir/seq.out" >>"$dir/seq1.lat"
    [ "$(jq -r '.sends' "$dir/seq.out")" = 1 ] || multi=$((multi + 1))
  done
  local seq_ok; seq_ok=$(wc -l <"$dir/seq.lat")
  read -r s50 s99 smax < <(stats <"$dir/seq.lat")
  read -r o50 _ omax < <(stats <"$dir/seq1.lat")
  POINSOT_TRANSPORT=$rb timeout 300 "$BIN/poinsot" request --domain "$dom" --timeout 120 --no-profile \
    --repeat "$N_BURST" --json "{\"id\":\"burst\",$REQ_BASE}" --summary "$dir/burst.json" >"$dir/burst.out" 2>&1 || true
  local b; b=$dir/burst.json
  local sent ok resends tmo dup el b50 b99 bmax rps loss
  sent=$(jq .sent "$b"); ok=$(jq .ok "$b"); resends=$(jq .resends "$b"); tmo=$(jq .timeout "$b")
  dup=$(jq .duplicate_statuses "$b"); el=$(jq .elapsed_s "$b")
  b50=$(jq '.latency_ms_p50*100|round/100' "$b"); b99=$(jq '.latency_ms_p99*100|round/100' "$b")
  bmax=$(jq '.latency_ms_max*100|round/100' "$b")
  rps=$(awk -v n="$ok" -v t="$el" 'BEGIN {printf "%.0f", n/t}')
  loss=$((sent - ok))
  echo "| $name | $pb | $rb | $seq_ok/$N_SEQ ($multi re-sent) | $s50 / $s99 / $smax | $o50 / $omax | $ok/$sent, $tmo timeouts, $resends re-sends, $dup duplicates | $b50 / $b99 / $bmax | $rps | $loss |" >>"$ROWS"
  echo "| $name | $rss_idle_pl | $(rss_kb "$pl") | $(rss_kb "$sim") | $(rss_kb "$mon") |" >>"$RSS_ROWS"
  stop "$mon"; stop "$sim"; stop "$pl"
}

: >"$ROWS"; : >"$RSS_ROWS"
run_pair fastdds fastdds fastdds 196
run_pair cyclonedds cyclonedds cyclonedds 197
run_pair mixed-C-planner cyclonedds fastdds 198
run_pair mixed-F-planner fastdds cyclonedds 199

# Raw Cyclone ping-pong, same machine, same run: 200-byte KS samples (a ManeuverRequest is ~200 bytes on the wire).
RAW=$WORK/ddsperf
mkdir -p "$RAW"
PING_SUMMARY="not run (ddsperf not installed)"
if command -v ddsperf >/dev/null; then
  export CYCLONEDDS_URI=file://$ROOT/config/cyclonedds.xml
  timeout 20 ddsperf -i 197 -D 12 pong >"$RAW/pong.out" 2>&1 &
  PONG=$!; PIDS+=("$PONG")
  timeout 20 ddsperf -i 197 -D 10 -Qminmatch:1 -Qinitwait:5 ping size 200 >"$RAW/ping.out" 2>&1 || true
  stop "$PONG"
  unset CYCLONEDDS_URI
  # per-second lines: "... size 200 mean Xus min Xus 50% Xus 90% Xus 99% Xus max Xus cnt N"
  PING_SUMMARY=$(python3 - "$RAW/ping.out" <<'PY'
import re, statistics, sys
p50, p99, mx, cnt = [], [], [], 0
for line in open(sys.argv[1]):
    m = re.search(r' size 200 mean \S+ min \S+ 50% ([\d.]+)us 90% \S+ 99% ([\d.]+)us max ([\d.]+)us cnt (\d+)', line)
    if m:
        p50.append(float(m[1])); p99.append(float(m[2])); mx.append(float(m[3])); cnt += int(m[4])
if not p50:
    print("no ping-pong result")
else:
    print(f"round trip median of per-second medians {statistics.median(p50):.1f} us, worst per-second p99 "
          f"{max(p99):.1f} us, max {max(mx):.1f} us, {cnt} round trips in {len(p50)} s (one-way about half)")
PY
)
fi

ver() { dpkg-query -W -f='${Version}' "$1" 2>/dev/null || echo "?"; }
SECTION=$WORK/section.md
{
  echo "<!-- bus:begin (generated by bench/run_bus_bench.sh; do not edit by hand) -->"
  echo "## Bus"
  echo
  echo "Request → status latency through the real planner (paper case, quasi_optimal, one worker thread), with an idle"
  echo "sim and a monitor on the same domain (the monitor reads every status, as in flight). Latency is the"
  echo "requester's first write → first status sample (\`latency_ms\` of \`poinsot request\`; the profile is written"
  echo "before the status). *Sequential*: $N_SEQ requests, one \`poinsot request\` process each (discovery excluded: it"
  echo "waits for the planner to match; \"re-sent\" counts requests whose first write raced discovery and went out"
  echo "again after 0.25 s). *Burst*: one requester writes $N_BURST requests at once (\`--repeat $N_BURST --no-profile\`);"
  echo "requests/s = answered / elapsed, zero loss when every request got exactly one status and none timed out."
  echo "A re-sent request's latency includes the requester's re-send delay (0.25 s early re-send when nothing was"
  echo "answered yet, else the 1 s period): the \"sent once\" column is the path itself, p99 / max show the race of"
  echo "a fresh requester's first writes with discovery (its writer can report a match before the planner's reader"
  echo "has matched it back, and volatile samples are then dropped; docs in tools/request.cpp)."
  echo "Loopback only, 2 CPUs shared with other jobs; figures in ms unless stated."
  echo
  echo "- Machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
  echo "- Versions: Poinsot $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- planner_component sim_component monitor_component component_kit transport tools solver || echo " (working tree with uncommitted changes)"), Fast DDS $(ver libfastrtps-dev) (fastrtps), Cyclone DDS $(ver cyclonedds-dev) (ddsperf $(ver cyclonedds-tools)), $(g++ --version | head -1)"
  echo "- Command: \`BUILD_DIR=$(basename "$BUILD_DIR") N_SEQ=$N_SEQ N_BURST=$N_BURST bench/run_bus_bench.sh\`"
  echo "- Date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo
  echo "| run | planner (+sim, monitor) | requester | sequential answered | sequential median / p99 / max | sent once: median / max | burst answered | burst median / p99 / max | burst requests/s | lost |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  cat "$ROWS"
  echo
  echo "Raw DDS on the same machine in the same run, Cyclone \`ddsperf -i 197 ping size 200\` ↔ \`ddsperf pong\`"
  echo "(reliable, keep-last 1, loopback config): $PING_SUMMARY."
  echo "No raw Fast DDS ping-pong tool is installed here (Fast DDS ships none in the Debian package), so the Fast DDS"
  echo "rows have no raw counterpart in this run."
  echo
  echo "Resident memory (VmRSS, kB) of each component: planner idle (3 s after start) and after the sequential and"
  echo "burst requests (statuses are never disposed: ~300 B per request, docs/planner.md), sim and monitor at the end."
  echo
  echo "| run | planner idle | planner after $((N_SEQ + N_BURST)) requests | sim | monitor |"
  echo "|---|---|---|---|---|"
  cat "$RSS_ROWS"
  echo
  echo "Not measured here: 100 spacecraft served by one planner at 1 Hz each."
  echo "<!-- bus:end -->"
} >"$SECTION"

[ -f "$OUT" ] || printf '# Poinsot benchmark results\n\n' >"$OUT"
python3 - "$OUT" "$SECTION" <<'PY'
import re, sys
out, sec = sys.argv[1], open(sys.argv[2]).read()
text = open(out).read()
if '<!-- bus:begin' in text:
    text = re.sub(r'<!-- bus:begin.*?<!-- bus:end -->\n?', lambda m: sec, text, flags=re.S)
else:
    text = text.rstrip('\n') + '\n\n' + sec
open(out, 'w').write(text)
PY
cat "$SECTION"
