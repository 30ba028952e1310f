#!/usr/bin/env python3
"""Writes docs/validation.md and its charts (docs/validation/*.png) from result folders made by
validation/validate.py (results/*.json, stability/*.json), CPU and GPU runs together.

  python3 validation/report.py RESULT_FOLDER [RESULT_FOLDER ...] [--docs DIR] [--name NAME]
                              [--title TEXT] [--no-analysis]

Needs matplotlib (Debian python3-matplotlib). The hand-written reading of the results is
validation/analysis.md, copied into the report after the tables.
"""
import argparse
import glob
import itertools
import textwrap
import json
import math
import os
import sys

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Published throughput of DualSPHysics 5.0 (particle-steps per second; DESIGN.md and
# docs/benchmarks.md): its cost for the same particles and steps is particles x steps / rate.
DUALSPHYSICS_RATE = {"cpu": 3.1e5, "gpu": 2.15e8}


def load(folders):
    records, maps = [], []
    for folder in folders:
        for path in sorted(glob.glob(os.path.join(folder, "results", "*.json"))):
            with open(path) as record_file:
                records.append(json.load(record_file))
        for path in sorted(glob.glob(os.path.join(folder, "stability", "*.json"))):
            with open(path) as map_file:
                maps.append(json.load(map_file))
    # one record per (case, variant, resolution, backend): the last folder given wins
    unique = {}
    for record in records:
        unique[(record["case"], record.get("variant_key", ""), record["resolution"], record["backend"])] = record
    unique_maps = {}
    for document in maps:
        unique_maps[document["map"]] = document
    return list(unique.values()), list(unique_maps.values())


def format_value(value):
    if value is None:
        return "-"
    if isinstance(value, bool):
        return str(value)
    if value == 0:
        return "0"
    if abs(value) >= 1000 or abs(value) < 1e-3:
        return f"{value:.3g}"
    return f"{value:.4g}"


def speed_accuracy_chart(case, records, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(figsize=(6, 4.2))
    plotted = False
    for backend, style in (("cpu", "o-"), ("gpu", "s-")):
        points = sorted((r for r in records if r["backend"] == backend and r.get("error", {}).get("value")
                         and r.get("wall_seconds")), key=lambda r: r["resolution_index"])
        if not points:
            continue
        x = [r["wall_seconds"] for r in points]
        y = [r["error"]["value"] for r in points]
        axes.loglog(x, y, style, label=f"Scree {backend.upper()} ({points[0]['device']})")
        for record, xi, yi in zip(points, x, y):
            axes.annotate(record["resolution"], (xi, yi), textcoords="offset points", xytext=(5, 4), fontsize=8)
        plotted = True
        dual = [r for r in points if r.get("particles") and r.get("steps") and r.get("dualsphysics_rate")]
        for record in dual:
            cost = record["particles"] * record["steps"] / DUALSPHYSICS_RATE[backend]
            axes.axvline(cost, color="grey", linestyle=":", linewidth=0.8)
        if dual:
            axes.plot([], [], color="grey", linestyle=":", label=f"DualSPHysics {backend.upper()}: same particles x steps at its "
                                                                 f"published rate (time loop only; its error not known)")
    tolerance = next((m["tolerance"] for r in records for m in r.get("metrics", [])
                      if m["name"] == r["error"]["name"]), None)
    if tolerance:
        axes.axhline(tolerance, color="red", linestyle="--", linewidth=0.8, label="tolerance")
    if not plotted:
        plt.close(figure)
        return False
    axes.set_xlabel("wall time (s)")
    axes.set_ylabel(records[0]["error"]["name"])
    axes.set_title(case, fontsize=10)
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return True


def series_chart(case, records, path):
    """The measured quantity against the reference where the series carries both."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    chosen = [r for r in records if r.get("series")]
    if not chosen:
        return False
    name = next(iter(chosen[0]["series"]))
    columns = chosen[0]["series"][name]["columns"]
    figure, axes = plt.subplots(figsize=(6, 4.2))
    if case == "dambreak2d":
        reference_drawn = False
        for record in sorted(chosen, key=lambda r: (r["backend"], r["resolution_index"])):
            rows = record["series"]["front"]["rows"]
            if not reference_drawn:
                axes.plot([row[0] for row in rows], [row[1] for row in rows], "k^", label="Martin & Moyce (1952)")
                reference_drawn = True
            axes.plot([row[0] for row in rows], [row[2] for row in rows], "-",
                      label=f"{record['backend'].upper()} {record['resolution']}")
        axes.set_xlabel("T = t sqrt(2g/a)")
        axes.set_ylabel("Z = x_front / a")
    elif case == "hydrostatic2d":
        for record in sorted(chosen, key=lambda r: (r["backend"], r["resolution_index"])):
            rows = record["series"]["tank"]["rows"]
            axes.semilogy([row[0] for row in rows], [max(row[2], 1e-6) for row in rows],
                          label=f"pressure error {record['backend'].upper()} {record['resolution']}")
        axes.axhline(0.02, color="red", linestyle="--", linewidth=0.8, label="tolerance")
        axes.set_xlabel("t (s)")
        axes.set_ylabel("interior pressure error / (rho g H)")
    elif columns[:2] == ["time", "body"] and len(columns) >= 5:
        # Body trajectories: the bodies' mean centre, which the self-convergence measure follows
        # (single bodies take chaotic paths), as its displacement from where it started.
        for record in sorted(chosen, key=lambda r: (r["backend"], r["resolution_index"])):
            centres = {}
            for row in record["series"][name]["rows"]:
                centres.setdefault(row[0], []).append(row[2:5])
            times = sorted(centres)
            means = [[sum(c[k] for c in centres[t]) / len(centres[t]) for k in range(3)] for t in times]
            label = f"{record['backend'].upper()} {record['resolution']}"
            line, = axes.plot(times, [m[0] - means[0][0] for m in means], "-", label=f"x, {label}")
            axes.plot(times, [m[2] - means[0][2] for m in means], "--", color=line.get_color(),
                      label=f"z, {label}")
        axes.set_xlabel("t (s)")
        axes.set_ylabel("mean body centre - its start (m)")
    elif len(columns) >= 2:
        for record in sorted(chosen, key=lambda r: (r["backend"], r["resolution_index"])):
            rows = record["series"][name]["rows"]
            for column in range(1, min(len(columns), 4)):
                axes.plot([row[0] for row in rows], [row[column] for row in rows],
                          label=f"{columns[column]} {record['backend'].upper()} {record['resolution']}")
        axes.set_xlabel(columns[0])
    else:
        plt.close(figure)
        return False
    axes.set_title(case, fontsize=10)
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return True


REASON_CODES = [("NaN", "NaN"), ("dt collapse", "DT"), ("particles lost", "STOP"), ("lost", "lost"),
                ("energy growth", "E+"), ("not still", "MOV"), ("unstable", "UNST")]


def reason_code(reason):
    """Short cell labels: NaN = non-finite values, DT = dt at DtMin, STOP = the solver stopped the
    run for losing too many particles, lost = particles removed in a finished run, E+ = energy
    grew, MOV = a still tank moving; other reasons keep their first word."""
    for prefix, code in REASON_CODES:
        if reason.startswith(prefix):
            return code
    return reason.split()[0] if reason else "fail"


def ordered_axes(document):
    """The swept step size (CFL number, time-step multiplier) first: it runs along the chart."""
    axes_names = list(document["axes"])
    for name in ("cfl", "step_multiplier"):
        if name in axes_names:
            axes_names.remove(name)
            axes_names.insert(0, name)
    return axes_names


def stability_chart(document, path):
    """A grid: columns the first axis, rows every combination of the others; green stable, red
    failed with the reason's first letters."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    axes_names = ordered_axes(document)
    runs = document["runs"]
    column_values = sorted({run[axes_names[0]] for run in runs}, key=lambda v: (isinstance(v, str), v))
    row_axes = axes_names[1:]
    row_values = []
    for run in runs:
        key = tuple(run[a] for a in row_axes)
        if key not in row_values:
            row_values.append(key)
    figure, axes = plt.subplots(figsize=(1.0 + 0.75 * len(column_values), 0.9 + 0.42 * len(row_values)))
    for row_index, row_key in enumerate(row_values):
        for column_index, column_value in enumerate(column_values):
            run = next((r for r in runs if r[axes_names[0]] == column_value
                        and tuple(r[a] for a in row_axes) == row_key), None)
            if run is None:
                continue
            colour = "#5cb85c" if run["stable"] else "#d9534f"
            label = "ok" if run["stable"] else reason_code(run["reason"])
            if run["stable"] and run.get("reason", "").startswith("ok, but"):
                colour = "#f0ad4e"  # stable, but the result is off (the DEM map: e more than 5 % off)
                label = run["reason"].split("e ", 1)[-1].replace(" off", "").replace(" ", "")
            axes.add_patch(plt.Rectangle((column_index, row_index), 1, 1, facecolor=colour, edgecolor="white"))
            axes.text(column_index + 0.5, row_index + 0.5, label, ha="center", va="center", fontsize=7)
    axes.set_xlim(0, len(column_values))
    axes.set_ylim(0, len(row_values))
    axes.set_xticks([i + 0.5 for i in range(len(column_values))])
    axes.set_xticklabels([str(v) for v in column_values], fontsize=8)
    axes.set_yticks([i + 0.5 for i in range(len(row_values))])
    axes.set_yticklabels([" / ".join(str(v) for v in key) for key in row_values], fontsize=7)
    axes.set_xlabel(axes_names[0])
    axes.set_title("\n".join(textwrap.wrap(document["title"], 90)), fontsize=9)
    axes.invert_yaxis()
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def first_failures(document):
    """For each combination of the other axes, the smallest first-axis value that fails."""
    axes_names = ordered_axes(document)
    lines = []
    groups = {}
    for run in document["runs"]:
        groups.setdefault(tuple(run[a] for a in axes_names[1:]), []).append(run)
    for key, runs in groups.items():
        failed = sorted((r for r in runs if not r["stable"]), key=lambda r: r[axes_names[0]])
        name = " / ".join(str(v) for v in key)
        if failed:
            lines.append(f"| {name} | {failed[0][axes_names[0]]} | {failed[0]['reason']} |")
        else:
            lines.append(f"| {name} | none | |")
    return lines


def variant_section(records, variants):
    """Model no more than the scene needs: each variant against the base model at the same
    resolution and backend."""
    out = ["## Model no more than the scene needs", "",
           "The same scene modelled two ways, at the same resolution and on the same machine: what the",
           "extra model costs and what it changes in the measured result.", "",
           "| case | model | backend | resolution | particles | steps | wall s | result |",
           "|---|---|---|---|---:|---:|---:|---|"]
    shown = set()  # the base runs already in the table: one row each, above its variants
    for variant in sorted(variants, key=lambda r: (r["case"], r["backend"], r["resolution_index"])):
        base = next((r for r in records if r["case"] == variant["case"] and r["backend"] == variant["backend"]
                     and r["resolution"] == variant["resolution"]), None)
        key = (variant["case"], variant["backend"], variant["resolution"])
        if key in shown:
            base = None
        shown.add(key)
        for record, label in ((base, "as shipped"), (variant, variant["variant"])):
            if record is None:
                continue
            values = ", ".join(f"{m['name']} = {format_value(m['value'])}" for m in record.get("metrics", [])
                               if not m.get("informative") or m["name"] == record["error"]["name"])
            out.append(f"| {record['case']} | {label} | {record['backend']} | {record['resolution']} | "
                       f"{record.get('particles') or '-'} | {record.get('steps') or '-'} | "
                       f"{format_value(record.get('wall_seconds'))} | {values} |")
    return out + [""]


def write_report(folders, docs, name="validation", title="Validation", analysis_file=True):
    records, maps = load(folders)
    variants = [r for r in records if r.get("variant_key")]
    records = [r for r in records if not r.get("variant_key")]
    chart_dir = os.path.join(docs, name)
    os.makedirs(chart_dir, exist_ok=True)
    out = [f"# {title}", "",
           "Generated by `validation/report.py` from the runs of `scripts/scree validate` (validation/README.md);",
           "do not edit by hand. `scripts/scree validate --quick` is the CI subset (fails when a case leaves its",
           "tolerance); `scripts/scree validate --stability` adds the stability maps; `--gpu` runs the solver on",
           "the GPU. Each case states its reference and tolerances in `cases/<name>/validation.json`.", ""]
    cases = []
    for record in sorted(records, key=lambda r: (r["case"], r["backend"], r["resolution_index"])):
        if record["case"] not in cases:
            cases.append(record["case"])
    out += ["## Summary", "", "| case | backend | resolution | particles | wall s | headline error | pass |",
            "|---|---|---|---:|---:|---:|---|"]
    for case in cases:
        for record in sorted((r for r in records if r["case"] == case),
                             key=lambda r: (r["backend"], r["resolution_index"])):
            headline = record.get("error", {})
            out.append(f"| {case} | {record['backend']} | {record['resolution']} | {record.get('particles') or '-'} | "
                       f"{format_value(record.get('wall_seconds'))} | {headline.get('name', '')} = "
                       f"{format_value(headline.get('value'))} | {'pass' if record['pass'] else '**fail**'} |")
    out.append("")
    for case in cases:
        case_records = sorted((r for r in records if r["case"] == case),
                              key=lambda r: (r["backend"], r["resolution_index"]))
        first = case_records[0]
        out += [f"## {first['title']}", "", f"Reference: {first.get('reference', '')}.", ""]
        devices = sorted({f"{r['backend'].upper()}: {r['device']} ({r.get('date', '')})" for r in case_records})
        out += ["Measured on " + "; ".join(devices) + ".", ""]
        metric_names = [m["name"] for m in first.get("metrics", [])]
        if metric_names:
            out.append("| metric | tolerance | " + " | ".join(f"{r['backend']} {r['resolution']}" for r in case_records) + " |")
            out.append("|---|---|" + "---:|" * len(case_records))
            for metric_name in metric_names:
                metric = next(m for m in first["metrics"] if m["name"] == metric_name)
                cells = []
                for record in case_records:
                    found = next((m for m in record.get("metrics", []) if m["name"] == metric_name), None)
                    if found is None:
                        cells.append("-")
                    else:
                        mark = "" if found["pass"] else (" (over)" if found.get("informative") else " **fail**")
                        cells.append(format_value(found["value"]) + mark)
                informative = " (reported)" if metric.get("informative") else ""
                out.append(f"| {metric_name}{informative} | {metric['comparison']} {format_value(metric['tolerance'])} "
                           f"{metric.get('unit', '')} | " + " | ".join(cells) + " |")
            out.append("")
            for metric_name in metric_names:
                metric = next(m for m in first["metrics"] if m["name"] == metric_name)
                out.append(f"* `{metric_name}`: {metric['description']}")
            out.append("")
        extra = [r for r in case_records if r.get("problem")]
        for record in extra:
            out.append(f"* {record['backend']} {record['resolution']}: {record['problem']}")
        if extra:
            out.append("")
        cost = ", ".join(f"{r['backend']} {r['resolution']}: {r.get('particles') or '-'} particles, "
                         f"{r.get('steps') or '-'} steps, {format_value(r.get('wall_seconds'))} s"
                         for r in case_records)
        out += [f"Cost: {cost}.", ""]
        chart = os.path.join(chart_dir, f"{case}_speed_accuracy.png")
        if speed_accuracy_chart(case, case_records, chart):
            out += [f"![{case}: error against wall time]({name}/{os.path.basename(chart)})", ""]
        chart = os.path.join(chart_dir, f"{case}_series.png")
        if series_chart(case, case_records, chart):
            out += [f"![{case}: measured against the reference]({name}/{os.path.basename(chart)})", ""]
    if variants:
        out += variant_section(records, variants)
    if maps:
        out += ["## Stability maps", "",
                "Each cell is one run: ok = stable; NaN = non-finite values; DT = dt held at DtMin; STOP = the solver",
                "stopped the run for losing more than MaxLostFraction of the fluid; lost = particles removed (density",
                "out of RhopOut or out of the domain) in a run that finished; E+ = the mechanical energy grew by more",
                "than 1 % of the potential energy; MOV = the tank's kinetic energy at the end above 1e-4 of its",
                "potential energy (validation/stability.py); in the DEM map a yellow cell is stable but its restitution",
                "more than 5 % off the requested one (criteria: validation/dem/README.md).", ""]
        for document in maps:
            chart = os.path.join(chart_dir, f"stability_{document['map']}.png")
            stability_chart(document, chart)
            stable = sum(1 for r in document["runs"] if r["stable"])
            out += [f"### {document['title']}", "",
                    f"{stable} of {len(document['runs'])} runs stable ({document.get('backend', 'cpu')}, "
                    f"{document.get('device', '')}, {document.get('date', '')}).", "",
                    f"![stability {document['map']}]({name}/{os.path.basename(chart)})", "",
                    f"First failure along {ordered_axes(document)[0]}:", "",
                    f"| {' / '.join(ordered_axes(document)[1:])} | first failing {ordered_axes(document)[0]} | reason |",
                    "|---|---|---|"] + first_failures(document) + [""]
    analysis = os.path.join(SOURCE, "validation", "analysis.md")
    if analysis_file and os.path.isfile(analysis):
        with open(analysis) as text:
            out += [text.read().rstrip(), ""]
    path = os.path.join(docs, f"{name}.md")
    with open(path + ".tmp", "w") as report:
        report.write("\n".join(out) + "\n")
    os.replace(path + ".tmp", path)
    print(f"report: {path} ({len(records)} runs, {len(maps)} stability maps)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+")
    parser.add_argument("--docs", default=os.path.join(SOURCE, "docs"))
    parser.add_argument("--name", default="validation",
                        help="the report DOCS/NAME.md and its charts DOCS/NAME/*.png (default validation)")
    parser.add_argument("--title", default="Validation", help="the report's heading")
    parser.add_argument("--no-analysis", action="store_true",
                        help="leave validation/analysis.md out (a report of a partial set of runs)")
    options = parser.parse_args()
    write_report(options.folders, options.docs, options.name, options.title, not options.no_analysis)
    return 0


if __name__ == "__main__":
    sys.exit(main())
