"""Scores over seeds: IQM and mean with 95% stratified-bootstrap confidence intervals (rliable).

The final score of a run is defined once, by the runner: the last evaluation row, written into
summary.json as `final_metrics`. Everything here reads that, never eval.csv's last line again.
"""
from __future__ import annotations

import json
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

BOOTSTRAP_REPS = 2000
BOOTSTRAP_SEED = 0  # CIs are part of committed tables: the same records give the same CIs
COUNTER_KEYS = {"frames", "env_steps", "updates", "episodes", "n_episodes", "return_std"}


@dataclass(frozen=True)
class Estimate:
    n: int
    iqm: float
    mean: float
    iqm_ci: tuple[float, float]
    mean_ci: tuple[float, float]


def trimmed_mean(values: np.ndarray, axis: int = -1, cut: float = 0.25) -> np.ndarray:
    """scipy.stats.trim_mean's own operations (partition at the cuts, mean of the middle), so the
    same bits; called directly because its argument-checking wrapper cost ~8 ms a call, half of
    a leaderboard export."""
    n = values.shape[axis]
    low = int(cut * n)
    middle = [slice(None)] * values.ndim
    middle[axis] = slice(low, n - low)
    return np.partition(values, (low, n - low - 1), axis)[tuple(middle)].mean(axis=axis)


def estimate(scores, reps: int = BOOTSTRAP_REPS, seed: int = BOOTSTRAP_SEED) -> Estimate:
    """IQM and mean of one task x algorithm over runs, each with its 95% bootstrap CI.

    rliable's stratified bootstrap of one task, vectorised: rliable (through arch) evaluates each
    of the `reps` resamples in a Python loop, ~0.5 s per estimate, and a leaderboard has
    hundreds. The resampling indices are the ones rliable draws (`np.random.choice(n, (n, 1))`
    per resample from NumPy's legacy RNG seeded with `seed`, here all at once), the aggregates its
    `aggregate_iqm` (25% trimmed mean) and `aggregate_mean`, the interval its percentile one:
    the same numbers (tests/test_stats_and_outputs.py checks them against rliable)."""
    scores = np.asarray(scores, dtype=np.float64).ravel()
    resampled = scores[np.random.RandomState(seed).choice(len(scores), (reps, len(scores)))]
    iqm_ci = np.percentile(trimmed_mean(resampled, axis=1), [2.5, 97.5])
    mean_ci = np.percentile(resampled.mean(axis=1), [2.5, 97.5])
    return Estimate(len(scores), float(trimmed_mean(scores)), float(scores.mean()),
                    (float(iqm_ci[0]), float(iqm_ci[1])), (float(mean_ci[0]), float(mean_ci[1])))


def curve_estimates(curves: np.ndarray, reps: int = 500, seed: int = BOOTSTRAP_SEED):
    """Per evaluation point over runs: IQM and its CI, for (runs x points) learning curves."""
    iqm, low, high = [], [], []
    for column in curves.T:
        e = estimate(column, reps=reps, seed=seed)
        iqm.append(e.iqm)
        low.append(e.iqm_ci[0])
        high.append(e.iqm_ci[1])
    return np.array(iqm), np.array(low), np.array(high)


MIN_SEEDS = 3   # fewer runs than this give a number to look at, never a verdict
VERDICTS = ("reproduced", "better", "worse", "indicative", "not_comparable", "not_run",
            "no_reference", "reference_only")
CONVERGED = 0.9   # "trials to converge" (PSL Fig. C.1): the first evaluation at success >= this


def verdict(goal: str, paper: float | None, ci: tuple[float, float] | None, n: int,
            paper_interval: tuple[float, float] | None = None, comparable: bool = True) -> str:
    """The one rule every table and the leaderboard use to set ours beside a paper value.

    `reproduced`: at least MIN_SEEDS runs and the paper value inside our 95% CI or, for a
    reference with an interval (the CI of the official seeds' mean, a printed +-), our CI
    overlapping it; `better` / `worse`: at least MIN_SEEDS runs and our CI clear of it on one side
    (`goal` says which side is better); `indicative`: fewer runs; `not_comparable`: the protocols
    differ (declared); `not_run`: no run has the value; `no_reference`: no paper value."""
    if paper is None:
        return "no_reference"
    if n == 0 or ci is None:   # before the protocol: a row nothing has run yet says so
        return "not_run"
    if not comparable:
        return "not_comparable"
    if n < MIN_SEEDS:
        return "indicative"
    low, high = ci
    ref_low, ref_high = paper_interval or (paper, paper)
    if low <= ref_high and high >= ref_low:
        return "reproduced"
    return "better" if (low > ref_high) == (goal == "max") else "worse"


