#!/usr/bin/env bash
# CPU of the shot executor process at the real control rate: flies a mission at 1x (real time), samples
# /proc/PID/stat of each drone's cinefleet-shot-executor every second while the mission runs, and
# prints the median and the maximum share of one core over the seconds in which a shot was running.
# Usage: tests/bench/executor_cpu.sh [MISSION] (default missions/parkour.yaml; takes the mission's length).
set -euo pipefail
cd "$(dirname "$0")/../.."
mission="${1:-missions/parkour.yaml}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
./build/bin/cinefleet run "$mission" --speed 1 --out "$out/run" > "$out/run.log" 2>&1 &
runner=$!
ticks=$(getconf CLK_TCK)
declare -A last
: > "$out/samples"
while kill -0 "$runner" 2> /dev/null; do
  for pid in $(pgrep -f cinefleet-shot-executor || true); do
    cmdline=$(tr '\0' ' ' 2> /dev/null < "/proc/$pid/cmdline") || continue
    drone=$(sed -n 's/.*--drone \([^ ]*\).*/\1/p' <<< "$cmdline")
    epoch=$(sed -n 's/.*--epoch-ns \([0-9]*\).*/\1/p' <<< "$cmdline")
    read -r -a stat < "/proc/$pid/stat" 2> /dev/null || continue
    busy=$((stat[13] + stat[14]))
    if [[ -n "${last[$pid]:-}" ]]; then
      # mission time of the sample: wall time since the clock's epoch (1x)
      echo "$drone $(( ($(date +%s%N) - epoch) / 1000000 )) $((busy - last[$pid]))" >> "$out/samples"
    fi
    last[$pid]=$busy
  done
  sleep 1
done
wait "$runner" || { cat "$out/run.log"; exit 1; }
# The seconds inside a shot (sample times are mission times in ms).
python3 - "$out/run/report.json" "$out/samples" "$ticks" <<'PY'
import json, sys, statistics
report, ticks = json.load(open(sys.argv[1])), int(sys.argv[3])
rows = [l.split() for l in open(sys.argv[2]) if l.strip()]
for drone in sorted({r[0] for r in rows}):
    shots = [(s["start"], s["end"]) for s in report["shots"] if s["drone"] == drone]
    inside = [100.0 * int(busy) / ticks for d, ms, busy in rows
              if d == drone and any(a + 1 <= int(ms) / 1000 <= b for a, b in shots)]
    if inside:
        print(f"{drone}: cinefleet-shot-executor at its 50 Hz control rate, {len(inside)} s inside shots: "
              f"median {statistics.median(inside):.1f} % of one core, max {max(inside):.1f} %")
PY
