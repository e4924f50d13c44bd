#!/usr/bin/env bash
# Regenerates the "Bus" section of bench/RESULTS.md (issue 6, item 2): request -> status latency through the real
# planner for each vendor pairing, next to a raw ping-pong of the same pairing and sample size in the same run
# (bench_raw_pingpong; Cyclone's ddsperf as a cross-check), sustained requests per second with zero loss, resident
# memory of each component, a fleet (1000 spacecraft at 1 Hz each by default) against one planner per vendor
# (bench_fleet_load, planner CPU and RSS), "Faults under load": the planner SIGKILLed and restarted while a fleet
# load runs, and issue 15's targets judged on the figures of the same run. Other sections of RESULTS.md are kept.
#
# Uses an existing build (BUILD_DIR, default build/; needs bin/poinsot, poinsot-planner, poinsot-sim,
# poinsot-monitor, bench_raw_pingpong, bench_fleet_load). Every DDS process uses the project's loopback-only
# configuration: the components and bench_fleet_load load config/fastdds_profiles.xml / config/cyclonedds.xml by
# default (the user's FASTRTPS_DEFAULT_PROFILES_FILE / CYCLONEDDS_URI are unset here), bench_raw_pingpong loads the
# same files itself before its participant, ddsperf gets CYCLONEDDS_URI=file://config/cyclonedds.xml. Domains
# DOMAIN_BASE..DOMAIN_BASE+3 only (196..199 by default). Every process started here is stopped by its pid
# (SIGTERM, so that Fast DDS cleans /dev/shm); the only SIGKILL is the fault run's planner, on Cyclone DDS by
# default (no /dev/shm files).
#
# Knobs (environment; the defaults took 4.5 minutes on the shared 2-core machine at load average ~5):
#   BUILD_DIR=build      build tree to use
#   N_SEQ=30             sequential single requests per pairing (one `poinsot request` process each)
#   N_BURST=2000         requests of the burst (one requester, all at once)
#   N_RAW=10000          measured raw ping-pong round trips per pairing (after RAW_WARMUP=1000)
#   N_RAW_PACED=200      and again paced as the steady load, 1/STEADY_RATE_HZ apart (both sides idle between)
#   METHOD=quasi_optimal the requests' method for the latency rows (sequential, burst, steady; the fleet and fault
#                        loads keep the planner's default, auto, as an operator would send)
#   STEADY_RATE_HZ=20 STEADY_DURATION_S=10   steady: one spacecraft, one requester that stays matched, a request
#                        every 1/STEADY_RATE_HZ s: request -> status on a live connection, per vendor pairing
#   FLEET_SPACECRAFT=1000 FLEET_RATE_HZ=1 FLEET_DURATION_S=30  the fleet load (requests per second per spacecraft)
#   FAULT_SPACECRAFT=100 the fault run's fleet
#   FLEET_VENDORS="fastdds cyclonedds"                           planner (and generator, monitor) vendor per fleet run
#   FLEET_WORKERS=1      the fleet planner's worker_threads (requests sharded by spacecraft id, docs/planner.md)
#   FLEET_METHOD=auto    the fleet requests' method (empty: none, the planner's default_method, auto)
#   FAULT_VENDORS=cyclonedds  planners to SIGKILL under load; adding fastdds runs `fastdds shm clean` afterwards (a
#                        killed Fast DDS process leaves /dev/shm files, and that also removes other processes' orphans)
#   FAULT_DURATION_S=20 FAULT_KILL_AT_S=8 FAULT_RESTART_DELAY_S=2   fault run: load length, kill time after the
#                        load started, and the pause before the new planner starts
#   OUT=bench/RESULTS.md
#   DOMAIN_BASE=196      the four DDS domains used are DOMAIN_BASE .. DOMAIN_BASE + 3
#
#   BUILD_DIR=build-busbench bench/run_bus_bench.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
BIN=$BUILD_DIR/bin
N_SEQ=${N_SEQ:-30}        # sequential single requests (one `poinsot request` process each): unloaded latency
N_BURST=${N_BURST:-2000}  # one requester, all at once: throughput and latency under load
N_RAW=${N_RAW:-10000}
RAW_WARMUP=${RAW_WARMUP:-1000}
N_RAW_PACED=${N_RAW_PACED:-200}
METHOD=${METHOD:-quasi_optimal}
STEADY_RATE_HZ=${STEADY_RATE_HZ:-20}
STEADY_DURATION_S=${STEADY_DURATION_S:-10}
FLEET_SPACECRAFT=${FLEET_SPACECRAFT:-1000}
FAULT_SPACECRAFT=${FAULT_SPACECRAFT:-100}
FLEET_RATE_HZ=${FLEET_RATE_HZ:-1}
FLEET_DURATION_S=${FLEET_DURATION_S:-30}
FLEET_VENDORS=${FLEET_VENDORS:-fastdds cyclonedds}
FLEET_WORKERS=${FLEET_WORKERS:-1}
FLEET_METHOD=${FLEET_METHOD-auto}
FAULT_VENDORS=${FAULT_VENDORS:-cyclonedds}
FAULT_DURATION_S=${FAULT_DURATION_S:-20}
FAULT_KILL_AT_S=${FAULT_KILL_AT_S:-8}
FAULT_RESTART_DELAY_S=${FAULT_RESTART_DELAY_S:-2}
OUT=${OUT:-$ROOT/bench/RESULTS.md}
DOMAIN_BASE=${DOMAIN_BASE:-196}
D1=$DOMAIN_BASE D2=$((DOMAIN_BASE + 1)) D3=$((DOMAIN_BASE + 2)) D4=$((DOMAIN_BASE + 3))
unset FASTRTPS_DEFAULT_PROFILES_FILE CYCLONEDDS_URI
for exe in poinsot poinsot-planner poinsot-sim poinsot-monitor bench_raw_pingpong bench_fleet_load; do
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

REQ_BASE='"q0":[0.79509256194387445,0.2980972113136322,-0.39749628143968069,0.34779674637665642],"w0_rad_s":[0.0045649999999999996,-0.00398,-0.0050000000000000001],"qT":[0.84436290552569382,0.39839012480118052,-0.32601353643525854,0.14849837135162386],"wT_rad_s":[0,0,-0.0098333333333333328],"T_s":60,"method":"'"$METHOD"'"'