def printed_spread_interval(value: float, pm: float, kind, n) -> tuple[tuple[float, float], str]:
    """A paper's `value ± pm` as the interval `verdict` sets our CI against: where the source says
    the spread is a standard deviation over n values (`kind` sd, or sd_pop for numpy's population
    std), the 95% CI of the mean, value ± t(0.975, n-1) * sd / sqrt(n), as a reference curve's
    interval is the CI of its seeds' mean and not their spread. Where it does not say (`kind`
    empty), the ± as printed: the widest reading, so no verdict is harsher than the source."""
    from scipy.special import stdtrit  # Student's t quantile; scipy.stats takes seconds to import
    n = int(n) if pd.notna(n) else 0
    if kind in ("sd", "sd_pop") and n >= 2:
        sd = pm * np.sqrt(n / (n - 1)) if kind == "sd_pop" else pm
        half = float(stdtrit(n - 1, 0.975) * sd / np.sqrt(n))
        return (value - half, value + half), f"95% CI of the mean of {n} (± {pm:g} sd as printed)"
    return (value - pm, value + pm), "± as printed (the source does not say what it is)"


_WARNED: set[str] = set()


def _skip(path: Path, reason: str) -> None:
    """One warning line per damaged file, however often it is read."""
    if str(path) not in _WARNED:
        _WARNED.add(str(path))
        print(f"warning: skipped {path}: {reason}", file=sys.stderr)


# The columns without which a table is not a record's (a foreign or clobbered file).
TABLE_KEYS = {"eval.csv": ("frames", "env_steps"), "train.csv": ("env_steps", "updates")}


def read_table(path: Path) -> pd.DataFrame | None:
    """A record's eval.csv / train.csv, or None when it is missing, empty or unreadable (one
    warning line for a damaged one): one bad file in a sweep must not cost the reader the rest."""
    path = Path(path)
    if not path.exists():
        return None
    try:
        table = pd.read_csv(path)
    except (pd.errors.EmptyDataError, pd.errors.ParserError, UnicodeDecodeError) as error:
        _skip(path, f"{type(error).__name__}: {str(error).splitlines()[0]}")
        return None
    missing = [key for key in TABLE_KEYS.get(path.name, ()) if key not in table.columns]
    if missing:
        _skip(path, f"no {', '.join(missing)} column")
        return None
    return table


def _summary(path: Path) -> dict | None:
    try:
        summary = json.loads(path.read_text())
        missing = [key for key in ("task", "algo", "seed", "status") if key not in summary]
    except (json.JSONDecodeError, UnicodeDecodeError, TypeError) as error:
        _skip(path, f"{type(error).__name__}: {error}")
        return None
    if missing:
        _skip(path, f"no {', '.join(missing)}")
        return None
    return summary


def load_runs(root: Path) -> pd.DataFrame:
    """One row per run folder under `root` (any depth): identity, status and final metrics.
    Damaged summaries are skipped with a warning line each; `attrs` counts read and skipped."""
    rows, skipped = [], 0
    for summary_path in sorted(Path(root).rglob("summary.json")):
        summary = _summary(summary_path)
        if summary is None:
            skipped += 1
            continue
        rows.append({"run_dir": str(summary_path.parent), "task": summary["task"],
                     "algo": summary["algo"], "seed": summary["seed"], "status": summary["status"],
                     "experiment": summary.get("experiment"), "budget": summary.get("budget"),
                     "variant": summary.get("variant", ""),
                     "env_steps": summary.get("env_steps", 0), "wall_s": summary.get("wall_s", 0.0),
                     "frames": summary.get("frames", summary.get("env_steps", 0)),
                     "final_metric": summary.get("final_metric"),
                     "metric_goals": summary.get("metric_goals", {}),
                     "arrival_metrics": summary.get("arrival_metrics", []),
                     "arrived_if": summary.get("arrived_if", "success_rate"),
                     "final_metrics": summary.get("final_metrics", {})})
    runs = pd.DataFrame(rows, columns=["run_dir", "task", "algo", "seed", "status", "experiment",
                                       "budget", "variant", "env_steps", "wall_s", "frames",
                                       "final_metric", "metric_goals", "arrival_metrics",
                                       "arrived_if", "final_metrics"])
    runs.attrs.update(read=len(rows), skipped=skipped)
    return runs


