"""The critical-state line of the report (report.py): the end point of each run's last shear
stage, whether it is at a steady state, the line fitted through the steady ones and the state
parameter of each run against it (docs/report.md, docs/theory/macro-parameters.md)."""
import math

import numpy as np

STEADY_WINDOW_AXIAL_STRAIN = 0.05
STEADY_MAX_STRESS_RATIO_CHANGE = 0.02
STEADY_MAX_DILATANCY_RATE = 0.02
SHEAR_MIN_STRESS_RATIO = 0.1  # a stage reaching this eta is a shear stage
REFERENCE_PRESSURE = 1000.0  # Pa, p_ref of Gamma (analysis/critical_state_line.hpp)

# Critical state: end points of the last shear stage of each run, and the fitted line.

def last_shear_stage(run):
    for name in reversed(list(run.series)):
        s = run.series[name]
        if s.has("eta") and s.has("axial_strain") and np.nanmax(np.abs(s["eta"])) >= \
                SHEAR_MIN_STRESS_RATIO:
            return name
    return None


def fitted_slope(x, y):
    if np.ptp(x) <= 0:
        return math.inf
    return float(np.polyfit(x, y, 1)[0])


def end_point(run):
    """(stage, {p, q, e, steady, ...}) at the end of the run's last shear stage, or None."""
    stage = last_shear_stage(run)
    if stage is None:
        return None
    s = run.series[stage]
    ea = s["axial_strain"]
    window = ea >= ea[-1] - STEADY_WINDOW_AXIAL_STRAIN
    long_enough = np.ptp(ea) >= STEADY_WINDOW_AXIAL_STRAIN and window.sum() >= 2
    stress_change = fitted_slope(ea[window], s["eta"][window]) * STEADY_WINDOW_AXIAL_STRAIN
    dilatancy = fitted_slope(ea[window], s["eps_v"][window]) if s.has("eps_v") else math.inf
    steady = bool(long_enough and not s.partial
                  and abs(stress_change) <= STEADY_MAX_STRESS_RATIO_CHANGE
                  and abs(dilatancy) <= STEADY_MAX_DILATANCY_RATE)
    point = {"folder": str(run.folder), "stage": stage, "steady_state": steady,
             "stress_ratio_change": stress_change, "dilatancy_rate": dilatancy,
             "p": float(np.mean(s["p"][window])), "q": float(np.mean(s["q"][window]))}
    if s.has("void_ratio"):
        point["void_ratio"] = float(np.mean(s["void_ratio"][window]))
    return point


def fit_critical_state(points):
    """q = M p' through the origin; e = Gamma - lambda ln(p'/p_ref) by least squares."""
    p = np.array([pt["p"] for pt in points])
    q = np.array([pt["q"] for pt in points])
    e = np.array([pt["void_ratio"] for pt in points])
    log_p = np.log(p / REFERENCE_PRESSURE)
    slope, intercept = np.polyfit(log_p, e, 1)
    residual = e - (intercept + slope * log_p)
    spread = np.sum((e - e.mean()) ** 2)
    return {"M": float(np.dot(p, q) / np.dot(p, p)), "Gamma": float(intercept),
            "lambda": float(-slope), "reference_pressure": REFERENCE_PRESSURE,
            "r_squared_void_ratio": float(1 - np.sum(residual ** 2) / spread) if spread > 0
            else 1.0}


def critical_state(runs):
    points, excluded = [], []
    for run in runs:
        point = end_point(run)
        if point is None:
            excluded.append({"folder": str(run.folder), "reason": "no shear stage"})
        elif not point["steady_state"] or "void_ratio" not in point or point["p"] <= 0:
            excluded.append({**point, "reason": "the last shear stage does not end at a "
                             "steady state" if not point["steady_state"] else "no void ratio"})
        else:
            points.append(point)
    result = {"points": points, "excluded": excluded, "fitted": False}
    if len({round(pt["p"], 6) for pt in points}) < 2:
        result["reason"] = "fewer than two steady end points at distinct p'"
        return result
    result.update(fit_critical_state(points), fitted=True)
    result["state_parameters"] = state_parameters(runs, result)
    return result


def state_parameters(runs, line):
    """psi0 = e0 - e_cs(p0) at the first row of each run's last shear stage (Been & Jefferies
    1985; docs/theory/macro-parameters.md): < 0 denser than critical, > 0 looser."""
    out = []
    for run in runs:
        stage = last_shear_stage(run)
        if stage is None:
            continue
        s = run.series[stage]
        if not s.has("void_ratio") or not s["p"][0] > 0:
            continue
        p0, e0 = float(s["p"][0]), float(s["void_ratio"][0])
        e_cs = line["Gamma"] - line["lambda"] * math.log(p0 / line["reference_pressure"])
        out.append({"folder": str(run.folder), "stage": stage, "p0": p0, "e0": e0,
                    "psi0": e0 - e_cs})
    return out
