"""Task adapters: one module per task family, behind the contract in `tasks.base`.

`make(task_cfg, seed)` returns a TorchRL env, `info(task_cfg)` what the runner may know of the
task (`tasks.base.TaskInfo`). Families are imported lazily so that using one simulator never
imports the others.
"""
from __future__ import annotations

import importlib
import os
import sys

# Headless rendering through Mesa, for every family: must be set before mujoco is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")
# mujoco refuses any other value with a traceback from deep in its import (these are the values
# its gl_context accepts on Linux); bad input is one line and exit 2, before anything imports it.
_GL_BACKENDS = ("egl", "osmesa", "glx", "glfw", "", "disable", "disabled", "off", "false", "0",
                "enable", "enabled", "on", "true", "1")
if os.environ["MUJOCO_GL"].lower().strip() not in _GL_BACKENDS:
    print(f"error: MUJOCO_GL={os.environ['MUJOCO_GL']} is not a rendering backend; valid: egl "
          "(headless, the default when unset), osmesa (software), glx or glfw (a display)",
          file=sys.stderr)
    raise SystemExit(2)

FAMILIES = {"ur10": "tasks.ur10", "dmc": "tasks.dmc", "gym": "tasks.gym", "kelo": "tasks.kelo_fr3",
            "robosuite": "tasks.robosuite", "metaworld": "tasks.metaworld",
            "kitchen": "tasks.kitchen", "obstructed": "tasks.obstructed"}


class TaskConfigError(ValueError):
    """A task config that cannot be built (unknown family, unsupported obs mode, ...)."""


def plain(cfg) -> dict:
    """A task config as a plain dict (adapters read it per step; OmegaConf lookups are slow)."""
    from omegaconf import DictConfig, OmegaConf
    return OmegaConf.to_container(cfg, resolve=True) if isinstance(cfg, DictConfig) else dict(cfg)


def register(family: str, module) -> None:
    """Add a task family: `module` (a module or its dotted name) keeps the contract in
    `tasks.base`. The project's own families are listed in FAMILIES; a user's (or a test's) task
    joins them here without editing this package."""
    FAMILIES[family] = module


def family_module(family: str):
    if family not in FAMILIES:
        raise TaskConfigError(f"unknown task family {family!r}; "
                              f"valid: {', '.join(sorted(FAMILIES))}")
    module = FAMILIES[family]
    return importlib.import_module(module) if isinstance(module, str) else module


def check(task_cfg) -> None:
    """Reject what the family cannot build, before anything is written."""
    module = family_module(task_cfg["family"])
    if task_cfg["obs"] not in module.OBS_MODES:
        raise TaskConfigError(
            f"task {task_cfg['family']}/{task_cfg['name']} has no obs mode {task_cfg['obs']!r}; "
            f"valid: {', '.join(module.OBS_MODES)}")
    if hasattr(module, "check"):
        module.check(task_cfg)


def info(task_cfg):
    """The task's declared `TaskInfo`: its metrics and goals, evaluation cases, trace columns."""
    from tasks.base import default_info
    cfg = plain(task_cfg)
    module = family_module(cfg["family"])
    return module.info(cfg) if hasattr(module, "info") else default_info(cfg, module.OBS_MODES)


def make(task_cfg, seed: int, evaluation: bool = False, num_envs: int = 1):
    """The env for one run (training) or its evaluation twin (held-out episodes, own seed); with
    `num_envs` > 1, that many copies stepped as a batch (seeds seed..seed+num_envs-1)."""
    check(task_cfg)
    build = family_module(task_cfg["family"]).make
    if num_envs == 1:
        return build(task_cfg, seed=seed, evaluation=evaluation)
    from functools import partial

    from tasks.base import VectorTask
    return VectorTask(num_envs, [partial(build, task_cfg, seed=seed + i, evaluation=evaluation)
                                 for i in range(num_envs)])
