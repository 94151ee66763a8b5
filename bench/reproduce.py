"""python -m bench.reproduce experiment=<name> [overrides ...] [--root DIR] [--no-run]

Runs the sweep an experiment config declares (through bench.train, so resume and failure records
work as for any sweep), keeps the small record files of every run under
<root>/records/<name>/<task>/<algo>/seed_<n>/, and writes <root>/tables/<name>.{csv,md} (paper
value, ours as IQM with 95% CI over n seeds, verdict), one file per paper table where the
experiment lists them (`table_files`), the leaderboard and the plots. Rows and verdicts come
from `bench.reference.compare`, the same rows the leaderboard holds. An experiment with
`shortfalls_below: <success>` also lists each PSL run short of it with its cause and its
evaluations' history (best success, evaluations at the bar), at the end of its .md and in
<root>/shortfalls/<name>.csv.
Extra overrides go to the sweep, e.g. `hydra/launcher=local` to use both cores, or `budget=smoke`.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd

from bench import leaderboard, plots
from bench.config import ToolParser
from bench.record import RECORD_FILES, atomic_write
from bench.reference import (
    PROJECT_ROOT,
    TABLE_COLUMNS,
    compare,
    experiment_config,
    experiment_sweeps,
    experiment_table_files,
    experiment_tables,
    load_paper_table,
    paper_table_of,
    runs_of,
    shortfalls,
)
from bench.stats import load_runs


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


def sweep_override(key: str, value) -> str:
    """One `sweeps:` entry as a command-line override. A task key (task.method=psl) exists only
    once Hydra has picked the swept task, and Hydra composes the sweep's base config with the
    default task: as a one-value sweep, choice(psl), it is set per job instead."""
    if key.startswith("task.") and "," not in str(value) and "(" not in str(value):
        return f"{key}=choice({value})"
    return f"{key}={value}"


def experiment_table(name: str, runs: pd.DataFrame) -> pd.DataFrame:
    paper_table = load_paper_table()
    rows = [compare(runs_of(runs, name, spec), spec, paper_table)
            for spec in experiment_tables()[name]]
    return pd.DataFrame(rows, columns=TABLE_COLUMNS)


LEGEND = ("Ours: IQM over seeds with its 95% stratified-bootstrap CI (rliable's method), and the "
          "mean. Verdicts (`bench.stats.verdict`): `reproduced` with n >= 3 seeds and the paper "
          "value inside our CI (for a reference with an interval, our CI overlapping it: the "
          "95% CI of the paper's mean where the source says its ± is a standard deviation over n "
          "values, else the ± as printed); "
          "`better`/`worse` with n >= 3 and our CI clear of it on one side; `indicative` with "
          "n < 3 (shown, not a verdict); `not_comparable` where the protocols differ; `not_run` "
          "where no run has the value. Arrival: the fraction of evaluation episodes that reached "
          "the goal, for metrics counted over those episodes only. Env steps: simulator steps "
          "(agent steps x action repeat), ours / the paper's, and the fraction of the paper's "
          "budget we spent.")


def _number(value, digits: int = 2) -> str:
    return "" if value is None or pd.isna(value) else f"{value:.{digits}f}"


def _of(part, whole) -> str:
    return "–" if pd.isna(whole) else f"{part:.0f} of {whole:.0f}"   # no eval.csv: no history


def _steps(value) -> str:
    if value is None or pd.isna(value):
        return "–"   # not run, or the paper does not say
    value = float(value)
    return (f"{value / 1e6:g}M" if value >= 1e6 else f"{value / 1e3:g}k" if value >= 1e3
            else f"{value:g}")


def to_markdown(table: pd.DataFrame, name: str, experiment: str | None = None) -> str:
    lines = [f"# {name}: ours vs paper", "", LEGEND, "",
             (f"Rerun: `python -m bench.reproduce experiment={experiment or name}` (the "
              f"experiment's config, conf/experiment/, says what it runs and how long it takes)."),
             "",
             ("| task | algo | metric | protocol (ours / paper) | paper | ours IQM [95% CI] "
              "| mean | n | failed | arrival | env steps (ours / paper = fraction) | verdict |"),
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in table.itertuples():
        paper = "" if pd.isna(r.paper_value) else f"{r.paper_value:g} ({r.paper_source})"
        if not pd.isna(r.paper_low):
            paper = (f"{r.paper_value:g} ± {r.paper_value - r.paper_low:g} ({r.paper_source})"
                     if r.paper_interval.startswith("±") else
                     f"{r.paper_value:.4g} [{r.paper_low:.4g}, {r.paper_high:.4g}] "
                     f"({r.paper_source}; {r.paper_interval})")
        ours = "" if pd.isna(r.iqm) else f"{r.iqm:.2f} [{r.ci_low:.2f}, {r.ci_high:.2f}]"
        protocol = r.protocol if not r.paper_protocol or r.paper_protocol == r.protocol \
            else f"{r.protocol} / {r.paper_protocol}"
        budget = (f"{_steps(r.frames)} / {_steps(r.paper_frames)}"
                  + ("" if pd.isna(r.budget_fraction) else f" = {r.budget_fraction:.2g}"))
        verdict_text = r.verdict + (f" ({r.note})" if isinstance(r.note, str) and r.note else "")
        lines.append(f"| {r.task} | {r.label} | {r.metric} | {protocol} | {paper} | {ours} "
                     f"| {_number(r.mean)} | {r.n_seeds} | {r.n_failed} | {_number(r.arrival)} "
                     f"| {budget} | {verdict_text} |")
    return "\n".join(lines) + "\n"


def _cause_counts(runs: pd.DataFrame) -> str:
    """'learning 10, termination check 3': each cause's runs, the most first."""
    return ", ".join(f"{cause} {n}" for cause, n in sorted(
        runs.cause.value_counts().items(), key=lambda item: (-item[1], item[0])))


