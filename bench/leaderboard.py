"""python -m bench.leaderboard [--records DIR ...] [--out CSV]

One row per task / algo / metric over the run records under DIR (default results/records): IQM and
mean with 95% bootstrap CIs, n seeds, failed runs, and the paper value it stands beside.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from bench.record import atomic_write
from bench.reference import (
    PROJECT_ROOT,
    load_paper_table,
    paper_refs,
    paper_spread,
    paper_value,
    verdict,
)
from bench.stats import COUNTER_KEYS, estimate, load_runs

COLUMNS = ["task", "algo", "variant", "metric", "goal", "n_seeds", "iqm", "mean", "ci_low",
           "ci_high", "mean_ci_low", "mean_ci_high", "env_steps", "episodes", "wall_s",
           "paper_value", "paper_source", "verdict", "n_failed", "experiment"]


def leaderboard(runs: pd.DataFrame) -> pd.DataFrame:
    refs, table, rows = paper_refs(), load_paper_table(), []
    # Runs pool only with runs of the same config: a variant (e.g. algo.lr=1e-4) is its own row.
    for (task, algo, variant), group in runs.groupby(["task", "algo", "variant"], sort=True):
        done = group[group.status == "completed"]
        n_failed = int(group.status.isin(["failed", "diverged"]).sum())
        if done.empty:
            rows.append({"task": task, "algo": algo, "variant": variant, "metric": "", "n_seeds": 0,
                         "n_failed": n_failed,
                         "verdict": "no_completed_runs"})
            continue
        finals = pd.DataFrame(list(done.final_metrics))
        goals = done.metric_goals.iloc[0]
        metrics = [m for m in finals.columns if m not in COUNTER_KEYS and m != "wall_s"]
        for metric in metrics:
            values = finals[metric].dropna().to_numpy()
            if not len(values):  # e.g. success_rate of a task without a success notion
                continue
            est = estimate(values)
            goal = goals.get(metric, "max")
            ref = refs.get((task, algo, metric)) if not variant else None
            value, source = paper_value(ref, table)
            rows.append({
                "task": task, "algo": algo, "variant": variant, "metric": metric, "goal": goal,
                "n_seeds": est.n,
                "iqm": est.iqm, "mean": est.mean, "ci_low": est.iqm_ci[0], "ci_high": est.iqm_ci[1],
                "mean_ci_low": est.mean_ci[0], "mean_ci_high": est.mean_ci[1],
                "env_steps": int(done.env_steps.mean()),
                "episodes": float(finals["episodes"].mean()),
                "wall_s": float(done.wall_s.mean()), "paper_value": value, "paper_source": source,
                "verdict": verdict(goal, value, est.iqm_ci, paper_spread(ref, table)),
                "n_failed": n_failed,
                "experiment": ",".join(sorted(set(done.experiment.dropna()))),
            })
    board = pd.DataFrame(rows, columns=COLUMNS)
    for column in ("iqm", "mean", "ci_low", "ci_high", "mean_ci_low", "mean_ci_high", "wall_s"):
        board[column] = board[column].astype(float).round(4)
    return board


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--records", nargs="+", type=Path,
                        default=[PROJECT_ROOT / "results" / "records"])
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "results" / "leaderboard.csv")
    parser.add_argument("--show", nargs="*", metavar="TASK/ALGO",
                        help="also print these rows (all rows if given without values)")
    args = parser.parse_args(argv)
    missing = [str(p) for p in args.records if not p.is_dir()]
    if missing:
        print(f"error: no records folder {', '.join(missing)}; pass --records DIR with run folders",
              file=sys.stderr)
        return 2
    runs = pd.concat([load_runs(p) for p in args.records], ignore_index=True)
    if runs.empty:
        print(f"error: no run records (summary.json) under {', '.join(map(str, args.records))}",
              file=sys.stderr)
        return 2
    board = leaderboard(runs)
    atomic_write(args.out, board.to_csv(index=False))
    if args.show is not None:
        shown = board if not args.show else board[(board.task + "/" + board.algo).isin(args.show)]
        with pd.option_context("display.width", 200, "display.max_columns", 30):
            brief = shown.drop(columns=["mean_ci_low", "mean_ci_high", "experiment"])
            print(brief.to_string(index=False))
    print(f"leaderboard: {len(board)} rows from {len(runs)} runs -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
