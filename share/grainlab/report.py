#!/usr/bin/python3
"""Figures of grainlab run folders and a self-contained HTML report that embeds them.

    report.py FOLDER [FOLDER ...] [-o OUTDIR]

A campaign folder (grainlab campaign -o DIR, with its campaign.json) gets the campaign's
report instead: its variants, and the main effects, S/N ratios and ANOVA shares of each
analysed response (report_campaign.py); a calibration folder (grainlab calibrate -o DIR, with
its calibration.json) the fitted parameters, the search and the targets reached
(report_calibration.py).

OUTDIR (FOLDER when there is one folder and no -o) receives report.html, the figures as
report/<stage>-<figure>.png and report/manifest.json (per figure: its file, stage, size in bytes,
the number of distinct colours drawn and of curves). With several folders the curves of the
stages of the same name are overlaid and the critical-state line is fitted to the end points
of the folders whose last shear stage ends at a steady state (OUTDIR/critical_state.json).

What each figure shows, and the definitions behind it, is in docs/report.md.
Exit status: 0; 2 for bad arguments (a folder or its summary.json missing or unreadable);
4 when matplotlib or numpy is not installed.
"""
import argparse
import base64
import csv
import html
import json
import math
import os
import signal
import sys
from dataclasses import dataclass
from pathlib import Path

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 4
EXIT_INTERRUPTED = 130  # SIGINT, as grainlab run
EXIT_TERMINATED = 143  # SIGTERM


def missing_module(error):
    print(f"grainlab report: {error.name} is not installed (Debian: apt-get install "
          "python3-matplotlib)", file=sys.stderr)
    sys.exit(EXIT_NO_MATPLOTLIB)


try:
    import numpy as np
except ImportError as error:
    missing_module(error)
plt = None  # matplotlib.pyplot, imported once the arguments are known to be good (~1 s)

# The modules next to this script (Python puts the script's folder first on the path).
from report_critical_state import REFERENCE_PRESSURE, critical_state  # noqa: E402
from report_roses import figure_rose, rose_files  # noqa: E402
from report_runs import BadInput, Series, read_run, run_labels  # noqa: E402
from report_tables import stage_table, table_html  # noqa: E402
from report_campaign import CampaignInput, is_campaign, write_campaign_report  # noqa: E402
from report_calibration import is_calibration, write_calibration_report  # noqa: E402


def import_pyplot():
    global plt
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot
    except ImportError as error:
        missing_module(error)
    plt = matplotlib.pyplot

DPI = 100
FIGURE_SIZE = (6.4, 3.3)
LEDGER_TERMS = ["W_boundary", "W_gravity", "E_kin_t", "E_kin_r", "E_strain_n", "E_strain_t",
                "E_friction", "E_damp_local", "E_damp_viscous", "E_damp_contact", "W_growth",
                "E_removed", "W_tangential_stiffness"]
# The ledger in words, in two groups of their own scale: what goes in and is dissipated
# (cumulative in the stage), and what is stored (states).
FLOW_TERMS = [("W_boundary", "work of the boundaries"), ("W_gravity", "work of gravity"),
              ("W_growth", "work of radius growth"),
              ("W_tangential_stiffness", "work of the tangential stiffening (total form)"),
              ("E_friction", "frictional dissipation"), ("E_damp_local", "local damping"),
              ("E_damp_viscous", "viscous damping"), ("E_damp_contact", "contact dashpots"),
              ("E_removed", "removed with particles")]
STORED_TERMS = [("E_strain_n", "normal strain energy"),
                ("E_strain_t", "tangential strain energy"),
                ("E_kin_t", "kinetic energy, translation"), ("E_kin_r", "kinetic energy, rotation")]
# Where |W_boundary| is below this fraction of its largest value the error is not divided by
# it (it starts at zero), paper 002 Fig 5.
ERROR_DENOMINATOR_FLOOR = 1e-3
# Steady state at the end of a shear stage, as analysis/steady_state.hpp defines it.
LINE_STYLES = ["-", "--", ":", "-."]


