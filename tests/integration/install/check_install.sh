#!/usr/bin/env bash
# The deployment contract (docs/deploy.md, cmake/PoinsotInstall.cmake), in three parts:
#   find_package  installs the build tree into a scratch prefix, checks the installed tree, then builds and runs a
#                 separate project that uses find_package(Poinsot COMPONENTS solver transport);
#   run           runs the installed planner as its systemd unit's ExecStart says (config from <prefix>/etc/poinsot,
#                 edited there to prove it is the one read), sends the paper case with the installed `poinsot request`
#                 and the installed copy of config/demo_maneuver.jsonl, and stops the planner with SIGTERM;
#   package       `cpack -G DEB` in the build folder, then checks each package's file list (dpkg-deb -c) and
#                 dependencies (dpkg-deb -f).
# Every DDS process uses the installed loopback-only configuration. Domain 230.
# Usage: check_install.sh find_package|run|package BUILD_DIR SCRATCH_DIR
set -euo pipefail
part=$1 build=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "check_install: $*" >&2; exit 1; }

install_tree() {
  rm -rf "$scratch" && mkdir -p "$scratch"
  cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
  for f in bin/poinsot bin/poinsot-planner bin/poinsot-sim bin/poinsot-monitor \
           lib/libpoinsot_solver.a lib/libpoinsot_transport.a lib/libpoinsot_profile_codec.a \
           include/poinsot/solver/solver.hpp include/poinsot/transport/transport.hpp \
           lib/cmake/Poinsot/PoinsotConfig.cmake lib/cmake/Poinsot/PoinsotConfigVersion.cmake \
           lib/cmake/Poinsot/PoinsotSolverTargets.cmake lib/cmake/Poinsot/PoinsotTransportTargets.cmake \
           share/poinsot/idl/poinsot.idl share/poinsot/demo_maneuver.jsonl \
           etc/poinsot/planner.yaml etc/poinsot/sim.yaml etc/poinsot/monitor.yaml \
           etc/poinsot/fastdds_profiles.xml etc/poinsot/cyclonedds.xml \
           etc/poinsot/security/governance.xml etc/poinsot/security/permissions.xml \
           etc/poinsot/network/fastdds-unicast.xml etc/poinsot/network/fastdds-multicast.xml \
           etc/poinsot/network/cyclonedds-unicast.xml etc/poinsot/network/cyclonedds-multicast.xml \
           lib/systemd/system/poinsot-planner@.service lib/systemd/system/poinsot-sim@.service \
           lib/systemd/system/poinsot-monitor@.service; do
    [ -e "$scratch/prefix/$f" ] || fail "missing after install: $f"
  done
  cmp -s "$here/../../../idl/poinsot.idl" "$scratch/prefix/share/poinsot/idl/poinsot.idl" || fail "IDL differs"
}

case "$part" in
find_package)
  install_tree
  cmake -S "$here" -B "$scratch/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
  cmake --build "$scratch/consumer" >/dev/null
  out=$("$scratch/consumer/consumer")
  echo "$out"
  # Rest-to-rest 1 rad about one axis: J·T³ = 12 θ² (the eigen-axis closed form).
  [ "$out" = "eigenaxis J_nd=12.000000 transport=ok" ] || fail "consumer printed: $out"
  ;;
