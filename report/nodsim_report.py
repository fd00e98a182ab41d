"""nodsim report DIR --out FILE: one self-contained HTML page of a run, a
trials run or a sweep (docs/reports.md). Exit 0 written, 2 bad input."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

try:
    import html_page  # noqa: E402
    import run_page  # noqa: E402
    import sweep_page  # noqa: E402
    from run_files import ReportError  # noqa: E402
except ImportError as missing:
    print("nodsim report: internal error: %s; the report needs Debian's python3-matplotlib (scripts/setup installs it)" % missing,
          file=sys.stderr)
    sys.exit(3)


def main(argv):
    parser = argparse.ArgumentParser(prog="nodsim report", description=__doc__)
    parser.add_argument("dir", help="a nodsim run --out folder or a nodsim sweep --out folder")
    parser.add_argument("--out", required=True, help="the HTML file to write")
    args = parser.parse_args(argv)
    folder = args.dir
    try:
        if not os.path.isdir(folder):
            raise ReportError("%s: no such folder (expected the --out folder of nodsim run or nodsim sweep)" % folder)
        report_dir = os.path.dirname(os.path.abspath(args.out))
        if os.path.exists(os.path.join(folder, "sweep.json")):
            kind = "sweep"
            name, text = sweep_page.build(folder, report_dir)
        elif os.path.exists(os.path.join(folder, "summary.json")):
            kind = "run"
            name, text = run_page.build(folder)
        else:
            raise ReportError("%s: neither summary.json (a run) nor sweep.json (a sweep) in it" % folder)
        if not os.path.isdir(report_dir):
            raise ReportError("%s: no such folder for --out" % report_dir)
        html_page.write_atomically(args.out, text)
    except ReportError as e:
        print("nodsim report: error: %s" % e, file=sys.stderr)
        return 2
    print("nodsim report: %s %s -> %s (%d kB)" % (kind, name, args.out, os.path.getsize(args.out) // 1024))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
