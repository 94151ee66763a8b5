"""Paper numbers and which of our rows they stand beside.

Values come from results/reference/paper_tables.csv (shipped with the project) and, for DrQ-v2 on
DMC, from the official per-seed learning curves in results/reference/drqv2_curves/; the pairing of
a paper row with our (task, algo, metric) is declared once, in the `table:` of each experiment
config, and `compare` turns one such row into what every table, the leaderboard and the plots
show. A curve reference (`paper: {source: drqv2_curves, task: <dmc task>, frame: N}`) stands for
the official seeds at N frames: their mean, with the 95% CI of that mean as its interval.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd
from omegaconf import OmegaConf

from bench.config import CONF_DIR
from bench.stats import (
    CONVERGED,
    arrival,
    estimate,
    left_out_before_arrival_rule,
    one_variant,
    printed_spread_interval,
    read_table,
    runs_for_row,
    table_row_values,
    variant_text,
    verdict,
)

PROJECT_ROOT = CONF_DIR.parent
REFERENCE_TABLE = PROJECT_ROOT / "results" / "reference" / "paper_tables.csv"
CURVES_DIR = PROJECT_ROOT / "results" / "reference" / "drqv2_curves"


def experiment_tables() -> dict[str, list[dict]]:
    """experiment name -> its table rows ({task, algo, metric, paper: {...}})."""
    tables = {}
    for path in sorted((CONF_DIR / "experiment").glob("*.yaml")):
        cfg = OmegaConf.load(path)
        if "table" in cfg:
            tables[cfg.get("name", path.stem)] = OmegaConf.to_container(cfg.table)
    return tables


def experiment_config(name: str):
    for path in sorted((CONF_DIR / "experiment").glob("*.yaml")):
        cfg = OmegaConf.load(path)
        if cfg.get("name", path.stem) == name:
            return cfg
    return OmegaConf.create({})


def experiment_sweeps(name: str) -> list[dict]:
    """The sweeps an experiment runs: its `sweeps:` list (each a Hydra sweep of its own, since one
    Hydra sweep is a cartesian product), or [] for the one sweep of its `hydra.sweeper.params`."""
    cfg = experiment_config(name)
    return OmegaConf.to_container(cfg.sweeps) if cfg.get("sweeps") else []


def experiment_table_files(name: str) -> dict[str, list[str]]:
    """Extra table files an experiment writes, one per paper table
    (`table_files: {wbm_tab4: [IV]}`): each holds the rows whose reference is in those paper
    tables (a row without a reference names its table in `in_table`)."""
    cfg = experiment_config(name)
    return OmegaConf.to_container(cfg.table_files) if cfg.get("table_files") else {}


def paper_table_of(row: dict) -> str | None:
    return (row.get("paper") or {}).get("table") or row.get("in_table")


def official_curve(dmc_task: str) -> pd.DataFrame | None:
    """The official DrQ-v2 runs of one DMC task (`cartpole_balance`): seed, frame,
    episode_reward."""
    path = CURVES_DIR / f"dmc_{dmc_task}.csv"
    return pd.read_csv(path)[["seed", "frame", "episode_reward"]] if path.exists() else None


def curve_at(ref: dict) -> pd.Series:
    curve = official_curve(ref["task"])
    if curve is None:
        raise KeyError(f"no official curve for {ref['task']!r} in {CURVES_DIR}")
    at = curve[curve.frame == int(ref["frame"])].episode_reward
    if at.empty:
        raise KeyError(f"the official {ref['task']} curve has no point at frame {ref['frame']}")
    return at


def load_paper_table() -> pd.DataFrame:
    return pd.read_csv(REFERENCE_TABLE)


@dataclass(frozen=True)
class Reference:
    value: float
    source: str
    interval: tuple[float, float] | None   # the 95% CI of the reference's mean (or a printed +-)
    interval_kind: str                     # how the interval reads in a table
    frames: int | None                     # the paper's budget in simulator steps, if it says
    protocol: str                          # "final evaluation" | "training average" | ...


_PAPER_ROWS: dict[int, tuple[pd.DataFrame, dict]] = {}


def _paper_rows(table: pd.DataFrame) -> dict:
    """(source, table, method, task, metric) -> the first such row of a paper table, indexed once
    per table (a leaderboard looks up a thousand rows; filtering the frame for each was ~10% of
    its time). The table is held beside its index, so its id is not reused."""
    if id(table) not in _PAPER_ROWS:
        keys = zip(table.source, table.table.astype(str), table.method, table.task, table.metric)
        index = {}
        for key, (_, row) in zip(keys, table.iterrows()):
            index.setdefault(key, row)
        _PAPER_ROWS[id(table)] = (table, index)
    return _PAPER_ROWS[id(table)][1]


def reference(ref: dict | None, table: pd.DataFrame) -> Reference | None:
    if not ref:
        return None
    if ref.get("source") == "drqv2_curves":
        at, frame = curve_at(ref), int(ref["frame"])
        # the reference is the mean of the official seeds: its interval is that mean's CI,
        # not the seeds' min-max (one lucky or unlucky seed would widen it)
        return Reference(float(at.mean()), f"DrQ-v2 official, {len(at)} seeds at {frame} frames",
                         estimate(at.to_numpy()).mean_ci, f"95% CI of the mean of {len(at)} seeds",
                         frame, f"evaluation at {frame} frames")
    row = _paper_rows(table).get((ref["source"], str(ref["table"]), ref["method"], ref["task"],
                                  ref["metric"]))
    if row is None:
        raise KeyError(f"no paper value for {ref} in {REFERENCE_TABLE}")
    pm = float(row.pm) if pd.notna(row.pm) else 0.0
    interval, kind = (printed_spread_interval(float(row.value), pm, row.get("pm_kind"),
                                              row.get("pm_n")) if pm > 0 else (None, ""))
    return Reference(float(row.value), f"{ref['source']} Tab. {ref['table']} ({ref['method']})",
                     interval, kind, int(row.env_steps) if pd.notna(row.env_steps) else None,
                     str(row.protocol))


def reach_text(spec: dict) -> str:
    return str(CONVERGED) if spec["reach"] == "converged" else str(spec["reach"])


def our_protocol(spec: dict) -> str:
    if "reach" in spec:
        return f"first evaluation at {spec['metric']} >= {reach_text(spec)}"
    if spec.get("from") == "train":
        return "training average"
    return f"evaluation at {int(spec['frame'])} frames" if "frame" in spec else "final evaluation"


# the columns of a compared row: every table file and the leaderboard
TABLE_COLUMNS = ["task", "algo", "label", "variant", "metric", "protocol", "goal", "n_seeds",
                 "n_failed", "arrival", "iqm", "ci_low", "ci_high", "mean", "mean_ci_low",
                 "mean_ci_high", "env_steps", "frames", "paper_value", "paper_low", "paper_high",
                 "paper_interval", "paper_source", "paper_protocol", "paper_frames",
                 "budget_fraction", "verdict", "note"]


def runs_of(runs: pd.DataFrame, experiment: str, spec: dict) -> pd.DataFrame:
    """The runs a row of `experiment`'s table is made of: its own experiment's, or those of the
    experiment the row names (`experiment: psl_tab_c2`), so that a figure can set its runs
    beside another experiment's without running them twice."""
    return runs[runs.experiment == spec.get("experiment", experiment)]


