#!/usr/bin/env python3
"""scree validate: every validation case at three or more resolutions against its reference.

For each cases/<name>/validation.json (schema: validation/README.md) and each resolution:
scree-gencase at that dp, the case's parameter overrides written into parameters.txt,
scree-solver, scree-measure, and the metrics compared with their tolerances. One result record
per run goes to WORK/results/; the DEM scenes come from scree-validate-dem; the stability maps
(--stability) to WORK/stability/. Then validation/report.py writes the report.

Standard library only: it also runs on the GPU machine, which has python3 and nothing else.
Exit status: 0 when every metric of every run is within its tolerance, 1 otherwise, 2 on a
usage or setup error.
"""
import argparse
import glob
import json
import math
import os
import platform
import shutil
import subprocess
import sys
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(SOURCE, "validation"))
import stability  # noqa: E402  (validation/stability.py)
import case_parameters  # noqa: E402


def log(message):
    print(message, flush=True)


def find_tool(build, relative, required=True):
    for candidate in (os.path.join(build, relative), os.path.join(build, "tools", os.path.basename(relative))):
        if os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    if required:
        sys.exit(f"validate: {relative} not found under {build}: build it first (bash scripts/test.sh "
                 f"builds everything into build/), or pass --build DIR")
    return None


def device_description(backend):
    if backend == "gpu":
        try:
            name = subprocess.run(["nvidia-smi", "--query-gpu=name", "--format=csv,noheader"],
                                  capture_output=True, text=True, timeout=30).stdout.strip()
            if name:
                return name.splitlines()[0]
        except (OSError, subprocess.SubprocessError):
            pass
        return "GPU"
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores"


def substitute(value, context):
    if isinstance(value, str):
        for key, replacement in context.items():
            value = value.replace("{" + key + "}", replacement)
    return value


def compare(value, tolerance, comparison):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return False
    if comparison == "<=":
        return value <= tolerance
    if comparison == ">=":
        return value >= tolerance
    if comparison == "<":
        return value < tolerance
    if comparison == "==":
        return value == tolerance
    raise ValueError(f"unknown comparison {comparison}")


def evaluate_metrics(spec, values, resolution=""):
    """Each metric against its tolerance; an informative metric is reported, not required,
    except at the resolutions its `required_at` lists."""
    metrics, passed = [], True
    for metric in spec["metrics"]:
        value = values.get(metric["name"])
        ok = compare(value, metric["tolerance"], metric.get("comparison", "<="))
        informative = bool(metric.get("informative", False)) and resolution not in metric.get("required_at", [])
        metrics.append({"name": metric["name"], "value": value, "tolerance": metric["tolerance"],
                        "comparison": metric.get("comparison", "<="), "pass": ok,
                        "unit": metric.get("unit", ""), "description": metric.get("description", ""),
                        "informative": informative})
        if not ok and not informative:
            passed = False
    return metrics, passed


def run_logged(command, log_path, timeout=None):
    with open(log_path, "w") as log_file:
        log_file.write(" ".join(command) + "\n")
        log_file.flush()
        return subprocess.run(command, stdout=log_file, stderr=subprocess.STDOUT, timeout=timeout).returncode