def records_line(runs: pd.DataFrame) -> str:
    read, skipped = runs.attrs.get("read", len(runs)), runs.attrs.get("skipped", 0)
    return f"{read} records read, {skipped} skipped"


def load_curves(run_dirs, metric: str, x: str = "env_steps"):
    """(runs x points) matrix of `metric` and the shared `x` axis (env_steps or frames); runs are
    cut to the shortest so that every point has every run."""
    tables = [read_table(Path(d) / "eval.csv") for d in run_dirs]
    tables = [t for t in tables if t is not None and metric in t.columns and len(t)]
    if not tables:
        return None, None
    length = min(len(t) for t in tables)
    steps = tables[0][x].to_numpy()[:length]
    return np.stack([t[metric].to_numpy()[:length] for t in tables]), steps


def variant_overrides(variant: str) -> dict[str, str]:
    """A run's variant ("task.method=psl,task.obs=local_state", Hydra's override_dirname) as
    {key: value}; a value may itself hold commas (a list), so split only before a `key=`."""
    return dict(part.split("=", 1) for part in re.split(r",(?=[\w.+~/]+=)", variant) if part)


def variant_text(variant: str | dict) -> str:
    """A table row's variant as a string: a mapping of overrides reads as Hydra writes them."""
    if isinstance(variant, dict):
        return ",".join(f"{key}={value}" for key, value in sorted(variant.items()))
    return variant


def runs_for_row(runs: pd.DataFrame, spec: dict) -> pd.DataFrame:
    """The runs a table row speaks for: its task and algo, in the variant the row names (the
    exact override string, or a mapping of overrides the run's variant includes), or else the
    experiment as declared (its variants stay in the leaderboard)."""
    wanted = spec.get("variant")
    if isinstance(wanted, dict):
        wanted = {key: str(value) for key, value in wanted.items()}
        variant_ok = [wanted.items() <= variant_overrides(v).items() for v in runs.variant]
    elif wanted is not None:
        variant_ok = [v == wanted for v in runs.variant]
    else:
        variant_ok = [v == "" for v in runs.variant]
        variant_ok = variant_ok if any(variant_ok) else [True] * len(runs)
    return _rows_of(runs, spec, variant_ok)


def one_variant(mine: pd.DataFrame, spec: dict) -> pd.DataFrame:
    """A table row's runs, all of one configuration: a mapping that several variants include
    would average seeds of different settings into one IQM (psl_bad_plan's reference row once
    pooled 15 runs of six psl_tab_c2 variants). The leaderboard splits such a pool per variant;
    a table row names one."""
    if len(variants := sorted(set(mine.variant))) > 1:
        raise ValueError(
            f"the table row {spec['task']} {spec['algo']} {spec.get('label', '')!r} (variant "
            f"{spec.get('variant')!r}) matches runs of {len(variants)} variants: "
            f"{'; '.join(v or '(none)' for v in variants)}; name one exactly, as a string")
    return mine


def _rows_of(runs: pd.DataFrame, spec: dict, also=None, status: str | None = None):
    """The runs of the spec's task and algo (and `status`, and where `also` holds): one boolean
    index built in Python, not a pandas comparison per column (a row has a few runs, and
    pandas' cost per call on them was most of a leaderboard export)."""
    also = also if also is not None else [True] * len(runs)
    states = runs.status if status is not None else [None] * len(runs)
    keep = [ok and task == spec["task"] and algo == spec["algo"] and state == status
            for ok, task, algo, state in zip(also, runs.task, runs.algo, states)]
    return runs[np.array(keep, dtype=bool)]


