#!/usr/bin/env python3
"""One `cinefleet run` measured from outside (tests/bench/scale.sh, docs/benchmarks.md).

Runs the command, samples /proc every half second for every process below it (CPU time user+system,
resident memory), and when the run has ended reads its output folder: the report's shots, every
component's timer lateness, the time from the start to each drone's first plan. Prints one JSON object.

  scale_run.py --label NAME --out DIR -- cinefleet run MISSION ... --out DIR

CPU and memory per drone stack: each process's shared among the drones it runs components of (with
--layout single that is every drone, and the ground and the simulator come with them; otherwise the
processes of one drone's stack, with the simulator of its hardware where the layout puts it there), and
everything the run used over its drones.
"""
import argparse
import datetime
import glob
import json
import os
import re
import subprocess
import sys
import time

TICK = os.sysconf("SC_CLK_TCK")
PAGE_KB = os.sysconf("SC_PAGE_SIZE") // 1024


def children_of():
    """pid -> parent pid, for every process."""
    out = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        fields = stat[stat.rfind(")") + 2:].split()
        out[int(entry)] = int(fields[1])
    return out


def sample(pid):
    """(cpu seconds, rss kB, argv) of a live process, or None."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read()
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            argv = [a.decode() for a in f.read().split(b"\0") if a]
    except OSError:
        return None
    fields = stat[stat.rfind(")") + 2:].split()
    cpu = (int(fields[11]) + int(fields[12])) / TICK  # utime, stime
    rss = int(fields[21]) * PAGE_KB
    return cpu, rss, argv


def process_name(argv):
    """The name the run gives the process: cinefleet-host's --name, else the component and its drone."""
    exe = os.path.basename(argv[0]) if argv else "?"
    def value(flag):
        return argv[argv.index(flag) + 1] if flag in argv and argv.index(flag) + 1 < len(argv) else ""
    if exe == "cinefleet-host":
        return value("--name") or "host"
    name = exe.replace("cinefleet-", "")
    drone = value("--drone")
    return f"{name}-{drone}" if drone else name


def drones_in(argv):
    """The drones whose components the process runs (every --drone value of its arguments)."""
    return {argv[i + 1] for i, a in enumerate(argv[:-1]) if a == "--drone"}


def lateness(out_dir):
    """component -> (late ticks, ticks), from the 'timers:' line each component logs at its stop."""
    result = {}
    for path in glob.glob(os.path.join(out_dir, "logs", "*.log")):
        text = open(path, errors="replace").read()
        for m in re.finditer(r"\] \[([^\]]+)\] \[info\] timers: (?:(\d+) of )?(\d+) periodic ticks", text):
            late = int(m.group(2) or 0)
            result[m.group(1)] = (late, int(m.group(3)))
    return result