def run_resolution(spec, resolution, index, options, tools, context, variant=None):
    label = resolution["label"]
    safe = label.replace("/", "_").replace(" ", "")
    variant_key = variant["key"] if variant else ""
    run_dir = os.path.join(options.work, "runs",
                           f"{spec['name']}{'_' + variant_key if variant_key else ''}__{safe}__{options.backend}")
    case_dir, out_dir = os.path.join(run_dir, "case"), os.path.join(run_dir, "out")
    reuse = options.remeasure and os.path.isfile(os.path.join(out_dir, "run.json")) and os.path.isdir(
        os.path.join(out_dir, "frames"))
    if not reuse:
        shutil.rmtree(run_dir, ignore_errors=True)
        os.makedirs(run_dir)
    record = {"case": spec["name"], "title": spec["title"], "backend": options.backend,
              "device": context["device"], "resolution": label, "resolution_index": index,
              "dp": resolution["dp"], "reference": spec.get("reference", ""),
              "date": time.strftime("%Y-%m-%d"), "quick": options.quick,
              "variant": variant["label"] if variant else "", "variant_key": variant_key,
              "dualsphysics_rate": bool(spec.get("dualsphysics_rate"))}
    case_xml = variant["case"] if variant else spec["case"]
    gencase = [tools["gencase"], os.path.join(SOURCE, case_xml), case_dir, "--dp", repr(resolution["dp"]),
               "--quiet"]
    prebuilt_name = f"{spec['name']}{'_' + variant_key if variant_key else ''}__{safe}"
    prebuilt = os.path.join(options.prebuilt, prebuilt_name) if options.prebuilt else ""
    if reuse:
        pass  # --remeasure: the run of an earlier call (kept with --keep-frames) is measured again
    elif prebuilt and os.path.isdir(prebuilt):
        shutil.copytree(prebuilt, case_dir)  # made by --prepare-cases where gencase has the mesh libraries
    elif run_logged(gencase, os.path.join(run_dir, "gencase.log")) != 0:
        record.update(status="gencase failed", metrics=[])
        return finish(record, False, f"gencase failed, see {run_dir}/gencase.log")
    overrides = dict(spec.get("parameters", {}))
    overrides.update(resolution.get("parameters", {}))
    if options.quick:
        overrides.update(spec.get("quick_parameters", {}))
    if overrides and not reuse:
        case_parameters.override(os.path.join(case_dir, "parameters.txt"), overrides)
    solver = [tools["solver"], case_dir, out_dir, "--backend", options.backend, "--quiet"]
    threads = options.threads or spec.get("threads", 0)
    if threads and options.backend == "cpu":
        solver += ["--threads", str(threads)]
    started = time.time()
    solver_status = 0 if reuse else run_logged(solver, os.path.join(run_dir, "solver.log"))
    wall = time.time() - started
    summary = {}
    if os.path.isfile(os.path.join(out_dir, "run.json")):
        with open(os.path.join(out_dir, "run.json")) as run_json:
            summary = json.load(run_json)
    record.update(status=summary.get("status", "solver failed"), particles=summary.get("particles_initial"),
                  steps=summary.get("steps"), wall_seconds=summary.get("wall_seconds", wall),
                  loop_seconds=summary.get("loop_seconds"), simulated_time=summary.get("simulated_time"),
                  particle_steps_per_second=summary.get("particle_steps_per_second"))
    if solver_status != 0 or summary.get("status") != "finished":
        return finish(record, False, f"solver: {summary.get('message', 'failed')} ({run_dir}/solver.log)")
    measure = spec["measure"]
    result_path = os.path.join(run_dir, "measure.json")
    command = [tools["measure"], measure["kind"], out_dir, "--case", case_dir, "--json", result_path]
    for key, value in measure.get("options", {}).items():
        command += ["--" + key, str(substitute(value, context))]
    if run_logged(command, os.path.join(run_dir, "measure.log")) != 0:
        with open(os.path.join(run_dir, "measure.log")) as failure:
            return finish(record, False, "measure failed: " + failure.read().strip().splitlines()[-1])
    with open(result_path) as result_file:
        result = json.load(result_file)
    record["values"] = result["values"]
    record["series"] = result["series"]
    if options.keep_frames is False:
        shutil.rmtree(os.path.join(out_dir, "frames"), ignore_errors=True)
    return finish_metrics(spec, record)


def finish_metrics(spec, record):
    metrics, passed = evaluate_metrics(spec, record.get("values", {}), record.get("resolution", ""))
    record["metrics"] = metrics
    headline = spec["error"]
    record["error"] = {"name": headline, "value": record.get("values", {}).get(headline)}
    return finish(record, passed, "")


