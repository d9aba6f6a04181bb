#!/usr/bin/python3
"""The load figures (docs/benchmarks.md, "The dashboard under load"): 20 drones' fleet state at
10 Hz (cinefleet-fleet-load, on the dashboard's mission clock) to a cinefleet-dashboard with 5 pages open in
Debian's headless Chromium (python3-selenium). Each page measures how old each drone's state is when it
has it (its stamp against the mission clock: fleet_state to page); the dashboard's CPU comes from /proc.
Two phases side by side in one run: the 5 pages alone, then with a sixth client that asks for the stream
and never reads it.

  tests/bench/dashboard_load.py [--build build] [--seconds 30] [--clients 5] [--drones 20]
"""
import argparse
import json
import os
import socket
import statistics
import subprocess
import time

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def percentile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * len(v)))] if v else float("nan")


def browser(url):
    o = Options()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1200,800"):
        o.add_argument(a)
    d = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
    d.get(url)
    return d


def phase(label, pages, dashboard_pid, seconds):
    for p in pages:
        p.execute_script("window.cinefleet.latencies.length = 0;")
    cpu0, t0 = cpu_seconds(dashboard_pid), time.monotonic()
    time.sleep(seconds)
    cpu = (cpu_seconds(dashboard_pid) - cpu0) / (time.monotonic() - t0)
    per_page = [p.execute_script("return window.cinefleet.latencies.slice();") for p in pages]
    every = [x for lat in per_page for x in lat]
    return {
        "phase": label,
        "dashboard_cpu_percent_of_a_core": round(100 * cpu, 2),
        "samples_per_page": [len(lat) for lat in per_page],
        "latency_ms_p50": round(percentile(every, 0.5), 1),
        "latency_ms_p99": round(percentile(every, 0.99), 1),
        "latency_ms_max": round(max(every), 1) if every else None,
        "worst_page_p99_ms": round(max(percentile(lat, 0.99) for lat in per_page), 1),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--seconds", type=float, default=30)
    ap.add_argument("--clients", type=int, default=5)
    ap.add_argument("--drones", type=int, default=20)
    ap.add_argument("--domain", type=int, default=201)
    ap.add_argument("--port", type=int, default=18901)
    args = ap.parse_args()
    binary = lambda name: os.path.join(args.build, "bin", name)
    epoch = time.time_ns() + 3_000_000_000
    clock = ["--domain", str(args.domain), "--epoch-ns", str(epoch), "--rate", "1"]
    log = open("/tmp/dashboard-load.log", "w")
    dashboard = subprocess.Popen([binary("cinefleet-dashboard"), "--mission", "tests/missions/scale/scale_20.yaml",
                                  *clock, "--set", f"dashboard.port={args.port}"], stdout=log, stderr=log)
    load = subprocess.Popen([binary("cinefleet-fleet-load"), "--domain", str(args.domain), "--epoch-ns", str(epoch),
                             "--mission-id", "scale-20", "--drones", str(args.drones),
                             "--seconds", str(2 * args.seconds + 30)], stdout=subprocess.PIPE)
    url = f"http://127.0.0.1:{args.port}/"
    pages = []
    stalled = None
    try:
        time.sleep(4)
        pages = [browser(url) for _ in range(args.clients)]
        time.sleep(8)  # the pages load, the first pushes arrive
        results = [phase(f"{args.clients} pages", pages, dashboard.pid, args.seconds)]
        # A client that asks for the stream and never reads: its socket's buffers fill, its pushes block.
        stalled = socket.socket()
        stalled.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        stalled.connect(("127.0.0.1", args.port))
        stalled.sendall(b"GET /api/stream HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
        results.append(phase(f"{args.clients} pages and one that never reads", pages, dashboard.pid, args.seconds))
        for r in results:
            print(json.dumps(r))
        print(f"\n| phase | dashboard, % of a core | fleet_state to page p50 ms | p99 ms | max ms | worst page's p99 ms |")
        print("|---|---|---|---|---|---|")
        for r in results:
            print(f"| {r['phase']} | {r['dashboard_cpu_percent_of_a_core']} | {r['latency_ms_p50']} | "
                  f"{r['latency_ms_p99']} | {r['latency_ms_max']} | {r['worst_page_p99_ms']} |")
    finally:
        for p in pages:
            p.quit()
        if stalled:
            stalled.close()
        load.kill()
        dashboard.terminate()
        dashboard.wait(10)


if __name__ == "__main__":
    main()
