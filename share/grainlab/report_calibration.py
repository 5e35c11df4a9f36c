"""The report of a calibration folder (grainlab calibrate -o DIR): the fitted parameters and
the targets they reach, then the search (the objective of each evaluation and the best so
far, each parameter's path), each result target's value per evaluation against its target,
and each curve target's laboratory points against the curves of the best evaluation and of
the initial design's best. Drawn from DIR/calibration.json, DIR/history.csv and the best
evaluations' stage series; nothing is recomputed here (the objective is in docs/campaigns.md).
"""
import csv
import html
import json
import math

from report_campaign import CampaignInput, fresh_figure_dir, number, write_pages


def is_calibration(folder):
    return (folder / "calibration.json").is_file()


def read_calibration(folder):
    try:
        calibration = json.loads((folder / "calibration.json").read_text())
        with (folder / "history.csv").open() as f:
            history = list(csv.DictReader(f))
    except (OSError, ValueError) as e:
        raise CampaignInput(f"{folder}: {e}")
    for key in ("parameters", "targets", "best_evaluation"):
        if key not in calibration:
            raise CampaignInput(f"{folder / 'calibration.json'}: no '{key}' (written by an older "
                                "grainlab: run grainlab calibrate --resume to rewrite it)")
    return calibration, history


def stage_curve(folder, evaluation, target):
    """The (x, y) series of a curve target's stage in one evaluation, or None."""
    path = folder / "evaluations" / evaluation / f"{target['stage']}.csv"
    try:
        with path.open() as f:
            rows = list(csv.DictReader(f))
    except OSError:
        return None
    if not rows or target["x"] not in rows[0] or target["y"] not in rows[0]:
        return None
    return [number(r[target["x"]]) for r in rows], [number(r[target["y"]]) for r in rows]


