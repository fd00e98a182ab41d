"""The report of a sweep (`nodsim sweep` output folder): success rates
against each swept parameter with the spread over seeds, heat maps for pairs
of parameters, the sortable table of runs, failures with thumbnails and
links, the slowest runs."""
import itertools
import os

import html_page as h
import plots
from run_files import ReportError, load_json, read_png

MAX_SERIES = 8
MAX_THUMBNAILS = 36
MAX_HEAT_MAPS = 8


def as_number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


class Run:
    def __init__(self, out, record):
        self.record = record
        self.id = record["id"]
        self.folder = os.path.join(out, "runs", self.id)
        self.scenario = os.path.splitext(os.path.basename(record.get("scenario", "?")))[0]
        self.outcome = record.get("outcome", "error")
        summary_path = os.path.join(self.folder, "summary.json")
        self.summary = load_json(summary_path) if self.outcome != "error" and os.path.exists(summary_path) else None
        self.assertions = self.summary.get("assertions", []) if self.summary else []

    def held(self, kind_line):
        """Whether the assertion (kind, line) held; None when the run has no such assertion."""
        for a in self.assertions:
            if (a["kind"], a.get("line")) == kind_line:
                return bool(a["passed"])
        return None

    def passed(self):
        return self.outcome == "passed"


def measures(runs):
    """Per scenario, what to plot: every run passing, then each assertion that failed somewhere."""
    out = []
    for scenario in sorted({r.scenario for r in runs}):
        mine = [r for r in runs if r.scenario == scenario]
        out.append((scenario, "all held", lambda r: r.passed() if r.outcome != "error" else None))
        failed_kinds = []
        for r in mine:
            for a in r.assertions:
                key = (a["kind"], a.get("line"))
                if not a["passed"] and key not in failed_kinds:
                    failed_kinds.append(key)
        # Collisions first: they are what a sweep looks for.
        failed_kinds.sort(key=lambda k: (k[0] != "no_contact", k))
        for key in failed_kinds:
            out.append((scenario, "%s (line %s) held" % key, lambda r, key=key: r.held(key)))
    return out


def rate_with_seed_spread(runs, measure):
    """(rate, lowest per-seed rate, highest per-seed rate, n) of the runs that have the measure."""
    values = [(r.record.get("seed"), measure(r)) for r in runs]
    values = [(s, v) for s, v in values if v is not None]
    if not values:
        return None
    rate = sum(1 for _, v in values if v) / len(values)
    per_seed = {}
    for s, v in values:
        per_seed.setdefault(s, []).append(1.0 if v else 0.0)
    seed_rates = [sum(v) / len(v) for v in per_seed.values()]
    return rate, min(seed_rates), max(seed_rates), len(values)


def parameter_values(runs, path):
    values = []
    for r in runs:
        v = r.record.get("overrides", {}).get(path)
        if v is not None and v not in values:
            values.append(v)
    numeric = all(as_number(v) is not None for v in values)
    if numeric:
        values.sort(key=as_number)
    return values, numeric


def rate_section(runs, paths):
    parts = []
    series_all = measures(runs)
    if len(series_all) > MAX_SERIES:
        # The overall rate of each scenario first, then as many assertions as fit.
        series_all = [s for s in series_all if s[1] == "all held"] + [s for s in series_all if s[1] != "all held"]
        series_all = series_all[:MAX_SERIES]
    for path in paths:
        values, numeric = parameter_values(runs, path)
        if len(values) < 2:
            continue
        series = []
        for scenario, label, measure in series_all:
            xs, rates, lows, highs = [], [], [], []
            for v in values:
                at = [r for r in runs if r.scenario == scenario and r.record.get("overrides", {}).get(path) == v]
                stat = rate_with_seed_spread(at, measure)
                if stat is None:
                    continue
                xs.append(as_number(v) if numeric else v)
                rates.append(stat[0])
                lows.append(stat[1])
                highs.append(stat[2])
            if xs:
                series.append(("%s: %s" % (scenario, label), xs, rates, lows, highs, numeric))
        if series:
            parts.append(h.figure(plots.rate_plot(path, series),
                                  "Success rate against <code>%s</code>, over every other parameter and seed; "
                                  "bars: the lowest and the highest rate of any one seed." % h.esc(path)))
    return parts


def heat_map_section(runs, paths):
    parts = []
    count = 0
    for x_path, y_path in itertools.combinations(paths, 2):
        xs, _ = parameter_values(runs, x_path)
        ys, _ = parameter_values(runs, y_path)
        if len(xs) < 2 or len(ys) < 2:
            continue
        for scenario, label, measure in measures(runs):
            if count >= MAX_HEAT_MAPS:
                return parts
            grid = [[float("nan")] * len(xs) for _ in ys]
            counts = [[0] * len(xs) for _ in ys]
            for yi, yv in enumerate(ys):
                for xi, xv in enumerate(xs):
                    at = [r for r in runs if r.scenario == scenario and r.record.get("overrides", {}).get(x_path) == xv
                          and r.record.get("overrides", {}).get(y_path) == yv]
                    stat = rate_with_seed_spread(at, measure)
                    if stat:
                        grid[yi][xi], counts[yi][xi] = stat[0], stat[3]
            if not any(any(c) for c in counts):
                continue
            parts.append(h.figure(plots.heat_map(x_path, y_path, xs, ys, grid, counts, "%s: %s" % (scenario, label)),
                                  "%s, %s: rate over seeds and the other parameters; n runs per cell." % (h.esc(scenario), h.esc(label))))
            count += 1
    return parts