# ---------------------------------------------------------------------------------------------
# Figures. Each takes the series of one stage from every run ([(label, Series)]) and returns a
# matplotlib figure, or a string saying why there is nothing to draw.

def isotropic(s):
    """A stage that strains the sample without shearing it (a consolidation, an isotropic
    test): its deviatoric strain stays small against its volumetric strain."""
    if not (s.has("eps_q") and s.has("eps_v")):
        return False
    return np.nanmax(np.abs(s["eps_q"])) < 0.2 * max(np.nanmax(np.abs(s["eps_v"])), 1e-300)


def abscissa(entries):
    """Axial strain in % where every run has it (and it moves) and the stage shears, else
    time; both from the start of the stage."""
    if all(s.has("axial_strain") and np.ptp(s["axial_strain"]) > 0 and not isotropic(s)
           for _, s in entries):
        return "axial_strain", "axial strain ε_a in the stage (%)", 100.0
    return "time", "time in the stage (s)", 1.0


def accumulates(column):
    """Strain, work, dissipation and the balance error are counted from the start of the run;
    the figures show what the stage added (stored and kinetic energies are states: as is)."""
    return column in ("eps_v", "energy_error", "E_friction") or column.startswith(
        ("W_", "E_damp_"))


def from_stage_start(values):
    return values - values[0]


def stage_values(s, column):
    return from_stage_start(s[column]) if accumulates(column) else s[column]


def draw(ax, entries, quantities, x, y_scale=1.0):
    """Curves of `quantities` ([(column, legend)]) against x, one per run and quantity.

    One quantity: a colour per run. Several: a colour per quantity, a line style per run."""
    x_column, _, x_scale = x
    one = len(quantities) == 1
    drawn = set()  # indices of the quantities drawn
    for r, (label, s) in enumerate(entries):
        for k, (column, legend) in enumerate(quantities):
            if not s.has(column):
                continue
            ax.plot(from_stage_start(s[x_column]) * x_scale, stage_values(s, column) * y_scale,
                    color=f"C{r if one else k}",
                    linestyle="-" if one else LINE_STYLES[r % len(LINE_STYLES)],
                    marker="." if len(s) < 30 else None)
            drawn.add(k)
    if drawn:
        add_legend(ax, [label for label, _ in entries],
                   {k: quantities[k][1] for k in sorted(drawn)})
    ax.grid(True, alpha=0.3)
    # Short tick labels (a power of ten above the axis), so that the axis label stays inside
    # the figure's margin.
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useMathText=True)
    return drawn


def add_legend(ax, runs, quantities):
    """One entry per colour and per line style (not per curve, which grows as their product);
    `quantities` maps the colour index of each quantity drawn to its legend."""
    from matplotlib.lines import Line2D
    if len(quantities) == 1:
        names, handles = runs, [Line2D([], [], color=f"C{r}") for r in range(len(runs))]
    else:
        names = list(quantities.values()) + (runs if len(runs) > 1 else [])
        handles = [Line2D([], [], color=f"C{k}") for k in quantities]
        handles += [Line2D([], [], color="k", linestyle=LINE_STYLES[r % len(LINE_STYLES)])
                    for r in range(len(runs)) if len(runs) > 1]
    if len(names) > 1:
        ax.legend(handles, names, fontsize="x-small")


def with_column(entries, name, compute):
    """The entries with one more column, compute(series) (None leaves it out)."""
    extended = []
    for label, s in entries:
        values = compute(s)
        columns = s.columns if values is None else {**s.columns, name: values}
        extended.append((label, Series(columns, s.partial)))
    return extended


