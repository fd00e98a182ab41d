#!/usr/bin/env python3
"""Sweep throughput (issue 14): a 40-run sweep (the cans crossing the path,
5 s, five speeds x eight seeds) with the local executor at -j 1 (the
baseline) and -j 2, and on a single-node Slurm (scripts/slurm-local) with
chunks of 10; wall time of the whole command, ratio to the baseline, and
Slurm's overhead per run against the local executor on as many CPUs.
Whole processes, so start-up and loading count as they do in a sweep.
Also the CPU time (user + system) of each local command: when -j 2 uses
what -j 1 does, what keeps the ratio below 2 is time a core waits (the
sweep's start, before the first fork) and cores slowing each other.

  bench/sweep_throughput.py [--nodsim build/bin/nodsim] [--no-slurm]
"""
import argparse
import os
import resource
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SWEEP = """name: throughput
scenarios: [{scenario}]
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
parameters:
  - path: duration
    values: [5]
  - path: task.velocity.linear
    values: [0.2, 0.25, 0.3, 0.35, 0.4]
"""


def children_cpu():
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return u.ru_utime + u.ru_stime


def timed(cmd, env=None, cpu=None):
    t, c = time.monotonic(), children_cpu()
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} exited {r.returncode}: {r.stdout}{r.stderr}")
    if cpu is not None:
        cpu.append(children_cpu() - c)
    return time.monotonic() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nodsim", default=str(ROOT / "build" / "bin" / "nodsim"))
    ap.add_argument("--no-slurm", action="store_true")
    a = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="nodsim_sweep_bench_"))
    sweep = work / "throughput.yaml"
    sweep.write_text(SWEEP.format(scenario=ROOT / "scenarios" / "cans_crossing_the_path.yaml"))
    runs = 40
    results, cpu = {}, {}
    for jobs in (1, 2):
        used = []
        results[f"local -j {jobs}"] = timed([a.nodsim, "sweep", str(sweep), "--out", str(work / f"j{jobs}"), "-j", str(jobs)], cpu=used)
        cpu[f"local -j {jobs}"] = used[0]
    if not a.no_slurm:
        cluster = work / "slurm"
        subprocess.run([str(ROOT / "scripts" / "slurm-local"), "start", str(cluster)], check=True, capture_output=True)
        try:
            env = dict(os.environ, SLURM_CONF=str(cluster / "slurm.conf"))
            results["slurm, chunk 10"] = timed([a.nodsim, "sweep", str(sweep), "--out", str(work / "slurm_out"), "--executor", "slurm",
                                                "--chunk", "10"], env)
        finally:
            subprocess.run([str(ROOT / "scripts" / "slurm-local"), "stop", str(cluster)], capture_output=True)
    base = results["local -j 1"]
    print(f"{runs} runs of 5 s; baseline: local -j 1")
    for name, t in results.items():
        used = f"  CPU {cpu[name]:.2f} s" if name in cpu else ""
        print(f"  {name:18s} {t:7.2f} s  {base / t:5.2f}x the baseline{used}")
    if "slurm, chunk 10" in results:
        cpus = os.cpu_count() or 1
        local = results[f"local -j {min(cpus, 2)}"]
        print(f"  Slurm overhead per run against local -j {min(cpus, 2)}: {(results['slurm, chunk 10'] - local) / runs:.3f} s")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
