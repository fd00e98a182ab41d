"""Reading what `nodsim run` writes (docs/scenarios.md, "Outputs"), with a
clear error naming the file and line for anything malformed."""
import csv
import json
import math
import os


class ReportError(Exception):
    """Bad input: the message names the file (and line) and what was expected."""


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        raise ReportError("%s: missing" % path) from None
    except json.JSONDecodeError as e:
        raise ReportError("%s:%d: not valid JSON (%s)" % (path, e.lineno, e.msg)) from None


def load_trajectory(path):
    """trajectory.csv as a list of dicts of floats; an empty cell is NaN."""
    if not os.path.exists(path):
        return []
    rows = []
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        for line, row in enumerate(reader, start=2):
            try:
                rows.append({k: (float(v) if v not in ("", None) else math.nan) for k, v in row.items()})
            except ValueError as e:
                raise ReportError("%s:%d: expected numbers (%s)" % (path, line, e)) from None
    return rows


def load_events(path):
    """events.log as [(t_s, text)], failed assertions apart: ([events], [failures])."""
    events, failures = [], []
    if not os.path.exists(path):
        return events, failures
    with open(path, encoding="utf-8") as f:
        for line_no, line in enumerate(f, start=1):
            line = line.rstrip("\n")
            if not line:
                continue
            stamp, _, text = line.partition(" ")
            try:
                t = float(stamp)
            except ValueError:
                raise ReportError("%s:%d: expected 'SECONDS TEXT', got %r" % (path, line_no, line[:60])) from None
            (failures if text.startswith("assertion failed") else events).append((t, text))
    return events, failures


def read_png(folder, name):
    """The bytes of a PNG the run wrote, or None when it is not there."""
    if not name:
        return None
    path = os.path.join(folder, name)
    if not os.path.isfile(path):
        return None
    with open(path, "rb") as f:
        data = f.read()
    return data if data.startswith(b"\x89PNG") else None
