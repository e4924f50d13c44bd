#!/usr/bin/env bash
# Sanitizer builds for CI (issue 6):
#   asan  ASan + UBSan (preset asan, build-asan/): the unit tests, then the multi-process integration tests
#         (ASAN_INTEGRATION=0 skips those). The integration tests wait on conditions, not fixed times, so the
#         ~10x slowdown only makes them longer.
#   tsan  TSan (preset tsan, build-tsan/): the tests in TSAN_LABELS (a ctest -L regex), by default the in-process
#         ones (label unit: planner, sim and monitor flying together on the inproc transport with all their
#         threads — components.inproc_flight —, the inproc transport, solver, tools). Builds only their targets.
# The DDS tests are not in the TSan scope: Debian's Fast DDS 2.9 and Cyclone DDS 0.10 are not built with TSan,
# and under GCC 12's libtsan every Fast DDS process reports "unlock of an unlocked mutex" (its timed mutexes lock
# with pthread_mutex_clocklock, which this libtsan does not intercept) and lock-order inversions inside its
# discovery, and Cyclone reports races on its own socket buffers and mutexes. Only whole-library suppressions
# would silence that, and those would hide races in our listener callbacks too, which run on the vendors' threads.
# Run the DDS tests inside a private network namespace when others use the same domain ids:
#   unshare -n bash -c 'ip link set lo up && scripts/sanitize.sh asan'
# usage: scripts/sanitize.sh [asan|tsan|all]   (default all). 2 cores: -j 2 throughout.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-all}
TSAN_LABELS=${TSAN_LABELS:-unit}

run_asan() {
  cmake --preset asan >/dev/null
  cmake --build build-asan -j 2
  # Leaks count: the solver promises no allocation, and the components must not leak per request.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  ctest --test-dir build-asan -L unit -j 2 --output-on-failure --timeout 900
  # Debian's libfastrtps 2.9 frees its statistics writers/readers with a mismatched sized delete (reported inside
  # StatisticsWriterImpl/StatisticsReaderImpl, not in our code): that one check is off for the DDS processes.
  if [ "${ASAN_INTEGRATION:-1}" = 1 ]; then
    ASAN_OPTIONS="$ASAN_OPTIONS:new_delete_type_mismatch=0" \
      ctest --test-dir build-asan -L integration -j 1 --output-on-failure --timeout 900 --no-tests=ignore
  fi
}

# The executables of the tests labelled TSAN_LABELS, read off the default build's test list (same CMake, same
# names), so the TSan tree builds only those (a full TSan build of the DDS tests takes ~15 min on 2 cores).
# Prints nothing when build/ has no test list; the caller then builds everything.
tsan_targets() {
  [ -f build/CTestTestfile.cmake ] || return 0
  ctest --test-dir build -N -L "$TSAN_LABELS" --show-only=json-v1 | python3 -c '
import json, os, sys
names = {os.path.basename(t["command"][0]) for t in json.load(sys.stdin)["tests"] if t.get("command")}
print("\n".join(sorted(names)))'
}

run_tsan() {
  cmake --preset tsan >/dev/null
  local targets
  mapfile -t targets < <(tsan_targets)
  if [ ${#targets[@]} -gt 0 ]; then
    cmake --build build-tsan -j 2 --target "${targets[@]}"
  else
    cmake --build build-tsan -j 2
  fi
  # Spawned processes inherit TSAN_OPTIONS (tests/integration/process.cpp keeps the environment).
  export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp}
  ctest --test-dir build-tsan -L "$TSAN_LABELS" -j 2 --output-on-failure --timeout 900 --no-tests=error
}

case "$mode" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan && run_tsan ;;
  *) echo "usage: $0 [asan|tsan|all]" >&2; exit 2 ;;
esac
