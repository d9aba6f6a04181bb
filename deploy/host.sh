#!/usr/bin/env bash
# Starts this host's share of a mission, with its host file (deploy/hosts/HOST.yaml):
#   deploy/host.sh HOST MISSION START [cinefleet run options...]
# HOST: ground, or a drone id of the mission. START: mission time 0, the same on every host (anything
# `date -d` reads: "15:00 UTC", "@1765810800"); the hosts' clocks must agree (chrony, GPS). The DDS
# domain is $CINEFLEET_DOMAIN (42), the output folder $CINEFLEET_OUT/HOST (out/HOST).
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $# -lt 3 ]]; then
  sed -n '2,7p' "$0" >&2
  exit 2
fi
host=$1 mission=$2 start=$3
shift 3
if [[ ! -f deploy/hosts/$host.yaml ]]; then
  echo "deploy/host.sh: no host file deploy/hosts/$host.yaml" >&2
  exit 2
fi
epoch=$(date -d "$start" +%s%N)
exec ./build/bin/cinefleet run "$mission" --host "$host" --host-file "deploy/hosts/$host.yaml" \
  --domain "${CINEFLEET_DOMAIN:-42}" --epoch-ns "$epoch" --out "${CINEFLEET_OUT:-out}/$host" "$@"