rss_kb() { awk '/^VmRSS/ {print $2}' "/proc/$1/status" 2>/dev/null || echo "?"; }
forget() {  # drop a pid that has exited from PIDS, so that cleanup never signals a reused pid
  local keep=() p
  for p in "${PIDS[@]:-}"; do [ -n "$p" ] && [ "$p" != "$1" ] && keep+=("$p"); done
  PIDS=("${keep[@]:-}")
}
stop() {  # stop one pid (SIGTERM, bounded wait)
  kill -TERM "$1" 2>/dev/null || true
  timeout 15 tail --pid="$1" -f /dev/null 2>/dev/null || kill -KILL "$1" 2>/dev/null || true
  forget "$1"
}
# median / p99 / max of numbers on stdin, one per line
stats() { sort -g | awk '{v[NR]=$1} END {if (NR==0) {print "- - -"; exit} m=v[int((NR+1)/2)]; i=int(0.99*(NR-1)+0.5)+1; printf "%.2f %.2f %.2f\n", m, v[i], v[NR]}'; }

ROWS=$WORK/rows.md
RSS_ROWS=$WORK/rss.md
steady_load() {  # requester_vendor domain id_prefix out (out.json, out.err)
  POINSOT_TRANSPORT=$1 timeout $((STEADY_DURATION_S + 60)) "$BIN/bench_fleet_load" --domain "$2" --spacecraft 1 \
    --prefix "$3" --rate-hz "$STEADY_RATE_HZ" --duration "$STEADY_DURATION_S" --method "$METHOD" \
    >"$4.json" 2>"$4.err" || echo "steady load $4: exit $? ($(tail -1 "$4.err"))" >&2
}
# /proc/<pid>/stat: utime + stime in clock ticks (fields 14, 15; counted after the ")" that ends the name).
cpu_ticks() { sed 's/^.*) //' "/proc/$1/stat" 2>/dev/null | awk '{print $12 + $13}' || echo 0; }
CLK_TCK=$(getconf CLK_TCK)
TICK_US=$((1000000 / CLK_TCK))
burst() {  # requester_vendor domain id out [pid ...]: N_BURST requests at once from a new requester; writes
  # out.json; out_rate: requests/s after the probe, answered / everything per s, lost, the probe's wait (ms); and
  # out_cpu: the CPU time per answer (µs) of each pid given (over the requester's whole run), then of the requester
  # process itself (start-up and discovery included). The burst proper is the requests after the probe, from its
  # answer to the last answer; the probe's wait is discovery and, for a reader that joins a busy planner, its
  # transient-local history, printed beside.
  local rb=$1 dom=$2 id=$3 out=$4
  shift 4
  local before=() p
  for p in "$@"; do before+=("$(cpu_ticks "$p")"); done
  local TIMEFORMAT='%U %S'
  { time POINSOT_TRANSPORT=$rb timeout 300 "$BIN/poinsot" request --domain "$dom" --timeout 120 --no-profile \
    --repeat "$N_BURST" --json "{\"id\":\"$id\",$REQ_BASE}" --summary "$out.json" >"$out.out" 2>&1 || true; } \
    2>"$out.time"
  local ok sent el bs i cpu=""
  ok=$(jq .ok "$out.json"); sent=$(jq .sent "$out.json"); el=$(jq .elapsed_s "$out.json"); bs=$(jq .burst_s "$out.json")
  echo "$(awk -v n="$ok" -v t="$bs" 'BEGIN {printf "%.0f", (n - 1) / t}')" \
    "$(awk -v n="$ok" -v t="$el" 'BEGIN {printf "%.0f", n / t}')" "$((sent - ok))" \
    "$(jq '.probe_s*1000|round' "$out.json")" >"${out}_rate"
  i=0
  for p in "$@"; do
    cpu+="$(( ($(cpu_ticks "$p") - before[i]) * TICK_US / (ok > 0 ? ok : 1) )) "
    i=$((i + 1))
  done
  echo "$cpu$(awk -v n="$ok" '{printf "%.0f", ($1 + $2) * 1e6 / (n > 0 ? n : 1)}' "$out.time")" >"${out}_cpu"
}
run_pair() {  # name planner_backend requester_backend domain
  local name=$1 pb=$2 rb=$3 dom=$4 dir=$WORK/$1
  mkdir -p "$dir"
  POINSOT_TRANSPORT=$pb "$BIN/poinsot-planner" --domain "$dom" --log-level warn >"$dir/planner.out" 2>"$dir/planner.err" &
  local pl=$!; PIDS+=("$pl")
  sleep 3
  local rss_idle_pl; rss_idle_pl=$(rss_kb "$pl")
  # Steady with the planner alone on the domain: the same load as the steady run below, without the sim and the
  # monitor, which read every status and profile too and wake on each of them on the same two cores.
  steady_load "$rb" "$dom" alone- "$dir/steady-alone"
  # And the burst, planner alone: what the planner's path takes when it has the two cores to itself. It also
  # leaves the planner holding its full retention of statuses, as one that has run a while does, for the runs
  # below (on Fast DDS each status write costs time linear in that history, docs/planner.md "Limits").
  burst "$rb" "$dom" burst-alone "$dir/burst-alone" "$pl"
  POINSOT_TRANSPORT=$pb "$BIN/poinsot-sim" --domain "$dom" --log-level warn >"$dir/sim.out" 2>"$dir/sim.err" &
  local sim=$!; PIDS+=("$sim")
  POINSOT_TRANSPORT=$pb "$BIN/poinsot-monitor" --domain "$dom" --output-dir "" --log-level warn \
    >"$dir/monitor.out" 2>"$dir/monitor.err" &
  local mon=$!; PIDS+=("$mon")
  sleep 3
  : >"$dir/seq.lat"; : >"$dir/seq1.lat"; : >"$dir/seq.solve"
  local multi=0
  for i in $(seq 1 "$N_SEQ"); do
    POINSOT_TRANSPORT=$rb timeout 60 "$BIN/poinsot" request --domain "$dom" --timeout 20 \
      --json "{\"id\":\"seq-$i\",$REQ_BASE}" >"$dir/seq.out" 2>/dev/null || true
    jq -r 'select(.status=="ok") | .latency_ms' "$dir/seq.out" >>"$dir/seq.lat"
    jq -r 'select(.status=="ok" and .sends==1) | .latency_ms' "$dir/seq.out" >>"$dir/seq1.lat"
    jq -r 'select(.status=="ok") | .solve_time_us' "$dir/seq.out" >>"$dir/seq.solve"
    [ "$(jq -r '.sends' "$dir/seq.out")" = 1 ] || multi=$((multi + 1))
  done
  local seq_ok; seq_ok=$(wc -l <"$dir/seq.lat")
  read -r s50 s99 smax < <(stats <"$dir/seq.lat")
  read -r o50 _ omax < <(stats <"$dir/seq1.lat")
  echo "$o50" >"$dir/once_median_ms"  # for the raw comparison below
  stats <"$dir/seq.solve" | cut -d' ' -f1 >"$dir/solve_median_us"
  burst "$rb" "$dom" burst "$dir/burst" "$pl" "$sim" "$mon"
  local b; b=$dir/burst.json
  local sent ok resends tmo dup probe_ms b50 b99 bmax rps rps_all loss
  sent=$(jq .sent "$b"); ok=$(jq .ok "$b"); resends=$(jq .resends "$b"); tmo=$(jq .timeout "$b")
  dup=$(jq .duplicate_statuses "$b")
  b50=$(jq '.latency_ms_p50*100|round/100' "$b"); b99=$(jq '.latency_ms_p99*100|round/100' "$b")
  bmax=$(jq '.latency_ms_max*100|round/100' "$b")
  read -r rps rps_all loss probe_ms <"$dir/burst_rate"
  echo "| $name | $pb | $rb | $seq_ok/$N_SEQ ($multi re-sent) | $s50 / $s99 / $smax | $o50 / $omax | $ok/$sent, $tmo timeouts, $resends re-sends, $dup duplicates | $b50 / $b99 / $bmax | $probe_ms | $rps | $rps_all | $loss |" >>"$ROWS"
  echo "| $name | $rss_idle_pl | $(rss_kb "$pl") | $(rss_kb "$sim") | $(rss_kb "$mon") |" >>"$RSS_ROWS"
  # Steady: one requester that stays matched, one request at a time (20 Hz against sub-ms answers), so that the
  # latency is the path itself with no discovery race in it.
  steady_load "$rb" "$dom" steady- "$dir/steady"
  stop "$mon"; stop "$sim"; stop "$pl"
}

