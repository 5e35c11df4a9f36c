"""The report of a campaign folder (grainlab campaign -o DIR): the variants and their status,
then for each analysed response its main effects (mean response at each level of each
factor), its signal-to-noise ratios and each factor's share of its variance, drawn from the
DIR/main_effects.csv that grainlab computed (the formulas are in docs/campaigns.md; nothing is
recomputed here)."""
import csv
import html
import json
from collections import OrderedDict


class CampaignInput(Exception):
    pass


def is_campaign(folder):
    return (folder / "campaign.json").is_file()


def read_campaign(folder):
    try:
        campaign = json.loads((folder / "campaign.json").read_text())
    except (OSError, ValueError) as e:
        raise CampaignInput(f"{folder / 'campaign.json'}: {e}")
    effects = OrderedDict()
    path = folder / "main_effects.csv"
    if path.is_file():
        with path.open() as f:
            for row in csv.DictReader(f):
                effects.setdefault(row["response"], []).append(row)
    return campaign, effects


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def factor_rows(rows):
    """{factor: [(level, mean, sn, runs)]} and {factor: contribution}, error apart."""
    levels, share = OrderedDict(), OrderedDict()
    for r in rows:
        if r["factor"] == "error":
            share["error"] = number(r["contribution_percent"])
            continue
        levels.setdefault(r["factor"], []).append(
            (r["level"], number(r["mean"]), number(r["signal_to_noise_db"]), int(r["runs"])))
        share[r["factor"]] = number(r["contribution_percent"])
    return levels, share


def figure_effects(plt, rows, response, column, ylabel):
    levels, _ = factor_rows(rows)
    grand = [number(r["mean"]) for r in rows if r["factor"] == "error"]
    fig, axes = plt.subplots(1, len(levels), figsize=(2.4 * len(levels) + 0.8, 2.8), sharey=True,
                             squeeze=False)
    for ax, (factor, points) in zip(axes[0], levels.items()):
        xs = list(range(len(points)))
        ys = [p[column] for p in points]
        ax.plot(xs, ys, "o-", color="C0")
        ax.set_xticks(xs)
        ax.set_xticklabels([p[0] if len(p[0]) <= 10 else p[0][:9] + "…" for p in points],
                           fontsize=7)
        ax.set_title(factor, fontsize=9)
        if column == 1 and grand:
            ax.axhline(grand[0], color="0.5", linestyle="--", linewidth=0.8)
    axes[0][0].set_ylabel(ylabel, fontsize=8)
    fig.suptitle(response, fontsize=9)
    fig.tight_layout()
    return fig


def figure_contributions(plt, rows, response):
    _, share = factor_rows(rows)
    fig, ax = plt.subplots(figsize=(4.8, 2.6))
    names = list(share)
    ax.barh(range(len(names)), [share[n] for n in names],
            color=["0.6" if n == "error" else "C1" for n in names])
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels(names, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("contribution to the variance (%)", fontsize=8)
    ax.set_title(response, fontsize=9)
    fig.tight_layout()
    return fig


def variants_html(campaign):
    head = ["id"] + [f["name"] for f in campaign["factors"]] + ["status", "error"]
    cells = ["".join(f"<th>{html.escape(h)}</th>" for h in head)]
    for v in campaign["variants"]:
        row = [v["id"]] + list(v["levels"]) + [v["status"], v.get("error", "")]
        cells.append("".join(f"<td>{html.escape(str(c))}</td>" for c in row))
    return "<table>" + "".join(f"<tr>{c}</tr>" for c in cells) + "</table>"


def fresh_figure_dir(folder):
    """folder/report, emptied of an earlier report's figures."""
    figure_dir = folder / "report"
    figure_dir.mkdir(parents=True, exist_ok=True)
    for old in figure_dir.glob("*.png"):
        old.unlink()
    return figure_dir


def write_pages(folder, figures, page, partial, write_atomically):
    """The manifest of the figures, then report.html (last: under its name means complete)."""
    manifest = {"partial": partial,
                "figures": [{"file": f.file, "stage": f.stage, "colours": f.colours,
                             "curves": f.curves, "bytes": len(f.png)} for f in figures]}
    write_atomically(folder / "report" / "manifest.json", json.dumps(manifest, indent=2) + "\n")
    write_atomically(folder / "report.html", page)


def write_campaign_report(folder, plt, save, figure_html, write_atomically, style):
    """Writes folder/report.html and folder/report/*.png; returns the figures."""
    campaign, effects = read_campaign(folder)
    figure_dir = fresh_figure_dir(folder)
    figures, sections = [], []
    for k, (response, rows) in enumerate(effects.items()):
        if not any(r["factor"] != "error" and r["runs"] != "0" for r in rows):
            sections.append(f"<h2>{html.escape(response)}</h2><p class=note>no completed "
                            "variant has this response</p>")
            continue
        made = [save(figure_effects(plt, rows, response, 1, "mean"),
                     figure_dir / f"effects-{k + 1}.png", response,
                     f"Main effects on {response}: the mean at each level (dashed: the mean "
                     "of all runs)"),
                save(figure_effects(plt, rows, response, 2, "S/N (dB)"),
                     figure_dir / f"signal-to-noise-{k + 1}.png", response,
                     f"Signal-to-noise ratio of {response} at each level"),
                save(figure_contributions(plt, rows, response),
                     figure_dir / f"contributions-{k + 1}.png", response,
                     f"Each factor's share of the variance of {response} (ANOVA)")]
        figures += made
        sections.append(f"<h2>{html.escape(response)}</h2>" +
                        "".join(figure_html(f) for f in made))
    counts = OrderedDict()
    for v in campaign["variants"]:
        counts[v["status"]] = counts.get(v["status"], 0) + 1
    summary = ", ".join(f"{n} {s}" for s, n in counts.items())
    design = campaign["design"]
    title = f"grainlab campaign: {campaign['campaign_file']}"
    banner = "" if set(counts) == {"complete"} else (
        "<p class=partial>Not every variant completed: the main effects rest on those that did "
        "(the runs column of main_effects.csv).</p>")
    page = ("<!DOCTYPE html><html><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>{style}</style></head><body>"
            f"<h1>{html.escape(title)}</h1>{banner}"
            f"<p>{html.escape(design['kind'])}{' ' + html.escape(design.get('array', ''))} design "
            f"over {html.escape(campaign['scenario'])}, grainlab "
            f"{html.escape(campaign['grainlab_version'])}: {html.escape(summary)}.</p>"
            + variants_html(campaign) + "".join(sections) + "</body></html>\n")
    write_pages(folder, figures, page, set(counts) != {"complete"}, write_atomically)
    return figures
