#!/usr/bin/env bash
# Installs what is missing, builds, and runs the demo mission (missions/demo.yaml) in simulation: the
# simulator, the mission controller and, per drone, the vehicle layer, shot executor and scheduler, each
# its own process over loopback DDS. Arguments go to `cinefleet run` (e.g. --speed 4).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh cinefleet
out="out/demo-$(date +%Y%m%d-%H%M%S)"
status=0
./build/bin/cinefleet run missions/demo.yaml --out "$out" "$@" || status=$?
echo
echo "report: $PWD/$out/report.json"
echo "picture: $PWD/$out/report.png"
echo "component logs: $PWD/$out/logs/"
exit $status