def first_plans(out_dir, started):
    """drone -> wall seconds from the start of the run to its scheduler's first plan."""
    result = {}
    day = datetime.datetime.fromtimestamp(started).replace(hour=0, minute=0, second=0, microsecond=0).timestamp()
    for path in glob.glob(os.path.join(out_dir, "logs", "*.log")):
        for line in open(path, errors="replace"):
            m = re.match(r"\[(\d\d):(\d\d):(\d\d\.\d+)\] \[scheduler-([^\]]+)\] \[info\] plan revision", line)
            if not m:
                m2 = re.match(r"\[(\d\d):(\d\d):(\d\d\.\d+)\] \[scheduler\] \[info\] plan revision", line)
                if not m2:
                    continue
                drone = os.path.basename(path)[len("scheduler-"):-len(".log")]
                h, mi, s = m2.group(1), m2.group(2), m2.group(3)
            else:
                h, mi, s, drone = m.group(1), m.group(2), m.group(3), m.group(4)
            at = day + int(h) * 3600 + int(mi) * 60 + float(s)
            if at < started - 43200:
                at += 86400  # past midnight
            result.setdefault(drone, at - started)
            break
    return result


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--label", required=True)
    ap.add_argument("--out", required=True, help="the run's output folder (its --out)")
    ap.add_argument("command", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    command = a.command[1:] if a.command and a.command[0] == "--" else a.command

    started = time.time()
    run = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    seen = {}  # pid -> (cpu, rss max, argv)
    load = []
    while run.poll() is None:
        parents = children_of()
        tree = {run.pid}
        grew = True
        while grew:
            grew = False
            for pid, parent in parents.items():
                if parent in tree and pid not in tree:
                    tree.add(pid)
                    grew = True
        for pid in tree - {run.pid}:
            s = sample(pid)
            if s is None:
                continue
            cpu, rss, argv = s
            old = seen.get(pid)
            # A process that is exiting has an empty command line (its memory is gone): keep the last.
            seen[pid] = (cpu, max(rss, old[1] if old else 0), argv or (old[2] if old else []))
        load.append(os.getloadavg()[0])
        time.sleep(0.5)
    output = run.stdout.read()
    wall = time.time() - started

    drones = set()
    for _, _, argv in seen.values():
        drones |= drones_in(argv)
    # A process's CPU and memory are shared among the drones it runs components of (the single layout:
    # all of them, with the ground and the simulator; the others: one drone's stack).
    per_drone_cpu = {d: 0.0 for d in drones}
    per_drone_rss = {d: 0.0 for d in drones}
    processes = []
    for pid, (cpu, rss, argv) in seen.items():
        exe = os.path.basename(argv[0]) if argv else ""
        if not exe.startswith("cinefleet-") or exe == "cinefleet-report":
            continue  # the report, written after the run; shells
        name = process_name(argv)
        processes.append({"name": name, "cpu_s": round(cpu, 2), "rss_kb": rss})
        mine = drones_in(argv)
        for d in mine:
            per_drone_cpu[d] += cpu / len(mine)
            per_drone_rss[d] += rss / len(mine)

    report = {}
    report_path = os.path.join(a.out, "report.json")
    if os.path.exists(report_path):
        report = json.load(open(report_path))
    shots = report.get("shots", [])
    late = lateness(a.out)
    worst_late = max((l / t for l, t in late.values() if t), default=0.0)
    plans = first_plans(a.out, started)
    codes = re.findall(r"(\S+) (?:ended|exited) with code (\d+)", output)
    final = re.search(r"mission (\w[\w-]*)(?: \(.*\))? (?:in|after) \d+ s of mission time", output)
    mission_time = re.search(r"in (\d+) s of mission time", output)
    result = {
        "label": a.label,
        "exit": run.returncode,
        "wall_s": round(wall, 1),
        "mission_s": int(mission_time.group(1)) if mission_time else None,
        "final": final.group(1) if final else None,
        "shots": len(shots),
        "shots_done": sum(1 for s in shots if s.get("status") == "done"),
        "worst_position_settled_m": max((s.get("position_error_rms_settled_m", -1) for s in shots), default=None),
        "worst_pointing_settled_deg": max((s.get("pointing_error_rms_settled_deg", -1) for s in shots), default=None),
        "shot_errors": {s["id"]: [s.get("position_error_rms_settled_m"), s.get("pointing_error_rms_settled_deg")]
                        for s in shots},
        "worst_central_third": min((s["st_in_central_third"] for s in shots
                                    if isinstance(s.get("st_in_central_third"), (int, float))), default=None),
        "worst_late_fraction": worst_late,
        "worst_late_component": max(late, key=lambda k: late[k][0] / max(late[k][1], 1)) if late else None,
        "components_with_lateness": len(late),
        "processes": len(processes),
        "cpu_cores": round(sum(p["cpu_s"] for p in processes) / wall, 3) if wall > 0 else None,
        "cpu_per_drone_s": round(sum(per_drone_cpu.values()) / max(len(drones), 1), 2),
        "rss_per_drone_kb": int(sum(per_drone_rss.values()) / max(len(drones), 1)),
        # Everything the run used (ground, simulators, every stack) over its drones: the layouts compared
        # on what they cost in all, wherever a layout puts the simulator.
        "cpu_all_per_drone_s": round(sum(p["cpu_s"] for p in processes) / max(len(drones), 1), 2),
        "rss_all_per_drone_kb": int(sum(p["rss_kb"] for p in processes) / max(len(drones), 1)),
        "first_plan_s": {"median": sorted(plans.values())[len(plans) // 2] if plans else None,
                         "last": max(plans.values()) if plans else None, "drones": len(plans)},
        "nonzero_exits": codes,
        "load_max": round(max(load), 1) if load else None,
        "process_list": sorted(processes, key=lambda p: -p["cpu_s"])[:8],
    }
    print(json.dumps(result))
    sys.stdout.flush()
    tail = output.strip().splitlines()[-6:]
    print("\n".join("  | " + line for line in tail), file=sys.stderr)


if __name__ == "__main__":
    main()