def panels(rows, columns=1, width=FIGURE_SIZE[0], row_height=2.4, sharex=True, **subplot_kw):
    """A figure of rows x columns axes with margins fixed in inches (a layout engine would
    cost more than the drawing)."""
    height = rows * row_height + 0.9
    fig, axes = plt.subplots(rows, columns, figsize=(width, height), dpi=DPI, squeeze=False,
                             sharex=sharex, subplot_kw=subplot_kw or None)
    fig.subplots_adjust(left=1.05 / width, right=1 - 0.3 / width, bottom=0.6 / height,
                        top=1 - 0.35 / height, hspace=0.45 if subplot_kw else 0.15,
                        wspace=0.35)
    return fig, list(axes.flat)


def figure_stress(entries):
    if not any(s.has("q") for _, s in entries):
        return "no stress columns (the boundaries do not define the sample's volume)"
    x = abscissa(entries)
    fig, (top, bottom) = panels(2)
    draw(top, entries, [("eta", "η = q/p′")], x)
    top.set_ylabel("stress ratio η = q/p′")
    draw(bottom, entries, [("q", "q")], x, y_scale=1e-3)
    bottom.set_ylabel("deviator stress q (kPa)")
    bottom.set_xlabel(x[1])
    return fig


def figure_volumetric(entries):
    if not any(s.has("eps_v") for _, s in entries):
        return "no strain columns (the boundaries do not define the sample's volume)"
    x = abscissa(entries)
    fig, (ax,) = panels(1)
    draw(ax, entries, [("eps_v", "ε_v")], x, y_scale=100.0)
    ax.set_ylabel("ε_v in the stage (%)")
    ax.set_xlabel(x[1])
    return fig


def figure_compression(entries):
    """e against p′ on a log axis (the compression curve of an oedometer or isotropic test),
    over the rows that carry a mean stress (a consolidation's gas phase has none)."""
    if not any(s.has("void_ratio") and s.has("p") and isotropic(s) for _, s in entries):
        return "not an isotropic stage (the compression curve e – log p′ is drawn for those)"
    fig, (ax,) = panels(1)
    for r, (label, s) in enumerate(entries):
        if not (s.has("void_ratio") and s.has("p")):
            continue
        loaded = s["p"] > 0
        ax.semilogx(s["p"][loaded] * 1e-3, s["void_ratio"][loaded], color=f"C{r}",
                    marker="." if loaded.sum() < 30 else None, label=label)
    if len(entries) > 1:
        ax.legend(fontsize="x-small")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_xlabel("mean stress p′ (kPa)")
    ax.set_ylabel("void ratio e")
    return fig


def present(entries, terms):
    return [(t, name) for t, name in terms
            if any(s.has(t) and np.abs(stage_values(s, t)).max() > 0 for _, s in entries)]


def figure_energy(entries):
    flows, stored = present(entries, FLOW_TERMS), present(entries, STORED_TERMS)
    if not flows and not stored:
        return "no energy ledger columns (or every term is zero)"
    x = abscissa(entries)
    fig, axes = panels(int(bool(flows)) + int(bool(stored)), row_height=2.6)
    if flows:
        draw(axes[0], entries, flows, x)
        axes[0].set_ylabel("in the stage (J)")
    if stored:
        draw(axes[-1], entries, stored, x)
        axes[-1].set_ylabel("stored, kinetic (J)")
    axes[-1].set_xlabel(x[1])
    return fig


def error_percent(s):
    """100 x the stage's energy_error / the stage's W_boundary where that is not ~0 (it starts
    at zero), else NaN; with no boundary work at all, the largest ledger term of each row."""
    if not s.has("energy_error"):
        return None
    error = stage_values(s, "energy_error")
    reference = np.abs(stage_values(s, "W_boundary")) if s.has("W_boundary") else 0 * error
    if reference.max() <= 0:
        present = [np.abs(stage_values(s, t)) for t in LEDGER_TERMS if s.has(t)]
        reference = np.max(present, axis=0) if present else reference
    floor = ERROR_DENOMINATOR_FLOOR * reference.max()
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(reference > floor, 100.0 * error / reference, np.nan)


