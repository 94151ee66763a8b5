"""Paper numbers and which of our rows they stand beside.

Values come from results/reference/paper_tables.csv (shipped with the project); the pairing of a
paper row with our (task, algo, metric) is declared once, in the `table:` of each experiment config.
"""
from __future__ import annotations

import pandas as pd
from omegaconf import OmegaConf

from bench.config import CONF_DIR

PROJECT_ROOT = CONF_DIR.parent
REFERENCE_TABLE = PROJECT_ROOT / "results" / "reference" / "paper_tables.csv"


def experiment_tables() -> dict[str, list[dict]]:
    """experiment name -> its table rows ({task, algo, metric, paper: {...}})."""
    tables = {}
    for path in sorted((CONF_DIR / "experiment").glob("*.yaml")):
        cfg = OmegaConf.load(path)
        if "table" in cfg:
            tables[cfg.get("name", path.stem)] = OmegaConf.to_container(cfg.table)
    return tables


def paper_refs() -> dict[tuple[str, str, str], dict]:
    return {(row["task"], row["algo"], row["metric"]): row["paper"]
            for rows in experiment_tables().values() for row in rows if row.get("paper")}


def paper_value(ref: dict | None, table: pd.DataFrame) -> tuple[float | None, str]:
    if not ref:
        return None, ""
    match = table[(table.source == ref["source"]) & (table.table.astype(str) == str(ref["table"]))
                  & (table.method == ref["method"]) & (table.task == ref["task"])
                  & (table.metric == ref["metric"])]
    if match.empty:
        raise KeyError(f"no paper value for {ref} in {REFERENCE_TABLE}")
    return float(match.value.iloc[0]), f"{ref['source']} Tab. {ref['table']} ({ref['method']})"


def load_paper_table() -> pd.DataFrame:
    return pd.read_csv(REFERENCE_TABLE)


def verdict(goal: str, paper: float | None, ci: tuple[float, float]) -> str:
    """`reproduced` if the paper value lies in our 95% CI, else `better` or `worse` than it."""
    if paper is None:
        return "no_reference"
    low, high = ci
    if low <= paper <= high:
        return "reproduced"
    ours_above = low > paper
    return "better" if ours_above == (goal == "max") else "worse"
