#!/usr/bin/env bash
# The main job: builds Poinsot (installing missing Debian packages first) and flies the paper's manoeuvre
# (6.6)–(6.7) in physical units (T = 60 s).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j 2 >/dev/null
build/bin/poinsot solve --input config/demo_maneuver.jsonl