def finish(record, passed, problem):
    record["pass"] = passed
    if problem:
        record["problem"] = problem
    return record


def trajectory_samples(record):
    """The sampled centres of each body, in sample order: {body: [(x, y, z), ...]}."""
    samples = {}
    for row in record["series"]["trajectories"]["rows"]:
        samples.setdefault(int(row[1]), []).append(row[2:])
    return samples


def trajectory_difference(record, base):
    """Largest distance between two runs' body centres at the same sample (the samples of
    body_trajectories are evenly spaced over each run's own output span, so sample k of two runs
    to the same TimeMax is the same time to within an output step), over the base run's largest
    displacement."""
    ours, theirs = trajectory_samples(record), trajectory_samples(base)
    worst = 0.0
    for body, centres in ours.items():
        for mine, other in zip(centres, theirs.get(body, [])):
            worst = max(worst, math.dist(mine, other))
    span = max((v for k, v in base["values"].items() if k.startswith("displacement_")), default=0.0)
    return worst / span if span > 0 else worst


def self_convergence(spec, records):
    """Cases without measured data (the cubes' trajectories): each resolution's error is the
    largest distance between its sampled trajectory and the finest resolution's, over the
    finest run's largest displacement (Roache's grid-convergence comparison)."""
    finest = max((r for r in records if r.get("series")), key=lambda r: r["resolution_index"], default=None)
    if finest is None:
        return
    for record in records:
        if not record.get("series") or record is finest:
            continue
        record["values"]["trajectory_difference_to_finest"] = trajectory_difference(record, finest)
        finish_metrics(spec, record)
    finest["values"]["trajectory_difference_to_finest"] = 0.0
    finish_metrics(spec, finest)
    finest["error"]["value"] = None  # the reference itself: no error to chart


def stored_resolutions(options, spec, records):
    """The records of this case's other resolutions already in the results folder (from a run of
    other --resolutions, e.g. an earlier call on a GPU machine, copied into --results): the
    self-convergence error of each needs the finest run, whichever run made it."""
    have = {record["resolution"] for record in records}
    stored = []
    for path in sorted(glob.glob(os.path.join(options.results, "*.json"))):
        with open(path) as record_file:
            record = json.load(record_file)
        if (record.get("case") == spec["name"] and not record.get("variant_key")
                and record.get("backend") == options.backend and record.get("resolution") not in have):
            stored.append(record)
    return stored


def compare_with(spec, record, base):
    """A variant without measured data: its trajectory against the base model's at the same
    resolution (what modelling it otherwise changed)."""
    if base is None or not record.get("series") or not base.get("series"):
        return
    record["values"]["trajectory_difference_to_finest"] = trajectory_difference(record, base)
    finish_metrics(spec, record)


def write_record(options, record):
    os.makedirs(options.results, exist_ok=True)
    safe = record["resolution"].replace("/", "_").replace(" ", "")
    variant = "_" + record["variant_key"] if record.get("variant_key") else ""
    path = os.path.join(options.results, f"{record['case']}{variant}__{safe}__{record['backend']}.json")
    temporary = path + ".tmp"
    with open(temporary, "w") as out:
        json.dump(record, out, indent=1)
    os.replace(temporary, path)


def print_record(record):
    failed = [m["name"] for m in record.get("metrics", []) if not m["pass"] and not m.get("informative")]
    headline = record.get("error", {}).get("value")
    log(f"  {record['case']:<18} {record['resolution']:<10} {record.get('particles') or 0:>9} particles "
        f"{record.get('wall_seconds') or 0:8.1f} s  error {headline if headline is not None else '-'!s:<12.6} "
        f"{'pass' if record['pass'] else 'FAIL ' + (record.get('problem') or ', '.join(failed))}")


