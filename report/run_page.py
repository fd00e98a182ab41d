"""The report of one run or of a trials run (`nodsim run` output folder)."""
import math
import os

import html_page as h
import plots
from run_files import ReportError, load_events, load_json, load_trajectory, read_png


class Trial:
    """One run's results and files: summary (or one entry of its trials) and its folder."""

    def __init__(self, folder, data, label):
        self.folder = folder
        self.data = data
        self.label = label
        self.trajectory = load_trajectory(os.path.join(folder, "trajectory.csv"))
        self.events, self.failures = load_events(os.path.join(folder, "events.log"))
        plan_path = os.path.join(folder, "plan.json")
        self.plan = load_json(plan_path) if os.path.exists(plan_path) else None

    @property
    def passed(self):
        return bool(self.data.get("passed"))


def trials_of(folder, summary):
    if "trials" not in summary:
        return [Trial(folder, summary, "seed %s" % summary.get("seed", "?"))]
    trials = []
    for t in summary["trials"]:
        sub = os.path.join(folder, "seed_%s" % t["seed"])
        if not os.path.isdir(sub):
            raise ReportError("%s: missing (summary.json lists a trial with seed %s)" % (sub, t["seed"]))
        trials.append(Trial(sub, t, "seed %s" % t["seed"]))
    return trials


def facts(summary, trials):
    rows = [
        ["scenario", h.esc(summary.get("scenario", "?"))],
        ["file", "<code>%s</code>" % h.esc(summary.get("source", "?"))],
        ["outcome", h.outcome_span("passed" if summary.get("passed") else "failed")],
        ["seeds", h.esc(", ".join(str(t.data.get("seed")) for t in trials))],
        ["sim time", "%.2f s" % summary.get("sim_time_s", 0.0)],
        ["real-time factor", "%.1f x" % summary.get("real_time_factor", 0.0)],
        ["state hash", "<code>%s</code>" % h.esc(summary.get("state_hash", ""))],
    ]
    return h.table(None, rows)


def assertion_table(trial):
    rows = []
    for a in trial.data.get("assertions", []):
        shot = read_png(trial.folder, a.get("snapshot"))
        picture = h.img(shot, a.get("snapshot"), "thumb") if shot else ""
        t = a.get("t_s")
        rows.append([h.esc(a["kind"]), str(a.get("line", "")), h.outcome_span("passed" if a["passed"] else "failed"),
                     "" if t is None else "%.2f" % t, h.esc(a.get("message", "")), picture])
    return h.table(["assertion", "line", "outcome", "decided at (s)", "message", "snapshot"], rows)


def snapshot_figures(trial):
    seen, parts = set(), []
    for s in trial.data.get("snapshots", []):
        png = read_png(trial.folder, s.get("file"))
        if png:
            seen.add(s["file"])
            parts.append(h.figure(png, "%s at %.2f s" % (h.esc(s["name"]), s.get("t_s", 0.0))))
    for a in trial.data.get("assertions", []):
        name = a.get("snapshot")
        png = read_png(trial.folder, name)
        if png and name not in seen:
            seen.add(name)
            verdict = "held" if a["passed"] else "failed"
            parts.append(h.figure(png, "%s (line %s) %s: %s" % (h.esc(a["kind"]), a.get("line"), verdict, h.esc(name))))
    return parts


def plan_part(trials, title):
    with_plan = [t for t in trials if t.plan]
    if not with_plan:
        return '<p class="muted">No plan.json in this run (written by nodsim run since issue 14).</p>'
    paths = [(t.label, [r["x_m"] for r in t.trajectory], [r["y_m"] for r in t.trajectory]) for t in trials]
    assertions = [a for t in trials for a in t.data.get("assertions", [])]
    # One figure per assertion: a failed one in any trial wins over its held ones.
    by_line = {}
    for a in assertions:
        key = (a["kind"], a.get("line"))
        if key not in by_line or not a["passed"]:
            by_line[key] = a
    png = plots.plan_figure(with_plan[0].plan, paths, list(by_line.values()), title)
    return h.figure(png, "Top-down view: footprints (brighter = taller), the driven path from the circle to the square, "
                         "each assertion's geometry; 1 m scale bar.", "top-down view")