def compare(runs: pd.DataFrame, spec: dict, table: pd.DataFrame) -> dict:
    """One row of a `table:` (its task, algo, metric and paper reference) over the runs of its
    experiment: ours (IQM, 95% CI, mean, n seeds, arrival, budget), the paper's, the verdict.
    Every table file, the leaderboard and the bars in the plots are made of these rows."""
    mine = one_variant(runs_for_row(runs, spec), spec)
    values = table_row_values(mine, spec)
    ref = reference(spec.get("paper"), table)
    protocol = our_protocol(spec)
    # a declared mismatch (`comparable: false`, with a `note`) or two different protocols
    comparable = spec.get("comparable", True) and (ref is None or ref.protocol == protocol)
    ran = mine[mine.status.isin(["completed", "interrupted"])]
    frames = int(ran.frames.mean()) if len(ran) else None
    base_metric = spec["metric"].split("@")[0]   # `time_to_goal@g5_0` has time_to_goal's goal
    goal = mine.metric_goals.iloc[0].get(base_metric, "max") if len(mine) else "max"
    metric = spec["metric"]
    if "reach" in spec:   # how long it took to get there: fewer is better
        goal, metric = "min", f"{spec.get('x', 'env_steps')} to {metric} >= {reach_text(spec)}"
    est = estimate(values) if values else None
    row = {"task": spec["task"], "algo": spec["algo"], "label": spec.get("label", spec["algo"]),
           # a row naming its variant by overrides shows the variant its runs have
           "variant": (mine.variant.iloc[0] if len(mine) and isinstance(spec.get("variant"), dict)
                       else variant_text(spec.get("variant", ""))),
           "metric": metric, "protocol": protocol,
           "goal": goal, "n_seeds": len(values),
           "n_failed": int(mine.status.isin(["failed", "diverged"]).sum()),
           "arrival": arrival(mine, spec),
           "iqm": est.iqm if est else None, "mean": est.mean if est else None,
           "ci_low": est.iqm_ci[0] if est else None, "ci_high": est.iqm_ci[1] if est else None,
           "mean_ci_low": est.mean_ci[0] if est else None,
           "mean_ci_high": est.mean_ci[1] if est else None,
           "env_steps": int(ran.env_steps.mean()) if len(ran) else None, "frames": frames,
           "paper_value": ref.value if ref else None,
           "paper_low": ref.interval[0] if ref and ref.interval else None,
           "paper_high": ref.interval[1] if ref and ref.interval else None,
           "paper_interval": ref.interval_kind if ref and ref.interval else "",
           "paper_source": ref.source if ref else "",
           "paper_protocol": ref.protocol if ref else "",
           "paper_frames": ref.frames if ref else None,
           "budget_fraction": (frames / ref.frames if ref and ref.frames and frames else None),
           "verdict": verdict(goal, ref.value if ref else None, est.iqm_ci if est else None,
                              len(values), ref.interval if ref else None, comparable),
           "note": spec.get("note", "")}
    if older := left_out_before_arrival_rule(mine, spec):
        row["note"] = "; ".join(filter(None, [row["note"], (
            f"{older} of {(mine.status == 'completed').sum()} runs left out: their records "
            f"predate the arrival rule (their value averages every episode)")]))
    if spec.get("reference_only"):   # a method this suite does not run: the paper's number only
        row["verdict"], row["note"] = "reference_only", spec["reference_only"]
    elif mine.empty:   # nothing of this config ran (yet), with a paper value or without
        row["verdict"] = "not_run"
    elif not values and row["arrival"] == 0.0:
        row["note"] = row["note"] or ("no run got there" if "reach" in spec
                                      else "no episode arrived: no value to compare")
    return row


