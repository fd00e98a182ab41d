#!/usr/bin/env python3
"""ROS lockstep overhead (issue 15): the real-time factor of the same
scenario with the stack in-process (--wire: the same arithmetic) and with
the stack as its own process over ROS topics in lockstep (--ros with
nodsim-stack), against a master of its own (scripts/rosmaster-local).
The in-process run is the baseline, measured in the same session; each
figure is the median of --repeats runs (the simulate phase, as summary.json
times it). Both runs must give the same state hash (checked). Not a test
(timing). Usage: bench/ros_overhead.py [--bin build/bin] [--repeats 3]"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = [("reactive: cans_avoided_in_3d", "scenarios/cans_avoided_in_3d.yaml", []),
             ("viewpoint: viewpoint_small_box_1m2 seed 1", "scenarios/families/viewpoint_small_box_1m2.yaml", ["--seed", "1"])]


def master(tmp):
    d = Path(tmp) / "master"
    subprocess.run([str(ROOT / "scripts/rosmaster-local"), "start", str(d)], check=True, capture_output=True)
    env = dict(os.environ)
    for line in (d / "env").read_text().splitlines():
        k, v = line.replace("export ", "").split("=", 1)
        env[k] = v
    return d, env


def timed(cmd, out, env, stack=None):
    p = subprocess.run(cmd + ["--out", str(out), "--threads", "1"], cwd=ROOT, env=env, capture_output=True, text=True)
    if stack is not None:
        stack.wait(timeout=120)
    if p.returncode not in (0, 1):
        raise SystemExit("%s exited %d:\n%s" % (" ".join(cmd), p.returncode, p.stderr))
    s = json.loads((out / "summary.json").read_text())
    return s["sim_time_s"] / s["wall_time_s"], s["state_hash"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default=str(ROOT / "build/bin"))
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    nodsim, stack = os.path.join(a.bin, "nodsim"), os.path.join(a.bin, "nodsim-stack")
    with tempfile.TemporaryDirectory() as tmp:
        mdir, env = master(tmp)
        try:
            for name, scenario, extra in SCENARIOS:
                inproc, ros, hashes = [], [], set()
                for i in range(a.repeats):
                    rtf, h = timed([nodsim, "run", scenario, "--wire"] + extra, Path(tmp) / ("w%d" % i), env)
                    inproc.append(rtf)
                    hashes.add(h)
                    s = subprocess.Popen([stack, "--stack", scenario], cwd=ROOT, env=env, stdout=subprocess.DEVNULL)
                    rtf, h = timed([nodsim, "run", scenario, "--ros"] + extra, Path(tmp) / ("r%d" % i), env, s)
                    ros.append(rtf)
                    hashes.add(h)
                if len(hashes) != 1:
                    raise SystemExit("%s: the state hashes differ between in-process and ROS: %s" % (name, hashes))
                i, r = statistics.median(inproc), statistics.median(ros)
                print("%-44s in-process %6.1fx real time, over ROS %6.1fx: ROS at %.2f of in-process speed (%.1fx slower)" %
                      (name, i, r, r / i, i / r))
        finally:
            subprocess.run([str(ROOT / "scripts/rosmaster-local"), "stop", str(mdir)], capture_output=True)


if __name__ == "__main__":
    main()