: >"$ROWS"; : >"$RSS_ROWS"
run_pair fastdds fastdds fastdds "$D1"
run_pair cyclonedds cyclonedds cyclonedds "$D2"
run_pair mixed-C-planner cyclonedds fastdds "$D3"
run_pair mixed-F-planner fastdds cyclonedds "$D4"

# Raw ping-pong per pairing, same run: the requester's vendor pings, the planner's vendor pongs. Samples exactly as
# large on the wire as a ManeuverRequest (bench_raw_pingpong sizes them with the project's Fast DDS type).
RAW_ROWS=$WORK/raw.md
: >"$RAW_ROWS"
RAW_BYTES=""
raw_pingpong() {  # ping_vendor pong_vendor domain out_json round_trips pause_ms
  local pv=$1 qv=$2 dom=$3 out=$4 n=$5 pause=$6
  "$BIN/bench_raw_pingpong" --vendor "$qv" --role pong --domain "$dom" --max-seconds 240 \
    >"$out.pong.out" 2>"$out.pong.err" &
  local pong=$!; PIDS+=("$pong")
  timeout 240 "$BIN/bench_raw_pingpong" --vendor "$pv" --role ping --domain "$dom" --round-trips "$n" \
    --warmup "$RAW_WARMUP" --pause-ms "$pause" >"$out" 2>"$out.err" || echo "raw ping-pong $out failed: $(cat "$out.err")" >&2
  # the pong leaves on the ping's stop sample; stop() only if it did not
  timeout 10 tail --pid="$pong" -f /dev/null 2>/dev/null || true
  stop "$pong"
}
run_raw() {  # pair_name ping_vendor pong_vendor domain
  local name=$1 pv=$2 qv=$3 dom=$4 dir=$WORK/raw-$1
  mkdir -p "$dir"
  raw_pingpong "$pv" "$qv" "$dom" "$dir/ping.json" "$N_RAW" 0
  # Paced as the steady load is: both sides idle between round trips, as the planner and its requester are.
  raw_pingpong "$pv" "$qv" "$dom" "$dir/paced.json" "$N_RAW_PACED" "$(awk -v r="$STEADY_RATE_HZ" 'BEGIN {print 1000 / r}')"
  [ -s "$dir/ping.json" ] && RAW_BYTES=$(jq .sample_bytes "$dir/ping.json")
  echo "$pv $qv" >"$dir/vendors"
}
# One row per pairing, written after the fleet runs: the planner's figures are the sequential sent-once median
# and, for one-vendor pairs, the median of the fleet load (thousands of requests, no discovery race).
raw_row() {  # pair_name fleet_vendor|-
  local name=$1 fv=$2 dir=$WORK/raw-$1 pv qv
  read -r pv qv <"$dir/vendors"
  local j=$dir/ping.json planner_ms solve_us fleet_ms="–"
  planner_ms=$(cat "$WORK/$name/once_median_ms" 2>/dev/null || echo "-")
  solve_us=$(cat "$WORK/$name/solve_median_us" 2>/dev/null || echo "-")
  [ "$fv" != - ] && [ -s "$WORK/fleet-$fv/load.json" ] && fleet_ms=$(jq '.latency_ms_p50*100|round/100' "$WORK/fleet-$fv/load.json")
  if [ ! -s "$j" ]; then
    echo "| $name | $pv → $qv | – | failed | – | $planner_ms | $fleet_ms | $solve_us | – |" >>"$RAW_ROWS"
    return
  fi
  local n tmo rb sb m99 mx md ratio ratio_fleet
  n=$(jq .round_trips "$j"); tmo=$(jq .timeouts "$j"); rb=$(jq .request_bytes "$j"); sb=$(jq .sample_bytes "$j")
  md=$(jq '.rtt_us_median*10|round/10' "$j"); m99=$(jq '.rtt_us_p99*10|round/10' "$j"); mx=$(jq '.rtt_us_max*10|round/10' "$j")
  ratio_of() { awk -v p="$1" -v r="$md" 'BEGIN {if (p+0 > 0 && r+0 > 0) printf "%.0f×", p*1000/r; else print "–"}'; }
  ratio=$(ratio_of "$planner_ms"); ratio_fleet=$(ratio_of "$fleet_ms")
  echo "| $name | $pv → $qv | $rb / $sb | $md / $m99 / $mx | $n ($tmo timeouts) | $planner_ms | $fleet_ms | $solve_us | $ratio / $ratio_fleet |" >>"$RAW_ROWS"
}
run_raw fastdds fastdds fastdds "$D1"
run_raw cyclonedds cyclonedds cyclonedds "$D2"
run_raw mixed-C-planner fastdds cyclonedds "$D3"
run_raw mixed-F-planner cyclonedds fastdds "$D4"

