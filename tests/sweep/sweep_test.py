#!/usr/bin/env python3
"""`nodsim sweep` end to end (issue 14): resume after kill -9, a crashed run
retried, determinism across -j and against `nodsim run`, a changed sweep
file refused.

  sweep_test.py NODSIM OUT_DIR CASE
CASE: resume_after_kill, crashed_run_retried, crash_without_retries,
same_results_any_jobs, workers_same_as_process_per_run, changed_sweep_refused; slurm_same_as_local,
slurm_scancel_then_resume, slurm_settings_from_the_file (these need SLURM_CONF: scripts/slurm-local).
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SHORT = ROOT / "tests" / "fixtures" / "sweeps" / "short.yaml"
RUNS = 8


def sweep(nodsim, out, *extra, sweep_file=SHORT):
    return subprocess.run([nodsim, "sweep", str(sweep_file), "--out", str(out), *extra],
                          cwd=ROOT, capture_output=True, text=True)


def rows(out):
    with open(out / "results.csv", newline="") as f:
        return list(csv.DictReader(f))


def records(out):
    return {p.parent.relative_to(out / "runs").as_posix(): json.loads(p.read_text())
            for p in (out / "runs").glob("*/*/run.json")}


def expect(cond, what):
    if not cond:
        print("FAILED: " + what)
        sys.exit(1)


def run_log_of(pid):
    """The run.log a run's process writes its stdout to, or None (from /proc)."""
    try:
        target = os.readlink(Path("/proc") / str(pid) / "fd" / "1")
    except OSError:
        return None
    return Path(target) if target.endswith("/run.log") else None


def children_running(out):
    """The runs' processes writing below `out`: each a fork of the sweep with
    its stdout on its run folder's run.log (from /proc)."""
    found = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        log = run_log_of(d.name)
        if log is not None and str(out) in str(log):
            found.append(int(d.name))
    return found


def wait_for(pred, timeout_s, what):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if pred():
            return
        time.sleep(0.02)
    expect(False, "timed out waiting for " + what)


