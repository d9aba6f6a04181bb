#!/usr/bin/env python3
"""The cost figures (docs/benchmarks.md, "Recording a flight"): missions at 1x recorded by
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
INFO_ROW = re.compile(r"^(/\S+)\s+(\S+)\s+(\d+)\s+.*s at\s+[\d.]+ s\s+(\d+), (\d+)$")


def channel_of(key):
    """topic@cinefleet.vehicle.ID -> /ID/topic; topic -> /topic (the recorder's channel names)."""
    topic, _, partition = key.partition("@")
    if not partition:
        return "/" + topic
    prefix = "cinefleet.vehicle."
    owner = partition[len(prefix):] if partition.startswith(prefix) else partition
    return "/" + owner + "/" + topic


# What `cinefleet record` leaves out unless asked (--images, --autopilot-link): not counted as missing.
NOT_RECORDED_BY_DEFAULT = ("onboard/camera_image", "sim/autopilot_command", "sim/autopilot_setpoint",
                           "sim/autopilot_state")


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
                    if key.partition("@")[0] in NOT_RECORDED_BY_DEFAULT:
                        continue
                    ch = channel_of(key)
                    written[ch] = written.get(ch, 0) + int(w)
                    matched[ch] = matched.get(ch, 0) + int(wm)
    return written, matched


def recorded_counts(binary, mcap):
    out = subprocess.run([binary, "info", mcap], capture_output=True, text=True, check=True).stdout
    counts, before_match, skipped = {}, {}, {}
    for line in out.splitlines()[2:]:
        m = INFO_ROW.match(line)
        if m:  # a channel of one writer ("several writers" has no sequence accounting)
            counts[m.group(1)] = int(m.group(3))
            before_match[m.group(1)] = int(m.group(4)) - 1
            skipped[m.group(1)] = int(m.group(5))
        elif line.startswith("/") and "several writers" in line:
            counts[line.split()[0]] = int(line.split()[2])
    return counts, before_match, skipped


def run_once(label, build, results, drones_of):
    mission, extra = RUNS[label]
    out = os.path.join(results, label + "-" + str(int(time.time())))
    cmd = [os.path.join(build, "bin", "cinefleet"), "run", mission, "--speed", "1", "--out", out] + extra
    print("==", " ".join(cmd), file=sys.stderr)
    run = subprocess.run(cmd, capture_output=True, text=True)
    return account(label, cmd[0], mission, out, run.returncode, drones_of)


def account(label, binary, mission, out, exit_code, drones_of):
    with open(os.path.join(out, "logs", "recorder.log")) as f:
        m = SUMMARY.search(f.read())
    if not m:
        raise SystemExit(label + ": no recorder summary in " + out + "/logs/recorder.log")
    messages, channels, size, wall, cpu, percent = m.groups()
    recorded, before_match, skipped = recorded_counts(binary, os.path.join(out, "run.mcap"))
    written, matched = writers_counts(os.path.join(out, "logs"))
    # Written while some reader was matched and not recorded: before the recorder matched the writer (its
    # first recorded sequence number says), skipped on the way (a gap in the numbers), or after the
    # recorder's last sample (the rest).
    lost = {ch: matched[ch] - recorded.get(ch, 0) for ch in matched if matched[ch] > recorded.get(ch, 0)}
    early = on_the_way = at_the_end = 0
    for ch, missing in lost.items():
        e = min(before_match.get(ch, 0), missing)
        w = min(skipped.get(ch, 0), missing - e)
        early, on_the_way, at_the_end = early + e, on_the_way + w, at_the_end + missing - e - w
    drones = drones_of(mission)
    minutes = float(wall) / 60.0
    r = {
        "label": label,
        "mission_exit": exit_code,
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
        "not_recorded": sum(lost.values()),
        "before_the_recorder_matched": early,
        "skipped_on_the_way": on_the_way,
        "after_the_last_recorded": at_the_end,
        "lost": on_the_way,
        "not_recorded_by_channel": dict(sorted(lost.items(), key=lambda kv: -kv[1])[:10]),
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
    ap.add_argument("--account", nargs="+", metavar="LABEL=OUT",
                    help="no runs: account the output folders of earlier ones (e.g. scale20=/tmp/x/scale20-17...)")
    args = ap.parse_args()
    if args.account:
        binary = os.path.join(args.build, "bin", "cinefleet")
        for item in args.account:
            label, _, out = item.partition("=")
            account(label, binary, RUNS[label][0], out, 0, drones_in)
        return
    results = os.environ.get("RESULTS", "/tmp/cinefleet-recording-" + time.strftime("%Y%m%d-%H%M%S"))
    os.makedirs(results, exist_ok=True)
    table = []
    for label in args.only or ["scale4", "scale4-processes", "scale20"]:
        runs = [run_once(label, args.build, results, drones_in) for _ in range(args.repeat)]
        med = lambda k: statistics.median(r[k] for r in runs)
        total = lambda k: sum(r[k] for r in runs)
        table.append((label, runs[0]["drones"], med("recorder_cpu_percent_of_a_core"), med("messages_per_s"),
                      med("mb_per_minute_per_drone"), total("written_while_matched"),
                      total("before_the_recorder_matched"), total("after_the_last_recorded"), total("lost")))
    print("\n| run | drones | recorder, % of a core (median) | messages/s | MB per minute per drone | "
          "samples written while matched | not recorded: before the recorder matched | after its last | "
          "skipped on the way (lost) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, drones, cpu, rate, mb, matched, early, end, lost in table:
        print(f"| {label} | {drones} | {cpu:.2f} | {rate:.0f} | {mb:.2f} | {matched} | {early} | {end} | {lost} |")


if __name__ == "__main__":
    main()