def figure_search(plt, history):
    """The objective of each evaluation (initial design and algorithm apart) and the best."""
    fig, ax = plt.subplots(figsize=(6.0, 3.0))
    best, best_so_far = math.inf, []
    for r in history:
        best = min(best, number(r["objective"]))
        best_so_far.append(best)
    xs = list(range(1, len(history) + 1))
    for phase, marker, colour in (("initial", "s", "C1"), (None, "o", "C0")):
        points = [(x, number(r["objective"])) for x, r in zip(xs, history)
                  if (r["phase"] == "initial") == (phase == "initial")]
        if points:
            ax.plot([p[0] for p in points], [p[1] for p in points], marker, color=colour,
                    linestyle="none", label="initial design" if phase else history[-1]["phase"])
    ax.step(xs, best_so_far, where="post", color="0.3", linewidth=1.0, label="best so far")
    ax.set_yscale("log")
    ax.set_xlabel("evaluation", fontsize=8)
    ax.set_ylabel("objective J (-)", fontsize=8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def figure_parameters(plt, history, parameters, best):
    fig, axes = plt.subplots(1, len(parameters), figsize=(2.8 * len(parameters) + 0.6, 2.6),
                             squeeze=False)
    xs = list(range(1, len(history) + 1))
    for ax, p in zip(axes[0], parameters):
        ax.plot(xs, [number(r[p["name"]]) for r in history], "o-", color="C0", markersize=3,
                linewidth=0.8)
        ax.axhline(best[p["name"]], color="C3", linestyle="--", linewidth=0.8)
        if p["scale"] == "log":
            ax.set_yscale("log")
        ax.set_ylim(p["low"], p["high"])
        ax.set_title(p["name"], fontsize=9)
        ax.set_xlabel("evaluation", fontsize=8)
        ax.set_ylabel(p["unit"] or "(-)", fontsize=8)
    fig.tight_layout()
    return fig


def figure_result_target(plt, history, target):
    fig, ax = plt.subplots(figsize=(4.8, 2.6))
    xs = list(range(1, len(history) + 1))
    ax.plot(xs, [number(r.get(target["name"])) for r in history], "o-", color="C0",
            markersize=3, linewidth=0.8, label="evaluation")
    ax.axhline(target["value"], color="C3", linestyle="--", linewidth=1.0, label="target")
    ax.set_xlabel("evaluation", fontsize=8)
    ax.set_ylabel(target["name"], fontsize=8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def figure_curve_target(plt, folder, target, evaluations):
    fig, ax = plt.subplots(figsize=(4.8, 3.0))
    xs, ys = zip(*target["points"]) if target["points"] else ((), ())
    ax.plot(xs, ys, "o", color="C3", markersize=4, label="laboratory")
    curves = 0
    for (label, evaluation), style in zip(evaluations, ("-", "--")):
        curve = stage_curve(folder, evaluation, target)
        if curve:
            ax.plot(curve[0], curve[1], style, color="C0", label=f"{label} ({evaluation})")
            curves += 1
    ax.set_xlabel(target["x"], fontsize=8)
    ax.set_ylabel(target["y"], fontsize=8)
    ax.set_title(f"stage '{target['stage']}'", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig, curves


def table_of(rows):
    """An HTML table, its first row the header."""
    def cells(row, tag):
        return "".join(f"<{tag}>{html.escape(c)}</{tag}>" for c in row)
    return ("<table><tr>" + cells(rows[0], "th") + "</tr>" +
            "".join(f"<tr>{cells(row, 'td')}</tr>" for row in rows[1:]) + "</table>")


def best_html(calibration, history):
    best_row = next((r for r in history if r["evaluation"] == calibration["best_evaluation"]), {})
    rows = [("parameter", "value", "range")]
    for p in calibration["parameters"]:
        unit = f" {p['unit']}" if p["unit"] else ""
        rows.append((p["name"], f"{calibration['best_parameters'][p['name']]:.6g}{unit}",
                     f"[{p['low']:.4g}, {p['high']:.4g}]{unit} ({p['scale']})"))
    targets = [("target", "wanted", "reached")]
    for t in calibration["targets"]:
        if "result" in t:
            reached = number(best_row.get(t["name"]))
            targets.append((t["name"], f"{t['value']:.6g}",
                            f"{reached:.6g} ({100 * (reached / t['value'] - 1):+.1f} %)"))
        else:
            targets.append((f"curve {t['stage']}: {t['y']}({t['x']})",
                            f"{len(t['points'])} points", f"RMS error {best_row.get(t['name'], '')}"))
    return table_of(rows) + table_of(targets)


def write_calibration_report(folder, plt, save, figure_html, write_atomically, style):
    """Writes folder/report.html and folder/report/*.png; returns the figures."""
    calibration, history = read_calibration(folder)
    figure_dir = fresh_figure_dir(folder)
    figures = [save(figure_search(plt, history), figure_dir / "objective.png", "",
                    "The objective of each evaluation, and the best so far"),
               save(figure_parameters(plt, history, calibration["parameters"],
                                      calibration["best_parameters"]),
                    figure_dir / "parameters.png", "",
                    "Each parameter per evaluation within its range (dashed: the best)")]
    initial = [r for r in history if r["phase"] == "initial"]
    initial_best = min(initial, key=lambda r: number(r["objective"]))["evaluation"] if initial else None
    evaluations = [("best", calibration["best_evaluation"])]
    if initial_best and initial_best != calibration["best_evaluation"]:
        evaluations.append(("initial design's best", initial_best))
    for k, t in enumerate(calibration["targets"]):
        if "result" in t:
            figures.append(save(figure_result_target(plt, history, t),
                                figure_dir / f"target-{k + 1}.png", "",
                                f"{t['name']} per evaluation against its target"))
        else:
            fig, _ = figure_curve_target(plt, folder, t, evaluations)
            figures.append(save(fig, figure_dir / f"target-{k + 1}.png", t["stage"],
                                f"The laboratory curve {t['y']}({t['x']}) against the fitted "
                                "runs"))
    title = f"grainlab calibration: {calibration['calibration_file']}"
    page = ("<!DOCTYPE html><html><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>{style}</style></head><body>"
            f"<h1>{html.escape(title)}</h1>"
            f"<p>{html.escape(calibration['algorithm'])} over {html.escape(calibration['scenario'])}: "
            f"{calibration['evaluations']} evaluations, best objective "
            f"{calibration['best_objective']:.4g} at evaluation {calibration['best_evaluation']} "
            f"(initial design's best {calibration['initial_best_objective']:.4g}); "
            f"{html.escape(calibration['stopped_because'])}.</p>"
            + best_html(calibration, history) + "".join(figure_html(f) for f in figures)
            + "</body></html>\n")
    write_pages(folder, figures, page, False, write_atomically)
    return figures
