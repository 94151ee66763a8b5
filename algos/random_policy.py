"""Uniform random actions: the floor every benchmark row is read against."""
from __future__ import annotations

from algos import Algorithm

VECTOR_ENVS = True  # acts on a batch of envs (num_envs > 1)


class RandomPolicy(Algorithm):
    def __init__(self, action_spec, frames_per_batch: int):
        self.action_spec, self.frames_per_batch = action_spec, frames_per_batch

    def act(self, td, explore: bool):
        # torch's global RNG, seeded by the runner
        td["action"] = self.action_spec.rand(td.batch_size)
        return td

    def update(self, batch):
        return {}


def incompatibility(observation_spec, action_spec):
    return None


def build(cfg, observation_spec, action_spec, workdir=None):
    return RandomPolicy(action_spec, int(cfg["frames_per_batch"]))
