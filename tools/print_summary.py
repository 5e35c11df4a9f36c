#!/usr/bin/python3
"""Prints the key results of a grainlab summary.json: the run, then per stage the steps,
the coordination numbers, the energy ledger and its relative balance error."""
import json
import sys

LEDGER = ["W_boundary", "W_gravity", "E_kin_t", "E_kin_r", "E_strain_n", "E_strain_t",
          "E_friction", "E_damp_local", "E_damp_viscous", "E_damp_contact", "energy_error"]


# Macro parameters of a stage's results, with their units, in the order they are printed.
RESULTS = [("E50_Pa", "E50", 1e-6, "MPa"), ("nu50", "nu50", 1, ""),
           ("q_peak_Pa", "q_peak", 1e-3, "kPa"), ("phi_peak_deg", "phi_peak", 1, "deg"),
           ("phi_cs_deg", "phi_cs", 1, "deg"), ("M_cs", "M_cs", 1, ""),
           ("psi_dilatancy_deg", "psi (dilatancy)", 1, "deg"), ("K0", "K0", 1, ""),
           ("G_Pa", "G", 1e-6, "MPa"), ("kappa", "kappa", 1, ""),
           ("void_ratio_initial", "e initial", 1, ""), ("void_ratio_final", "e final", 1, "")]


def print_results(results):
    for key, label, scale, unit in RESULTS:
        if key in results:
            print(f"  {label:<15} {results[key] * scale:.4g} {unit}".rstrip())
    if "phi_peak_deg" in results and "phi_cs_deg" not in results:
        print("  phi_cs          not reached (the end of the test is not at steady state)")
    if "stopped_by" in results:
        print(f"  stopped by      {results['stopped_by']}")
    energy = results.get("energy", {})
    if "energy_error_rel" in energy:
        print(f"  energy balance  {energy['energy_error_rel']:+.3e} of the stage's boundary work")


def main(argv):
    if len(argv) != 2:
        print("usage: print_summary.py OUTDIR/summary.json", file=sys.stderr)
        return 2
    try:
        with open(argv[1], encoding="utf-8") as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        print(f"print_summary.py: cannot read {argv[1]}: {e}", file=sys.stderr)
        return 2

    print(f"grainlab {s.get('grainlab_version', '?')}: {s.get('scenario_file', '?')}"
          f"  status: {s.get('status', '?')}")
    if s.get("status") == "failed":
        where = f" (stage '{s['failed_stage']}')" if "failed_stage" in s else ""
        print(f"  failed{where} with exit status {s.get('exit_status')}: {s.get('error')}")
    if "time_step" in s:
        dt = s["time_step"]
        print(f"  {s.get('particle_count')} particles, {s.get('law')} law, time step "
              f"{dt['value']:.4g} s ({dt['mode']}; estimate {dt['estimate']:.4g} s)")
    for st in s.get("stages", []):
        print(f"\nstage '{st['name']}': {st['steps']} steps, {st['time']:.6g} s simulated, "
              f"{st['rows']} rows in {st['time_series']}")
        line = (f"  Z = {st['Z']:.3f}  Zm = {st['Zm']:.3f}  "
                f"sliding fraction = {st['sliding_fraction']:.3f}")
        if "p" in st:
            line += f"  p = {st['p']:.6g} Pa  q = {st['q']:.6g} Pa  e = {st['void_ratio']:.4f}"
        print(line)
        ledger = st["ledger"]
        for name in LEDGER:
            print(f"  {name:<15} {ledger[name]: .6e} J")
        print(f"  energy_error_rel = {st['energy_error_rel']:+.3e}"
              "  (energy_error / largest ledger term)")
        print_results(st.get("results", {}))
    return 0 if s.get("status") == "complete" else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