def table_row_values(runs: pd.DataFrame, spec: dict) -> list[float]:
    """One value per run for a row of an experiment's `table:` (runs of that task and algo): the
    final `metric` of each completed run, or with `frame: N` the metric at evaluation frame N of
    every run whose eval.csv reached it (completed or interrupted, to be resumed): the same point
    of every learning curve, as the official curves are compared. With `from: train`, the mean of
    a training scalar (train.csv) over the last 10% of each completed run's steps: a paper's
    "average training return" at the end of training."""
    runs = _rows_of(runs, spec)
    metric = spec["metric"]
    if "reach" in spec:
        return [value for run_dir in runs[runs.status == "completed"].run_dir
                if (value := first_reaching(read_table(Path(run_dir) / "eval.csv"), metric,
                                            spec["reach"], spec.get("x", "env_steps")))
                is not None]
    if spec.get("from") == "train":
        values = []
        for run_dir in runs[runs.status == "completed"].run_dir:
            curve = read_table(Path(run_dir) / "train.csv")
            if curve is not None and metric in curve and len(curve):
                tail = curve[curve.env_steps > 0.9 * curve.env_steps.max()][metric].dropna()
                values += [float(tail.mean())] if len(tail) else []
        return values
    if "frame" not in spec:  # NaN: an arrival metric of a run that never arrived has no value
        return [f[metric] for status, f, predates in
                zip(runs.status, runs.final_metrics, _predating(runs.arrival_metrics, metric))
                if status == "completed" and not predates and metric in f
                and not np.isnan(f[metric])]
    values = []
    for run_dir in runs[runs.status.isin(["completed", "interrupted"])].run_dir:
        curve = read_table(Path(run_dir) / "eval.csv")
        if curve is None or "frames" not in curve:
            continue
        at = curve[curve.frames == int(spec["frame"])]
        if len(at) and metric in at:
            values.append(float(at[metric].iloc[0]))
    return values


def first_reaching(curve: pd.DataFrame | None, metric: str, reach, x: str) -> float | None:
    """How long a run took to get there: `x` (env_steps, or episodes: PSL's "trials") at its first
    evaluation with `metric` >= `reach` (a number; "converged": CONVERGED, PSL's "trials to
    converge"; "final": the run's own final value, for a run that learned something: final > 0).
    None when it never did."""
    if curve is None or metric not in curve or x not in curve or curve.empty:
        return None
    target = {"final": float(curve[metric].iloc[-1]), "converged": CONVERGED}.get(reach, reach)
    target = float(target)
    if reach == "final" and not target > 0:
        return None
    hit = curve[curve[metric] >= target]
    return float(hit[x].iloc[0]) if len(hit) else None


def reached(runs: pd.DataFrame, spec: dict) -> float | None:
    """For a `reach:` row, the fraction of its completed runs that got there."""
    done = _rows_of(runs, spec, status="completed")
    if "reach" not in spec or done.empty:
        return None
    hits = [first_reaching(read_table(Path(d) / "eval.csv"), spec["metric"], spec["reach"],
                           spec.get("x", "env_steps")) is not None for d in done.run_dir]
    return float(np.mean(hits))


def before_arrival_rule(runs: pd.DataFrame, metric: str) -> pd.Series:
    """Per run, whether its record predates its task's arrival rule for `metric`: other runs of
    the task declare the metric as counting only the episodes that arrived, this one does not (its
    value averages every episode). Such a run is left out of the metric's rows, never pooled."""
    return pd.Series(_predating(runs.arrival_metrics, metric), index=runs.index, dtype=bool)


def _predating(arrival_metrics, metric: str) -> list[bool]:
    """`before_arrival_rule` over the runs' `arrival_metrics` values, in plain Python (as
    `_rows_of`, for the same reason)."""
    base = metric.partition("@")[0]
    declared = [base in names for names in arrival_metrics]
    return [not d for d in declared] if any(declared) else declared


def left_out_before_arrival_rule(runs: pd.DataFrame, spec: dict) -> int:
    """How many of a row's completed runs `table_row_values` leaves out of its final metric for
    predating the arrival rule (0 for curve points, `reach:` and training rows: none is)."""
    if {"frame", "reach"} & spec.keys() or spec.get("from") == "train":
        return 0
    done = [names for status, names in zip(runs.status, runs.arrival_metrics)
            if status == "completed"]
    return sum(_predating(done, spec["metric"]))


def arrival(runs: pd.DataFrame, spec: dict) -> float | None:
    """For a row of a metric that only counts episodes that arrived (the task's
    `arrival_metrics`), the fraction of final-evaluation episodes that did, over the row's
    completed runs (per case for a per-case metric); None for any other row."""
    runs = _rows_of(runs, spec, status="completed")
    metric, _, case = spec["metric"].partition("@")
    if "reach" in spec:
        return reached(runs, spec)
    if not any(metric in names for names in runs.arrival_metrics):
        return None   # not an arrival metric (most rows): the checks below would say so too
    runs = runs[~before_arrival_rule(runs, metric)]
    if runs.empty or "frame" in spec or spec.get("from") == "train" \
            or metric not in runs.arrival_metrics.iloc[0]:
        return None
    key = runs.arrived_if.iloc[0] + (f"@{case}" if case else "")
    fractions = [f[key] for f in runs.final_metrics if key in f]
    return float(np.mean(fractions)) if fractions else None
