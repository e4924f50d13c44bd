#!/usr/bin/env bash
# Makes a throw-away DDS Security PKI for tests and demos (never for flight: the CA keys sit next to the
# certificates, unprotected). Nothing here is committed; the output goes where you say, normally the build tree.
#
# Usage: scripts/make-test-pki.sh OUT_DIR
# Result (each directory is a complete --security-dir; an identity NAME uses NAME.cert.pem, NAME.key.pem and
# NAME.permissions.p7s next to identity_ca.pem, permissions_ca.pem and governance.p7s):
#   OUT_DIR/          CA "Poinsot Test CA"; identities planner, sim, monitor, request (role grants, see
#                     docs/security.md) and intruder (reads everything, writes nothing - not even requests)
#   OUT_DIR/foreign/  an unrelated CA "Foreign Test CA" with identities request and monitor, same grants, so the
#                     only thing wrong with them is who signed them
# EC P-256 keys, SHA-256 signatures; governance and permissions are S/MIME-signed by the CA (openssl smime -sign).
# Idempotent: an existing OUT_DIR/.complete-3 skips the work (delete OUT_DIR to start over). The marker names the
# grants' version (3: poinsot/maneuver_command, poinsot/clock, poinsot/event), so that a directory made for older
# grants is made again.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 OUT_DIR" >&2; exit 2; }
OUT=$1
TEMPLATES="$(cd "$(dirname "$0")/.." && pwd)/config/security"
[ -f "$OUT/.complete-3" ] && exit 0
command -v openssl >/dev/null || { echo "make-test-pki.sh: openssl not found" >&2; exit 1; }
umask 077
mkdir -p "$OUT"

T_REQ=poinsot/maneuver_request
T_STATUS=poinsot/maneuver_status
T_PROFILE=poinsot/reference_profile
T_TELEMETRY=poinsot/attitude_telemetry
T_HEARTBEAT=poinsot/heartbeat
T_COMMAND=poinsot/maneuver_command
T_CLOCK=poinsot/clock
T_EVENT=poinsot/event

# Validity of certificates and grants: from yesterday (clock skew between hosts) for ten years.
NOT_BEFORE=$(date -u -d 'yesterday' +%Y-%m-%dT%H:%M:%S)
NOT_AFTER=$(date -u -d '+10 years' +%Y-%m-%dT%H:%M:%S)

make_ca() {  # dir common-name
  local d=$1 cn=$2
  mkdir -p "$d/private"
  # The CA also S/MIME-signs governance and permissions: without digitalSignature the plugins' PKCS7_verify refuses it.
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$d/private/ca.key" 2>/dev/null
  openssl req -x509 -new -key "$d/private/ca.key" -sha256 -days 3650 -subj "/C=XX/O=Poinsot Test/CN=$cn" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
    -out "$d/identity_ca.pem"
  # One CA plays both parts here; a real deployment may split identity and permissions CAs.
  cp "$d/identity_ca.pem" "$d/permissions_ca.pem"
}

sign_doc() {  # dir xml p7s
  openssl smime -sign -text -in "$2" -out "$3" -signer "$1/permissions_ca.pem" -inkey "$1/private/ca.key"
}

make_governance() {  # dir
  sed -e "s|@RTPS_PROTECTION@|ENCRYPT|" "$TEMPLATES/governance.xml" >"$1/governance.xml"
  sign_doc "$1" "$1/governance.xml" "$1/governance.p7s"
}

topics_block() {  # publish|subscribe topic...
  local kind=$1; shift
  [ $# -gt 0 ] || return 0
  printf '        <%s>\n          <topics>\n' "$kind"
  for t in "$@"; do printf '            <topic>%s</topic>\n' "$t"; done
  printf '          </topics>\n        </%s>\n' "$kind"
}

make_identity() {  # dir name "publish topics" "subscribe topics"
  local d=$1 name=$2 pubs=$3 subs=$4
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$d/$name.key.pem" 2>/dev/null
  openssl req -new -key "$d/$name.key.pem" -subj "/C=XX/O=Poinsot Test/CN=$name" -out "$d/private/$name.csr"
  printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' >"$d/private/ext.cnf"
  openssl x509 -req -in "$d/private/$name.csr" -CA "$d/identity_ca.pem" -CAkey "$d/private/ca.key" \
    -CAcreateserial -CAserial "$d/private/ca.srl" -days 3650 -sha256 -extfile "$d/private/ext.cnf" \
    -out "$d/$name.cert.pem" 2>/dev/null
  local subject rules
  subject=$(openssl x509 -in "$d/$name.cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  # shellcheck disable=SC2086  # word splitting of the topic lists is intended
  rules="$(topics_block publish $pubs; topics_block subscribe $subs)"
  awk -v rules="$rules" -v subject="$subject" -v grant="poinsot_$name" -v nb="$NOT_BEFORE" -v na="$NOT_AFTER" '
    /@RULES@/ { print rules; next }
    { gsub(/@SUBJECT@/, subject); gsub(/@GRANT@/, grant); gsub(/@NOT_BEFORE@/, nb); gsub(/@NOT_AFTER@/, na); print }
  ' "$TEMPLATES/permissions.xml" >"$d/$name.permissions.xml"
  sign_doc "$d" "$d/$name.permissions.xml" "$d/$name.permissions.p7s"
}

# The role grants (docs/security.md). Every component publishes its own heartbeat and events (docs/events.md); the
# monitor reads them. The sim also reads requests: it takes the initial attitude from them (sim_component/src/sim.cpp).
# Commands (cancel, abort) go from requesters to planner, sim and monitor; the sim publishes its clock, which a
# planner with use_sim_time reads.
grant_role() {  # dir role
  case $2 in
    planner) make_identity "$1" planner "$T_STATUS $T_PROFILE $T_HEARTBEAT $T_EVENT" "$T_REQ $T_COMMAND $T_CLOCK" ;;
    sim) make_identity "$1" sim "$T_TELEMETRY $T_HEARTBEAT $T_CLOCK $T_EVENT" "$T_REQ $T_PROFILE $T_COMMAND" ;;
    monitor) make_identity "$1" monitor "$T_HEARTBEAT $T_EVENT" \
      "$T_REQ $T_STATUS $T_PROFILE $T_TELEMETRY $T_HEARTBEAT $T_COMMAND $T_EVENT" ;;
    request) make_identity "$1" request "$T_REQ $T_COMMAND" "$T_STATUS $T_PROFILE $T_TELEMETRY" ;;
    intruder) make_identity "$1" intruder "" \
      "$T_REQ $T_STATUS $T_PROFILE $T_TELEMETRY $T_HEARTBEAT $T_COMMAND $T_CLOCK" ;;
  esac
}

make_ca "$OUT" "Poinsot Test CA"
make_governance "$OUT"
for role in planner sim monitor request intruder; do grant_role "$OUT" "$role"; done

make_ca "$OUT/foreign" "Foreign Test CA"
make_governance "$OUT/foreign"
for role in request monitor; do grant_role "$OUT/foreign" "$role"; done

chmod -R go-rwx "$OUT"
touch "$OUT/.complete-3"
