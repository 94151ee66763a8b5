"""Scores over seeds: IQM and mean with 95% stratified-bootstrap confidence intervals (rliable).

The final score of a run is defined once, by the runner: the last evaluation row, written into
summary.json as `final_metrics`. Everything here reads that, never eval.csv's last line again.
"""
from __future__ import annotations

import json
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


def estimate(scores, reps: int = BOOTSTRAP_REPS, seed: int = BOOTSTRAP_SEED) -> Estimate:
    """IQM and mean of one task x algorithm over runs, each with its 95% bootstrap CI.

    With one task the stratified bootstrap resamples runs; rliable takes (runs x tasks) matrices.
    """
    # rliable is imported here: it pulls in arch, statsmodels and scipy.stats (about a second),
    # which importing bench.stats for load_runs alone need not pay.
    from rliable import library as rly
    from rliable import metrics as rly_metrics

    scores = np.asarray(scores, dtype=np.float64).reshape(-1, 1)

    def aggregates(x):
        return np.array([rly_metrics.aggregate_iqm(x), rly_metrics.aggregate_mean(x)])

    # rliable draws its resampling indices from NumPy's global RNG
    # (StratifiedBootstrap.update_indices calls np.random.choice; its random_state argument does
    # not reach them), so the global RNG is seeded here and put back afterwards.
    saved = np.random.get_state()
    np.random.seed(seed)
    try:
        point, interval = rly.get_interval_estimates({"runs": scores}, aggregates, reps=reps)
    finally:
        np.random.set_state(saved)
    (iqm, mean), ci = point["runs"], interval["runs"]
    return Estimate(len(scores), float(iqm), float(mean), (float(ci[0, 0]), float(ci[1, 0])),
                    (float(ci[0, 1]), float(ci[1, 1])))


def curve_estimates(curves: np.ndarray, reps: int = 500, seed: int = BOOTSTRAP_SEED):
    """Per evaluation point over runs: IQM and its CI, for (runs x points) learning curves."""
    iqm, low, high = [], [], []
    for column in curves.T:
        e = estimate(column, reps=reps, seed=seed)
        iqm.append(e.iqm)
        low.append(e.iqm_ci[0])
        high.append(e.iqm_ci[1])
    return np.array(iqm), np.array(low), np.array(high)


def load_runs(root: Path) -> pd.DataFrame:
    """One row per run folder under `root` (any depth): identity, status and final metrics."""
    rows = []
    for summary_path in sorted(Path(root).rglob("summary.json")):
        summary = json.loads(summary_path.read_text())
        rows.append({"run_dir": str(summary_path.parent), "task": summary["task"],
                     "algo": summary["algo"], "seed": summary["seed"], "status": summary["status"],
                     "experiment": summary.get("experiment"), "budget": summary.get("budget"),
                     "variant": summary.get("variant", ""),
                     "env_steps": summary.get("env_steps", 0), "wall_s": summary.get("wall_s", 0.0),
                     "final_metric": summary.get("final_metric"),
                     "metric_goals": summary.get("metric_goals", {}),
                     "final_metrics": summary.get("final_metrics", {})})
    return pd.DataFrame(rows, columns=["run_dir", "task", "algo", "seed", "status", "experiment",
                                       "budget", "variant", "env_steps", "wall_s", "final_metric",
                                       "metric_goals", "final_metrics"])


def load_curves(run_dirs, metric: str, x: str = "env_steps"):
    """(runs x points) matrix of `metric` and the shared `x` axis (env_steps or frames); runs are
    cut to the shortest so that every point has every run."""
    tables = [pd.read_csv(Path(d) / "eval.csv") for d in run_dirs]
    tables = [t for t in tables if metric in t.columns and len(t)]
    if not tables:
        return None, None
    length = min(len(t) for t in tables)
    steps = tables[0][x].to_numpy()[:length]
    return np.stack([t[metric].to_numpy()[:length] for t in tables]), steps


def runs_for_row(runs: pd.DataFrame, spec: dict) -> pd.DataFrame:
    """The runs a table row speaks for: its task and algo, in the variant the row names, or else
    the experiment as declared (its variants stay in the leaderboard)."""
    if "variant" in spec:
        pool = runs[runs.variant == spec["variant"]]
    else:
        pool = runs[runs.variant == ""] if (runs.variant == "").any() else runs
    return pool[(pool.task == spec["task"]) & (pool.algo == spec["algo"])]


def table_row_values(runs: pd.DataFrame, spec: dict) -> list[float]:
    """One value per run for a row of an experiment's `table:` (runs of that task and algo): the
    final `metric` of each completed run, or with `frame: N` the metric at evaluation frame N of
    every run whose eval.csv reached it (completed or interrupted, to be resumed): the same point
    of every learning curve, as the official curves are compared. With `from: train`, the mean of
    a training scalar (train.csv) over the last 10% of each completed run's steps: a paper's
    "average training return" at the end of training."""
    runs = runs[(runs.task == spec["task"]) & (runs.algo == spec["algo"])]
    metric = spec["metric"]
    if spec.get("from") == "train":
        values = []
        for run_dir in runs[runs.status == "completed"].run_dir:
            curve = pd.read_csv(Path(run_dir) / "train.csv")
            if metric in curve and len(curve):
                tail = curve[curve.env_steps > 0.9 * curve.env_steps.max()][metric].dropna()
                values += [float(tail.mean())] if len(tail) else []
        return values
    if "frame" not in spec:
        return [f[metric] for f in runs[runs.status == "completed"].final_metrics if metric in f]
    values = []
    for run_dir in runs[runs.status.isin(["completed", "interrupted"])].run_dir:
        curve = pd.read_csv(Path(run_dir) / "eval.csv")
        at = curve[curve.frames == int(spec["frame"])]
        if len(at) and metric in at:
            values.append(float(at[metric].iloc[0]))
    return values
