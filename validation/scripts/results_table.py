#!/usr/bin/env python3
"""Prints the checks of a bendcap-validate report as a Markdown table (check, what, metric (run),
measured, tolerance), for the docs: the numbers come from a run, not from hand copies.

Usage: results_table.py REPORT_DIR
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import bendcap  # noqa: E402


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    report = bendcap.load_report(sys.argv[1])
    print("| check | what | metric (run) | measured | tolerance |")
    print("|---|---|---|---|---|")
    for check in report.results["checks"]:
        for i, m in enumerate(check["metrics"]):
            name, title = (check["name"], check["title"]) if i == 0 else ("", "")
            value = "n/a" if m["value"] is None else f"{m['value']:.3g}"
            print(f"| {name} | {title} | {m['name']} ({m['run']}) | {value} | {m['tolerance']:g} |")
    provenance = report.results.get("provenance", {})
    print(f"\nFrom `{report.directory}/results.json` ({report.results['started_utc']}, "
          f"commit {provenance.get('git_commit', 'unknown')[:12]}, {provenance.get('cpu', '')}).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
