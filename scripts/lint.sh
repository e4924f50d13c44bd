#!/usr/bin/env bash
# clang-tidy (config: .clang-tidy) on the project's own C++ sources, using BUILD_DIR/compile_commands.json
# (default build/), then clang-format --dry-run -Werror (config: .clang-format) on the same files plus headers.
# Tracked files only unless --all (then untracked, not ignored files too). Exit status 1 on any finding.
#   scripts/lint.sh [--all] [--tidy-only|--format-only] [paths...]     (LINT_JOBS: parallel clang-tidy, default 2)
set -uo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
ls_flags=(-c)
do_tidy=1
do_format=1
paths=()
for a in "$@"; do
  case "$a" in
    --all) ls_flags=(-c -o --exclude-standard) ;;
    --tidy-only) do_format=0 ;;
    --format-only) do_tidy=0 ;;
    *) paths+=("$a") ;;
  esac
done
[ ${#paths[@]} -eq 0 ] && paths=(base solver client tools transport component_kit planner_component sim_component monitor_component tests bench fuzz)

# Generated DDS type support is not ours to lint.
mapfile -t files < <(git ls-files "${ls_flags[@]}" -- "${paths[@]}" | grep -E '\.(cpp|hpp|h)$' |
  grep -vE '(^|/)(generated|gen)/|PubSubTypes|TypeObject|Cdr(Aux)?\.(cpp|hpp|ipp)' | sort -u)
status=0

if [ $do_tidy -eq 1 ]; then
  [ -f "$BUILD_DIR/compile_commands.json" ] || { echo "lint: $BUILD_DIR/compile_commands.json missing (configure first)" >&2; exit 2; }
  mapfile -t tus < <(python3 - "$BUILD_DIR/compile_commands.json" "${files[@]}" <<'PY'
import json, os, sys
db = {os.path.realpath(e["file"]) for e in json.load(open(sys.argv[1]))}
for f in sys.argv[2:]:
    if os.path.realpath(f) in db:
        print(f)
PY
)
  echo "lint: clang-tidy on ${#tus[@]} translation units (of ${#files[@]} files)"
  out=$(printf '%s\n' "${tus[@]}" | xargs -r -P "${LINT_JOBS:-2}" -n 1 clang-tidy -p "$BUILD_DIR" --quiet 2>/dev/null)
  if [ -n "$out" ]; then
    echo "$out"
    status=1
  fi
  echo "lint: clang-tidy findings: $(grep -cE ': (warning|error):' <<<"$out")"
fi

if [ $do_format -eq 1 ]; then
  fmt=$(clang-format --dry-run -Werror "${files[@]}" 2>&1)
  if [ -n "$fmt" ]; then
    status=1
    echo "$fmt" | grep -E ': error:' | cut -d: -f1 | sort | uniq -c | sed 's/^/lint: clang-format: /'
  fi
  echo "lint: clang-format: $(grep -cE ': error:' <<<"$fmt") findings in $(grep -E ': error:' <<<"$fmt" | cut -d: -f1 | sort -u | grep -c .) of ${#files[@]} files"
fi
exit $status
