#!/bin/bash
# mavlink_fidelity.sh [RUNS] [SPEEDS...]: missions/parkour.yaml flown RUNS times (default 3) at each clock
# rate (default 2 4 8) with the simulator backend, then through MAVLink with PX4's and ArduPilot's
# behaviour, side by side in one invocation; prints each backend's median footage error (the RMS over the
# shots of each shot's settled error) and its ratio to the simulator backend's (docs/benchmarks.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-3}
shift || true
speeds=${*:-2 4 8}
out=$(mktemp -d /tmp/mavlink-fidelity.XXXXXX)
trap 'rm -rf "$out"' EXIT
for speed in $speeds; do
  for i in $(seq "$runs"); do
    for backend in simulator px4 ardupilot; do
      extra=()
      [ "$backend" != simulator ] && extra=(--set ual.backend=mavlink --set simulator.mavlink.dialect=$backend)
      build/bin/cinefleet run missions/parkour.yaml --layout single --speed "$speed" "${extra[@]}" \
        --out "$out/$speed-$backend-$i" >/dev/null 2>&1 || echo "run $speed x $backend $i failed" >&2
    done
  done
done
python3 - "$out" "$runs" $speeds <<'PY'
import json, math, statistics, sys
out, runs, speeds = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
def footage(path):
    r = json.load(open(path))
    rms = lambda k: math.sqrt(sum(s[k] ** 2 for s in r['shots']) / len(r['shots']))
    return rms('position_error_rms_settled_m') * 1000, rms('pointing_error_rms_settled_deg'), r['event_start_skew_ms'].get('START_RACE', 0)
print('| clock rate | runs | simulator mm | PX4 mm | ArduPilot mm | simulator deg | PX4 deg | ArduPilot deg | worst START_RACE skew ms |')
print('|---|---|---|---|---|---|---|---|---|')
for speed in speeds:
    got = {b: [footage(f'{out}/{speed}-{b}-{i}/report.json') for i in range(1, runs + 1)] for b in ('simulator', 'px4', 'ardupilot')}
    med = {b: (statistics.median(x[0] for x in v), statistics.median(x[1] for x in v)) for b, v in got.items()}
    skew = max(x[2] for v in got.values() for x in v)
    s = med['simulator']
    cell = lambda b, k: f'{med[b][k]:.{1 if k == 0 else 3}f}' + ('' if b == 'simulator' else f' ({med[b][k] / s[k]:.2f}x)')
    print(f'| {speed}x | {runs} | {cell("simulator", 0)} | {cell("px4", 0)} | {cell("ardupilot", 0)} | '
          f'{cell("simulator", 1)} | {cell("px4", 1)} | {cell("ardupilot", 1)} | {skew:.1f} |')
PY
