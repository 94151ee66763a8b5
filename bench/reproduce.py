"""python -m bench.reproduce experiment=<name> [overrides ...] [--root DIR] [--no-run]

Runs the sweep an experiment config declares (through bench.train, so resume and failure records
work as for any sweep), keeps the small record files of every run under
<root>/records/<name>/<task>/<algo>/seed_<n>/, and writes <root>/tables/<name>.{csv,md} (paper
value, ours as IQM with 95% CI over n seeds, verdict), one file per paper table where the
experiment lists them (`table_files`), the leaderboard and the plots.
Extra overrides go to the sweep, e.g. `hydra/launcher=local` to use both cores, or `budget=smoke`.
"""
from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd

from bench import leaderboard, plots
from bench.record import RECORD_FILES, atomic_write
from bench.reference import (
    PROJECT_ROOT,
    experiment_sweeps,
    experiment_table_files,
    experiment_tables,
    load_paper_table,
    paper_spread,
    paper_table_of,
    paper_value,
    verdict,
)
from bench.stats import estimate, load_runs, runs_for_row, table_row_values


def collect_records(runs_dir: Path, records_dir: Path) -> int:
    """Copy config/eval/train/summary of every run (never checkpoints) into the records tree."""
    count = 0
    for summary in runs_dir.rglob("summary.json"):
        run = summary.parent
        target = records_dir / run.relative_to(runs_dir)
        target.mkdir(parents=True, exist_ok=True)
        for name in RECORD_FILES:
            if (run / name).exists():
                shutil.copy2(run / name, target / name)
        count += 1
    return count


def experiment_table(name: str, runs: pd.DataFrame) -> pd.DataFrame:
    paper_table, rows = load_paper_table(), []
    for spec in experiment_tables()[name]:
        mine = runs_for_row(runs, spec)
        finals = table_row_values(mine, spec)
        paper, source = paper_value(spec.get("paper"), paper_table)
        spread = paper_spread(spec.get("paper"), paper_table)
        metric = spec["metric"] + (f" @ {int(spec['frame'])} frames" if "frame" in spec else "") + \
            (" (training, last 10%)" if spec.get("from") == "train" else "")
        row = {"task": spec["task"], "algo": spec.get("label", spec["algo"]), "metric": metric,
               "paper_value": paper, "paper_low": spread[0] if spread else None,
               "paper_high": spread[1] if spread else None, "paper_source": source,
               "n_seeds": len(finals),
               "n_failed": int(mine.status.isin(["failed", "diverged"]).sum())}
        if finals:
            est = estimate(finals)
            # a per-case metric (`time_to_goal@g5_0`) has the goal of its metric
            goal = mine.metric_goals.iloc[0].get(spec["metric"].split("@")[0], "max")
            row.update(iqm=round(est.iqm, 3), ci_low=round(est.iqm_ci[0], 3),
                       ci_high=round(est.iqm_ci[1], 3), mean=round(est.mean, 3),
                       env_steps=int(mine[mine.status.isin(["completed", "interrupted"])]
                                     .env_steps.mean()),
                       verdict=verdict(goal, paper, est.iqm_ci, spread))
        rows.append(row)
    return pd.DataFrame(rows, columns=["task", "algo", "metric", "paper_value", "paper_low",
                                       "paper_high", "paper_source",
                                       "iqm", "ci_low", "ci_high", "mean", "n_seeds", "n_failed",
                                       "env_steps", "verdict"])


def to_markdown(table: pd.DataFrame, name: str) -> str:
    lines = [f"# {name}: ours vs paper", "",
             ("Ours: IQM over seeds with its 95% stratified-bootstrap CI (rliable), final "
              "evaluation of each run. Verdict: `reproduced` if the paper value lies in our CI, "
              "or where the reference has a spread (the official DrQ-v2 seeds' range, a printed ±) "
              "if our CI overlaps it."), "",
             ("| task | algo | metric | paper | ours IQM [95% CI] | mean | n | failed | env steps "
              "| verdict |"),
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in table.itertuples():
        paper = "" if pd.isna(r.paper_value) else f"{r.paper_value:g} ({r.paper_source})"
        if not pd.isna(r.paper_low):
            paper = (f"{r.paper_value:.0f}, seeds {r.paper_low:.0f}-{r.paper_high:.0f} "
                     f"({r.paper_source})" if "seeds" in r.paper_source else
                     f"{r.paper_value:g} ± {r.paper_value - r.paper_low:g} ({r.paper_source})")
        ours = "" if pd.isna(r.iqm) else f"{r.iqm:.2f} [{r.ci_low:.2f}, {r.ci_high:.2f}]"
        mean = "" if pd.isna(r.mean) else f"{r.mean:.2f}"
        steps = "" if pd.isna(r.env_steps) else f"{int(r.env_steps)}"
        verdict_text = "" if pd.isna(r.verdict) else r.verdict
        lines.append(f"| {r.task} | {r.algo} | {r.metric} | {paper} | {ours} | {mean} "
                     f"| {r.n_seeds} | {r.n_failed} | {steps} | {verdict_text} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("overrides", nargs="*", help="experiment=<name> and sweep overrides")
    parser.add_argument("--root", type=Path, default=PROJECT_ROOT / "results",
                        help="where runs/, records/, tables/ and leaderboard.csv go")
    parser.add_argument("--plots", type=Path, default=PROJECT_ROOT / "plots")
    parser.add_argument("--no-run", action="store_true",
                        help="train nothing: collect the runs there are, rebuild tables and plots")
    args = parser.parse_args(argv)
    names = [o.split("=", 1)[1] for o in args.overrides if o.startswith("experiment=")]
    tables = experiment_tables()
    if len(names) != 1 or names[0] not in tables:
        print(f"error: give one experiment=<name>; valid: {', '.join(sorted(tables))}",
              file=sys.stderr)
        return 2
    name = names[0]
    runs_dir, records_dir = args.root / "runs" / name, args.root / "records" / name
    if not args.no_run:
        for sweep in experiment_sweeps(name) or [{}]:
            command = [sys.executable, "-m", "bench.train", "-m", *args.overrides,
                       *(f"{key}={value}" for key, value in sweep.items()),
                       f"hydra.sweep.dir={runs_dir}"]
            if subprocess.call(command, cwd=PROJECT_ROOT) == 2:
                return 2
    if runs_dir.is_dir():  # also under --no-run: runs stopped mid-way (to resume) are recorded too
        collect_records(runs_dir, records_dir)
    runs = load_runs(records_dir) if records_dir.is_dir() else pd.DataFrame()
    if runs.empty:
        print(f"error: no records under {records_dir}", file=sys.stderr)
        return 2
    table = experiment_table(name, runs)
    tables_dir = args.root / "tables"
    atomic_write(tables_dir / f"{name}.csv", table.to_csv(index=False))
    atomic_write(tables_dir / f"{name}.md", to_markdown(table, name))
    print(to_markdown(table, name))
    specs = experiment_tables()[name]
    for file, paper_tables in experiment_table_files(name).items():
        part = table[[paper_table_of(spec) in paper_tables for spec in specs]]
        atomic_write(tables_dir / f"{file}.csv", part.to_csv(index=False))
        atomic_write(tables_dir / f"{file}.md", to_markdown(part, file))
    leaderboard.main(["--records", str(args.root / "records"), "--out",
                      str(args.root / "leaderboard.csv")])
    plots.main(["--records", str(args.root / "records"), "--out", str(args.plots)])
    return 0


if __name__ == "__main__":
    sys.exit(main())
