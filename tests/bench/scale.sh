#!/bin/bash
# The figures, side by side in one run (docs/benchmarks.md, "Twenty drones on one machine"):
#   20 drones at 1x in the per-drone, single and processes layouts (processes with a discovery server and without)
#   4 drones at 1x in every layout: CPU and memory per drone stack
#   previews in the single layout: parkour at 40x (and 10x, 20x, 80x), the 12-drone mission at 8x,
#   against their 1x runs in the processes layout; regatta (camera images and the detector) at 4x to 32x
# Each run is measured from outside by scale_run.py (CPU and memory from /proc, timers from the logs,
# shots from the report). Usage, after ./deploy/build.sh:
#   tests/bench/scale.sh [--only LABEL]...      (BUILD=build by default; results in $RESULTS)
set -u
cd "$(dirname "$0")/../.."
BIN=${BUILD:-build}/bin
RESULTS=${RESULTS:-/tmp/cinefleet-scale-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$RESULTS"
ONLY=()
while [ $# -gt 0 ]; do
  case "$1" in
    --only) ONLY+=("$2"); shift 2 ;;
    *) echo "usage: $0 [--only LABEL]..." >&2; exit 2 ;;
  esac
done

wanted() {
  [ ${#ONLY[@]} -eq 0 ] && return 0
  for o in "${ONLY[@]}"; do [ "$o" = "$1" ] && return 0; done
  return 1
}

DOMAIN=150
# run LABEL MISSION [cinefleet run options...]
run() {
  local label=$1 mission=$2
  shift 2
  wanted "${label%%#*}" || return 0
  DOMAIN=$((DOMAIN + 1))
  echo "== $label: cinefleet run $mission $*" >&2
  python3 tests/bench/scale_run.py --label "$label" --out "$RESULTS/$label" -- \
    "$BIN/cinefleet" run "$mission" --out "$RESULTS/$label" --domain "$DOMAIN" "$@" \
    | tee -a "$RESULTS/results.jsonl"
}

# One machine with a discovery server (what a fleet of processes needs to discover at all).
cat > "$RESULTS/discovery-server.yaml" <<'EOF'
dds:
  discovery_servers: ["127.0.0.1:11911"]
discovery_server:
  id: 0
EOF

S=tests/missions/scale
run scale20-per-drone "$S/scale_20.yaml" --speed 1 --layout per-drone --timeout 400
run scale20-single "$S/scale_20.yaml" --speed 1 --layout single --timeout 400
run scale20-processes-ds "$S/scale_20.yaml" --speed 1 --layout processes --timeout 250 \
  --host-file "$RESULTS/discovery-server.yaml"
# And with simple discovery, as the issue found it (102 participants announcing to one another).
run scale20-processes "$S/scale_20.yaml" --speed 1 --layout processes --timeout 250
for layout in processes per-drone single; do
  run "scale4-$layout" "$S/scale_4.yaml" --speed 1 --layout "$layout"
done
run scale12-per-drone-1x "$S/scale_12.yaml" --speed 1 --layout per-drone
# Previews against their 1x runs. A run's settled errors are centimetres and vary from run to run (two
# 1x runs of one mission differ by up to 1.5x in their worst shot), so the baselines and the 40x preview
# are flown REPEAT times and compared on medians.
REPEAT=${REPEAT:-3}
for i in $(seq 1 "$REPEAT"); do
  run "parkour-processes-1x#$i" missions/parkour.yaml --speed 1 --layout processes
  run "parkour-single-40x#$i" missions/parkour.yaml --speed 40 --layout single
done
for speed in 10 20 80; do
  run "parkour-single-${speed}x" missions/parkour.yaml --speed "$speed" --layout single
done
for i in $(seq 1 2); do
  run "scale12-processes-1x#$i" "$S/scale_12.yaml" --speed 1 --layout processes
  run "scale12-single-8x#$i" "$S/scale_12.yaml" --speed 8 --layout single
done
# The camera pipeline (rendered images and the detector) at preview speeds: regatta films with vision.
for speed in 4 8 16 32; do
  run "regatta-single-${speed}x" missions/regatta.yaml --speed "$speed" --layout single
done

python3 tests/bench/scale_table.py "$RESULTS/results.jsonl"
echo "results: $RESULTS" >&2