def time_part(trials):
    series = [(t.label, t.trajectory) for t in trials if t.trajectory]
    if not series:
        return '<p class="muted">No trajectory (a run without a robot).</p>'
    failures = [f for t in trials for f in t.failures]
    events = trials[0].events if len(trials) == 1 else []
    png = plots.time_plots(series, failures, events)
    return h.figure(png, "Speed, clearance from the robot's collision shapes to the nearest body (exact within 2 m, "
                         "gaps beyond), the laser's pitch; red lines: failed assertions, dotted: events.", "plots over time")


def timeline_part(trial, duration_s):
    if not trial.events and not trial.failures:
        return '<p class="muted">No events.</p>'
    return h.figure(plots.timeline(trial.events, trial.failures, duration_s), "Events (grey) and failures (red) of %s" % h.esc(trial.label))


def trial_section(trial, duration_s, open_it):
    verdict = "passed" if trial.passed else "failed"
    parts = ["<details%s><summary>%s: %s</summary>" % (" open" if open_it else "", h.esc(trial.label), h.outcome_span(verdict))]
    parts.append(assertion_table(trial))
    parts.append(h.row(snapshot_figures(trial)))
    if not trial.passed:  # the passed ones are in the overview above
        parts.append(plan_part([trial], "%s, %s" % (trial.data.get("scenario", ""), trial.label)))
        parts.append(time_part([trial]))
        parts.append(timeline_part(trial, duration_s))
    parts.append("</details>")
    return "".join(parts)


def trials_table(trials, summary):
    rows = []
    for t in trials:
        goal = t.data.get("goal_time_s")
        rows.append([h.esc(t.data.get("seed")), h.outcome_span("passed" if t.passed else "failed"),
                     "" if goal is None else "%.2f" % goal, "%.2f" % t.data.get("wall_time_s", 0.0),
                     "<code>%s</code>" % h.esc(t.data.get("state_hash", "")), h.esc("; ".join(t.data.get("failures", [])))])
    out = h.table(["seed", "outcome", "goal time (s)", "wall time (s)", "state hash", "failures"], rows, sortable=True)
    stats = summary.get("table3")
    if stats:
        out += "<p>Success rate %.2f over %d trials (at least %.2f asked); execution time %s.</p>" % (
            stats.get("success_rate", 0.0), stats.get("trials", 0), stats.get("min_success_rate", 0.0),
            "mean %.2f s, standard deviation %.2f s" % (stats["execution_time_mean_s"], stats["execution_time_stddev_s"])
            if stats.get("execution_time_mean_s") is not None else "not measured (no goal)")
    return out


def build(folder):
    summary = load_json(os.path.join(folder, "summary.json"))
    if "scenario" not in summary:
        raise ReportError("%s: no 'scenario' field (not a nodsim run summary)" % os.path.join(folder, "summary.json"))
    trials = trials_of(folder, summary)
    duration = max([t.data.get("sim_time_s", 0.0) for t in trials] + [0.0])
    name = summary["scenario"]
    parts = ["<h1>%s %s</h1>" % (h.esc(name), h.outcome_span("passed" if summary.get("passed") else "failed"))]
    parts.append(facts(summary, trials))
    if len(trials) == 1:
        t = trials[0]
        parts += ["<h2>Assertions</h2>", assertion_table(t), "<h2>Snapshots</h2>"]
        parts.append(h.row(snapshot_figures(t)) if snapshot_figures(t) else '<p class="muted">No snapshots.</p>')
        parts.append(h.legend_html())
        parts += ["<h2>Driven path</h2>", plan_part(trials, name), "<h2>Over time</h2>", time_part(trials),
                  "<h2>Events</h2>", timeline_part(t, duration)]
    else:
        parts += ["<h2>Trials</h2>", trials_table(trials, summary), "<h2>All trials</h2>", plan_part(trials, name + ", every trial"),
                  time_part(trials), "<h2>Each trial</h2>", h.legend_html()]
        first_failed = next((t for t in trials if not t.passed), None)
        for t in trials:
            parts.append(trial_section(t, duration, t is first_failed))
    return name, h.page("nodsim report: " + name, parts)