# --- PSL shortfalls --------------------------------------------------------------------------
SHORTFALL_COLUMNS = ["task", "label", "variant", "seed", "success_rate", "last_stage_held",
                     "seq_failed", "cause", "best_success", "evals_met", "evals"]


def last_stage_held(final: dict) -> float:
    """The fraction of a PSL run's final evaluation episodes whose last stage's check held
    (`stage_<k>_done` of the plan's last k); NaN for a run without stages."""
    stages = [key for key in final if key.startswith("stage_") and key.endswith("_done")]
    if not stages:
        return float("nan")
    return float(final[max(stages, key=lambda key: int(key.split("_")[1]))])


def success_history(run_dir, met_at: float) -> tuple[float, float, float]:
    """A run's best evaluation success, how many of its evaluations reached `met_at` and how many
    it had (NaN for each without a readable eval.csv with successes): a learner that got there
    and lost it is a different shortfall from one that never got there, though the final
    evaluation reads alike."""
    table = read_table(Path(run_dir) / "eval.csv")
    success = (table.success_rate.dropna() if table is not None and "success_rate" in table
               else pd.Series(dtype=float))
    if success.empty:
        return float("nan"), float("nan"), float("nan")
    return float(success.max()), float((success >= met_at).sum()), float(len(success))


def check_ends_episodes(run_dir) -> bool:
    """Whether the last stage's check ended a PSL run's episodes where it held (its config's
    `psl.end_at_last_stage` and not `psl.last_stage_until_success`; with either set the stage
    ran on past a check that held without the task's success). The env's defaults where the
    record has no config."""
    path = Path(run_dir) / "config.yaml"
    record = OmegaConf.load(path) if path.is_file() else {}
    psl = (record.get("task") or {}).get("psl") or {}
    return (bool(psl.get("end_at_last_stage", True))
            and not bool(psl.get("last_stage_until_success", False)))


def shortfall_cause(final: dict, met_at: float, check_ends: bool = True) -> str:
    """Why a PSL run's final evaluation fell short of `met_at` success, from its own episode
    metrics (Sequencing, termination check or learning): `met` where it did not; else
    `Sequencing` where the module failed in an episode; else `termination check` where the last
    stage's check from vision held in more episodes than the task's own success did and
    (`check_ends`) each of those episodes ended there, as a failure; else `learning`."""
    success = float(final.get("success_rate", float("nan")))
    if success >= met_at:
        return "met"
    if float(final.get("seq_failed", 0.0)) > 0:
        return "Sequencing"
    if check_ends and last_stage_held(final) > success:
        return "termination check"
    return "learning"


def shortfalls(runs: pd.DataFrame, experiment: str, specs: list[dict],
               met_at: float) -> pd.DataFrame:
    """One row per completed PSL run behind the experiment's final success rows: its success, how
    often its last stage's check held, its Sequencing failures, `shortfall_cause` and its
    evaluations' history (`success_history`). Only rows labelled PSL: E2E runs (no stages) and
    the SayCan-style skills (nothing learned) are not PSL's shortfalls."""
    rows, seen = [], set()
    for spec in specs:
        label = str(spec.get("label") or "")
        if spec["metric"] != "success_rate" or "reach" in spec or not label.startswith("PSL"):
            continue
        mine = runs_for_row(runs_of(runs, experiment, spec), spec)
        for run in mine[mine.status == "completed"].itertuples():
            final = run.final_metrics
            if "stages_completed" not in final or run.run_dir in seen:
                continue
            seen.add(run.run_dir)
            cause = shortfall_cause(final, met_at)
            # the record's config (~0.1 s to load) only where it can change the cause
            if cause == "termination check" and not check_ends_episodes(run.run_dir):
                cause = shortfall_cause(final, met_at, check_ends=False)
            rows.append({"task": run.task, "label": label,
                         "variant": run.variant, "seed": int(run.seed),
                         "success_rate": float(final.get("success_rate", float("nan"))),
                         "last_stage_held": last_stage_held(final),
                         "seq_failed": float(final.get("seq_failed", 0.0)),
                         "cause": cause,
                         **dict(zip(("best_success", "evals_met", "evals"),
                                    success_history(run.run_dir, met_at)))})
    return pd.DataFrame(rows, columns=SHORTFALL_COLUMNS)
