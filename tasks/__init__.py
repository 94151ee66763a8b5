"""Task adapters. `make(task_cfg, seed)` returns a TorchRL env; one module per task family.

A family module exposes `make(task_cfg, seed, evaluation) -> EnvBase` and `OBS_MODES`. Families
are imported lazily so that using one simulator never imports the others.
"""
from __future__ import annotations

import importlib
import os

# Headless rendering through Mesa, for every family: must be set before mujoco is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")

FAMILIES = {"ur10": "tasks.ur10", "dmc": "tasks.dmc", "gym": "tasks.gym", "kelo": "tasks.kelo_fr3",
            "robosuite": "tasks.robosuite", "metaworld": "tasks.metaworld", "kitchen": "tasks.kitchen",
            "obstructed": "tasks.obstructed"}


class TaskConfigError(ValueError):
    """A task config that cannot be built (unknown family, unsupported obs mode, ...)."""


def plain(cfg) -> dict:
    """A task config as a plain dict (adapters read it per step; OmegaConf lookups are slow)."""
    from omegaconf import DictConfig, OmegaConf
    return OmegaConf.to_container(cfg, resolve=True) if isinstance(cfg, DictConfig) else dict(cfg)


def family_module(family: str):
    if family not in FAMILIES:
        raise TaskConfigError(f"unknown task family {family!r}; valid: {', '.join(sorted(FAMILIES))}")
    return importlib.import_module(FAMILIES[family])


def check(task_cfg) -> None:
    """Reject what the family cannot build, before anything is written."""
    module = family_module(task_cfg["family"])
    if task_cfg["obs"] not in module.OBS_MODES:
        raise TaskConfigError(
            f"task {task_cfg['family']}/{task_cfg['name']} has no obs mode {task_cfg['obs']!r}; "
            f"valid: {', '.join(module.OBS_MODES)}")
    if hasattr(module, "check"):
        module.check(task_cfg)


def make(task_cfg, seed: int, evaluation: bool = False):
    """The env for one run (training) or its evaluation twin (held-out episodes, own seed)."""
    check(task_cfg)
    return family_module(task_cfg["family"]).make(task_cfg, seed=seed, evaluation=evaluation)