def resume_after_kill(nodsim, out):
    p = subprocess.Popen([nodsim, "sweep", str(SHORT), "--out", str(out), "-j", "2"], cwd=ROOT,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wait_for(lambda: len(records(out)) >= 2, 120, "two finished runs")
    p.send_signal(signal.SIGKILL)
    p.wait()
    before = records(out)
    expect(len(before) < RUNS, f"the sweep was killed after it finished ({len(before)} runs): the test shows nothing")
    wait_for(lambda: not children_running(out), 10, "the killed sweep's runs to die with it")
    mtimes = {k: (out / "runs" / k / "run.json").stat().st_mtime_ns for k in before}
    r = sweep(nodsim, out, "-j", "2")
    expect(r.returncode == 0, f"the resumed sweep exited {r.returncode}: {r.stdout}{r.stderr}")
    expect(f"{len(before)} already done, {RUNS - len(before)} to run" in r.stdout, "resume message: " + r.stdout)
    ids = [row["id"] for row in rows(out)]
    expect(len(ids) == RUNS and len(set(ids)) == RUNS, f"results.csv holds {len(ids)} rows, {len(set(ids))} distinct")
    for k, t in mtimes.items():
        expect((out / "runs" / k / "run.json").stat().st_mtime_ns == t, k + " ran again after the resume")
    again = sweep(nodsim, out, "-j", "2")
    expect(f"{RUNS} already done, 0 to run" in again.stdout, "a finished sweep ran again: " + again.stdout)
    # The interrupted sweep's results are those of one that was not.
    clean = out.parent / (out.name + "_clean")
    shutil.rmtree(clean, ignore_errors=True)
    sweep(nodsim, clean, "-j", "1")
    expect({k: v["state_hash"] for k, v in records(out).items()} == {k: v["state_hash"] for k, v in records(clean).items()},
           "the resumed sweep's state hashes differ from an uninterrupted one's")


def kill_one_run(nodsim, out, retries):
    p = subprocess.Popen([nodsim, "sweep", str(SHORT), "--out", str(out), "-j", "1", "--retries", str(retries)], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wait_for(lambda: children_running(out), 60, "a run to start")
    victim = children_running(out)[0]
    run_dir = run_log_of(victim).parent
    os.kill(victim, signal.SIGKILL)  # a crash, as a run's own SIGSEGV would be
    text, _ = p.communicate(timeout=300)
    return p.returncode, text, run_dir.relative_to(out / "runs").as_posix()


def crashed_run_retried(nodsim, out):
    code, text, killed = kill_one_run(nodsim, out, 1)
    expect(code == 0, f"exit {code}: {text}")
    rec = records(out)[killed]
    expect(rec["attempts"] == 2 and rec["outcome"] in ("passed", "failed"), f"{killed}: {rec}")
    expect(len(rows(out)) == RUNS, "a retried run counted twice or lost")


def crash_without_retries(nodsim, out):
    code, text, killed = kill_one_run(nodsim, out, 0)
    expect(code == 3, f"a sweep with an errored run exited {code}: {text}")
    rec = records(out)[killed]
    expect(rec["outcome"] == "error" and rec["signal"] == signal.SIGKILL and rec["attempts"] == 1, f"{killed}: {rec}")
    expect("1 errors" in text, text)
    # Errors are run again on resume.
    r = sweep(nodsim, out)
    expect(r.returncode == 0 and f"{RUNS - 1} already done, 1 to run" in r.stdout, r.stdout + r.stderr)


def same_results_any_jobs(nodsim, out):
    one, two = out / "j1", out / "j2"
    expect(sweep(nodsim, one, "-j", "1").returncode == 0, "-j 1 failed")
    expect(sweep(nodsim, two, "-j", "2").returncode == 0, "-j 2 failed")
    a, b = records(one), records(two)
    expect(len(a) == RUNS and {k: v["state_hash"] for k, v in a.items()} == {k: v["state_hash"] for k, v in b.items()},
           "-j 1 and -j 2 differ")
    # A sweep's run is `nodsim run --seed S --set ...`.
    k = "cans_crossing_the_path/p0001_s3"
    direct = out / "direct"
    subprocess.run([nodsim, "run", "scenarios/cans_crossing_the_path.yaml", "--out", str(direct), "--seed", "3",
                    "--set", "duration=5", "--set", "task.velocity.linear=0.4"], cwd=ROOT, capture_output=True)
    h = json.loads((direct / "summary.json").read_text())["state_hash"]
    expect(a[k]["state_hash"] == h, f"{k}: {a[k]['state_hash']} in the sweep, {h} from nodsim run")
    expect(a[k]["overrides"] == {"duration": "5", "task.velocity.linear": "0.4"}, str(a[k]["overrides"]))
    # Its pictures too, byte for byte: the sweep's runs render with the
    # renderer it made before forking them, a fresh process with its own.
    for png in ("can_crossing.png", "snapshot_plan.png"):
        mine, theirs = (one / "runs" / k / png).read_bytes(), (direct / png).read_bytes()
        expect(mine == theirs, f"{k}/{png} differs between the sweep and nodsim run")


def workers_same_as_process_per_run(nodsim, out):
    """The default -j workers run one run after another in a process; each
    run must come out as it does alone in a fresh fork: state hashes, and
    every picture byte for byte (a worker's renderer carries GL state from
    one run to the next)."""
    fresh, workers = out / "fresh", out / "workers"
    expect(sweep(nodsim, fresh, "-j", "2", "--process-per-run").returncode == 0, "--process-per-run failed")
    expect(sweep(nodsim, workers, "-j", "1").returncode == 0, "-j 1 with one worker failed")
    a, b = records(fresh), records(workers)
    expect(len(a) == RUNS and {k: v["state_hash"] for k, v in a.items()} == {k: v["state_hash"] for k, v in b.items()},
           "the worker's runs differ from fresh forks")
    pictures = sorted(p.relative_to(fresh) for p in fresh.glob("runs/*/*/*.png"))
    expect(len(pictures) >= RUNS, f"{len(pictures)} pictures")
    for png in pictures:
        expect((fresh / png).read_bytes() == (workers / png).read_bytes(), f"{png} differs between a worker and a fresh fork")


def changed_sweep_refused(nodsim, out):
    changed = out.parent / (out.name + "_sweep.yaml")
    changed.write_text(SHORT.read_text().replace("seeds: [1, 2, 3, 4]", "seeds: [1, 2]")
                       .replace("../../../scenarios/", str(ROOT / "scenarios") + "/"))
    expect(sweep(nodsim, out, sweep_file=SHORT).returncode == 0, "the first sweep failed")
    r = sweep(nodsim, out, sweep_file=changed)
    expect(r.returncode == 2 and "the sweep file changed" in r.stderr and "--force" in r.stderr, f"exit {r.returncode}: {r.stderr}")
    r = sweep(nodsim, out, "--force", sweep_file=changed)
    expect(r.returncode == 0 and "4 runs, 4 already done" in r.stdout, r.stdout + r.stderr)


def hashes(out):
    return {k: v["state_hash"] for k, v in records(out).items()}


def local_reference(nodsim, out):
    ref = out.parent / (out.name + "_local")
    shutil.rmtree(ref, ignore_errors=True)
    expect(sweep(nodsim, ref, "-j", "2").returncode == 0, "the local reference sweep failed")
    return hashes(ref)


def slurm_same_as_local(nodsim, out):
    r = sweep(nodsim, out, "--executor", "slurm", "--chunk", "3")
    expect(r.returncode == 0, f"exit {r.returncode}: {r.stdout}{r.stderr}")
    expect("submitted job array" in r.stdout and "(3 tasks)" in r.stdout, r.stdout)
    expect(len(rows(out)) == RUNS, f"{len(rows(out))} rows")
    expect(hashes(out) == local_reference(nodsim, out), "Slurm and local runs differ")


def slurm_scancel_then_resume(nodsim, out):
    args = [nodsim, "sweep", str(SHORT), "--out", str(out), "--executor", "slurm", "--chunk", "2", "--retries", "0"]
    p = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wait_for(lambda: len(records(out)) >= 1, 120, "a first run on Slurm")
    job = (out / "slurm" / "active_job").read_text().strip()
    subprocess.run(["scancel", job], check=True)
    text, _ = p.communicate(timeout=120)
    done = len(records(out))
    expect(p.returncode == 3 and done < RUNS, f"after scancel: exit {p.returncode}, {done} runs done: {text}")
    expect(f"{RUNS - done} errors" in text, text)
    r = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
    expect(r.returncode == 0 and f"{done} already done, {RUNS - done} to run" in r.stdout, r.stdout + r.stderr)
    ids = [row["id"] for row in rows(out)]
    expect(len(ids) == RUNS and len(set(ids)) == RUNS, f"{len(ids)} rows, {len(set(ids))} distinct")
    expect(hashes(out) == local_reference(nodsim, out), "the resumed Slurm sweep differs from a local one")


def slurm_settings_from_the_file(nodsim, out):
    f = out.parent / (out.name + "_sweep.yaml")
    f.write_text(SHORT.read_text().replace("../../../scenarios/", str(ROOT / "scenarios") + "/") + "slurm: {chunk: 4}\n")
    r = sweep(nodsim, out, "--executor", "slurm", sweep_file=f)
    expect(r.returncode == 0 and "(2 tasks)" in r.stdout, "the file's chunk of 4: " + r.stdout + r.stderr)
    other = out.parent / (out.name + "_flag")
    shutil.rmtree(other, ignore_errors=True)
    r = sweep(nodsim, other, "--executor", "slurm", "--chunk", "8", sweep_file=f)
    expect(r.returncode == 0 and "(1 tasks)" in r.stdout, "--chunk 8 over the file's 4: " + r.stdout + r.stderr)


def main():
    nodsim, out, case = sys.argv[1], Path(sys.argv[2]).resolve(), sys.argv[3]
    shutil.rmtree(out, ignore_errors=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    globals()[case](nodsim, out)
    print("passed: " + case)


if __name__ == "__main__":
    main()