# Cross-check: Cyclone's own ddsperf ping-pong, same machine, same run, KS samples of the same size.
RAW=$WORK/ddsperf
mkdir -p "$RAW"
DDSPERF_SIZE=${RAW_BYTES:-200}
PING_SUMMARY="not run (ddsperf not installed)"
if command -v ddsperf >/dev/null; then
  export CYCLONEDDS_URI=file://$ROOT/config/cyclonedds.xml
  timeout 20 ddsperf -i "$D2" -D 12 pong >"$RAW/pong.out" 2>&1 &
  PONG=$!; PIDS+=("$PONG")
  timeout 20 ddsperf -i "$D2" -D 10 -Qminmatch:1 -Qinitwait:5 ping size "$DDSPERF_SIZE" >"$RAW/ping.out" 2>&1 || true
  stop "$PONG"
  # per-second lines: "... size N mean Xus min Xus 50% Xus 90% Xus 99% Xus max Xus cnt N". ddsperf records half
  # the round trip, (now - the ping's source timestamp) / 2 in its pong handler (src/tools/ddsperf/ddsperf.c,
  # process_pong): a one-way estimate. Doubled here, to compare round trip with round trip.
  PING_SUMMARY=$(python3 - "$RAW/ping.out" <<'PY'
import re, statistics, sys
p50, p99, mx, cnt = [], [], [], 0
for line in open(sys.argv[1]):
    m = re.search(r' size \d+ mean \S+ min \S+ 50% ([\d.]+)us 90% \S+ 99% ([\d.]+)us max ([\d.]+)us cnt (\d+)', line)
    if m:
        p50.append(2 * float(m[1])); p99.append(2 * float(m[2])); mx.append(2 * float(m[3])); cnt += int(m[4])
if not p50:
    print("no ping-pong result")
else:
    open(sys.argv[1] + ".median_us", "w").write(f"{statistics.median(p50):.1f}\n")
    print(f"round trip (twice the one-way figure ddsperf prints) median of per-second medians "
          f"{statistics.median(p50):.1f} us, worst per-second p99 {max(p99):.1f} us, max {max(mx):.1f} us, {cnt} round "
          f"trips in {len(p50)} s")
PY
)
  # The vendor's own floor at the steady load's pacing: ddsperf pings STEADY_RATE_HZ times a second, so every
  # round trip starts with both sides asleep, as a request to an idle planner does. Per-second lines carry
  # STEADY_RATE_HZ samples each, so the overall p99 is at least the second largest per-second maximum.
  timeout $((STEADY_DURATION_S + 10)) ddsperf -i "$D2" -D $((STEADY_DURATION_S + 2)) pong >"$RAW/pong-paced.out" 2>&1 &
  PONG=$!; PIDS+=("$PONG")
  timeout $((STEADY_DURATION_S + 8)) ddsperf -i "$D2" -D "$STEADY_DURATION_S" -Qminmatch:1 -Qinitwait:5 \
    ping "${STEADY_RATE_HZ}Hz" size "$DDSPERF_SIZE" >"$RAW/ping-paced.out" 2>&1 || true
  stop "$PONG"
  unset CYCLONEDDS_URI
  python3 - "$RAW/ping-paced.out" <<'PY' || true
import json, re, statistics, sys
p50, mx, cnt = [], [], 0
for line in open(sys.argv[1]):
    m = re.search(r' size \d+ mean \S+ min \S+ 50% ([\d.]+)us 90% \S+ 99% \S+ max ([\d.]+)us cnt (\d+)', line)
    if m:
        p50.append(2 * float(m[1])); mx.append(2 * float(m[2])); cnt += int(m[3])
if len(mx) >= 2:
    json.dump({"rtt_us_median": statistics.median(p50), "rtt_us_p99_at_least": sorted(mx)[-2],
               "rtt_us_max": max(mx), "round_trips": cnt}, open(sys.argv[1] + ".json", "w"))
PY
fi

start_planner() {  # vendor domain dir tag [planner flags...] -> pid in $PLANNER
  local v=$1 dom=$2 d=$3 tag=$4; shift 4
  POINSOT_TRANSPORT=$v "$BIN/poinsot-planner" --domain "$dom" --log-level warn "$@" >"$d/planner-$tag.out" \
    2>"$d/planner-$tag.err" &
  PLANNER=$!; PIDS+=("$PLANNER")
}
start_monitor() {  # vendor domain dir -> pid in $MONITOR; its stdout lines get a unix-time prefix (gap report)
  POINSOT_TRANSPORT=$1 "$BIN/poinsot-monitor" --domain "$2" --output-dir "" --log-level warn \
    > >(while IFS= read -r l; do printf '%s %s\n' "$EPOCHREALTIME" "$l"; done >"$3/monitor.out") 2>"$3/monitor.err" &
  MONITOR=$!; PIDS+=("$MONITOR")
}

