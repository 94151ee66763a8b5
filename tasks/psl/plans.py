"""The PSL plan data (conf/psl/plans/<family>.yaml): per suite, §E.4's SayCan skill library and,
per task, §G's description and plan, our SayCan skill plan, and each object's grounding (the
suite's internal stage target, its MuJoCo bodies, its joint).

The suites read their stage lists from here (`stages`), so the plan has one home. Imports
nothing heavy: the task modules import it at load time.
"""
from __future__ import annotations

import functools
from pathlib import Path

import yaml

PLANS_DIR = Path(__file__).resolve().parents[2] / "conf" / "psl" / "plans"


@functools.cache
def load(family: str) -> dict:
    """The family's plan data, parsed once (shared: do not mutate)."""
    with open(PLANS_DIR / f"{family}.yaml", encoding="utf-8") as f:
        return yaml.safe_load(f)


def stages(family: str, name: str) -> tuple[tuple[str, str], ...] | None:
    """The task's internal (operator, stage target) pairs in plan order, the Scene's stage names
    being f"{operator} {target}"; None for a task without data (the suite's own default then).

    The target is the plan object's `stage`; the operator is §G's, or the task's
    `stage_operators` where the suite's internal operator differs from the verbatim one.
    """
    task = (load(family).get("tasks") or {}).get(name)
    if task is None:
        return None
    operators = task.get("stage_operators") or [operator for _, operator in task["plan"]]
    if len(operators) != len(task["plan"]):
        raise ValueError(f"conf/psl/plans/{family}.yaml: task {name}'s stage_operators has "
                         f"{len(operators)} entries for a plan of {len(task['plan'])} stages")
    return tuple((str(operator), str(task["objects"][obj]["stage"]))
                 for (obj, _), operator in zip(task["plan"], operators))
