#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then builds and runs a separate project that uses
# find_package(Poinsot) and links poinsot::solver: the deployment contract of docs/ and cmake/PoinsotInstall.cmake.
# Usage: check_install.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
build=$1 scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
for f in bin/poinsot bin/poinsot-planner bin/poinsot-sim bin/poinsot-monitor share/poinsot/config/fastdds_profiles.xml \
         share/poinsot/config/cyclonedds.xml share/poinsot/config/planner.yaml lib/cmake/Poinsot/PoinsotConfig.cmake; do
  [ -e "$scratch/prefix/$f" ] || { echo "missing after install: $f" >&2; exit 1; }
done
cmake -S "$(dirname "$0")" -B "$scratch/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/consumer" >/dev/null
out=$("$scratch/consumer/consumer")
echo "$out"
# Rest-to-rest 1 rad about one axis: J·T³ = 12 θ² (the eigen-axis closed form).
[ "$out" = "eigenaxis J_nd=12.000000" ]
