#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and runs each one for a bounded time.
# CI calls it. Exit status 1 when any target found a crash, a sanitizer report, a hang or an unverified `ok`;
# the reproducer is then in fuzz/crashes/ (replay: build-fuzz/bin/<target> fuzz/crashes/<file>).
#   FUZZ_SECONDS   time per target (default 60)     BUILD_DIR   build directory (default build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD_DIR=${BUILD_DIR:-$ROOT/build-fuzz}
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
TARGETS=(fuzz_request fuzz_solver)

SAN="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$SAN" -DCMAKE_C_FLAGS="$SAN" \
  -DPOINSOT_BUILD_FUZZ=ON -DPOINSOT_BUILD_TESTS=OFF -DPOINSOT_BUILD_BENCH=OFF -DPOINSOT_BUILD_TRANSPORT=OFF >/dev/null
cmake --build "$BUILD_DIR" -j 2 --target "${TARGETS[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
mkdir -p "$ROOT/fuzz/crashes"
failed=()
for t in "${TARGETS[@]}"; do
  # New inputs go to a scratch corpus in the build dir; the committed seeds stay small and reviewed.
  work="$BUILD_DIR/corpus/$t"
  mkdir -p "$work"
  extra=()
  [ "$t" = fuzz_request ] && extra=(-dict="$ROOT/fuzz/request.dict" -max_len=2048)
  echo "== $t: ${FUZZ_SECONDS}s"
  if ! "$BUILD_DIR/bin/$t" -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$ROOT/fuzz/crashes/$t-" "${extra[@]}" "$work" "$ROOT/fuzz/corpus/$t" 2>"$BUILD_DIR/$t.log"; then
    failed+=("$t")
    tail -n 60 "$BUILD_DIR/$t.log"
  else
    grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added)|cov:' "$BUILD_DIR/$t.log" | tail -n 4
  fi
done

if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (reproducers in fuzz/crashes/)" >&2
  exit 1
fi
echo "fuzz: no findings in ${FUZZ_SECONDS}s per target"
