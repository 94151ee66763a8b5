"""Finished runs as frozen policies, for an algorithm that builds on them.

An algo module declares `PRETRAINED = {role: task}` (algos/__init__.py); its config names each run
it uses as `algo.<role>: <run folder>`. Here the folders are checked before a run (`check`) and
the policies loaded for it (`load`): each rebuilt by its own algo config for the task it trained
on, then restored from its checkpoint.
"""
from __future__ import annotations

from pathlib import Path

import torch
from omegaconf import OmegaConf

import algos
import tasks
from bench.record import CHECKPOINT, RunRecord


def roles(algo_cfg) -> dict[str, tuple[str, str | None]]:
    """The runs this algo config uses: role -> (run folder, the task it must have trained on, or
    None for any). A role its config gives a list of runs (`algo.stages: [run, run]`) is one role
    per run, `stages.0`, `stages.1`, ..."""
    declared = getattr(algos.module(algo_cfg["name"]), "PRETRAINED", {})
    found = {}
    for role, task in declared.items():
        value = algo_cfg.get(role)
        if OmegaConf.is_list(value) or isinstance(value, list):
            found.update({f"{role}.{i}": (run, task) for i, run in enumerate(value)})
        elif role in algo_cfg:
            found[role] = (value, task)
    return found


def check(algo_cfg, observation_spec=None, action_spec=None) -> None:
    """Reject run folders that cannot give a pretrained policy, before anything is written; given
    the task's spaces, also policies the algorithm cannot use in them (it checks as it builds)."""
    for role, (run, task) in roles(algo_cfg).items():
        needs = (f"algo.{role} must be the folder of a run" + (f" on {task}" if task else "")
                 + " (with config.yaml and a checkpoint)")
        if not run or not (Path(run) / "config.yaml").exists() or \
                not (Path(run) / CHECKPOINT).exists():
            raise algos.AlgoConfigError(f"{needs}; {run!r} is not")
        config = OmegaConf.load(Path(run) / "config.yaml")
        trained_on = f"{config.task.family}/{config.task.name}"
        if task and trained_on != task:
            raise algos.AlgoConfigError(f"{needs}; {run} is {config.algo.name} on {trained_on}")
    if observation_spec is not None and roles(algo_cfg):
        with torch.random.fork_rng():   # a trial build: not a draw of the run's random stream
            algos.build(algo_cfg, observation_spec, action_spec, pretrained=load(algo_cfg))


def load(algo_cfg) -> dict:
    """A builder per run this algo config uses, by role ({} when it uses none): called, it
    rebuilds the run's policy by its own algo config and restores its checkpoint. The algorithm
    calls it where it would build that level, so the run's random stream is drawn as if the level
    were built there (and records made before the policies were loaded here keep their numbers).
    Each builder also carries the run's `observation_spec`, `config` and `run` folder, for an
    algorithm to check that the policy will see what it was trained on."""
    builders, built = {}, {}
    for role, (run, _) in roles(algo_cfg).items():
        if str(run) in built:   # one run in several roles (a chain reusing a stage's policy)
            builders[role] = built[str(run)]
            continue
        record = RunRecord(Path(run))
        config = OmegaConf.load(record.dir / "config.yaml")
        env = tasks.make(config.task, seed=0)   # for its spaces
        spaces = (env.observation_spec, env.action_spec)
        env.close()
        state = record.load_checkpoint()["algo"]

        def build(config=config, spaces=spaces, state=state):
            policy = algos.build(config.algo, *spaces)
            policy.load_state_dict(state)
            return policy
        build.observation_spec, build.config, build.run = spaces[0], config, str(run)
        builders[role] = built[str(run)] = build
    return builders