def figure_energy_error(entries):
    if not any(s.has("energy_error") for _, s in entries):
        return "no energy_error column"
    x = abscissa(entries)
    fig, (ax,) = panels(1)
    entries = with_column(entries, "error_percent", error_percent)
    if not draw(ax, entries, [("error_percent", "error")], x):
        plt.close(fig)
        return "the ledger terms are all zero: no energy balance to check"
    uses_boundary = all(s.has("W_boundary") and np.ptp(s["W_boundary"]) > 0 for _, s in entries)
    ax.set_ylabel("balance error (%)")
    ax.set_title("energy error of the stage, % of " +
                 ("its boundary work" if uses_boundary else "the largest ledger term"),
                 fontsize="small")
    ax.set_xlabel(x[1])
    return fig


def figure_coordination(entries):
    if not any(s.has("Z") for _, s in entries):
        return "no coordination columns"
    x = abscissa(entries)
    fig, (top, bottom) = panels(2)
    draw(top, entries, [("Z", "Z"), ("Zm", "Z_m")], x)
    top.set_ylabel("coordination Z, Z_m")
    draw(bottom, entries, [("sliding_fraction", "sliding")], x)
    bottom.set_ylabel("sliding fraction")
    bottom.set_xlabel(x[1])
    return fig


def figure_fabric(entries):
    if not any(s.has("fabric_dev") for _, s in entries):
        return ("no deviatoric fabric columns (fabric_dev, fabric_dev_sliding) in the time "
                "series")
    x = abscissa(entries)
    eigenvalues = any(s.has("fabric_1") for _, s in entries)
    roses = any(s.has("rose_cv") for _, s in entries)
    fig, axes = panels(1 + eigenvalues + roses)
    draw(axes[0], entries, [("fabric_dev", "all contacts"), ("fabric_dev_sliding", "sliding")], x)
    axes[0].set_ylabel("deviatoric fabric λ_max − λ_min")
    if eigenvalues:
        draw(axes[1], entries, [(f"fabric_{k}", f"λ{k} all") for k in (1, 2, 3)] +
             [(f"fabric_sliding_{k}", f"λ{k} sliding") for k in (1, 2, 3)], x)
        axes[1].set_ylabel("eigenvalues of Φ (eq 38)")
    if roses:
        draw(axes[-1], entries, [("rose_cv", "contacts"),
                                 ("rose_cv_dissipation", "frictional dissipation")], x)
        axes[-1].set_ylabel("c_v of x–z, y–z bins")
    axes[-1].set_xlabel(x[1])
    return fig


def work_columns(entries):
    """Work-equation and work-split columns: any W_* beyond the ledger's."""
    names = []
    for _, s in entries:
        names += [c for c in s.columns if c.startswith("W_") and c not in LEDGER_TERMS
                  and c not in names and s.has(c)]
    return names


def split_sum(s):
    if s.has("W_volumetric") and s.has("W_distortional"):
        return s["W_volumetric"] + s["W_distortional"]
    return None


def figure_work(entries):
    extra = work_columns(entries)
    if not extra:
        return ("no work columns (W_volumetric, W_distortional or work equations) in the time "
                "series")
    x = abscissa(entries)
    fig, (ax,) = panels(1)
    entries = with_column(entries, "W_split_sum", split_sum)
    quantities = [(c, c) for c in ["W_boundary"] + extra + ["E_friction"]]
    quantities.append(("W_split_sum", "W_volumetric + W_distortional"))
    draw(ax, entries, quantities, x)
    ax.set_ylabel("work (J) in the stage")
    ax.set_xlabel(x[1])
    return fig


