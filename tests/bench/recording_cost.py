#!/usr/bin/env python3
"""Issue 19's cost figures (docs/benchmarks.md, "Recording a flight"): missions at 1x recorded by
`cinefleet run` itself, measured from the recorder's own summary (its CPU time over its wall time, from
getrusage) and from the file; then every channel's recorded count against what the components' writers
say they wrote while a reader was matched (the "samples written:" line each process logs as it stops).

  tests/bench/recording_cost.py [--build build] [--repeat N] [--only LABEL]...

Labels: scale4 (tests/missions/scale/scale_4.yaml, single layout), scale4-processes, scale20 (20 drones,
per-drone layout). Prints one JSON line per run and a table; results under $RESULTS (/tmp/...).
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time

RUNS = {
    "scale4": ("tests/missions/scale/scale_4.yaml", ["--layout", "single"]),
    "scale4-processes": ("tests/missions/scale/scale_4.yaml", ["--layout", "processes"]),
    "scale20": ("tests/missions/scale/scale_20.yaml", ["--layout", "per-drone", "--timeout", "400"]),
}
SUMMARY = re.compile(r"cinefleet record: (\d+) messages on (\d+) channels, (\d+) bytes in ([\d.]+) s, "
                     r"([\d.]+) s of CPU \(([\d.]+) % of a core\)")
WRITTEN = re.compile(r"samples written: (.*)$")
INFO_ROW = re.compile(r"^(/\S+)\s+(\S+)\s+(\d+)\s+")


def channel_of(key):
    """topic@cinefleet.vehicle.ID -> /ID/topic; topic -> /topic (the recorder's channel names)."""
    topic, _, partition = key.partition("@")
    if not partition:
        return "/" + topic
    prefix = "cinefleet.vehicle."
    owner = partition[len(prefix):] if partition.startswith(prefix) else partition
    return "/" + owner + "/" + topic


def writers_counts(logs):
    written, matched = {}, {}
    for name in sorted(os.listdir(logs)):
        if name == "recorder.log" or not name.endswith(".log"):
            continue
        with open(os.path.join(logs, name), errors="replace") as f:
            for line in f:
                m = WRITTEN.search(line)
                if not m:
                    continue
                for item in m.group(1).split():
                    key, _, counts = item.rpartition("=")
                    w, _, wm = counts.partition("/")
                    ch = channel_of(key)
                    written[ch] = written.get(ch, 0) + int(w)
                    matched[ch] = matched.get(ch, 0) + int(wm)
    return written, matched


def recorded_counts(binary, mcap):
    out = subprocess.run([binary, "info", mcap], capture_output=True, text=True, check=True).stdout
    counts = {}
    for line in out.splitlines()[2:]:
        m = INFO_ROW.match(line)
        if m:
            counts[m.group(1)] = int(m.group(3))
    return counts


def run_once(label, build, results, drones_of):
    mission, extra = RUNS[label]
    out = os.path.join(results, label + "-" + str(int(time.time())))
    cmd = [os.path.join(build, "bin", "cinefleet"), "run", mission, "--speed", "1", "--out", out] + extra
    print("==", " ".join(cmd), file=sys.stderr)
    run = subprocess.run(cmd, capture_output=True, text=True)
    with open(os.path.join(out, "logs", "recorder.log")) as f:
        m = SUMMARY.search(f.read())
    if not m:
        raise SystemExit(label + ": no recorder summary in " + out + "/logs/recorder.log")
    messages, channels, size, wall, cpu, percent = m.groups()
    recorded = recorded_counts(cmd[0], os.path.join(out, "run.mcap"))
    written, matched = writers_counts(os.path.join(out, "logs"))
    lost = {ch: matched[ch] - recorded.get(ch, 0) for ch in matched if matched[ch] > recorded.get(ch, 0)}
    drones = drones_of(mission)
    minutes = float(wall) / 60.0
    r = {
        "label": label,
        "mission_exit": run.returncode,
        "drones": drones,
        "recorder_cpu_percent_of_a_core": float(percent),
        "recorder_cpu_s": float(cpu),
        "wall_s": float(wall),
        "messages": int(messages),
        "messages_per_s": int(messages) / float(wall),
        "channels": int(channels),
        "bytes": int(size),
        "mb_per_minute_per_drone": int(size) / 1e6 / minutes / drones,
        "writer_channels": len(matched),
        "written": sum(written.values()),
        "written_while_matched": sum(matched.values()),
        "recorded_of_those": sum(min(recorded.get(ch, 0), n) for ch, n in matched.items()),
        "lost": sum(lost.values()),
        "lost_by_channel": dict(sorted(lost.items(), key=lambda kv: -kv[1])[:10]),
        "out": out,
    }
    print(json.dumps(r), flush=True)
    return r


def drones_in(mission):
    with open(mission) as f:
        return sum(1 for line in f if re.match(r"\s*- \{id: ", line) and "home:" in line)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--only", action="append", choices=sorted(RUNS))
    args = ap.parse_args()
    results = os.environ.get("RESULTS", "/tmp/cinefleet-recording-" + time.strftime("%Y%m%d-%H%M%S"))
    os.makedirs(results, exist_ok=True)
    table = []
    for label in args.only or ["scale4", "scale4-processes", "scale20"]:
        runs = [run_once(label, args.build, results, drones_in) for _ in range(args.repeat)]
        med = lambda k: statistics.median(r[k] for r in runs)
        table.append((label, runs[0]["drones"], med("recorder_cpu_percent_of_a_core"), med("messages_per_s"),
                      med("mb_per_minute_per_drone"), sum(r["written_while_matched"] for r in runs),
                      sum(r["lost"] for r in runs)))
    print("\n| run | drones | recorder, % of a core (median) | messages/s | MB per minute per drone | "
          "samples written while matched | lost |")
    print("|---|---|---|---|---|---|---|")
    for label, drones, cpu, rate, mb, matched, lost in table:
        print(f"| {label} | {drones} | {cpu:.2f} | {rate:.0f} | {mb:.2f} | {matched} | {lost} |")


if __name__ == "__main__":
    main()
