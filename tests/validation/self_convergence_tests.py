#!/usr/bin/env python3
"""validation/validate.py's self-convergence error when a case runs in parts (--resolutions): the
records of the resolutions run earlier, found in the results folder, join the new ones, and every
resolution is measured against the finest run whichever part made it."""
import json
import math
import os
import sys
import tempfile
import types

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "validation"))

import validate  # noqa: E402


def record(label, index, offset):
    """A run whose one body moves along x by 1 m over 3 samples, `offset` m beside the finest's
    path in y."""
    rows = [[0.1 * k, 0, 1.0 * k / 2, offset, 0.0] for k in range(3)]
    return {"case": "debrisflow", "backend": "gpu", "resolution": label, "resolution_index": index,
            "series": {"trajectories": {"rows": rows}}, "values": {"displacement_0": 1.0},
            "status": "finished"}


def main():
    with open(os.path.join(SOURCE, "cases", "debrisflow", "validation.json")) as spec_file:
        spec = json.load(spec_file)
    failures = []
    with tempfile.TemporaryDirectory() as results:
        options = types.SimpleNamespace(results=results, backend="gpu")
        # The first part ran the two coarse resolutions and, alone, measured the coarsest
        # against the middle one; a variant's record and a CPU record lie beside them.
        first = [record("dp 0.01", 0, 0.3), record("dp 0.0075", 1, 0.1)]
        validate.self_convergence(spec, first)
        for earlier in first:
            validate.write_record(options, earlier)
        variant = dict(record("dp 0.005", 2, 0.0), variant_key="shell2")
        validate.write_record(options, variant)
        validate.write_record(options, dict(record("dp 0.005", 2, 0.5), backend="cpu"))
        # The second part runs the finest.
        second = [record("dp 0.005", 2, 0.0)]
        merged = second + validate.stored_resolutions(options, spec, second)
        merged.sort(key=lambda entry: entry["resolution_index"])
        validate.self_convergence(spec, merged)
        labels = [entry["resolution"] for entry in merged]
        if labels != ["dp 0.01", "dp 0.0075", "dp 0.005"]:
            failures.append(f"merged resolutions {labels}, expected the three GPU runs")
        errors = {entry["resolution"]: entry["values"]["trajectory_difference_to_finest"]
                  for entry in merged}
        for label, expected in (("dp 0.01", 0.3), ("dp 0.0075", 0.1), ("dp 0.005", 0.0)):
            if not math.isclose(errors.get(label, -1.0), expected, abs_tol=1e-12):
                failures.append(f"{label}: error {errors.get(label)} against the finest, expected "
                                f"{expected}")
        passes = {entry["resolution"]: entry["pass"] for entry in merged}
        if passes != {"dp 0.01": False, "dp 0.0075": True, "dp 0.005": True}:
            failures.append(f"pass/fail {passes}, expected only dp 0.01 over the 0.15 tolerance")
        # Nothing stored: the run alone.
        with tempfile.TemporaryDirectory() as empty:
            alone = types.SimpleNamespace(results=empty, backend="gpu")
            if validate.stored_resolutions(alone, spec, second):
                failures.append("an empty results folder gave stored records")
    for failure in failures:
        print("FAILED:", failure)
    print(f"self-convergence in parts: {'ok' if not failures else f'{len(failures)} failures'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
