#!/usr/bin/env bash
# Installs what is missing, builds, and flies the paper's parkour mission (missions/parkour.yaml: two
# drones, five shots on START_RACE) in simulation: the simulator, the mission controller and, per drone,
# the vehicle layer, target tracker, shot executor and scheduler, each its own process over loopback
# DDS. The director's dashboard is served meanwhile (its address is printed: open it in a browser) and the
# run is recorded (run.mcap). Arguments go to `cinefleet run` (e.g. --speed 4, or another mission with
# --mission FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh cinefleet
mission=missions/parkour.yaml
if [[ "${1:-}" == "--mission" ]]; then
  mission="$2"
  shift 2
fi
out="out/$(basename "$mission" .yaml)-$(date +%Y%m%d-%H%M%S)"
status=0
./build/bin/cinefleet run "$mission" --out "$out" --dashboard=0 "$@" || status=$?
echo
echo "report: $PWD/$out/report.json"
echo "picture: $PWD/$out/report.png"
echo "recording: $PWD/$out/run.mcap (docs/recording.md)"
echo "component logs: $PWD/$out/logs/"
exit $status
