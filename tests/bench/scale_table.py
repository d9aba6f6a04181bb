#!/usr/bin/env python3
"""The table of tests/bench/scale.sh's runs (one JSON object per line), for docs/benchmarks.md."""
import json
import sys


def fmt(v, spec="{:.2f}"):
    return "-" if v is None else spec.format(v)


def main():
    runs = [json.loads(line) for line in open(sys.argv[1]) if line.startswith("{")]
    print("| run | exit | mission | shots done | worst settled pos / pointing | late ticks (worst component) "
          "| processes | CPU (cores) | CPU per drone stack | RSS per drone stack | all CPU / RSS per drone "
          "| first plan: median / last | load max |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in runs:
        wall = r["wall_s"] or 1
        late = r["worst_late_fraction"] * 100
        print(f"| {r['label']} | {r['exit']} | {r['final']} in {r['mission_s']} s ({r['wall_s']} s wall) "
              f"| {r['shots_done']}/{r['shots']} "
              f"| {fmt(r['worst_position_settled_m'])} m / {fmt(r['worst_pointing_settled_deg'])}° "
              f"| {late:.2f} % ({r['worst_late_component']}) | {r['processes']} | {fmt(r['cpu_cores'])} "
              f"| {r['cpu_per_drone_s'] / wall * 100:.1f} % of a core | {r['rss_per_drone_kb'] / 1024:.0f} MiB "
              f"| {r['cpu_all_per_drone_s'] / wall * 100:.1f} % / {r['rss_all_per_drone_kb'] / 1024:.0f} MiB "
              f"| {fmt(r['first_plan_s']['median'], '{:.1f}')} / {fmt(r['first_plan_s']['last'], '{:.1f}')} s "
              f"| {r['load_max']} |")
        if r["nonzero_exits"]:
            print(f"|  | exits: {', '.join(n + ' ' + c for n, c in r['nonzero_exits'])} ||||||||||||")

    # Fidelity of the previews against their 1x runs: each shot's settled errors, the ratio of the worst.
    by = {r["label"]: r for r in runs}
    for preview, base in (("parkour-single-40x", "parkour-processes-1x"), ("scale12-single-8x", "scale12-processes-1x")):
        if preview not in by or base not in by:
            continue
        p, b = by[preview], by[base]
        worst_pos = worst_pnt = 0.0
        for shot, (pos, pnt) in p["shot_errors"].items():
            bp, bt = b["shot_errors"].get(shot, [None, None])
            if None in (pos, pnt, bp, bt) or bp <= 0 or bt <= 0:
                continue
            worst_pos, worst_pnt = max(worst_pos, pos / bp), max(worst_pnt, pnt / bt)
        print(f"\n{preview} against {base}: worst per-shot settled error ratio {worst_pos:.2f} (position), "
              f"{worst_pnt:.2f} (pointing); worst settled {fmt(p['worst_position_settled_m'])} m / "
              f"{fmt(p['worst_pointing_settled_deg'])}° against {fmt(b['worst_position_settled_m'])} m / "
              f"{fmt(b['worst_pointing_settled_deg'])}°; {p['shots_done']}/{p['shots']} shots done, "
              f"{p['wall_s']} s wall against {b['wall_s']} s")


if __name__ == "__main__":
    main()