# Work equations and dilatancy: <stage>_work.csv (docs/output.md), what grainlab run computed.
WORK_EQUATIONS = [("W_cam_clay", "Cam Clay (eq 17)"),
                  ("W_cam_clay_total_shear", "Cam Clay, total ε_q"),
                  ("W_modified_cam_clay", "Modified Cam Clay (eq 18)"),
                  ("W_dissipation", "δΦ (eq 24)"),
                  ("W_free_energy", "dΨ2 (eq 23)"),
                  ("W_thermodynamic", "dΨ2 + δΦ (eq 25)")]


def shear_abscissa(entries):
    if all(s.has("eps_q") and np.ptp(s["eps_q"]) > 0 for _, s in entries):
        return "eps_q", "deviatoric strain ε_q in the stage (%)", 100.0
    return abscissa(entries)


def figure_work_equations(entries):
    if not any(s.has("W_modified_cam_clay") for _, s in entries):
        return "no work equations (<stage>_work.csv)"
    x = shear_abscissa(entries)
    # The lower panel: how far each work equation's prediction of the dissipation is from the
    # frictional dissipation (paper 002 Fig 16). dΨ2 is a free energy, not a prediction of the
    # dissipation: its difference from E_f would read as an error it is not, so it is left out.
    # (Listed all the same, its column left absent, so each equation keeps its colour.)
    predictions = [(c, legend) for c, legend in WORK_EQUATIONS if c != "W_free_energy"]
    differences = [(f"{c}_minus_friction", legend) for c, legend in WORK_EQUATIONS]
    for column, _ in predictions:
        entries = with_column(entries, f"{column}_minus_friction",
                              lambda s, c=column: s[c] - s["E_friction"]
                              if s.has(c) and s.has("E_friction") else None)
    fig, (top, bottom) = panels(2, row_height=3.0)
    draw(top, entries, WORK_EQUATIONS + [("E_friction", "frictional dissipation E_f")], x)
    top.set_ylabel("work (J) in the stage")
    draw(bottom, entries, differences, x)
    bottom.set_ylabel("work equation − E_f (J)")
    bottom.set_xlabel(x[1])
    return fig


def figure_dilatancy(entries):
    if not any(s.has("dilatancy") for _, s in entries):
        return "no plastic dilatancy (<stage>_work.csv)"
    x = abscissa(entries)
    fig, (a, b, c) = panels(3)
    draw(a, entries, [("dilatancy", "D^p"), ("M_minus_eta", "M − η")], x)
    a.set_ylabel("dilatancy")
    draw(b, entries, [("dE_friction_d_eps_a", "dE_f/dε_a")], x)
    b.set_ylabel("dE_f / dε_a (J)")
    draw(c, entries, [("D_plus_eta", "D^p + η")], x)
    c.set_ylabel("D^p + η")
    c.set_xlabel(x[1])
    return fig


WORK_FIGURES = [
    ("work-equations", figure_work_equations,
     "Work equations against deviatoric strain (top) and, for those that predict the "
     "dissipation, their difference from the frictional dissipation E_f (bottom; paper 002 "
     "Figs 15, 16)"),
    ("dilatancy", figure_dilatancy,
     "Plastic dilatancy D^p with the Cam Clay flow rule M − η, rate of frictional dissipation "
     "and D^p + η (paper 002 Fig 14)"),
]


FIGURES = [
    ("stress", figure_stress, "Stress ratio η = q/p′ and deviator stress q (paper 002 Fig 3a)"),
    ("volumetric", figure_volumetric,
     "Volumetric strain ε_v in the stage, compression positive (paper 002 Fig 3b)"),
    ("compression", figure_compression,
     "Compression curve: void ratio against the mean stress on a log scale"),
    ("energy", figure_energy,
     "Energy ledger in the stage: work done on the sample and what friction and damping "
     "dissipated (top), stored and kinetic energy (bottom); terms that stay zero are left "
     "out (paper 002 Fig 6)"),
    ("energy-error", figure_energy_error,
     "Energy balance error of the stage as a percentage of its boundary work (paper 002 "
     "Fig 5)"),
    ("coordination", figure_coordination,
     "Coordination number Z, mechanical coordination number Z_m and sliding fraction "
     "(paper 002 Fig 4)"),
    ("fabric", figure_fabric, "Deviatoric fabric of all and of sliding contacts "
     "(paper 002 Fig 12)"),
    ("work", figure_work, "Boundary work, its volumetric and distortional parts and the work "
     "equations, with frictional dissipation (paper 002 Figs 7 and 15)"),
]


