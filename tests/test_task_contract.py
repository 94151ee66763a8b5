"""A new task built only through the public contract (tasks.base, tasks.register) runs under
every algorithm that can act in its spaces, at a smoke budget, and resumes exactly."""
from __future__ import annotations

import sys

import numpy as np
import pandas as pd
import pytest
import torch
from omegaconf import OmegaConf
from torchrl.data import Categorical
from torchrl.envs.utils import check_env_specs

import algos
import bench.runner
import tasks
from tasks.base import LeanStep, Task, box, vector
from tests.conftest import compose_cfg


# ---------------------------------------------------------------- the toy task: 30 lines
class Corridor(Task):
    """Walk to the corridor's last cell from a random one; an action steps left, stays or
    steps right (discrete), or moves by its rounded value (continuous)."""

    def outputs(self):
        return {"observation": vector(1), "distance": vector(),
                "state_index": Categorical(self.cfg["cells"], shape=(), dtype=torch.int64)}

    def action_space(self):
        return (Categorical(3, shape=(), dtype=torch.int64) if self.cfg["discrete"]
                else box([-1.0], [1.0]))

    def begin(self, case):
        self.ep.cell = int(self.rng.integers(self.cfg["cells"] - 1))

    def advance(self, action):
        move = int(action) - 1 if self.cfg["discrete"] else int(np.rint(action[0]))
        self.ep.cell = int(np.clip(self.ep.cell + move, 0, self.cfg["cells"] - 1))
        return 1.0 if self.status()[0] else -0.1

    def status(self):
        arrived = self.ep.cell == self.cfg["cells"] - 1
        return arrived, arrived

    def observe(self):
        last = self.cfg["cells"] - 1
        return {"observation": [self.ep.cell / last], "distance": last - self.ep.cell,
                "state_index": self.ep.cell}


OBS_MODES = ("state",)


def make(cfg, seed, evaluation=False):
    return Corridor(tasks.plain(cfg), seed, horizon=tasks.plain(cfg)["max_episode_steps"])
# ------------------------------------------------------------------------------------------


tasks.register("toy", sys.modules[__name__])
SMOKE = {"total_steps": 400, "eval_every": 200, "eval_episodes": 3, "train_log_every": 100}
# Batches and warm-ups small enough that every learner updates within the smoke budget.
SMALL = {"frames_per_batch": 100, "minibatch_size": 50, "learning_starts": 100, "batch_size": 32,
         "learning_starts_batches": 2}


def toy_cfg(discrete: bool, algo: str, **budget):
    cfg = compose_cfg(f"algo={algo}", "budget=smoke", "progress=false")
    cfg.task = OmegaConf.create({
        "family": "toy", "name": "corridor", "obs": "state", "cells": 6, "discrete": discrete,
        "max_episode_steps": 20, "metrics": ["distance"], "metric_goals": {"distance": "min"},
        "final_metric": "distance", "budgets": {"smoke": {**SMOKE, **budget}}})
    for key, value in SMALL.items():
        if key in cfg.algo:
            cfg.algo[key] = value
    return cfg


def compatible(discrete: bool) -> list[str]:
    env = make(toy_cfg(discrete, "random").task, seed=0)
    return [(discrete, name) for name in sorted(algos.ALGOS)
            if not algos.module(name).incompatibility(env.observation_spec, env.action_spec)]


PAIRS = compatible(True) + compatible(False)


def test_the_toy_task_keeps_torchrl_specs_and_reaches_many_algorithms():
    check_env_specs(make(toy_cfg(True, "random").task, seed=0))
    assert {name for _, name in PAIRS} >= {"dqn", "qlearning", "sac", "ppo", "random"}


class _Killed(RuntimeError):
    pass


