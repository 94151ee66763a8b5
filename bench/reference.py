"""Paper numbers and which of our rows they stand beside.

Values come from results/reference/paper_tables.csv (shipped with the project) and, for DrQ-v2 on
DMC, from the official per-seed learning curves in results/reference/drqv2_curves/; the pairing of
a paper row with our (task, algo, metric) is declared once, in the `table:` of each experiment
config. A curve reference (`paper: {source: drqv2_curves, task: <dmc task>, frame: N}`) stands
for the official seeds at N frames: their mean, and their min-max spread for the verdict.
"""
from __future__ import annotations

import pandas as pd
from omegaconf import OmegaConf

from bench.config import CONF_DIR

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


def _experiment(name: str):
    for path in sorted((CONF_DIR / "experiment").glob("*.yaml")):
        cfg = OmegaConf.load(path)
        if cfg.get("name", path.stem) == name:
            return cfg
    return OmegaConf.create({})


def experiment_sweeps(name: str) -> list[dict]:
    """The sweeps an experiment runs: its `sweeps:` list (each a Hydra sweep of its own, since one
    Hydra sweep is a cartesian product), or [] for the one sweep of its `hydra.sweeper.params`."""
    cfg = _experiment(name)
    return OmegaConf.to_container(cfg.sweeps) if cfg.get("sweeps") else []


def experiment_table_files(name: str) -> dict[str, list[str]]:
    """Extra table files an experiment writes, one per paper table
    (`table_files: {wbm_tab4: [IV]}`): each holds the rows whose reference is in those paper
    tables (a row without a reference names its table in `in_table`)."""
    cfg = _experiment(name)
    return OmegaConf.to_container(cfg.table_files) if cfg.get("table_files") else {}


def paper_table_of(row: dict) -> str | None:
    return (row.get("paper") or {}).get("table") or row.get("in_table")


def paper_refs() -> dict[tuple[str, str, str], dict]:
    """References by (task, algo, metric), for the leaderboard; rows of a variant are left out
    (the leaderboard sets no variant against a paper value)."""
    return {(row["task"], row["algo"], row["metric"]): row["paper"]
            for rows in experiment_tables().values() for row in rows
            if row.get("paper") and not row.get("variant")}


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


def paper_spread(ref: dict | None,
                 table: pd.DataFrame | None = None) -> tuple[float, float] | None:
    """The range a reference stands for: min and max over the official seeds for curve
    references, value ± pm for a table row that prints one; None otherwise."""
    if not ref:
        return None
    if ref.get("source") == "drqv2_curves":
        at = curve_at(ref)
        return float(at.min()), float(at.max())
    row = _table_row(ref, load_paper_table() if table is None else table)
    pm = float(row.pm) if pd.notna(row.pm) else 0.0
    return (float(row.value) - pm, float(row.value) + pm) if pm > 0 else None


def _table_row(ref: dict, table: pd.DataFrame) -> pd.Series:
    match = table[(table.source == ref["source"]) & (table.table.astype(str) == str(ref["table"]))
                  & (table.method == ref["method"]) & (table.task == ref["task"])
                  & (table.metric == ref["metric"])]
    if match.empty:
        raise KeyError(f"no paper value for {ref} in {REFERENCE_TABLE}")
    return match.iloc[0]


def paper_value(ref: dict | None, table: pd.DataFrame) -> tuple[float | None, str]:
    if not ref:
        return None, ""
    if ref.get("source") == "drqv2_curves":
        at = curve_at(ref)
        return float(at.mean()), f"DrQ-v2 official, {len(at)} seeds at {int(ref['frame'])} frames"
    source = f"{ref['source']} Tab. {ref['table']} ({ref['method']})"
    return float(_table_row(ref, table).value), source


def load_paper_table() -> pd.DataFrame:
    return pd.read_csv(REFERENCE_TABLE)


def verdict(goal: str, paper: float | None, ci: tuple[float, float],
            spread: tuple[float, float] | None = None) -> str:
    """`reproduced` if the paper value lies in our 95% CI (or, for a reference with a spread,
    seeds' min-max or a printed ±, if our CI overlaps it), else `better` or `worse` than it."""
    if paper is None:
        return "no_reference"
    low, high = ci
    if spread is not None:
        if low <= spread[1] and high >= spread[0]:
            return "reproduced"
        return "better" if (low > spread[1]) == (goal == "max") else "worse"
    if low <= paper <= high:
        return "reproduced"
    ours_above = low > paper
    return "better" if ours_above == (goal == "max") else "worse"
