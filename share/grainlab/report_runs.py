"""Reading grainlab run folders for the report (report.py): summary.json, the stages' time
series <stage>.csv (or .csv.partial of an interrupted run) and <stage>_work.csv."""
import csv
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


class BadInput(Exception):
    """An argument the report cannot use; the message names the path."""


# ---------------------------------------------------------------------------------------------
# Reading run folders

@dataclass
class Series:
    """The time series of one stage of one run: named columns of equal length."""
    columns: dict
    partial: bool

    def has(self, name):
        return name in self.columns and np.isfinite(self.columns[name]).any()

    def __getitem__(self, name):
        return self.columns[name]

    def __len__(self):
        return len(self.columns.get("step", []))


@dataclass
class Run:
    folder: Path
    label: str
    summary: dict
    series: dict = field(default_factory=dict)   # stage name -> Series, in stage order
    results: dict = field(default_factory=dict)  # stage name -> summary stage entry
    work: dict = field(default_factory=dict)     # stage name -> Series of <stage>_work.csv
    notes: list = field(default_factory=list)

    @property
    def complete(self):
        return self.summary.get("status") == "complete" and not any(
            s.partial for s in self.series.values())


def read_table(path):
    """Columns of a CSV as float arrays; a row cut short by an interrupted write is dropped."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, values = rows[0], []
    for row in rows[1:]:
        try:
            if len(row) == len(header):
                values.append([float(cell) for cell in row])
        except ValueError:
            continue
    data = np.array(values, dtype=float).reshape(len(values), len(header))
    return {name: data[:, k] for k, name in enumerate(header)}


def stage_names(summary, folder):
    """Stage names in run order: completed, scheduled (scenario echo), then stray partials."""
    names = [s.get("name") for s in summary.get("stages", [])]
    names += [s.get("name") for s in summary.get("scenario", {}).get("stages", [])
              if isinstance(s, dict)]
    names.append(summary.get("failed_stage"))
    names += sorted(p.name[:-len(".csv.partial")] for p in folder.glob("*.csv.partial")
                    if not p.name.startswith("sample-"))
    return [n for k, n in enumerate(names) if isinstance(n, str) and n and n not in names[:k]]


def read_run(folder, label):
    if not folder.is_dir():
        raise BadInput(f"{folder}: no such folder")
    summary_path = folder / "summary.json"
    if not summary_path.is_file():
        raise BadInput(f"{summary_path}: no summary.json (is this a grainlab run folder?)")
    try:
        summary = json.loads(summary_path.read_text())
    except (OSError, ValueError) as e:
        raise BadInput(f"{summary_path}: cannot read it: {e}") from e
    if not isinstance(summary, dict):
        raise BadInput(f"{summary_path}: not a grainlab summary (expected a JSON object)")
    run = Run(folder, label, summary)
    run.results = {s["name"]: s for s in summary.get("stages", []) if isinstance(s, dict)
                   and "name" in s}
    if summary.get("status") != "complete":
        reason = summary.get("error", "the run did not finish")
        run.notes.append(f"run status '{summary.get('status', 'unknown')}': {reason}")
    for name in stage_names(summary, folder):
        add_stage_series(run, name)
    return run


def add_stage_series(run, name):
    complete, partial = run.folder / f"{name}.csv", run.folder / f"{name}.csv.partial"
    path = complete if complete.is_file() else partial if partial.is_file() else None
    if path is None:
        run.notes.append(f"stage '{name}': no time series (the stage did not start)")
        return
    try:
        columns = read_table(path)
    except (OSError, ValueError) as e:
        run.notes.append(f"stage '{name}': {path.name} unreadable ({e})")
        return
    run.series[name] = Series(columns, partial=path is partial)
    work = run.folder / f"{name}_work.csv"
    if work.is_file():
        try:
            run.work[name] = Series(read_table(work), partial=False)
        except (OSError, ValueError) as e:
            run.notes.append(f"stage '{name}': {work.name} unreadable ({e})")
    if path is partial:
        run.notes.append(f"stage '{name}': partial time series ({path.name}, "
                         f"{len(run.series[name])} rows), the stage did not finish")


def run_labels(folders):
    """Folder names, or their full paths where two names clash."""
    names = [f.resolve().name or str(f) for f in folders]
    return [n if names.count(n) == 1 else str(f) for n, f in zip(names, folders)]