def load_specs(selected):
    specs = []
    for path in sorted(glob.glob(os.path.join(SOURCE, "cases", "*", "validation.json"))):
        with open(path) as spec_file:
            spec = json.load(spec_file)
        spec["_path"] = path
        if selected and spec["name"] not in selected:
            continue
        specs.append(spec)
    if selected:  # in the order asked for (a time-limited run does the first ones first)
        specs.sort(key=lambda spec: selected.index(spec["name"]))
    return specs


def prepare_cases(options, tools, selected):
    for spec in load_specs(selected):
        models = [("", spec["case"], [r["label"] for r in spec["resolutions"]])]
        models += [("_" + v["key"], v["case"], v["resolutions"]) for v in spec.get("variants", [])]
        for suffix, case_xml, labels in models:
            for resolution in spec["resolutions"]:
                if resolution["label"] not in labels:
                    continue
                safe = resolution["label"].replace("/", "_").replace(" ", "")
                target = os.path.join(options.prepare_cases, f"{spec['name']}{suffix}__{safe}")
                shutil.rmtree(target, ignore_errors=True)
                subprocess.run([tools["gencase"], os.path.join(SOURCE, case_xml), target, "--dp",
                                repr(resolution["dp"]), "--quiet"], check=True)
                log(f"prepared {target}")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the CI subset (coarse resolutions, short runs)")
    parser.add_argument("--gpu", action="store_true", help="run the solver on the GPU (--backend gpu)")
    parser.add_argument("--build", default=os.path.join(SOURCE, "build"), help="build folder (default build/)")
    parser.add_argument("--work", default=os.path.join(SOURCE, "out", "validation"), help="run folder")
    parser.add_argument("--results", default="", help="where the result records go (default WORK/results)")
    parser.add_argument("--cases", default="", help="comma-separated case names (default: all)")
    parser.add_argument("--threads", type=int, default=0, help="CPU threads for the solver")
    parser.add_argument("--shared", default=os.path.join(os.path.dirname(SOURCE), "shared"),
                        help="the shared folder with reference records (default ../shared)")
    parser.add_argument("--stability", action="store_true", help="also run the stability maps")
    parser.add_argument("--stability-only", action="store_true", help="run only the stability maps")
    parser.add_argument("--maps", default="", help="comma-separated stability maps (default: all)")
    parser.add_argument("--no-dem", action="store_true", help="skip scree-validate-dem")
    parser.add_argument("--report", action="store_true",
                        help="write docs/validation.md from WORK and --extra-results afterwards")
    parser.add_argument("--extra-results", default="", help="more result folders for the report (GPU runs)")
    parser.add_argument("--prebuilt", default="", help="folder of case folders made by --prepare-cases")
    parser.add_argument("--prepare-cases", default="",
                        help="only build the case folders of the selected cases into this folder (to carry "
                             "to a machine whose scree-gencase lacks the mesh libraries), then stop")
    parser.add_argument("--resolutions", default="",
                        help="comma-separated resolution labels (default: all); a self-convergence case "
                             "also reads its other resolutions' records from --results, so it can be run "
                             "in parts")
    parser.add_argument("--remeasure", action="store_true",
                        help="measure the runs already in WORK (made with --keep-frames) again, without running them")
    parser.add_argument("--variants-only", action="store_true", help="run only the model variants")
    parser.add_argument("--no-variants", action="store_true", help="skip the model variants (solid/shell, 2D/3D)")
    parser.add_argument("--keep-frames", action="store_true", help="keep the frames of every run")
    options = parser.parse_args()
    options.backend = "gpu" if options.gpu else "cpu"
    options.work = os.path.abspath(options.work)
    options.results = os.path.abspath(options.results or os.path.join(options.work, "results"))
    tools = {"gencase": find_tool(options.build, "gencase/scree-gencase"),
             "solver": find_tool(options.build, "solver/scree-solver"),
             "measure": find_tool(options.build, "validation/scree-measure"),
             "dem": find_tool(options.build, "validation/dem/scree-validate-dem", required=False)}
    context = {"source": SOURCE, "shared": os.path.abspath(options.shared),
               "device": device_description(options.backend)}
    os.makedirs(options.work, exist_ok=True)
    if options.prepare_cases:
        return prepare_cases(options, tools, [n for n in options.cases.split(",") if n])
    selected = [name for name in options.cases.split(",") if name]
    all_passed = True
    started = time.time()

    if not options.stability_only:
        for spec in load_specs(selected):
            needs = [substitute(path, context) for path in spec.get("needs", [])]
            missing = [path for path in needs if not os.path.exists(path)]
            if missing:
                log(f"{spec['name']}: skipped: {', '.join(missing)} not found (the reference records live in "
                    f"../shared beside the checkout; pass --shared DIR)")
                continue
            if options.gpu and spec.get("cpu_only"):
                log(f"{spec['name']}: skipped on the GPU ({spec['cpu_only']})")
                continue
            if not options.gpu and spec.get("gpu_only"):
                log(f"{spec['name']}: GPU only ({spec['gpu_only']}): scree validate --gpu")
                continue
            resolutions = spec["resolutions"]
            chosen = [(i, r) for i, r in enumerate(resolutions) if not options.quick or r["label"] in spec["quick"]]
            if options.resolutions:
                chosen = [(i, r) for i, r in chosen if r["label"] in options.resolutions.split(",")]
            if not chosen:
                continue
            log(f"{spec['name']}: {spec['title']}")
            records = []
            for index, resolution in ([] if options.variants_only else chosen):
                record = run_resolution(spec, resolution, index, options, tools, context)
                records.append(record)
                # Written at once, so that a run cut short keeps what it made; a self-convergence
                # record is written again below, with its error against the finest run.
                write_record(options, record)
                if spec.get("error_mode") != "self_convergence":
                    print_record(record)
            if spec.get("error_mode") == "self_convergence":
                records += stored_resolutions(options, spec, records)
                records.sort(key=lambda record: record["resolution_index"])
                self_convergence(spec, records)
                for record in records:
                    write_record(options, record)
                    print_record(record)
            all_passed &= all(record["pass"] for record in records)
            if options.quick or options.no_variants:
                continue
            for variant in spec.get("variants", []):  # the same scene modelled otherwise
                # at the resolutions both the variant and --resolutions name
                at = [(i, r) for i, r in chosen if r["label"] in variant["resolutions"]]
                if at:
                    log(f"{spec['name']}: variant {variant['label']}")
                for index, resolution in at:
                    record = run_resolution(spec, resolution, index, options, tools, context, variant)
                    if spec.get("error_mode") == "self_convergence":
                        finest = next((r for r in records if r["resolution"] == resolution["label"]), None)
                        compare_with(spec, record, finest)
                    write_record(options, record)
                    print_record(record)

        if tools["dem"] and not options.no_dem and (not selected or "dem" in selected):
            log("dem: DEM scenes (scree-validate-dem)")
            command = [tools["dem"], "--output", options.work] + (["--quick"] if options.quick else [])
            if options.threads:
                command += ["--threads", str(options.threads)]
            status = subprocess.run(command).returncode
            if status not in (0, 1):
                log(f"  scree-validate-dem failed with exit status {status}")
            all_passed &= status == 0

    if options.stability or options.stability_only:
        stability.run_maps(options, tools, context)

    log(f"validate: {'all within tolerance' if all_passed else 'SOME CASES LEFT THEIR TOLERANCE'} "
        f"({time.time() - started:.0f} s); records in {options.work}/results")
    if options.report:
        import report  # noqa: E402  (validation/report.py, needs matplotlib)
        folders = [options.work] + [folder for folder in options.extra_results.split(",") if folder]
        report.write_report(folders, os.path.join(SOURCE, "docs"))
    return 0 if all_passed else 1


if __name__ == "__main__":
    sys.exit(main())
