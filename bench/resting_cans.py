#!/usr/bin/env python3
"""Cost of resting bodies (issue 14): a blind 10 s run across a 20 x 20 m
floor with N resting cans, whole `nodsim run` commands, the median of
--repeats; N = 0 is the baseline measured in the same run, and each row
says how many times slower it is. Checks the state hash of each N is the
same on every repeat. Not a test (timing), a benchmark.
Usage: bench/resting_cans.py [--nodsim build/bin/nodsim] [--counts 0,50,200,800] [--repeats 3]"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def write_scene(folder, n):
    bodies = []
    for i in range(n):
        # A grid of standing cans north of the robot's path, 0.45 x 0.35 m apart.
        x, y = -9 + (i % 40) * 0.45, 2 + (i // 40) * 0.35
        bodies.append("  - {name: can_%d, pose: {xyz: [%.2f, %.2f, 0.06]}, mass: 0.3, "
                      "shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: alu}]}" % (i, x, y))
    world = os.path.join(folder, "cans_%d_world.yaml" % n)
    with open(world, "w") as f:
        f.write("name: cans_%d\nmaterials:\n  grey: {rgba: [0.5, 0.5, 0.5, 1], reflectivity: 0.5, friction: 0.6}\n"
                "  alu: {rgba: [0.8, 0.1, 0.1, 1], reflectivity: 0.7, friction: 0.4}\n"
                "floor: {size: [20, 20], center: [0, 0], material: grey}\n" % n)
        f.write("bodies:\n" + "\n".join(bodies) + "\n" if bodies else "bodies: []\n")
    scenario = os.path.join(folder, "cans_%d.yaml" % n)
    with open(scenario, "w") as f:
        f.write("name: cans_%d\nworld: %s\nrobot: package://pioneer3dx/robot.yaml\npackage_path: [%s]\nseed: 1\nduration: 10.0\n"
                "start: {x: -8, y: -5, yaw: 0.0}\ntask: {velocity: {linear: 0.3, angular: 0.0}}\n"
                "sensors: {stereo: {enabled: false}}\nassertions:\n  - progress: {min_distance: 1.0}\n"
                % (n, os.path.basename(world), os.path.relpath(os.path.join(ROOT, "robots"), folder)))
    return scenario


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--nodsim", default=os.path.join(ROOT, "build", "bin", "nodsim"))
    p.add_argument("--counts", default="0,50,200,800")
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    counts = [int(c) for c in args.counts.split(",")]
    with tempfile.TemporaryDirectory() as work:
        rows = []
        for n in counts:
            scenario = write_scene(work, n)
            times, hashes = [], set()
            for _ in range(args.repeats):
                start = time.monotonic()
                out = subprocess.run([args.nodsim, "run", scenario, "--out", os.path.join(work, "out_%d" % n), "--threads", "1"],
                                     capture_output=True, text=True, check=True).stdout
                times.append(time.monotonic() - start)
                hashes.add(re.search(r"state_hash ([0-9a-f]+)", out).group(1))
            rows.append((n, statistics.median(times), hashes))
        base = rows[0][1]
        print("%8s %12s %10s %s" % ("cans", "median (s)", "x of N=0", "state hash (same every repeat)"))
        for n, t, hashes in rows:
            print("%8d %12.3f %10.2f %s%s" % (n, t, t / base, ",".join(sorted(hashes)), "" if len(hashes) == 1 else "  NOT DETERMINISTIC"))


if __name__ == "__main__":
    main()