def figure_critical_state(result):
    pts = result["points"]
    p = np.array([pt["p"] for pt in pts])
    fig, (left, right) = panels(1, 2, width=FIGURE_SIZE[0] * 1.4, row_height=3.1, sharex=False)
    line_p = np.geomspace(p.min() / 1.5, p.max() * 1.5, 50)
    left.semilogx(p * 1e-3, [pt["void_ratio"] for pt in pts], "o", color="C0")
    left.semilogx(line_p * 1e-3, result["Gamma"] - result["lambda"] *
                  np.log(line_p / REFERENCE_PRESSURE), "-", color="C1", label="CSL")
    left.set(xlabel="p′ (kPa)", ylabel="void ratio e", title="e – ln p′ (paper 002 Fig 2a)")
    right.plot(p * 1e-3, [pt["q"] * 1e-3 for pt in pts], "o", color="C0")
    right.plot([0, line_p.max() * 1e-3], [0, result["M"] * line_p.max() * 1e-3], "-",
               color="C1", label=f"q = {result['M']:.3f} p′")
    right.set(xlabel="p′ (kPa)", ylabel="q (kPa)", title="q – p′ (paper 002 Fig 2b)")
    for ax in (left, right):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small")
    return fig


# ---------------------------------------------------------------------------------------------
# Output: PNG files, the manifest and the HTML page.

@dataclass
class Figure:
    file: str
    stage: str
    caption: str
    png: bytes
    colours: int
    curves: int


def partial_of(path):
    return path.with_name(path.name + ".partial")


def write_atomically(path, text):
    """Writes `text` as PATH.partial and renames it: a file under its final name is whole."""
    partial = partial_of(path)
    partial.write_text(text)
    os.replace(partial, path)


def save(fig, path, stage, caption):
    """Writes the PNG (as PATH.partial, then renamed) and measures how many distinct colours
    its canvas holds."""
    fig.savefig(partial_of(path), dpi=DPI, format="png", metadata={"Software": None})
    os.replace(partial_of(path), path)
    # savefig drew the canvas at the figure's own dpi: its buffer is the image just written.
    pixels = np.ascontiguousarray(fig.canvas.buffer_rgba()).reshape(-1, 4)
    colours = len(np.unique(pixels.view(np.uint32)))
    curves = sum(len(ax.lines) + len(ax.patches) for ax in fig.axes)
    plt.close(fig)
    return Figure(path.name, stage, caption, path.read_bytes(), colours, curves)


def stage_order(runs):
    names = []
    for run in runs:
        names += [n for n in run.series if n not in names]
    return names


def render_stage(runs, stage, figure_dir, notes):
    entries = [(run.label, run.series[stage]) for run in runs if stage in run.series]
    figures = []
    for key, make, caption in FIGURES:
        fig = make(entries)
        if isinstance(fig, str):
            notes.append(f"{key}: {fig}")
            continue
        figures.append(save(fig, figure_dir / f"{stage}-{key}.png", stage, caption))
    work_entries = [(run.label, run.work[stage]) for run in runs if stage in run.work]
    for key, make, caption in WORK_FIGURES:
        if not work_entries:
            break
        fig = make(work_entries)
        if isinstance(fig, str):
            notes.append(f"{key}: {fig}")
            continue
        figures.append(save(fig, figure_dir / f"{stage}-{key}.png", stage, caption))
    for index, run in enumerate(runs):
        for suffix, path, when in rose_files(run, stage):
            fig = figure_rose(plt, path, DPI)
            name = f"{stage}-rose" + (f"-{suffix}" if suffix else "") + \
                ("" if len(runs) == 1 else f"-{index + 1}")
            if isinstance(fig, str):
                notes.append(f"rose diagrams: {fig}")
            else:
                figures.append(save(fig, figure_dir / f"{name}.png", stage,
                                    f"Rose diagrams of {run.label} {when} "
                                    "(paper 002 Figs 8, 10, 11)".replace("  ", " ")))
    if not any(rose_files(run, stage) for run in runs):
        notes.append(f"rose diagrams: no roses/{stage}_end.csv in the run folder (written by "
                     "shearing protocol stages)")
    return figures


