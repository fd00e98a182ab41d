#!/usr/bin/env python3
"""Closed-loop speed (issue 14): how fast runs go inside a sweep, one core,
and where their time goes. Runs the example sweep
scenarios/sweeps/speed_and_seed.yaml (reactive: the cans and the
descending stairs) and a viewpoint sweep (paper_figure5_viewpoint and the
viewpoint family's slowest file, viewpoint_box_against_wall, three seeds
each) with -j 1 --profile, then prints per scenario the median real-time
factor of the whole run as the sweep timed it (fork to exit: loading,
building, simulating, writing), the median share of each phase and
scheduler client (profile.json), and the physics ceiling measured in the
same runs (sim time / physics time): the baseline the rest is held to.
Not a test (timing).
Usage: bench/closed_loop_speed.py [--nodsim build/bin/nodsim]"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VIEWPOINT = """name: viewpoint_speed
scenarios: [{figure5}, {against_wall}]
seeds: [1, 2, 3]
parameters:
  - path: end_on_goal
    values: [false]
"""


def sweep(nodsim, sweep_file, out):
    subprocess.run([nodsim, "sweep", str(sweep_file), "--out", str(out), "-j", "1", "--profile"], cwd=ROOT,
                   capture_output=True, text=True)
    return json.loads((out / "results.json").read_text())["runs"]


def report(out, runs):
    by = {}
    for r in runs:
        by.setdefault(Path(r["scenario"]).stem, []).append(r)
    for name, rs in by.items():
        rtf = [r["sim_time_s"] / r["wall_time_s"] for r in rs]
        shares, ceilings = {}, []
        for r in rs:
            p = json.loads((out / "runs" / r["id"] / "profile.json").read_text())
            whole = r["wall_time_s"]
            parts = dict(p["phases_s"])
            sim = parts.pop("simulate")
            clients = {k: v["s"] for k, v in p["clients"].items()}
            parts.update({"sim: " + k: v for k, v in clients.items()})
            parts["sim: scheduler and the rest"] = sim - sum(clients.values())
            parts["outside the run (worker, untimed)"] = whole - p["total_s"]
            for k, v in parts.items():
                shares.setdefault(k, []).append(v / whole)
            ceilings.append(p["sim_time_s"] / max(clients.get("physics", 0.0), 1e-9))
        print(f"{name}: {len(rs)} runs, median {statistics.median(rtf):.1f}x real time (min {min(rtf):.1f}x); "
              f"physics ceiling {statistics.median(ceilings):.0f}x, so {statistics.median(rtf) / statistics.median(ceilings):.2f} of it")
        for k, v in sorted(shares.items(), key=lambda kv: -statistics.median(kv[1])):
            m = statistics.median(v)
            if m >= 0.005:
                print(f"    {k:34s} {100 * m:5.1f} %")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nodsim", default=str(ROOT / "build" / "bin" / "nodsim"))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="nodsim_speed_") as work:
        work = Path(work)
        out = work / "reactive"
        report(out, sweep(a.nodsim, ROOT / "scenarios" / "sweeps" / "speed_and_seed.yaml", out))
        vp = work / "viewpoint.yaml"
        vp.write_text(VIEWPOINT.format(figure5=ROOT / "scenarios" / "paper_figure5_viewpoint.yaml",
                                       against_wall=ROOT / "scenarios" / "families" / "viewpoint_box_against_wall.yaml"))
        out = work / "viewpoint"
        report(out, sweep(a.nodsim, vp, out))


if __name__ == "__main__":
    main()
