#!/usr/bin/env python3
"""Compares grainlab with LAMMPS on the isotropic compression of the shared periodic packing.

Reads the LAMMPS log of tools/lammps/isotropic_compression.in and the `compress.csv` series of
grainlab runs with both tangential forms, and prints, at every common step, the mean stress p
and the deviator q = sqrt(3 J2) of each code and grainlab's relative differences. Exits 1 when
grainlab's total form (the one gran/hertz/history uses) differs from LAMMPS by more than the
tolerance in p or q at the last step.

usage: compare_lammps_isotropic.py LAMMPS_LOG TOTAL_CSV INCREMENTAL_CSV [--tolerance 0.005]
"""
import argparse
import csv
import math
import sys


def invariants(sxx, syy, szz, sxy, sxz, syz):
    p = (sxx + syy + szz) / 3.0
    q = math.sqrt(0.5 * ((sxx - syy) ** 2 + (sxx - szz) ** 2 + (syy - szz) ** 2)
                  + 3.0 * (sxy ** 2 + sxz ** 2 + syz ** 2))
    return p, q


def lammps_rows(path):
    """step -> (p, q, volumetric strain) from the thermo block of the log."""
    rows, columns, first_volume = {}, None, None
    with open(path) as log:
        for line in log:
            words = line.split()
            if words[:2] == ["Step", "Lx"]:
                columns = words
                continue
            if columns is None:
                continue
            if not words or not words[0].isdigit() or len(words) != len(columns):
                columns = None if words and words[0] == "Loop" else columns
                continue
            values = dict(zip(columns, map(float, words)))
            volume = values["Lx"] * values["Ly"] * values["Lz"]
            first_volume = first_volume or volume
            p, q = invariants(*(values[f"c_pv[{k}]"] for k in range(1, 7)))
            rows[int(values["Step"])] = (p, q, -math.log(volume / first_volume))
    return rows


def grainlab_rows(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            rows[int(r["step"])] = (float(r["p"]), float(r["q"]), float(r["eps_v"]))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("lammps_log")
    parser.add_argument("total_csv")
    parser.add_argument("incremental_csv")
    parser.add_argument("--tolerance", type=float, default=0.005)
    a = parser.parse_args()
    lammps = lammps_rows(a.lammps_log)
    total, incremental = grainlab_rows(a.total_csv), grainlab_rows(a.incremental_csv)
    steps = sorted(set(lammps) & set(total) & set(incremental))
    if not steps:
        sys.exit("no common steps between the LAMMPS log and the grainlab series")
    print(f"{'step':>6} {'eps_v':>9} {'p LAMMPS':>12} {'q LAMMPS':>10} "
          f"{'dp total':>9} {'dq total':>9} {'dp incr':>9} {'dq incr':>9}")
    rel = lambda a, b: (a - b) / b
    for s in steps:
        (pl, ql, ev), (pt, qt, _), (pi, qi, _) = lammps[s], total[s], incremental[s]
        print(f"{s:>6} {ev:>9.5f} {pl:>12.6g} {ql:>10.6g} {rel(pt, pl):>+9.2e} "
              f"{rel(qt, ql):>+9.2e} {rel(pi, pl):>+9.2e} {rel(qi, ql):>+9.2e}")
    last = steps[-1]
    dp, dq = rel(total[last][0], lammps[last][0]), rel(total[last][1], lammps[last][1])
    ok = abs(dp) <= a.tolerance and abs(dq) <= a.tolerance
    print(f"total form at step {last} (eps_v = {lammps[last][2]:.4%}): p {dp:+.3%}, q {dq:+.3%} "
          f"of LAMMPS gran/hertz/history; tolerance {a.tolerance:.2%}: "
          f"{'within' if ok else 'OUTSIDE'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