def figure_html(fig):
    data = base64.b64encode(fig.png).decode("ascii")
    return (f"<figure><img alt='{html.escape(fig.file)}' src='data:image/png;base64,{data}'>"
            f"<figcaption>{html.escape(fig.caption)} — <code>report/{html.escape(fig.file)}"
            "</code></figcaption></figure>")


def notes_html(notes):
    if not notes:
        return ""
    items = "".join(f"<li>{html.escape(n)}</li>" for n in notes)
    return f"<ul class=note>{items}</ul>"


def critical_state_html(result, figure):
    if not result["fitted"]:
        return (f"<h2>Critical state</h2><p class=note>No critical-state line: "
                f"{html.escape(result['reason'])}.</p>" + excluded_html(result))
    rows = [("M", result["M"]), ("Gamma (p_ref = 1 kPa)", result["Gamma"]),
            ("lambda", result["lambda"]), ("R² of e – ln p′", result["r_squared_void_ratio"]),
            ("end points", len(result["points"]))]
    psi_rows = [(f"ψ0 of {pt['folder']} ({pt['stage']}: e0 = {pt['e0']:.4g}, "
                 f"p′0 = {pt['p0'] * 1e-3:.4g} kPa)", pt["psi0"])
                for pt in result.get("state_parameters", [])]
    return ("<h2>Critical state</h2>" + table_html(rows) + figure_html(figure) +
            ("<h3>State parameter at the start of shearing</h3>" + table_html(psi_rows)
             if psi_rows else "") + excluded_html(result))


def excluded_html(result):
    return notes_html([f"{pt['folder']}: left out, {pt['reason']}" for pt in result["excluded"]])


STYLE = ("body{font-family:sans-serif;max-width:60em;margin:auto;padding:1em}"
         "img{max-width:100%}table{border-collapse:collapse;margin:.5em 0}"
         "th,td{border:1px solid #ccc;padding:2px 8px;text-align:left}"
         ".note{color:#8a4b00}.partial{background:#fff3cd;padding:.5em;border:1px solid #e0b000}"
         ".invalid{color:#a00000;font-size:90%}")


def page_html(runs, sections, header_notes):
    title = "grainlab report: " + ", ".join(run.label for run in runs)
    rows = [(run.label, f"{run.summary.get('status', 'unknown')}, grainlab "
             f"{run.summary.get('grainlab_version', '?')}, {run.summary.get('scenario_file', '')}")
            for run in runs]
    banner = "" if all(run.complete for run in runs) else (
        "<p class=partial>Partial results: at least one run did not finish; its figures show "
        "what was written before it stopped.</p>")
    return ("<!DOCTYPE html><html><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>{STYLE}</style></head><body>"
            f"<h1>{html.escape(title)}</h1>{banner}{table_html(rows)}{notes_html(header_notes)}"
            + "".join(sections) + "</body></html>\n")