# FLEET_SPACECRAFT at FLEET_RATE_HZ each against one planner per vendor (planner + monitor only: the sim flies one spacecraft).
FLEET_ROWS=$WORK/fleet.md
: >"$FLEET_ROWS"
run_fleet() {  # vendor domain
  local v=$1 dom=$2 dir=$WORK/fleet-$1
  mkdir -p "$dir"
  start_planner "$v" "$dom" "$dir" a --worker-threads "$FLEET_WORKERS"; local pl=$PLANNER
  start_monitor "$v" "$dom" "$dir"; local mon=$MONITOR
  sleep 3
  local rss0 t0 c0 t1 c1 rss1 cpu
  rss0=$(rss_kb "$pl"); c0=$(cpu_ticks "$pl"); t0=$EPOCHREALTIME
  POINSOT_TRANSPORT=$v timeout $((FLEET_DURATION_S + 120)) "$BIN/bench_fleet_load" --domain "$dom" \
    --spacecraft "$FLEET_SPACECRAFT" --rate-hz "$FLEET_RATE_HZ" --duration "$FLEET_DURATION_S" --method "$FLEET_METHOD" \
    >"$dir/load.json" 2>"$dir/load.err" || echo "fleet load on $v: exit $? ($(tail -1 "$dir/load.err"))" >&2
  c1=$(cpu_ticks "$pl"); t1=$EPOCHREALTIME; rss1=$(rss_kb "$pl")
  cpu=$(awk -v a="$c0" -v b="$c1" -v x="$t0" -v y="$t1" -v hz="$CLK_TCK" 'BEGIN {printf "%.1f", (b-a)/hz/(y-x)*100}')
  local alarms; alarms=$(grep -c 'ALARM' "$dir/monitor.out" || true)
  stop "$mon"; stop "$pl"
  sleep 0.2
  local j=$dir/load.json
  if [ ! -s "$j" ]; then
    echo "| $v | failed: $(tail -1 "$dir/load.err") | | | | | | | | | |" >>"$FLEET_ROWS"
    return
  fi
  echo "| $v | $FLEET_SPACECRAFT × $FLEET_RATE_HZ Hz, $FLEET_DURATION_S s | $(jq .sent "$j") | $(jq .answered "$j") | $(jq .lost "$j") | $(jq .duplicates "$j") | $(jq '"\(.resent_requests) (\(.resends))"' -r "$j") | $(jq .profiles "$j") | $(jq -r '"\(.latency_ms_p50*100|round/100) / \(.latency_ms_p99*100|round/100) / \(.latency_ms_max*100|round/100)"' "$j") | $(jq -r '"\(.send_rate_hz*10|round/10) / \(.answer_rate_hz*10|round/10)"' "$j") | $cpu | $rss0 → $rss1 | $alarms |" >>"$FLEET_ROWS"
}
for v in $FLEET_VENDORS; do
  case $v in
    fastdds) run_fleet fastdds "$D1" ;;
    cyclonedds) run_fleet cyclonedds "$D2" ;;
    *) echo "FLEET_VENDORS: unknown vendor $v" >&2; exit 2 ;;
  esac
done

raw_row fastdds fastdds
raw_row cyclonedds cyclonedds
raw_row mixed-C-planner -
raw_row mixed-F-planner -

# Faults under load: the fleet load runs, the planner is SIGKILLed, a new one starts FAULT_RESTART_DELAY_S later.
FAULT_ROWS=$WORK/faults.md
FAULT_NOTES=$WORK/fault_notes.md
: >"$FAULT_ROWS"; : >"$FAULT_NOTES"
SHM_CLEANED=""
run_fault() {  # vendor domain
  local v=$1 dom=$2 dir=$WORK/fault-$1
  mkdir -p "$dir"
  start_planner "$v" "$dom" "$dir" a; local pa=$PLANNER
  start_monitor "$v" "$dom" "$dir"; local mon=$MONITOR
  sleep 3
  POINSOT_TRANSPORT=$v timeout $((FAULT_DURATION_S + 120)) "$BIN/bench_fleet_load" --domain "$dom" \
    --spacecraft "$FAULT_SPACECRAFT" --rate-hz "$FLEET_RATE_HZ" --duration "$FAULT_DURATION_S" \
    --answers-log "$dir/answers.log" >"$dir/load.json" 2>"$dir/load.err" &
  local load=$!; PIDS+=("$load")
  local load_t=$EPOCHREALTIME
  sleep "$FAULT_KILL_AT_S"
  local kill_t=$EPOCHREALTIME
  kill -KILL "$pa" 2>/dev/null || true
  { wait "$pa"; } 2>/dev/null || true  # reaped here, so bash prints no "Killed" job notice
  forget "$pa"
  sleep "$FAULT_RESTART_DELAY_S"
  local restart_t=$EPOCHREALTIME
  start_planner "$v" "$dom" "$dir" b; local pb=$PLANNER
  local rc=0
  wait "$load" || rc=$?
  forget "$load"
  sleep 4  # let the monitor print what it has
  stop "$mon"; stop "$pb"
  sleep 0.2  # the monitor's time-stamping reader finishes its file
  if [ "$v" = fastdds ] && command -v fastdds >/dev/null; then
    fastdds shm clean >/dev/null 2>&1 || true
    SHM_CLEANED=yes
  fi
  local j=$dir/load.json
  if [ ! -s "$j" ]; then
    echo "| $v | failed (exit $rc): $(tail -1 "$dir/load.err") | | | | | | | | |" >>"$FAULT_ROWS"
    return
  fi
  # First answer after the restart (the old planner is dead by then), last one before the kill.
  local first_after last_before
  first_after=$(awk -v t="$restart_t" '$1 > t {print $1; exit}' "$dir/answers.log")
  last_before=$(awk -v t="$kill_t" '$1 <= t {x=$1} END {print x}' "$dir/answers.log")
  local r2a k2a l2a
  r2a=$(awk -v a="$restart_t" -v b="$first_after" 'BEGIN {if (b == "") print "none"; else printf "%.2f", b-a}')
  k2a=$(awk -v a="$kill_t" -v b="$first_after" 'BEGIN {if (b == "") print "none"; else printf "%.2f", b-a}')
  l2a=$(awk -v a="$last_before" -v b="$first_after" 'BEGIN {if (a == "" || b == "") print "–"; else printf "%.2f", b-a}')
  # The monitor's gap report: its liveliness alarm and recovery for the planner, in seconds after the kill.
  local lost_line alive_line missing mon_txt
  lost_line=$(grep -m1 'lost liveliness: planner' "$dir/monitor.out" || true)
  alive_line=$(grep -m1 'planner/.* alive again' "$dir/monitor.out" || true)
  missing=$(grep -c 'missing answer' "$dir/monitor.out" || true)
  if [ -n "$lost_line" ]; then
    mon_txt="ALARM lost liveliness at +$(awk -v a="$kill_t" -v b="${lost_line%% *}" 'BEGIN {printf "%.2f", b-a}') s"
  else
    mon_txt="no liveliness alarm"
  fi
  if [ -n "$alive_line" ]; then
    mon_txt="$mon_txt, alive again at +$(awk -v a="$kill_t" -v b="${alive_line%% *}" 'BEGIN {printf "%.2f", b-a}') s"
  fi
  mon_txt="$mon_txt; $missing 'missing answer' alarms"
  echo "| $v | $FAULT_SPACECRAFT × $FLEET_RATE_HZ Hz, $FAULT_DURATION_S s; kill at +$(awk -v a="$load_t" -v b="$kill_t" 'BEGIN {printf "%.1f", b-a}') s, restart +$FAULT_RESTART_DELAY_S s | $(jq .sent "$j") | $(jq .answered "$j") | $(jq .lost "$j") | $(jq .duplicates "$j") | $(jq -r '"\(.resent_requests) (\(.resends))"' "$j") | $k2a / $r2a | $l2a | $(jq -r '.latency_ms_max|round' "$j") | $mon_txt |" >>"$FAULT_ROWS"
  {
    echo "- $v monitor lines about the planner (seconds after the kill):"
    grep -E 'planner/' "$dir/monitor.out" | awk -v a="$kill_t" '{t=$1; $1=""; printf "  `%+.2f s%s`\n", t-a, $0}' | head -6
  } >>"$FAULT_NOTES"
}
for v in $FAULT_VENDORS; do
  case $v in
    cyclonedds) run_fault cyclonedds "$D3" ;;
    fastdds) run_fault fastdds "$D4" ;;
    *) echo "FAULT_VENDORS: unknown vendor $v" >&2; exit 2 ;;
  esac
