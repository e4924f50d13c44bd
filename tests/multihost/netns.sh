#!/usr/bin/env bash
# A test bed of hosts on one link, made of network namespaces (docs/deploy.md, "Multi-host tests"):
#   <P>-br       the link: a bridge br0 with one port per host
#   <P>-planner  198.18.0.1/24 on eth0      <P>-sim  198.18.0.2/24      <P>-monitor  198.18.0.3/24
#   <P>-ctl      198.18.0.4/24 (the test harness: `poinsot request`)
# Every interface is created inside its namespace (nothing in the machine's own namespace, nothing bridged to a real
# interface), there is no default route, and only the 198.18.0.0/24 link and a multicast route on it exist: a
# namespace can reach the other test hosts and nothing else.
# Usage: netns.sh up P | down P | cut P HOST | restore P HOST | check
#   up       creates the test bed (removing a leftover one of the same name first); on any failure removes it again
#   down     removes everything of P (idempotent; never fails)
#   cut      link down on HOST's eth0 (the host is cut off); restore: link up again
#   check    exit 0 if namespaces can be made here, else 77 with the reason on stderr
# P must be short (it is part of namespace names) and unique per test, so that tests run in parallel.
set -uo pipefail
HOSTS=(planner sim monitor ctl)
declare -A ADDR=([planner]=198.18.0.1 [sim]=198.18.0.2 [monitor]=198.18.0.3 [ctl]=198.18.0.4)

down() {
  local p=$1
  for h in "${HOSTS[@]}" br; do
    ip netns pids "$p-$h" 2>/dev/null | xargs -r kill -9 2>/dev/null
    ip netns del "$p-$h" 2>/dev/null
  done
  return 0
}

up() {
  local p=$1
  down "$p"
  trap 'echo "netns.sh: setting up $p failed at line $LINENO" >&2; down "$p"; exit 1' ERR
  set -e
  ip netns add "$p-br"
  ip -n "$p-br" link add br0 type bridge
  ip -n "$p-br" link set lo up
  for h in "${HOSTS[@]}"; do
    ip netns add "$p-$h"
    ip -n "$p-$h" link set lo up
    ip link add eth0 netns "$p-$h" type veth peer name "$h" netns "$p-br"
    ip -n "$p-br" link set "$h" master br0
    ip -n "$p-br" link set "$h" up
    ip -n "$p-$h" addr add "${ADDR[$h]}/24" dev eth0
    ip -n "$p-$h" link set eth0 up
    # Multicast discovery sends to 239.255.0.1 / 239.255.0.1: without a route for it, and with no default route,
    # the kernel refuses the send. The route keeps the group on the test link.
    ip -n "$p-$h" route add 224.0.0.0/4 dev eth0
  done
  ip -n "$p-br" link set br0 up
  trap - ERR
}

check() {
  local p="pmhchk$$"
  if [ "$(id -u)" -ne 0 ]; then echo "network namespaces need root (ip netns)" >&2; exit 77; fi
  if ! command -v ip >/dev/null; then echo "no 'ip' (iproute2)" >&2; exit 77; fi
  if ! ip netns add "$p" 2>/dev/null; then
    echo "cannot create a network namespace here (ip netns add failed)" >&2; exit 77
  fi
  if ! ip link add eth0 netns "$p" type veth peer name x0 netns "$p" 2>/dev/null; then
    ip netns del "$p"; echo "cannot create veth pairs here" >&2; exit 77
  fi
  ip netns del "$p"
  exit 0
}

case "${1:-}" in
  up) up "$2" ;;
  down) down "$2" ;;
  cut) ip -n "$2-$3" link set eth0 down ;;
  restore) ip -n "$2-$3" link set eth0 up ;;
  check) check ;;
  *) echo "usage: $0 up P | down P | cut P HOST | restore P HOST | check" >&2; exit 2 ;;
esac