@pytest.mark.parametrize("discrete,algo", PAIRS)
def test_every_compatible_algorithm_trains_and_resumes_exactly(tmp_path, monkeypatch, discrete,
                                                                algo):
    whole = bench.runner.train(toy_cfg(discrete, algo), tmp_path / "whole")
    assert whole["status"] == "completed", whole.get("error")
    assert whole["env_steps"] == SMOKE["total_steps"]
    assert whole["updates"] > 0 or algo == "random"   # the random policy never updates
    assert {"distance", "success_rate"} <= set(whole["final_metrics"])

    # Killed right after its second checkpoint (the first evaluation after step 0): the rerun
    # resumes from that checkpoint and must write what the uninterrupted run wrote.
    save, saved = bench.runner.RunRecord.save_checkpoint, []

    def save_then_die(record, state):
        save(record, state)
        saved.append(state["counters"]["env_steps"])
        if len(saved) == 2 and state["counters"]["env_steps"] < SMOKE["total_steps"]:
            raise _Killed("killed after a checkpoint")

    monkeypatch.setattr(bench.runner.RunRecord, "save_checkpoint", save_then_die)
    assert bench.runner.train(toy_cfg(discrete, algo), tmp_path / "killed")["status"] == "failed"
    monkeypatch.undo()
    resumed = bench.runner.train(toy_cfg(discrete, algo), tmp_path / "killed")
    assert resumed["status"] == "completed"
    columns = lambda run: pd.read_csv(run / "eval.csv").drop(columns=["wall_s"])
    pd.testing.assert_frame_equal(columns(tmp_path / "killed"), columns(tmp_path / "whole"))


# A short horizon, so that the side-by-side walk below crosses several resets.
LEAN_STEP_TASKS = {"toy": (), "ur10/reach": ("task.max_episode_steps=12",),
                   "kelo/navigation": ("task.max_episode_steps=15",),
                   "metaworld/assembly": ("task.horizon=10",),
                   "gym/hopper": (),   # falls within a few dozen random steps: terminated
                   "gym/half_cheetah": (),
                   "dmc/cartpole_swingup": ("task.max_episode_steps=12",),
                   "dmc/walker_walk": ("task.max_episode_steps=12",),   # three observation keys
                   "dmc/cartpole_balance:fixed": ("task.max_episode_steps=6", "task.obs=fixed")}


@pytest.mark.parametrize("name", sorted(LEAN_STEP_TASKS))
def test_the_lean_step_gives_torchrls_transition_and_carry_bit_for_bit(name):
    """LeanStep.step_and_maybe_reset (the training loop's path) against EnvBase's own, on two
    copies of one seeded env fed the same actions: every key and value of every transition and
    carry, resets included, compared once the walk is over (a step must not alter what an
    earlier one returned). The policy's keys ride along as a learner's do, one of them a
    sub-tensordict it updates in place each step (the hierarchy's levels)."""
    from tensordict import TensorDict
    from torchrl.envs import EnvBase
    cfg = (toy_cfg(True, "random").task if name == "toy"
           else compose_cfg(f"task={name.split(':')[0]}", *LEAN_STEP_TASKS[name]).task)
    ours, torchrls = tasks.make(cfg, seed=3), tasks.make(cfg, seed=3)
    assert type(ours).step_and_maybe_reset is LeanStep.step_and_maybe_reset
    torch.manual_seed(0)
    actions = [ours.action_spec.rand() for _ in range(60)]
    walks = {"ours": [ours.reset()], "torchrl": [torchrls.reset()]}
    steps = {"ours": ours.step_and_maybe_reset,
             "torchrl": lambda td: EnvBase.step_and_maybe_reset(torchrls, td)}
    for step, action in enumerate(actions):
        for side, walk in walks.items():
            carry = walk[-1]
            carry["action"], carry["policy_extra"] = action.clone(), torch.tensor([float(step)])
            carry.update({"level": TensorDict({"value": torch.tensor([float(step)])}, [])})
            walk[-1:] = steps[side](carry)   # [..., transition, carry]
    resets = 0
    for got, want in zip(walks["ours"], walks["torchrl"]):
        assert set(got.keys(True, True)) == set(want.keys(True, True))
        for key in want.keys(True, True):
            assert got[key].dtype == want[key].dtype and got[key].shape == want[key].shape
            assert torch.equal(got[key], want[key]), key
        resets += int("next" in want and want["next", "done"].any())
    assert [float(t["level", "value"]) for t in walks["ours"][:-1]] == list(range(60))
    assert resets >= 2 or name == "gym/half_cheetah"   # its episodes last 1000 steps
