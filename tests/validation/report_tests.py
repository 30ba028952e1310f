#!/usr/bin/env python3
"""validation/report.py on made-up result records: the report lands under its own name with a
table row per metric, a base run is listed once above its variants, body trajectories get a
chart, and every chart it links exists. Exit 77 (ctest: skipped) without
matplotlib."""
import json
import os
import re
import sys
import tempfile

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "validation"))

try:
    import matplotlib  # noqa: F401
except ImportError:
    print("skipped: matplotlib is missing (Debian python3-matplotlib)")
    sys.exit(77)

import report  # noqa: E402


def record(case, resolution, index, error, passed):
    metrics = [{"name": "front_error", "value": error, "tolerance": 0.07, "comparison": "<=",
                "pass": passed, "unit": "", "description": "front error"},
               {"name": "height_error", "value": 0.01, "tolerance": 0.1, "comparison": "<=",
                "pass": True, "unit": "", "description": "height error", "informative": True}]
    return {"case": case, "title": "A test case", "reference": "a book", "backend": "cpu",
            "device": "a CPU", "date": "2026-12-21", "resolution": resolution,
            "resolution_index": index, "dp": 0.01 / (index + 1), "particles": 1000 * (index + 1),
            "steps": 100 * (index + 1), "wall_seconds": 2.0 * (index + 1), "status": "finished",
            "metrics": metrics, "error": {"name": "front_error", "value": error}, "pass": passed}


def body_record(resolution, index, variant=None):
    """A run with body trajectories (time, body, x, y, z), as the self-convergence cases write."""
    result = record("rocks", resolution, index, 0.02 * (index + 1), True)
    rows = [[0.1 * k, body, 0.5 + 0.01 * k * (body + 1), 0.1, 0.2 - 0.005 * k]
            for k in range(6) for body in range(2)]
    result["series"] = {"trajectories": {"columns": ["time", "body", "x", "y", "z"], "rows": rows}}
    if variant:
        result["variant"], result["variant_key"] = variant, variant.replace(" ", "_")
    return result


def main():
    failures = []
    with tempfile.TemporaryDirectory() as work:
        results = os.path.join(work, "runs", "results")
        os.makedirs(results)
        for index, (label, error) in enumerate([("a/20", 0.05), ("a/40", 0.03), ("a/60", 0.09)]):
            with open(os.path.join(results, f"sample__{index}__cpu.json"), "w") as out:
                json.dump(record("sample", label, index, error, error <= 0.07), out)
        # A case with body trajectories and two variants at its finest resolution.
        runs = [body_record("dp 0.02", 0), body_record("dp 0.01", 1),
                body_record("dp 0.01", 1, "shell 4"), body_record("dp 0.01", 1, "shell 2")]
        for number, run in enumerate(runs):
            with open(os.path.join(results, f"rocks__{number}__cpu.json"), "w") as out:
                json.dump(run, out)
        docs = os.path.join(work, "docs")
        os.makedirs(docs)
        report.write_report([os.path.join(work, "runs")], docs, name="checked", title="Checked",
                            analysis_file=False)
        path = os.path.join(docs, "checked.md")
        if not os.path.isfile(path):
            failures.append(f"no {path}; the folder holds {sorted(os.listdir(docs))}")
        else:
            text = open(path).read()
            for expected in ("# Checked", "| front_error | <= 0.07", "| height_error (reported) |",
                             "0.09 **fail**", "Reference: a book."):
                if expected not in text:
                    failures.append(f"the report lacks '{expected}'")
            shipped = [line for line in text.splitlines() if line.startswith("| rocks | as shipped |")]
            if len(shipped) != 1:
                failures.append(f"the base run of two variants is listed {len(shipped)} times, not once")
            for variant in ("| rocks | shell 4 |", "| rocks | shell 2 |"):
                if variant not in text:
                    failures.append(f"the variant table lacks '{variant}'")
            if "checked/rocks_series.png" not in text:
                failures.append("no series chart of the body trajectories")
            links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
            if not links:
                failures.append("the report links no chart")
            for link in links:
                if not os.path.isfile(os.path.join(docs, link)):
                    failures.append(f"the report links {link}, which was not written")
    for failure in failures:
        print("FAILED:", failure)
    print("report_tests:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