def run_link(report_dir, run):
    return '<a href="%s">%s</a>' % (h.esc(os.path.relpath(run.folder, report_dir)), h.esc(run.id))


def runs_table(runs, paths, report_dir):
    headers = ["run", "scenario"] + paths + ["seed", "outcome", "wall time (s)", "state hash", "failed assertions"]
    rows, keys = [], []
    for r in runs:
        rec = r.record
        failed = sorted({a["kind"] for a in r.assertions if not a["passed"]}) if r.assertions else rec.get("failures", [])[:1]
        row = [run_link(report_dir, r), h.esc(r.scenario)]
        row += [h.esc(rec.get("overrides", {}).get(p, "")) for p in paths]
        row += [h.esc(rec.get("seed")), h.outcome_span(r.outcome), "%.2f" % (rec.get("wall_time_s") or 0.0),
                "<code>%s</code>" % h.esc(rec.get("state_hash") or ""), h.esc(", ".join(failed))]
        rows.append(row)
        keys.append([r.id, None] + [rec.get("overrides", {}).get(p) for p in paths] + [None, r.outcome, rec.get("wall_time_s"), None, None])
    return h.table(headers, rows, sortable=True, sort_keys=keys)


def failure_gallery(runs, report_dir):
    parts = []
    failed = [r for r in runs if not r.passed()]
    for r in failed[:MAX_THUMBNAILS]:
        shot = None
        for a in r.assertions:
            if not a["passed"]:
                shot = read_png(r.folder, a.get("snapshot"))
                if shot:
                    break
        what = ", ".join(sorted({a["kind"] for a in r.assertions if not a["passed"]})) or r.outcome
        overrides = ", ".join("%s=%s" % kv for kv in r.record.get("overrides", {}).items())
        picture = h.img(shot, "failure of " + r.id, "thumb") if shot else '<span class="muted">(no snapshot)</span>'
        parts.append('<figure><a href="%s">%s</a><figcaption>%s<br>%s, seed %s: %s</figcaption></figure>' % (
            h.esc(os.path.relpath(r.folder, report_dir)), picture, run_link(report_dir, r), h.esc(overrides),
            h.esc(r.record.get("seed")), h.esc(what)))
    if len(failed) > MAX_THUMBNAILS:
        parts.append('<p class="muted">%d more failed runs are in the table above.</p>' % (len(failed) - MAX_THUMBNAILS))
    return parts or ['<p>No run failed.</p>']


def slowest(runs, report_dir):
    ranked = sorted(runs, key=lambda r: -(r.record.get("wall_time_s") or 0.0))[:10]
    rows = [[run_link(report_dir, r), "%.2f" % (r.record.get("wall_time_s") or 0.0), "%.1f" % (r.record.get("sim_time_s") or 0.0),
             h.esc(r.record.get("host", ""))] for r in ranked]
    return h.table(["run", "wall time (s)", "sim time (s)", "host"], rows)


def build(folder, report_dir):
    sweep = load_json(os.path.join(folder, "sweep.json"))
    results = load_json(os.path.join(folder, "results.json"))
    if "runs" not in results:
        raise ReportError("%s: no 'runs' list (not a nodsim sweep's results)" % os.path.join(folder, "results.json"))
    runs = [Run(folder, rec) for rec in results["runs"]]
    paths = [p["path"] for p in results.get("parameters", [])]
    name = results.get("name", os.path.basename(os.path.abspath(folder)))
    counts = {k: sum(1 for r in runs if r.outcome == k) for k in ("passed", "failed", "error")}
    planned = sweep.get("runs", len(runs))
    parts = ["<h1>Sweep %s</h1>" % h.esc(name),
             "<p>%d of %d runs finished: %d passed, %d failed, %d errors; %.1f s of run time. Sweep file <code>%s</code>.</p>" % (
                 len(runs), planned, counts["passed"], counts["failed"], counts["error"],
                 sum((r.record.get("wall_time_s") or 0.0) for r in runs), h.esc(sweep.get("sweep", "?")))]
    if not runs:
        parts.append("<p>No run has finished yet.</p>")
        return name, h.page("nodsim sweep report: " + name, parts)
    parts.append("<h2>Success rate against each parameter</h2>")
    parts.append(h.row(rate_section(runs, paths) or ['<p class="muted">No parameter takes two values.</p>']))
    parts.append("<h2>Pairs of parameters</h2>")
    parts.append(h.row(heat_map_section(runs, paths) or ['<p class="muted">Fewer than two parameters with two values.</p>']))
    parts += ["<h2>Failures</h2>", h.row(failure_gallery(runs, report_dir), "gallery")]
    parts += ["<h2>Slowest runs</h2>", slowest(runs, report_dir)]
    parts += ["<h2>Every run</h2>", '<p class="muted">Click a column to sort.</p>', runs_table(runs, paths, report_dir)]
    return name, h.page("nodsim sweep report: " + name, parts)