run)
  install_tree
  prefix=$scratch/prefix
  etc=$prefix/etc/poinsot
  # The configuration an administrator would edit: another domain and instance name in the installed file.
  sed -i -e 's/^  domain_id: 0\( .*\)\{0,1\}$/  domain_id: 230/' \
    -e 's/^  instance: planner-1\( .*\)\{0,1\}$/  instance: staged-planner/' \
    "$etc/planner.yaml"
  grep -q "instance: staged-planner" "$etc/planner.yaml" || fail "could not edit $etc/planner.yaml"
  unit=$prefix/lib/systemd/system/poinsot-planner@.service
  exec_start=$(sed -n 's/^ExecStart=//p' "$unit")
  [ "$exec_start" = "$prefix/bin/poinsot-planner --config $etc/%i.yaml" ] || fail "unexpected ExecStart: $exec_start"
  grep -q '^Restart=on-failure$' "$unit" || fail "unit does not restart on failure"
  grep -q '^KillSignal=SIGTERM$' "$unit" || fail "unit does not stop with SIGTERM"
  # systemd's own check of the installed units (syntax, directives, ExecStart executable), where it is installed.
  if command -v systemd-analyze >/dev/null; then
    for c in planner sim monitor; do
      systemd-analyze verify "$prefix/lib/systemd/system/poinsot-$c@$c.service" ||
        fail "systemd-analyze verify poinsot-$c@$c.service"
    done
  else
    echo "check_install: systemd-analyze not installed, units not verified by systemd"
  fi
  # The unit's command for instance "planner", outside systemd; from a directory without any config/.
  mkdir -p "$scratch/run" && cd "$scratch/run"
  env -u POINSOT_CONFIG_DIR -u POINSOT_TRANSPORT ${exec_start//%i/planner} 2> planner.err &
  planner=$!
  trap 'kill -9 $planner 2>/dev/null || true' EXIT
  set +e
  env -u POINSOT_CONFIG_DIR -u POINSOT_TRANSPORT "$prefix/bin/poinsot" request --domain 230 \
    --input "$prefix/share/poinsot/demo_maneuver.jsonl" --timeout 30 > request.out 2> request.err
  rc=$?
  kill -TERM $planner
  wait $planner
  planner_rc=$?
  set -e
  trap - EXIT
  cat request.out
  [ $rc -eq 0 ] || { cat request.err planner.err >&2; fail "poinsot request exited $rc"; }
  [ $planner_rc -eq 0 ] || { cat planner.err >&2; fail "planner exited $planner_rc on SIGTERM (expected 0)"; }
  grep -q "instance staged-planner" planner.err || { cat planner.err >&2; fail "planner did not read $etc/planner.yaml"; }
  # The paper's manoeuvre (6.6)-(6.7): J·T³ = 0.47813, the true optimum that auto returns (NOTES.md §2).
  [ "$(grep -c '^{' request.out)" -eq 1 ] || fail "expected one answer"
  grep -q '"status":"ok"' request.out || fail "the answer is not ok"
  jnd=$(grep -o '"J_nd":[-0-9.e]*' request.out | head -n 1 | cut -d: -f2)
  awk -v j="$jnd" 'BEGIN { exit !(j - 0.47813 < 5e-6 && 0.47813 - j < 5e-6) }' || fail "J_nd $jnd, expected 0.47813"
  echo "installed planner answered the paper case: J_nd $jnd"
  ;;
package)
  rm -rf "$scratch" && mkdir -p "$scratch"
  (cd "$build" && cpack -G DEB -B "$scratch/packages" >/dev/null) || fail "cpack -G DEB failed"
  runtime=$(ls "$scratch"/packages/poinsot_*.deb) || fail "no poinsot_*.deb"
  dev=$(ls "$scratch"/packages/poinsot-dev_*.deb) || fail "no poinsot-dev_*.deb"
  dpkg-deb -c "$runtime" | awk '{print $6}' | sed 's|^\./|/|' > "$scratch/runtime.list"
  dpkg-deb -c "$dev" | awk '{print $6}' | sed 's|^\./|/|' > "$scratch/dev.list"
  for f in /usr/bin/poinsot /usr/bin/poinsot-planner /usr/bin/poinsot-sim /usr/bin/poinsot-monitor \
           /usr/lib/systemd/system/poinsot-planner@.service /usr/lib/systemd/system/poinsot-sim@.service \
           /usr/lib/systemd/system/poinsot-monitor@.service /usr/share/poinsot/idl/poinsot.idl \
           /etc/poinsot/planner.yaml /etc/poinsot/sim.yaml /etc/poinsot/monitor.yaml \
           /etc/poinsot/fastdds_profiles.xml /etc/poinsot/cyclonedds.xml \
           /etc/poinsot/network/fastdds-unicast.xml /etc/poinsot/network/cyclonedds-multicast.xml \
           /etc/poinsot/security/governance.xml; do
    grep -qx "$f" "$scratch/runtime.list" || fail "$(basename "$runtime") lacks $f"
  done
  for f in /usr/include/poinsot/solver/solver.hpp /usr/include/poinsot/transport/transport.hpp \
           /usr/lib/libpoinsot_solver.a /usr/lib/libpoinsot_transport.a /usr/lib/cmake/Poinsot/PoinsotConfig.cmake \
           /usr/lib/cmake/Poinsot/PoinsotTransportTargets.cmake; do
    grep -qx "$f" "$scratch/dev.list" || fail "$(basename "$dev") lacks $f"
  done
  ! grep -q '^/usr/etc' "$scratch/runtime.list" || fail "configuration under /usr/etc instead of /etc"
  ! grep -q '^/work\|^/tmp' "$scratch/runtime.list" "$scratch/dev.list" || fail "build paths in a package"
  ! grep -rq "$scratch\|_CPack_Packages" <(dpkg-deb --fsys-tarfile "$runtime" | tar -xO --wildcards '*.service') ||
    fail "a unit names a staging path"
  # The packaged files themselves: the unit runs /usr/bin/... with /etc/poinsot/<instance>.yaml, and the (stripped)
  # executables still run.
  dpkg-deb -x "$runtime" "$scratch/root"
  exec_start=$(sed -n 's/^ExecStart=//p' "$scratch/root/usr/lib/systemd/system/poinsot-planner@.service")
  [ "$exec_start" = "/usr/bin/poinsot-planner --config /etc/poinsot/%i.yaml" ] || fail "packaged ExecStart: $exec_start"
  for exe in poinsot-planner poinsot-sim poinsot-monitor; do
    "$scratch/root/usr/bin/$exe" --help >/dev/null || fail "packaged $exe --help failed"
  done
  echo '{"q0":[1,0,0,0],"w0_rad_s":[0,0,0],"qT":[0,0,0,1],"wT_rad_s":[0,0,0],"T_s":10}' |
    "$scratch/root/usr/bin/poinsot" solve > "$scratch/solve.out" || fail "packaged poinsot solve failed"
  # Rest-to-rest half turn about z: the eigen-axis closed form J·T³ = 12 θ² = 12 π² = 118.4353.
  jnd=$(grep -o '"J_nd":[-0-9.e]*' "$scratch/solve.out" | cut -d: -f2)
  awk -v j="$jnd" 'BEGIN { d = j - 12 * atan2(0, -1)^2; exit !(d < 1e-6 && -d < 1e-6) }' ||
    fail "packaged poinsot solve: J_nd $jnd, expected 12 pi^2"
  depends=$(dpkg-deb -f "$runtime" Depends)
  echo "poinsot Depends: $depends"
  # Debian 12's names, as dpkg-shlibdeps gives them (libspdlog1.10 provides libspdlog1.10-fmt9).
  for p in libfastrtps2.9 libfastcdr1 libddsc0debian libspdlog1.10-fmt9 libyaml-cpp0.7; do
    echo "$depends" | tr ',' '\n' | sed 's/^ *//; s/ .*//' | grep -qx "$p" || fail "poinsot does not depend on $p"
  done
  dpkg-deb --ctrl-tarfile "$runtime" | tar -t | grep -q conffiles || fail "no conffiles"
  dpkg-deb --ctrl-tarfile "$runtime" | tar -t | grep -q postinst || fail "no postinst (system user)"
  dev_depends=$(dpkg-deb -f "$dev" Depends)
  echo "poinsot-dev Depends: $dev_depends"
  for p in poinsot libeigen3-dev libfastrtps-dev libfastcdr-dev cyclonedds-dev; do
    echo "$dev_depends" | tr ',' '\n' | sed 's/^ *//; s/ .*//' | grep -qx "$p" || fail "poinsot-dev does not depend on $p"
  done
  echo "packages: $(basename "$runtime") ($(wc -l < "$scratch/runtime.list") entries), $(basename "$dev") ($(wc -l < "$scratch/dev.list") entries)"
  ;;
*) fail "usage: check_install.sh find_package|run|package BUILD_DIR SCRATCH_DIR" ;;
esac
