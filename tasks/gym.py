"""Gymnasium MuJoCo tasks (`gym/<name>`, e.g. gym/half_cheetah -> HalfCheetah-v5), from state.

These are the standard continuous-control benchmarks that Stable-Baselines3 and CleanRL publish
curves for, so SAC and PPO can be checked against them before they are used on the robot tasks.
The episode limit is gymnasium's own (TimeLimit, 1000 steps), reported as truncation.
"""
from __future__ import annotations

import gymnasium
from torchrl.envs import DoubleToFloat, GymWrapper

from tasks import TaskConfigError, plain
from tasks.base import (
    Resumable,
    TaskInfo,
    default_info,
    mujoco_state,
    set_mujoco_state,
    state_step,
)

OBS_MODES = ("state",)
# What gymnasium.make's wrappers keep of an episode: TimeLimit's clock, OrderEnforcing's flag
# (PassiveEnvChecker's flags only decide whether a step is checked, never what it returns).
WRAPPER_EPISODE_ATTRS = ("_elapsed_steps", "_has_reset")


class GymTask(GymWrapper):
    """TorchRL's gymnasium wrapper, resumable mid-episode: the simulator's integration state, the
    env's random stream (reset noise) and the wrappers' episode state are saved and restored.
    TorchRL's wrapper itself keeps nothing of an episode."""

    def get_state(self) -> dict:
        sim = self._env.unwrapped
        return {"physics": mujoco_state(sim.model, sim.data),
                "random": sim.np_random.bit_generator.state,
                "wrappers": {name: self._env.get_wrapper_attr(name)
                             for name in WRAPPER_EPISODE_ATTRS if self._env.has_wrapper_attr(name)}}

    def set_state(self, state: dict) -> None:
        sim = self._env.unwrapped
        set_mujoco_state(sim.model, sim.data, state["physics"])
        sim.np_random.bit_generator.state = state["random"]
        for name, value in state["wrappers"].items():
            self._env.set_wrapper_attr(name, value)


class GymEnv(Resumable):
    """What `make` builds: TorchRL's gymnasium wrapper under DoubleToFloat, with the training
    step written out. Their spec lookups and conversions cost ~3x HalfCheetah's own step; here
    the same values (float32 observation, float32 reward, done = terminated | truncated) come
    from the gymnasium env directly, bit for bit (tests/test_task_contract.py). Evaluation,
    resets and resume take TorchRL's path."""

    def _lean_step(self, tensordict):
        action = tensordict.get("action").numpy()
        obs, reward, terminated, truncated, _ = self.base_env._env.step(action)
        return state_step(obs, reward, bool(terminated), bool(truncated))


def mujoco_env_ids() -> list[str]:
    return sorted(env_id for env_id, spec in gymnasium.registry.items()
                  if isinstance(spec.entry_point, str)
                  and spec.entry_point.startswith("gymnasium.envs.mujoco"))


def check(cfg) -> None:
    if cfg["env_id"] not in gymnasium.registry:
        raise TaskConfigError(f"unknown gymnasium env {cfg['env_id']!r}; valid MuJoCo ids: "
                              f"{', '.join(mujoco_env_ids())}")


def info(cfg: dict) -> TaskInfo:
    return default_info(cfg, OBS_MODES, has_success=False)   # locomotion has no success notion


def make(cfg, seed: int, evaluation: bool = False):
    env = GymEnv(GymTask(gymnasium.make(plain(cfg)["env_id"])), [DoubleToFloat()])
    env.set_seed(seed)
    return env
