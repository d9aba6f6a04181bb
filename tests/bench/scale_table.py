#!/usr/bin/env python3
"""The table of tests/bench/scale.sh's runs (one JSON object per line), for docs/benchmarks.md."""
import json
import re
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

    # Previews against their 1x runs, on the medians of the repeated runs (a label's runs: LABEL#1, #2...).
    groups = {}
    for r in runs:
        groups.setdefault(r["label"].split("#")[0], []).append(r)

    def median(values):
        values = sorted(v for v in values if v is not None and v >= 0)
        return values[len(values) // 2] if values else None

    def summary(label):
        rs = groups[label]
        return {"pos": median([r["worst_position_settled_m"] for r in rs]),
                "pnt": median([r["worst_pointing_settled_deg"] for r in rs]),
                "wall": median([r["wall_s"] for r in rs]), "n": len(rs),
                "done": sum(r["shots_done"] for r in rs), "shots": sum(r["shots"] for r in rs),
                "late": max(r["worst_late_fraction"] for r in rs) * 100,
                "third": median([r.get("worst_central_third") for r in rs])}

    print("\n| preview | runs | shots done | wall (median) | worst settled pos / pointing (median) "
          "| against the 1x processes run | ratio pos / pointing | worst late ticks | ST in central third (worst shot) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label in groups:
        base = label.split("-")[0] + "-processes-1x"
        if "-single-" not in label or base not in groups:
            continue
        p, b = summary(label), summary(base)
        ratio = lambda x, y: "-" if None in (x, y) or y <= 0 else f"{x / y:.2f}"
        print(f"| {label} | {p['n']} | {p['done']}/{p['shots']} | {fmt(p['wall'], '{:.1f}')} s "
              f"| {fmt(p['pos'], '{:.3f}')} m / {fmt(p['pnt'])}° "
              f"| {fmt(b['pos'], '{:.3f}')} m / {fmt(b['pnt'])}° ({b['n']} runs, {fmt(b['wall'], '{:.0f}')} s) "
              f"| {ratio(p['pos'], b['pos'])} / {ratio(p['pnt'], b['pnt'])} | {p['late']:.2f} % "
              f"| {fmt(p['third'])} |")
    for label in groups:
        if label.startswith("regatta-"):
            p = summary(label)
            print(f"| {label} | {p['n']} | {p['done']}/{p['shots']} | {fmt(p['wall'], '{:.1f}')} s "
                  f"| {fmt(p['pos'], '{:.3f}')} m / {fmt(p['pnt'])}° | - | - | {p['late']:.2f} % | {fmt(p['third'])} |")

    # The bar: a composed layout's CPU per drone stack against the processes layout's, runs of the
    # same mission in this one run of the script (a fleet size's processes runs, on their median).
    print("\n| drones | layout | CPU per drone stack (median) | against processes | all CPU per drone | against processes |")
    print("|---|---|---|---|---|---|")
    fleets = {}
    for r in runs:
        fleet, _, layout = r["label"].split("#")[0].partition("-")
        if not fleet.startswith("scale") or not r["wall_s"]:
            continue
        layout = layout.removesuffix("-1x")
        if re.search(r"-\d+x$", layout):
            continue  # a preview, not 1x
        stack, everything = r["cpu_per_drone_s"] / r["wall_s"] * 100, r["cpu_all_per_drone_s"] / r["wall_s"] * 100
        if r["final"] == "completed":  # a fleet that never flew is no baseline
            fleets.setdefault(fleet, {}).setdefault(layout, []).append((stack, everything))
    for fleet, layouts in fleets.items():
        base = layouts.get("processes") or layouts.get("processes-ds")
        for layout, values in layouts.items():
            stack, everything = median([v[0] for v in values]), median([v[1] for v in values])
            against = lambda x, i: "-" if not base else f"{x / median([v[i] for v in base]):.2f}"
            print(f"| {fleet.removeprefix('scale')} | {layout} ({len(values)} runs) | {stack:.1f} % "
                  f"| {against(stack, 0)} | {everything:.1f} % | {against(everything, 1)} |")


if __name__ == "__main__":
    main()