def shortfalls_markdown(table: pd.DataFrame, runs: pd.DataFrame, met_at: float) -> str:
    """The section under a PSL experiment's table (`shortfalls_below: <success>` in its config):
    how many tasks a PSL row meets `met_at` on, and each completed PSL run short of it with the
    cause its own episodes show (`bench.reference.shortfall_cause`) and whether an earlier
    evaluation had reached `met_at` (`bench.reference.success_history`)."""
    psl = table[(table.metric == "success_rate") & table.label.str.startswith("PSL")]
    met = sorted(set(psl[(psl.n_seeds >= 3) & (psl.iqm >= met_at)].task))
    short = runs[runs.cause != "met"]
    counts = _cause_counts(short)
    # reached the bar in an evaluation and lost it by the final one (a final success is known)
    lost = short[(short.evals_met > 0) & short.success_rate.notna()]
    lost_counts = _cause_counts(lost)
    lines = ["", f"## PSL's shortfalls at the final evaluation (success < {met_at:g})", "",
             (f"Tasks where a PSL row's IQM is >= {met_at:g} over >= 3 seeds: {len(met)} of "
              f"{psl.task.nunique()}" + (f" ({', '.join(met)})" if met else "") + ". "
              f"Completed PSL runs: {len(runs)}, {len(short)} short of it"
              + (f" ({counts})" if counts else "") + ". A run's cause, from its final "
              "evaluation's episodes: `Sequencing` where the module failed in one; else "
              "`termination check` where the last stage's check from vision held in more "
              "episodes than the task's own success and the run ended its episodes at that "
              "check (each such episode a failure; with `psl.last_stage_until_success` or "
              "`psl.end_at_last_stage=false` the stage ran on); else `learning`"
              + (f". Of the {len(short)} shortfalls, {len(lost)} reached success >= "
                 f"{met_at:g} in an earlier evaluation and lost it by the final one"
                 + (f" ({lost_counts})" if lost_counts else "") if len(short) else "")
              + "."), "",
             ("| task | learner | seed | success | last stage's check held | Sequencing failed "
              f"| cause | best evaluation's success | evaluations >= {met_at:g} |"),
             "|---|---|---|---|---|---|---|---|---|"]
    for r in short.sort_values(["task", "label", "seed"]).itertuples():
        lines.append(f"| {r.task} | {r.label} | {r.seed} | {_number(r.success_rate)} "
                     f"| {_number(r.last_stage_held)} | {_number(r.seq_failed)} | {r.cause} "
                     f"| {_number(r.best_success)} | {_of(r.evals_met, r.evals)} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = ToolParser(description=__doc__.splitlines()[0])
    parser.add_argument("overrides", nargs="*", help="experiment=<name> and sweep overrides")
    parser.add_argument("--root", type=Path, default=PROJECT_ROOT / "results",
                        help="where runs/, records/, tables/ and leaderboard.csv go")
    parser.add_argument("--plots", type=Path, default=PROJECT_ROOT / "plots")
    parser.add_argument("--no-run", action="store_true",
                        help="train nothing: collect the runs there are, rebuild tables and plots")
    parser.add_argument("--tables-only", action="store_true",
                        help="rebuild this experiment's tables, not the leaderboard and plots "
                             "(to regenerate many experiments, then those once)")
    args = parser.parse_args(argv)
    names = [o.split("=", 1)[1] for o in args.overrides if o.startswith("experiment=")]
    tables = experiment_tables()
    if len(names) != 1 or names[0] not in tables:
        print(f"error: give one experiment=<name>; valid: {', '.join(sorted(tables))}",
              file=sys.stderr)
        return 2
    name = names[0]
    parser.writable(args.root, "--root")
    parser.writable(args.plots, "--plots")
    runs_dir, records_dir = args.root / "runs" / name, args.root / "records" / name
    if not args.no_run:
        for sweep in experiment_sweeps(name) or [{}]:
            command = [sys.executable, "-m", "bench.train", "-m", *args.overrides,
                       *(sweep_override(key, value) for key, value in sweep.items()),
                       f"hydra.sweep.dir={runs_dir}"]
            if subprocess.call(command, cwd=PROJECT_ROOT) == 2:
                return 2
    if runs_dir.is_dir():  # also under --no-run: runs stopped mid-way (to resume) are recorded too
        collect_records(runs_dir, records_dir)
    # every experiment's records: a row may set this experiment's runs beside another's
    runs = load_runs(args.root / "records")
    if not (runs.experiment == name).any():
        if not args.no_run:
            print(f"error: no records under {records_dir}", file=sys.stderr)
            return 2
        # nothing run yet (a GPU experiment): its table says so, row by row
        print(f"{name}: no records under {records_dir}; every row is not_run", file=sys.stderr)
    table, specs = experiment_table(name, runs), experiment_tables()[name]
    tables_dir = args.root / "tables"
    text = to_markdown(table, name)
    if (met_at := experiment_config(name).get("shortfalls_below")) is not None:
        short = shortfalls(runs, name, specs, float(met_at))
        # beside tables/, whose CSVs are all bench.reference.compare rows (the leaderboard's)
        atomic_write(args.root / "shortfalls" / f"{name}.csv", short.to_csv(index=False))
        text += shortfalls_markdown(table, short, float(met_at))
    atomic_write(tables_dir / f"{name}.csv", table.to_csv(index=False))
    atomic_write(tables_dir / f"{name}.md", text)
    print(text)
    for file, paper_tables in experiment_table_files(name).items():
        part = table[[paper_table_of(spec) in paper_tables for spec in specs]]
        atomic_write(tables_dir / f"{file}.csv", part.to_csv(index=False))
        atomic_write(tables_dir / f"{file}.md", to_markdown(part, file, name))
    if args.tables_only:
        return 0
    leaderboard.main(["--records", str(args.root / "records"), "--out",
                      str(args.root / "leaderboard.csv")])
    plots.main(["--records", str(args.root / "records"), "--out", str(args.plots)])
    return 0


if __name__ == "__main__":
    sys.exit(main())