def write_report(runs, outdir):
    figure_dir = outdir / "report"
    figure_dir.mkdir(parents=True, exist_ok=True)
    for old in figure_dir.glob("*.png"):
        old.unlink()
    figures, sections = [], []
    header_notes = [f"{run.label}: {n}" for run in runs for n in run.notes]
    for stage in stage_order(runs):
        notes = []
        stage_figures = render_stage(runs, stage, figure_dir, notes)
        figures += stage_figures
        sections.append(f"<h2>Stage '{html.escape(stage)}'</h2>" +
                        "".join(stage_table(run, stage) for run in runs) +
                        "".join(figure_html(f) for f in stage_figures) + notes_html(notes))
    if not figures:
        header_notes.append("no stage wrote a time series: nothing to plot")
    manifest = {"partial": not all(run.complete for run in runs)}
    if len(runs) > 1:
        result = critical_state(runs)
        figure = None
        if result["fitted"]:
            figure = save(figure_critical_state(result), figure_dir / "critical_state.png",
                          "", "Critical-state line (paper 002 Fig 2)")
            figures.append(figure)
        sections.append(critical_state_html(result, figure))
        write_atomically(outdir / "critical_state.json", json.dumps(result, indent=2) + "\n")
    manifest["figures"] = [{"file": f.file, "stage": f.stage, "colours": f.colours,
                            "curves": f.curves, "bytes": len(f.png)} for f in figures]
    write_atomically(figure_dir / "manifest.json", json.dumps(manifest, indent=2) + "\n")
    # Last: a report.html under its name means every figure it embeds was written.
    write_atomically(outdir / "report.html", page_html(runs, sections, header_notes))
    return figures


def raise_terminated(number, frame):
    raise KeyboardInterrupt(EXIT_TERMINATED)


def folder_main(folder, write_folder_report):
    """The report of a campaign or calibration folder (report_campaign.py,
    report_calibration.py)."""
    signal.signal(signal.SIGTERM, raise_terminated)
    try:
        import_pyplot()
        figures = write_folder_report(folder, plt, save, figure_html, write_atomically, STYLE)
    except CampaignInput as e:
        print(f"grainlab report: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt as e:
        for leftover in list(folder.glob("*.partial")) + list((folder / "report").glob("*.partial")):
            leftover.unlink(missing_ok=True)
        print(f"grainlab report: interrupted; {folder / 'report.html'} was not written",
              file=sys.stderr)
        return e.args[0] if e.args else EXIT_INTERRUPTED
    print(f"report: {folder / 'report.html'}, {len(figures)} figures", file=sys.stderr)
    return 0


def main(argv):
    parser = argparse.ArgumentParser(prog="grainlab report", description=__doc__.split("\n")[0])
    parser.add_argument("folders", nargs="+", type=Path, help="run folders (grainlab run -o)")
    parser.add_argument("-o", "--output", type=Path, help="report folder")
    args = parser.parse_args(argv)
    if len(args.folders) > 1 and args.output is None:
        print("grainlab report: error: several folders need -o DIR for the combined report",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    if len(args.folders) == 1 and is_campaign(args.folders[0]) and args.output is None:
        return folder_main(args.folders[0], write_campaign_report)
    if len(args.folders) == 1 and is_calibration(args.folders[0]) and args.output is None:
        return folder_main(args.folders[0], write_calibration_report)
    try:
        runs = [read_run(f, label) for f, label in zip(args.folders, run_labels(args.folders))]
    except BadInput as e:
        print(f"grainlab report: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    outdir = args.output or args.folders[0]
    # Ctrl-C or SIGTERM: what was not finished is removed, and the report says so.
    signal.signal(signal.SIGTERM, raise_terminated)
    try:
        import_pyplot()
        figures = write_report(runs, outdir)
    except KeyboardInterrupt as e:
        for leftover in list(outdir.glob("*.partial")) + list((outdir / "report").glob("*.partial")):
            leftover.unlink(missing_ok=True)
        print(f"grainlab report: interrupted; {outdir / 'report.html'} was not written "
              "(run grainlab report again)", file=sys.stderr)
        return e.args[0] if e.args else EXIT_INTERRUPTED
    partial = "" if all(run.complete for run in runs) else " (partial run)"
    print(f"report: {outdir / 'report.html'}, {len(figures)} figures{partial}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
