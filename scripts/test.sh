#!/usr/bin/env bash
# Builds Poinsot from scratch (installing missing Debian packages first) and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset default
cmake --build --preset default -j 2
ctest --preset default "$@"
