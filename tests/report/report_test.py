"""End-to-end tests of nodsim report: real runs and a real sweep, the page
opened in headless Chromium (check_page.py), its screenshot kept.
Usage: report_test.py NODSIM WORK_DIR ARTIFACT_DIR CASE"""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIXTURES = os.path.join(ROOT, "tests", "fixtures")


def run(cmd, expect):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in expect:
        sys.exit("FAIL: %s exited %d, expected %s\n%s%s" % (" ".join(cmd), p.returncode, expect, p.stdout[-3000:], p.stderr[-3000:]))
    return p


def check_page(page, screenshot, min_images):
    run([sys.executable, os.path.join(HERE, "check_page.py"), page, "--screenshot", screenshot, "--min-images", str(min_images)], [0])


def html_of(page):
    with open(page, encoding="utf-8") as f:
        return f.read()


def expect_in(text, needles, what):
    for n in needles:
        if n not in text:
            sys.exit("FAIL: %s does not contain %r" % (what, n))


def self_contained(text, what):
    # Opens from disk with no network: nothing fetched from elsewhere.
    for bad in ('src="http', "src='http", 'href="http', "@import", 'src="file:'):
        if bad in text:
            sys.exit("FAIL: %s refers outside itself (%s)" % (what, bad))


def report(nodsim, folder, page, expect=(0,)):
    return run([nodsim, "report", folder, "--out", page], list(expect))


def case_failed_run(nodsim, work, artifacts):
    out = os.path.join(work, "run")
    run([nodsim, "run", os.path.join(FIXTURES, "broken_stack", "tables_corridor_below_table_top.yaml"), "--out", out], [1])
    page = os.path.join(work, "run.html")
    report(nodsim, out, page)
    text = html_of(page)
    expect_in(text, ["tables_corridor_below_table_top", "no_contact", "never_enters", "failed", "Driven path", "Over time",
                     "Events", "failure_no_contact_line20.png", "1 m scale bar"], page)
    self_contained(text, page)
    # 2 failure snapshots (table) + 2 (gallery) + plan + plots over time + timeline
    check_page(page, os.path.join(artifacts, "report_failed_run.png"), 7)


def case_trials(nodsim, work, artifacts):
    out = os.path.join(work, "trials")
    run([nodsim, "run", os.path.join(FIXTURES, "figure5_two_trials.yaml"), "--out", out], [0, 1])
    page = os.path.join(work, "trials.html")
    report(nodsim, out, page)
    text = html_of(page)
    expect_in(text, ["Trials", "seed 1", "seed 2", "Success rate"], page)
    self_contained(text, page)
    check_page(page, os.path.join(artifacts, "report_trials.png"), 2)


def case_sweep(nodsim, work, artifacts):
    out = os.path.join(work, "sweep")
    run([nodsim, "sweep", os.path.join(FIXTURES, "sweeps", "report.yaml"), "--out", out, "-j", "2"], [0, 1])
    page = os.path.join(work, "sweep.html")
    report(nodsim, out, page)
    text = html_of(page)
    expect_in(text, ["Success rate against", "Pairs of parameters", "Failures", "Slowest runs", "Every run",
                     "table class=\"sortable\"", "all held", "obstacle_at (line"], page)
    self_contained(text, page)
    # 2 rate plots, at least 1 heat map, failure thumbnails
    check_page(page, os.path.join(artifacts, "report_sweep.png"), 4)


def case_broken_page_caught(nodsim, work, artifacts):
    # The checker itself must fail a page with a broken image and a console error.
    p = subprocess.run([sys.executable, os.path.join(HERE, "check_page.py"), os.path.join(FIXTURES, "report", "broken.html")],
                       capture_output=True, text=True)
    if p.returncode != 1 or "did not decode" not in p.stderr or "deliberate error" not in p.stderr:
        sys.exit("FAIL: check_page passed a broken page (exit %d)\n%s" % (p.returncode, p.stderr))


def case_bad_input(nodsim, work, artifacts):
    p = report(nodsim, os.path.join(work, "missing"), os.path.join(work, "x.html"), expect=(2,))
    expect_in(p.stderr, ["no such folder"], "stderr")
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    p = report(nodsim, empty, os.path.join(work, "x.html"), expect=(2,))
    expect_in(p.stderr, ["neither summary.json", "nor sweep.json"], "stderr")
    corrupt = os.path.join(work, "corrupt")
    os.makedirs(corrupt)
    with open(os.path.join(corrupt, "summary.json"), "w") as f:
        f.write('{"scenario": "x",\n "passed": tru }\n')
    p = report(nodsim, corrupt, os.path.join(work, "x.html"), expect=(2,))
    expect_in(p.stderr, ["summary.json:2:", "not valid JSON"], "stderr")
    if os.path.exists(os.path.join(work, "x.html")):
        sys.exit("FAIL: a report was written for bad input")


def main():
    nodsim, work, artifacts, case = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.makedirs(artifacts, exist_ok=True)
    globals()["case_" + case](nodsim, work, artifacts)
    print("PASS " + case)


if __name__ == "__main__":
    main()
