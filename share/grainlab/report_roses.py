"""Rose diagrams of the report (report.py): roses/<stage>_end.csv and _peak.csv, columns plane
(xy, xz, yz; a 2D stage's only xy), bin (0..17, 10 degrees each) and one column per quantity
(docs/output.md).

In the a–b plane the angle is measured from +a towards +b (x–z: 0° along +x, 90° along +z, the
axial direction). The three planes of one quantity share one radial scale, printed on each
diagram, so that they can be compared."""
import csv
import math

import numpy as np

QUANTITIES = [("friction_dissipation", "frictional dissipation (J)", "Fig 8"),
              ("contacts", "contacts", "Fig 10"),
              ("mean_normal_force", "mean |F_n| (N)", "Fig 10"),
              ("mean_force_ratio", "mean |F_t|/|F_n|", "Fig 11"),
              ("sliding_fraction", "sliding fraction", "Fig 11")]
PLANES = ["xy", "xz", "yz"]
# What grainlab run writes (roses/<stage>_end.csv, _peak.csv), then older names.
FILES = [("end", "roses/{stage}_end.csv", "at the end of the stage"),
         ("peak", "roses/{stage}_peak.csv", "at the peak of q/p′"),
         ("", "{stage}-rose.csv", ""), ("", "rose-{stage}.csv", "")]
BIN_WIDTH = math.pi / 18


def rose_files(run, stage):
    """[(figure suffix, path, when)] of the stage's rose diagrams in the run folder."""
    found, suffixes = [], set()
    for suffix, pattern, when in FILES:
        path = run.folder / pattern.format(stage=stage)
        if path.is_file() and suffix not in suffixes:
            found.append((suffix, path, when))
            suffixes.add(suffix)
    return found


def read_rose(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    table = {}
    for row in rows:
        plane, k = row.get("plane", "").strip(), int(float(row["bin"]))
        for column, _, _ in QUANTITIES:
            if row.get(column) not in (None, ""):
                table.setdefault(column, {}).setdefault(plane, {})[k] = float(row[column])
    return table


def scale_ticks(largest):
    """Two or three round radial ticks up to `largest`."""
    if largest <= 0:
        return [1.0]
    step = 10 ** math.floor(math.log10(largest / 2))
    for factor in (1, 2, 5, 10):
        if largest / (factor * step) <= 3:
            step *= factor
            break
    return [step * k for k in range(1, int(largest / step) + 1)] or [largest]


def figure_rose(plt, path, dpi):
    table = read_rose(path)
    quantities = [q for q in QUANTITIES if q[0] in table]
    if not quantities:
        return f"{path.name}: none of the columns {', '.join(c for c, _, _ in QUANTITIES)}"
    planes = [p for p in PLANES if any(p in table[c] for c, _, _ in quantities)]
    width, row_height = 2.2 * len(planes) + 1.2, 2.45  # 1.2 in: the quantities' labels
    height = len(quantities) * row_height + 0.6
    fig, axes = plt.subplots(len(quantities), len(planes), figsize=(width, height), dpi=dpi,
                             squeeze=False, subplot_kw={"projection": "polar"})
    fig.subplots_adjust(left=1.2 / width, right=0.95, bottom=0.3 / height, top=1 - 0.5 / height,
                        hspace=0.4, wspace=0.5)
    for k, (column, legend, paper) in enumerate(quantities):
        largest = max((max(table[column].get(p, {0: 0.0}).values()) for p in planes),
                      default=0.0)
        ticks = scale_ticks(largest)
        for ax, plane in zip(axes[k], planes):
            bins = table[column].get(plane, {})
            theta = np.array([(b + 0.5) * BIN_WIDTH for b in bins] * 2)
            theta[len(bins):] += math.pi  # a direction and its opposite: the rose is symmetric
            ax.bar(theta, list(bins.values()) * 2, width=BIN_WIDTH, color="C0", edgecolor="k",
                   linewidth=0.3)
            ax.set_ylim(0, max(largest, ticks[-1]) * 1.05 or 1.0)
            ax.set_yticks(ticks)
            ax.set_yticklabels([f"{t:.3g}" for t in ticks], fontsize=6,
                               bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none",
                                     "alpha": 0.8})
            ax.set_rlabel_position(67.5)
            a, b = plane
            ax.set_thetagrids([0, 90, 180, 270], [f"+{a}", f"+{b}", f"−{a}", f"−{b}"],
                              fontsize=7)
            ax.tick_params(axis="x", pad=1)
            if k == 0:
                ax.set_title(f"{a}–{b} plane", fontsize="small", pad=14)
        axes[k][0].annotate(f"{legend}\n(paper 002 {paper})", xy=(-0.62, 0.5),
                            xycoords="axes fraction", ha="center", va="center",
                            rotation=90, fontsize="small")
    return fig
