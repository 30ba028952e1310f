"""Stability maps: where each method fails.

For the 2D dam break and the hydrostatic tank, every combination of CFL number x integrator x
density diffusion x boundary treatment runs at a coarse resolution; each run is classified
stable or failed by the first of:
  unstable      the solver stopped the run (NaN, dt at DtMin too long, too many particles lost)
  lost          particles were removed (left the domain, density out of RhopOut range)
  energy growth the fluid's mechanical energy rose above its value at the start (after the
                gravity ramp) by more than 1 % of its potential energy: energy came from
                nowhere (scree-measure mechanical_energy)
  not still     (tank only) kinetic energy at the end above 1e-4 of the potential energy: the
                water that should be at rest is moving
Only DBC walls exist in Scree, so the boundary axis has one value. The DEM map comes from
scree-validate-dem (WORK/stability/dem.json).
"""
import itertools
import json
import os
import shutil
import subprocess
import time

import case_parameters

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

CFL_NUMBERS = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0]
INTEGRATORS = ["symplectic", "verlet"]
DIFFUSIONS = ["none", "molteni", "fourtakas"]
BOUNDARIES = ["dbc"]

MAPS = [
    {"map": "dambreak2d", "title": "2D dam break (Martin & Moyce), dp = a/20, to t = 0.12 s (T = 2.2)",
     "case": "cases/dambreak2d/case.xml", "dp": 0.0028575, "parameters": {"TimeMax": 0.12, "TimeOut": 0.01},
     "energy_from": 0.0, "still_limit": None},
    {"map": "hydrostatic2d", "title": "hydrostatic tank, dp = 0.025 m, to t = 4 s",
     "case": "cases/hydrostatic2d/case.xml", "dp": 0.025, "parameters": {"TimeMax": 4, "TimeOut": 0.1},
     "energy_from": 0.5, "still_limit": 1e-4},
]

ENERGY_GROWTH_LIMIT = 0.01


def classify(run_dir, out_dir, tools, spec):
    run_json = os.path.join(out_dir, "run.json")
    if not os.path.isfile(run_json):
        return False, "solver failed to start", {}
    with open(run_json) as summary_file:
        summary = json.load(summary_file)
    details = {"simulated_time": summary.get("simulated_time"), "steps": summary.get("steps"),
               "wall_seconds": summary.get("wall_seconds"), "particles_lost": summary.get("particles_lost")}
    if summary.get("status") != "finished":
        message = summary.get("message", "")
        reason = "NaN" if "NaN" in message or "non-finite" in message else (
            "dt collapse" if "DtMin" in message else ("particles lost" if "lost" in message else "unstable"))
        return False, reason, dict(details, message=message[:300])
    if summary.get("particles_lost", 0) > 0:
        reasons = set()
        lost_csv = os.path.join(out_dir, "lost_particles.csv")
        if os.path.isfile(lost_csv):
            with open(lost_csv) as lost:
                next(lost, None)
                for line in lost:
                    fields = line.split(",")
                    if len(fields) > 2:
                        reasons.add(fields[2])
        return False, "lost (" + ", ".join(sorted(reasons)) + ")", details
    result_path = os.path.join(run_dir, "energy.json")
    command = [tools["measure"], "mechanical_energy", out_dir, "--case", os.path.join(run_dir, "case"),
               "--from", str(spec["energy_from"]), "--json", result_path]
    if subprocess.run(command, capture_output=True).returncode != 0:
        return False, "frames unreadable", details
    with open(result_path) as result_file:
        values = json.load(result_file)["values"]
    details.update(energy_growth=values["energy_growth"], kinetic_last=values["kinetic_last"])
    if values["energy_growth"] is None or values["energy_growth"] > ENERGY_GROWTH_LIMIT:
        return False, "energy growth", details
    if spec["still_limit"] is not None and values["kinetic_last"] > spec["still_limit"]:
        return False, "not still", details
    return True, "", details


def run_maps(options, tools, context):
    os.makedirs(os.path.join(options.work, "stability"), exist_ok=True)
    chosen = [name for name in getattr(options, "maps", "").split(",") if name]
    for spec in MAPS:
        if chosen and spec["map"] not in chosen:
            continue
        started = time.time()
        runs = []
        base_dir = os.path.join(options.work, "stability", spec["map"] + "_case")
        shutil.rmtree(base_dir, ignore_errors=True)
        subprocess.run([tools["gencase"], os.path.join(SOURCE, spec["case"]), base_dir, "--dp", repr(spec["dp"]),
                        "--quiet"], check=True, capture_output=True)
        for cfl, integrator, diffusion, boundary in itertools.product(CFL_NUMBERS, INTEGRATORS, DIFFUSIONS,
                                                                     BOUNDARIES):
            run_dir = os.path.join(options.work, "stability", "runs", f"{spec['map']}_{cfl}_{integrator}_{diffusion}")
            shutil.rmtree(run_dir, ignore_errors=True)
            os.makedirs(run_dir)
            case_dir, out_dir = os.path.join(run_dir, "case"), os.path.join(run_dir, "out")
            shutil.copytree(base_dir, case_dir)
            overrides = dict(spec["parameters"])
            overrides.update(CFLnumber=cfl, StepAlgorithm=integrator, DensityDT=diffusion)
            case_parameters.override(os.path.join(case_dir, "parameters.txt"), overrides)
            command = [tools["solver"], case_dir, out_dir, "--backend", options.backend, "--quiet"]
            if options.threads and options.backend == "cpu":
                command += ["--threads", str(options.threads)]
            with open(os.path.join(run_dir, "solver.log"), "w") as solver_log:
                subprocess.run(command, stdout=solver_log, stderr=subprocess.STDOUT)
            stable, reason, details = classify(run_dir, out_dir, tools, spec)
            runs.append(dict(details, cfl=cfl, integrator=integrator, diffusion=diffusion, boundary=boundary,
                             stable=stable, reason=reason))
            print(f"  {spec['map']:<14} CFL {cfl:<4} {integrator:<10} {diffusion:<9} {boundary}: "
                  f"{'stable' if stable else 'FAILED: ' + reason}", flush=True)
            shutil.rmtree(os.path.join(out_dir, "frames"), ignore_errors=True)
            shutil.rmtree(case_dir, ignore_errors=True)
        document = {"map": spec["map"], "title": spec["title"], "backend": options.backend,
                    "device": context["device"], "date": time.strftime("%Y-%m-%d"),
                    "axes": ["cfl", "integrator", "diffusion", "boundary"],
                    "criteria": {"energy_growth_limit": ENERGY_GROWTH_LIMIT, "still_limit": spec["still_limit"]},
                    "wall_seconds": time.time() - started, "runs": runs}
        folder = os.path.join(os.path.dirname(options.results), "stability")
        os.makedirs(folder, exist_ok=True)
        path = os.path.join(folder, spec["map"] + ".json")
        with open(path + ".tmp", "w") as out:
            json.dump(document, out, indent=1)
        os.replace(path + ".tmp", path)