done

# Issue 15's targets, each judged on figures of this run only.
TARGETS=$WORK/targets.md
python3 - "$WORK" "$FLEET_VENDORS" "$STEADY_RATE_HZ" >"$TARGETS" <<'PY'
import json, os, sys
work, fleet_vendors, steady_rate_hz = sys.argv[1], sys.argv[2].split(), sys.argv[3]
ncpu = os.cpu_count() or 1
def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None
def number(path):
    try:
        return float(open(path).read().split()[0])
    except (OSError, ValueError, IndexError):
        return None
def verdict(ok):
    return "–" if ok is None else ("met" if ok else "**not met**")
print("| pairing (planner / requester) | raw round trip median, back to back / paced (µs) | solve median (µs) "
      "| target: k × paced raw + solve (µs) | steady request → status median (µs) | median target "
      "| steady / back-to-back raw | steady p99 (µs), target ≤ 1000 | p99 target "
      "| planner alone: steady median / p99 (µs), targets "
      "| burst requests/s (lost), target ≥ 10,000, 0 lost | burst target "
      "| planner alone: burst requests/s (lost), target "
      "| burst CPU per answer (µs): planner + sim + monitor + requester = total: the cores' ceiling |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
pairs = [("cyclonedds", "cyclonedds / cyclonedds", 2), ("fastdds", "fastdds / fastdds", 3),
         ("mixed-C-planner", "cyclonedds / fastdds", 3), ("mixed-F-planner", "fastdds / cyclonedds", 3)]
for name, label, k in pairs:
    raw = load(f"{work}/raw-{name}/ping.json")
    b2b_us = raw["rtt_us_median"] if raw else None
    paced = load(f"{work}/raw-{name}/paced.json")
    raw_us = paced["rtt_us_median"] if paced else None
    solve_us = number(f"{work}/{name}/solve_median_us")
    steady = load(f"{work}/{name}/steady.json")
    bound = k * raw_us + solve_us if raw_us is not None and solve_us is not None else None
    med = steady["latency_ms_p50"] * 1000 if steady else None
    p99 = steady["latency_ms_p99"] * 1000 if steady else None
    lost = steady["lost"] if steady else None
    alone = load(f"{work}/{name}/steady-alone.json")
    if alone and bound is not None:
        a50, a99 = alone["latency_ms_p50"] * 1000, alone["latency_ms_p99"] * 1000
        alone_cell = (f"{a50:.0f} / {a99:.0f} ({alone['lost']} lost): {verdict(a50 <= bound and alone['lost'] == 0)}"
                      f" / {verdict(a99 <= 1000 and alone['lost'] == 0)}")
    else:
        alone_cell = "–"
    def burst_of(file):  # requests/s after the probe, lost, probe wait (ms); None where not measured
        try:
            rps, _, lost, probe_ms = open(f"{work}/{name}/{file}").read().split()
            return float(rps), int(lost), int(probe_ms)
        except (OSError, ValueError):
            return None, None, None
    burst, burst_lost, _ = burst_of("burst_rate")
    alone_burst, alone_burst_lost, _ = burst_of("burst-alone_rate")
    try:
        cpu = [float(x) for x in open(f"{work}/{name}/burst_cpu").read().split()]
    except (OSError, ValueError):
        cpu = []
    if len(cpu) == 4 and sum(cpu) > 0:
        ceiling = ncpu * 1e6 / sum(cpu)
        cpu_cell = (f"{cpu[0]:.0f} + {cpu[1]:.0f} + {cpu[2]:.0f} + {cpu[3]:.0f} = {sum(cpu):.0f}: "
                    f"{ncpu} cores ÷ {sum(cpu):.0f} µs = {ceiling:.0f}/s")
    else:
        cpu_cell = "–"
    alone_burst_ok = (None if alone_burst is None or alone_burst_lost is None
                      else (alone_burst >= 10000 and alone_burst_lost == 0))
    fmt = lambda x, d=0: "–" if x is None else f"{x:.{d}f}"
    med_ok = None if med is None or bound is None else (med <= bound and lost == 0)
    p99_ok = None if p99 is None else (p99 <= 1000 and lost == 0)
    burst_ok = None if burst is None or burst_lost is None else (burst >= 10000 and burst_lost == 0)
    ratio = "–" if med is None or not b2b_us else f"{med / b2b_us:.0f}×"
    print(f"| {label} | {fmt(b2b_us, 1)} / {fmt(raw_us, 1)} | {fmt(solve_us, 1)} | {k} × {fmt(raw_us, 1)} + "
          f"{fmt(solve_us, 1)} = {fmt(bound)} | {fmt(med)} ({'–' if lost is None else lost} lost) | {verdict(med_ok)} "
          f"| {ratio} | {fmt(p99)} "
          f"| {verdict(p99_ok)} | {alone_cell} | {fmt(burst)} ({'–' if burst_lost is None else burst_lost}) "
          f"| {verdict(burst_ok)} | {fmt(alone_burst)} ({'–' if alone_burst_lost is None else alone_burst_lost}): "
          f"{verdict(alone_burst_ok)} | {cpu_cell} |")
print()
raw = load(f"{work}/raw-cyclonedds/ping.json")
perf = number(f"{work}/ddsperf/ping.out.median_us")
if raw and perf:
    r = raw["rtt_us_median"] / perf
    print(f"- The project's raw Cyclone ping-pong within 1.5× of `ddsperf`: {raw['rtt_us_median']:.1f} µs against "
          f"{perf:.1f} µs round trip (ddsperf prints half of it), {r:.2f}×: {verdict(r <= 1.5)}.")
else:
    print("- The project's raw Cyclone ping-pong within 1.5× of `ddsperf`: not measured (a run failed).")
floor = load(f"{work}/ddsperf/ping-paced.out.json")
if floor:
    print(f"- Cyclone's own floor at the steady load's pacing (`ddsperf ping {steady_rate_hz}Hz`, "
          f"{floor['round_trips']} round trips): median {floor['rtt_us_median']:.1f} µs, p99 at least "
          f"{floor['rtt_us_p99_at_least']:.1f} µs, max {floor['rtt_us_max']:.1f} µs. A request → status is one such "
          f"round trip plus the planner's own stages (bench/run_planner_stages.sh).")
else:
    print("- Cyclone's own paced floor (`ddsperf ping` at the steady rate): not measured (ddsperf missing or failed).")
for v in fleet_vendors:
    j = load(f"{work}/fleet-{v}/load.json")
    if not j:
        print(f"- Fleet on {v}: not measured (the run failed).")
        continue
    ok = j["latency_ms_p99"] <= 10 and j["lost"] == 0 and j["answered"] == j["sent"]
    print(f"- Fleet on {v}, {j['sent']} requests: p99 {j['latency_ms_p99']:.2f} ms (target ≤ 10 ms), lost {j['lost']} "
          f"(target 0): {verdict(ok)}.")
PY

ver() { dpkg-query -W -f='${Version}' "$1" 2>/dev/null || echo "?"; }
SECTION=$WORK/section.md
{
  echo "<!-- bus:begin (generated by bench/run_bus_bench.sh; do not edit by hand) -->"
  echo "## Bus"
  echo
  echo "Request → status latency through the real planner (paper case, $METHOD, one worker thread), with an idle"
  echo "sim and a monitor on the same domain (the monitor reads every status, as in flight). Latency is the"
  echo "requester's first write → first status sample (\`latency_ms\` of \`poinsot request\`; the profile is written"
  echo "before the status). *Sequential*: $N_SEQ requests, one \`poinsot request\` process each (discovery excluded: it"
  echo "waits for the planner to match; \"re-sent\" counts requests whose first write raced discovery: its probe is"
  echo "re-sent after 20, 40, 80 ms ... until answered). *Burst*: one requester writes $N_BURST requests at once"
  echo "(\`--repeat $N_BURST --no-profile\`; the first is the probe, the rest go once it is answered);"
  echo "burst requests/s = the answers after the probe / the time from the probe's answer to the last answer (the"
  echo "probe's own wait, discovery and the planner's history for a new reader, is its own column, and answered /"
  echo "everything is printed beside); zero loss when every request got exactly one status and none timed out."
  echo "A re-sent request's latency includes the probe's back-off: the \"sent once\" column is the path itself, p99 /"
  echo "max show the race of a fresh requester's first write with discovery (its writer can report a match before the"
  echo "planner's reader has matched it back, and volatile samples are then dropped; docs/planner.md)."
  echo "Loopback only, 2 CPUs shared with other jobs; figures in ms unless stated."
  echo
  echo "- Machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
  echo "- Versions: Poinsot $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- planner_component sim_component monitor_component component_kit transport tools solver bench/raw_pingpong bench/fleet_load config || echo " (working tree with uncommitted changes)"), Fast DDS $(ver libfastrtps-dev) (fastrtps), Cyclone DDS $(ver cyclonedds-dev) (ddsperf $(ver cyclonedds-tools)), $(g++ --version | head -1)"
  echo "- Command: \`BUILD_DIR=$(basename "$BUILD_DIR") N_SEQ=$N_SEQ N_BURST=$N_BURST N_RAW=$N_RAW FLEET_SPACECRAFT=$FLEET_SPACECRAFT FLEET_RATE_HZ=$FLEET_RATE_HZ FLEET_DURATION_S=$FLEET_DURATION_S FLEET_WORKERS=$FLEET_WORKERS FLEET_METHOD=$FLEET_METHOD FAULT_SPACECRAFT=$FAULT_SPACECRAFT FAULT_VENDORS=\"$FAULT_VENDORS\" METHOD=$METHOD STEADY_RATE_HZ=$STEADY_RATE_HZ STEADY_DURATION_S=$STEADY_DURATION_S bench/run_bus_bench.sh\`"
  echo "- Date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo
  echo "### Targets (issue 15), judged on this run"
  echo
  echo "*Steady*: one requester that stays matched sends one request at a time ($STEADY_RATE_HZ Hz for"
  echo "$STEADY_DURATION_S s, \`bench_fleet_load --spacecraft 1\`, the requester's vendor) to the planner of the"
  echo "pairing, with its idle sim and monitor: request → status on a live connection, no discovery race. Raw round"
  echo "trip: \`bench_raw_pingpong\` of the same pairing and sample size (below), back to back and *paced*:"
  echo "$N_RAW_PACED round trips $(awk -v r="$STEADY_RATE_HZ" 'BEGIN {print 1000 / r}') ms apart, the steady load's spacing. The target is judged against"
  echo "the paced round trip, because a request every $(awk -v r="$STEADY_RATE_HZ" 'BEGIN {print 1000 / r}') ms finds every thread on its path asleep, and"
  echo "waking them (on this VM, an idle vCPU too) costs far more than the wire: the same raw ping-pong is an order"
  echo "of magnitude slower paced than back to back, measured here. The back-to-back ratio is printed beside it."
  echo "*Planner alone*: the same steady load before the sim and the monitor start, so that the planner's writer has"
  echo "one reader per topic and no other process wakes on each sample on the same two cores."
  echo "*Planner alone: burst*: the burst of the column below, after that steady load and before the sim and the"
  echo "monitor start; every later run finds the planner holding its full retention of statuses, as one that has run"
  echo "a while does (on Fast DDS each status write costs time linear in that history, docs/planner.md \"Limits\")."
  echo "k = 2 on Cyclone DDS, 3 on Fast DDS and mixed. Burst: the burst column below, with the sim and the monitor,"
  echo "which read every request, status and profile too, on the same two cores. *Burst CPU per answer*: each"
  echo "process's CPU time over that burst (user + system from /proc/<pid>/stat; the requester's whole run from the"
  echo "shell, its start-up and discovery included) divided by the answers; the cores divided by the sum are the most"
  echo "answers per second this machine has the CPU for, with all five processes on it. The machine is the shared 2-core"
  echo "one: a p99 \"not met\" under load says as much about the load average printed below as about the path."
  echo
  cat "$TARGETS"
  echo
  echo "| run | planner (+sim, monitor) | requester | sequential answered | sequential median / p99 / max | sent once: median / max | burst answered | burst median / p99 / max | probe answered after (ms) | burst requests/s after the probe | answered / (probe + burst) per s | lost |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  cat "$ROWS"
  echo
  echo "### Raw DDS next to the planner"
  echo
  echo "Raw round trips on the same machine in the same run, by \`bench_raw_pingpong\` (vendor APIs directly, no"
  echo "\`poinsot::transport\`, no planner): two processes, ping writes a sample on one topic and waits for the pong's"
  echo "echo on another, $N_RAW round trips after $RAW_WARMUP warm-up; reliable, volatile, keep-last 100, keyless"
  echo "samples exactly as large on the wire as the bench's ManeuverRequest (bytes: request / raw sample, XCDR1 with"
  echo "its 4-byte header; the echo is as large); the project's loopback-only configs (Fast DDS: the"
  echo "\`poinsot_participant\` and \`poinsot.maneuver_request.*\` profiles, SHM + UDP on 127.0.0.1, so Fast ↔ Fast"
  echo "goes over shared memory as the components do; Cyclone: \`dds_create_domain\` with config/cyclonedds.xml)."
  echo "The ping side is the requester's vendor, the pong side the planner's. \"Through the planner\" is the"
  echo "sequential requests' sent-once median above, and for one-vendor pairs the median of the fleet load"
  echo "below (request → planner → status is also a round trip, plus \`poinsot::transport\`, the planner's queue and"
  echo "worker thread, the solve and the profile written before the status); the solve-time median is the planner's"
  echo "own figure (\`solve_time_us\`) for the sequential requests."
  echo
  echo "| run | raw ping → pong | bytes | raw round trip median / p99 / max (µs) | raw round trips | planner, sequential sent once: median (ms) | planner, fleet load: median (ms) | solve median (µs) | planner / raw, medians (sequential / fleet) |"
  echo "|---|---|---|---|---|---|---|---|---|"
  cat "$RAW_ROWS"
  echo
  echo "Cross-check, Cyclone \`ddsperf -i $D2 ping size $DDSPERF_SIZE\` ↔ \`ddsperf pong\` (reliable, keep-last 1,"
  echo "loopback config): $PING_SUMMARY."
  echo
  echo "Resident memory (VmRSS, kB) of each component: planner idle (3 s after start) and after the planner-alone"
  echo "steady and burst, the sequential requests and the burst (the planner keeps the newest 1,000 statuses,"
  echo "docs/planner.md), sim and monitor at the end."
  echo
  echo "| run | planner idle | planner after $((STEADY_RATE_HZ * STEADY_DURATION_S + N_SEQ + 2 * N_BURST)) requests | sim | monitor |"
  echo "|---|---|---|---|---|"
  cat "$RSS_ROWS"
  echo
  echo "### Many spacecraft, one planner"
  echo
  echo "\`bench_fleet_load\` (over \`poinsot::transport\`, the components' own library) simulates $FLEET_SPACECRAFT"
  echo "spacecraft ids, each sending the paper-case request at $FLEET_RATE_HZ Hz with phases staggered evenly across"
  echo "the period, for $FLEET_DURATION_S s, after the planner matched and 1 s of settling; every status and profile"
  echo "is tracked, a request without a status for 1 s is re-sent with the same id, stragglers are awaited up to"
  echo "15 s. One planner per vendor (\`planner.spacecraft: []\`: it serves every id; worker_threads $FLEET_WORKERS;"
  echo "requests in method ${FLEET_METHOD:-none: the planner default_method}) and a"
  echo "monitor on the same domain, the generator on the planner's vendor; no sim (it flies one spacecraft)."
  echo "Latency: first send → first status. Rates from the spans between the first and the last send / answer."
  echo "Planner CPU: utime + stime from /proc/<pid>/stat over the generator's run (100 % = one core); RSS 3 s after"
  echo "start and at the end (statuses beyond the newest 10,000 are unregistered). Monitor alarms: its ALARM lines during the run."
  echo
  echo "| planner | load | sent | answered | lost | duplicates | re-sent requests (re-sends) | with profile | latency median / p99 / max (ms) | send / answer rate (Hz) | planner CPU % | planner RSS kB before → after | monitor alarms |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  cat "$FLEET_ROWS"
  echo
  echo "### Faults under load"
  echo
  echo "A fleet load of $FAULT_SPACECRAFT spacecraft for $FAULT_DURATION_S s against a planner and a monitor; $FAULT_KILL_AT_S s after the"
  echo "generator started, the planner is SIGKILLed (its queue and de-duplication memory die with it), and a new"
  echo "planner starts $FAULT_RESTART_DELAY_S s later. The generator re-sends every unanswered request with the same"
  echo "id each second; lost must be 0. \"Kill / restart → first answer\": from the SIGKILL or the new planner's start"
  echo "to the first status after the restart (the generator's answer log); \"status gap\": the last answer before the"
  echo "kill to the first after the restart. The monitor's liveliness timeout is 3 s after the last heartbeat (1 Hz),"
  echo "and it raises \"missing answer\" for a request without a status after 3 s. Cyclone DDS$( [ -n "$SHM_CLEANED" ] && echo "; Fast DDS too, followed by \`fastdds shm clean\` (a SIGKILLed Fast DDS process leaves /dev/shm files)" || echo " only by default: a SIGKILLed Fast DDS process leaves /dev/shm files (FAULT_VENDORS)")."
  echo
  echo "| planner | load, fault | sent | answered | lost | duplicates | re-sent requests (re-sends) | kill / restart → first answer (s) | status gap (s) | latency max (ms) | monitor |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  cat "$FAULT_ROWS"
  echo
  cat "$FAULT_NOTES"
  echo "<!-- bus:end -->"
} >"$SECTION"

bench/results_section.py "$OUT" "$SECTION" bus
cat "$SECTION"
