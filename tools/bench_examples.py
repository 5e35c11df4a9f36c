#!/usr/bin/python3
"""Prints the table of tools/bench-examples.sh from its scratch folder: per example the wall
time, the steps, particle-steps/s, whether every stage met its own end, and the largest
inertia number of each shearing stage; then the steps of a fixed-rate shear against the
automatic rate to the same strain."""
import csv
import json
import math
import os
import sys

SHEARING = ("drained_triaxial", "undrained_triaxial", "oedometer")


def largest_inertia(folder, stage):
    path = os.path.join(folder, stage + ".csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    values = [float(r["inertia_number"]) for r in rows if r.get("inertia_number")]
    return max(values) if values else None


def shear_stage(summary):
    protocols = {s["name"]: s.get("protocol", "generic")
                 for s in summary.get("scenario", {}).get("stages", [])}
    for s in summary["stages"]:
        if protocols.get(s["name"]) in SHEARING:
            return s
    return None


def main(scratch, names):
    print(f"{'example':32} {'wall s':>8} {'steps':>10} {'particles':>9} {'p-steps/s':>10} "
          f"{'converged':>9}  largest I of each shearing stage")
    for name in names:
        folder = os.path.join(scratch, name)
        summary = json.load(open(os.path.join(folder, "summary.json")))
        start, end = (float(v) for v in open(os.path.join(folder, "wall_s")).read().split())
        wall = end - start
        steps = sum(s["steps"] for s in summary["stages"])
        particles = summary.get("particle_count", 0)
        converged = all(s["results"].get("converged", True) for s in summary["stages"])
        protocols = {s["name"]: s.get("protocol", "generic")
                     for s in summary.get("scenario", {}).get("stages", [])}
        inertia = [f"{s['name']} {largest_inertia(folder, s['name']):.2g}"
                   for s in summary["stages"] if protocols.get(s["name"]) in SHEARING
                   and largest_inertia(folder, s["name"]) is not None]
        rate = particles * steps / wall if wall > 0 and particles else float("nan")
        print(f"RESULT {name:25} {wall:8.1f} {steps:10d} {particles:9d} {rate:10.3g} "
              f"{'yes' if converged else 'NO':>9}  {', '.join(inertia) or '-'}")
    print()
    print("fixed rate against the automatic rate, to the same axial strain:")
    if "demo" in names and os.path.isdir(os.path.join(scratch, "demo-auto")):
        fixed = shear_stage(json.load(open(os.path.join(scratch, "demo", "summary.json"))))
        auto = shear_stage(json.load(open(os.path.join(scratch, "demo-auto", "summary.json"))))
        fs, fe = fixed["steps"], fixed["results"]["axial_strain"]
        as_, ae = auto["steps"], auto["results"]["axial_strain"]
        print(f"RATE demo: 4 /s {fs} steps to {100 * fe:.1f} %, auto (I = 5e-4) {as_} steps to "
              f"{100 * ae:.1f} %: {fs / fe / (as_ / ae):.2f} x the steps per strain")
    if "paper000_cube_mesh_walls" in names:
        summary = json.load(open(os.path.join(scratch, "paper000_cube_mesh_walls", "summary.json")))
        shear = shear_stage(summary)
        strain = shear["results"]["axial_strain"]
        dt = summary["time_step"]["value"]
        # At a constant platen speed v: H = H0 - v t, so eps = ln(H0 / H) takes
        # t = H0 (1 - exp(-eps)) / v.
        height = 0.012
        for wall in shear.get("walls", []):
            if wall["name"] == "z_high":
                height = wall["position"] - next(w["position"] for w in shear["walls"]
                                                 if w["name"] == "z_low")
        height0 = height * math.exp(strain)
        fixed_steps = height0 * (1.0 - math.exp(-strain)) / 1e-3 / dt
        print(f"RATE paper000_cube_mesh_walls: auto (I = 5e-4) {shear['steps']} steps to "
              f"{100 * strain:.1f} %, the paper's 1 mm/s cap {fixed_steps:.3g} steps: "
              f"{fixed_steps / shear['steps']:.1f} x")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
