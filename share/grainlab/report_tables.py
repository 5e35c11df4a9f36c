"""The report's tables (report.py): a stage's summary and results from summary.json rendered
as HTML tables with names and units an engineer reads, nested values as nested tables (never
raw JSON)."""
import html

# key -> (label, unit, factor from SI); keys not listed keep their name and SI value.
LABELS = {
    "steps": ("steps", "", 1), "rows": ("rows of the time series", "", 1),
    "contacts": ("particle contacts", "", 1), "wall_contacts": ("wall contacts", "", 1),
    "Z": ("coordination number Z", "", 1), "Zm": ("mechanical coordination number Z_m", "", 1),
    "sliding_fraction": ("sliding fraction", "", 1),
    "p": ("mean stress p′", "kPa", 1e-3), "q": ("deviator stress q", "kPa", 1e-3),
    "eta": ("stress ratio η = q/p′", "", 1), "void_ratio": ("void ratio e", "", 1),
    "porosity": ("porosity n", "", 1),
    "energy_error_rel": ("energy balance error of the stage, relative", "", 1),
    "energy_error_stage": ("energy balance error of the stage", "J", 1),
    "energy_error_rel_cumulative": ("energy balance error since the first stage, relative",
                                    "", 1),
    "E50_Pa": ("secant modulus E50", "MPa", 1e-6), "nu50": ("Poisson ratio ν50", "", 1),
    "q_peak_Pa": ("peak deviator q_peak", "kPa", 1e-3),
    "axial_strain_at_peak": ("axial strain at the peak", "%", 100),
    "phi_peak_deg": ("peak friction angle φ_peak", "°", 1),
    "psi_dilatancy_deg": ("dilatancy angle ψ", "°", 1),
    "phi_cs_deg": ("critical-state friction angle φ_cs", "°", 1),
    "M_cs": ("critical-state stress ratio M", "", 1), "K0": ("K0 = σ_h/σ_v", "", 1),
    "phi_K0_deg": ("φ from Jaky's K0 = 1 − sin φ", "°", 1),
    "G_Pa": ("shear modulus G", "MPa", 1e-6), "kappa": ("swelling index κ", "", 1),
    "void_ratio_initial": ("void ratio at the start", "", 1),
    "void_ratio_final": ("void ratio at the end", "", 1),
    "axial_strain": ("axial strain reached", "%", 100),
    "volumetric_strain": ("volumetric strain reached", "%", 100),
    "stopped_by": ("stopped by", "", 1), "protocol_steps": ("steps of the test", "", 1),
    "pressure": ("target pressure p0", "kPa", 1e-3),
    "friction_prep": ("preparation friction μ_prep", "", 1), "friction": ("friction", "", 1),
    "W_boundary_stage": ("boundary work in the stage", "J", 1),
    "growth_complete": ("every radius reached its target", "", 1),
    "growth_shortfall": ("radii short of their targets, at most", "%", 100),
    "converged": ("met its own end (not its step limit)", "", 1),
    "convergence": ("why not", "", 1),
    "validity": ("what each result is worth", "", 1),
    "inertia_number_target": ("target inertia number I", "", 1),
    "axial_strain_rate_final": ("axial strain rate at the end", "1/s", 1),
    "mean_stress": ("mean stress reached", "kPa", 1e-3),
    "target_pressure": ("target mean stress", "kPa", 1e-3),
    "factor": ("growth factor applied", "", 1),
    "removed_particles": ("particles removed", "", 1),
    "stress_error": ("|p/p0 − 1|", "", 1), "anisotropy": ("anisotropy", "", 1),
    "unbalanced_force_ratio": ("unbalanced force ratio", "", 1),
    "kinetic_ratio": ("kinetic / strain energy", "", 1),
}
ENERGY_UNIT_PREFIXES = ("W_", "E_")
CELL_LIMIT = 12  # list entries shown before "..."


def label_of(key):
    """(label, unit, factor) of a summary key; ledger terms are in J."""
    if key in LABELS:
        return LABELS[key]
    if key.startswith(ENERGY_UNIT_PREFIXES) or key in ("energy_error", "initial_energy"):
        return key, "J", 1
    if key.endswith("_Pa"):
        return key[:-3], "kPa", 1e-3
    if key.endswith("_deg"):
        return key[:-4], "°", 1
    if key.endswith("_m"):
        return key[:-2], "m", 1
    return key, "", 1


def number(v, factor=1):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        return f"{v * factor:.6g}"
    return html.escape(str(v))


def cell_html(value, factor=1):
    if isinstance(value, dict):
        return table_html(value.items())
    if isinstance(value, list):
        if value and all(isinstance(v, dict) for v in value):
            return records_html(value)
        shown = ", ".join(cell_html(v, factor) for v in value[:CELL_LIMIT])
        return shown + (f", … ({len(value)} in all)" if len(value) > CELL_LIMIT else "")
    return number(value, factor)


def table_html(rows, notes=None):
    """Rows of (key, value): each key with its label and unit, each value in that unit; a
    key in `notes` gets its note (a result that is not valid) beside its value."""
    cells = []
    for key, value in rows:
        label, unit, factor = label_of(str(key))
        head = html.escape(label) + (f" ({html.escape(unit)})" if unit else "")
        note = (notes or {}).get(key)
        marked = f" <span class=invalid>{html.escape(note)}</span>" if note else ""
        cells.append(f"<tr><th>{head}</th><td>{cell_html(value, factor)}{marked}</td></tr>")
    return f"<table>{''.join(cells)}</table>"


def not_valid(results):
    """The results whose validity says they are not what their names say: key -> verdict."""
    validity = results.get("validity", {})
    return {k: v for k, v in validity.items() if isinstance(v, str) and v != "valid"}


def records_html(records):
    """A list of objects (e.g. a consolidation's phases) as one table, a row per object."""
    keys = []
    for r in records:
        keys += [k for k in r if k not in keys]
    head = "".join(f"<th>{html.escape(label_of(k)[0])}"
                   + (f" ({html.escape(label_of(k)[1])})" if label_of(k)[1] else "") + "</th>"
                   for k in keys)
    rows = "".join("<tr>" + "".join(f"<td>{cell_html(r[k], label_of(k)[2])}</td>" if k in r
                                    else "<td></td>" for k in keys) + "</tr>" for r in records)
    return f"<table><tr>{head}</tr>{rows}</table>"


SUMMARY_KEYS = ["steps", "rows", "contacts", "wall_contacts", "Z", "Zm", "sliding_fraction",
                "p", "q", "eta", "void_ratio", "energy_error_rel", "energy_error_stage",
                "energy_error_rel_cumulative"]


def stage_table(run, stage):
    entry = run.results.get(stage)
    if entry is None:
        return f"<p class=note>{html.escape(run.label)}: stage not in summary.json " \
               "(it did not finish).</p>"
    rows = [(k, entry[k]) for k in SUMMARY_KEYS if k in entry]
    results = entry.get("results", {})
    warning = ""
    if results.get("converged") is False:
        warning = (f"<p class=partial>Not converged: {html.escape(results.get('convergence', ''))}"
                   "</p>")
    shown = [(k, v) for k, v in results.items() if k != "validity"]
    return (f"<h4>{html.escape(run.label)}</h4>" + warning + table_html(rows) +
            ("<h5>Results</h5>" + table_html(shown, not_valid(results)) if results else ""))
