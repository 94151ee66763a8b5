"""DeepMind Control Suite tasks by name (`dmc/<domain>_<task>`), from state or from pixels.

Pixels follow DrQ-v2: 84x84 from camera 0 (2 for quadruped), 3 stacked frames, action repeat 2,
each a config value. Frames stay uint8 channels-first; learners scale them.
"""
from __future__ import annotations

import collections

import dm_env
import numpy as np
from dm_control import suite
from dm_control.mujoco.engine import Camera
from dm_control.rl import control
from torchrl.envs import CatTensors, DoubleToFloat, PermuteTransform
from torchrl.envs.libs.dm_control import DMControlWrapper

from tasks import TaskConfigError, plain, render
from tasks.base import (
    Resumable,
    Stacked,
    TaskInfo,
    default_info,
    mujoco_state,
    set_mujoco_state,
    state_step,
)

OBS_MODES = ("state", "fixed")


class _Wrapper(dm_env.Environment):
    """A dm_env env over another that passes through what it does not change (physics, task, ...
    for the wrappers above and TorchRL)."""

    def __init__(self, env):
        self._env = env

    def reset(self):
        return self._env.reset()

    def observation_spec(self):
        return self._env.observation_spec()

    def action_spec(self):
        return self._env.action_spec()

    def reward_spec(self):
        return self._env.reward_spec()

    def __getattr__(self, name):
        return getattr(self._env, name)


class ActionRepeat(_Wrapper):
    """Repeat each action, summing rewards, below the pixel wrapper: one frame is rendered per
    agent step, not one per simulator step (TorchRL's frame_skip sits above the renderer)."""

    def __init__(self, env, repeat: int):
        super().__init__(env)
        self._repeat = repeat

    def step(self, action):
        reward, discount = 0.0, 1.0
        for _ in range(self._repeat):
            time_step = self._env.step(action)
            reward += (time_step.reward or 0.0) * discount
            discount *= time_step.discount
            if time_step.last():
                break
        return time_step._replace(reward=reward, discount=discount)


class Pixels(_Wrapper):
    """The frames alone (`pixels`, HxWx3 uint8), as dm_control's pixels.Wrapper(pixels_only=True)
    gives them, drawn through one Camera kept for the env's life: the wrapper's physics.render
    builds a Camera, and allocates its scene, for every frame (11 of an 84x84 frame's 27 ms under
    llvmpipe). The frames are the same, pixel for pixel (tests/test_dmc)."""

    def __init__(self, env, size: int, camera_id: int, render_flag_overrides: dict):
        super().__init__(env)
        self._flags = render_flag_overrides
        self._camera = Camera(env.physics, height=size, width=size, camera_id=camera_id)
        self._spec = collections.OrderedDict(
            pixels=dm_env.specs.Array((size, size, 3), np.uint8, name="pixels"))

    def _with_frame(self, time_step):
        frame = self._camera.render(render_flag_overrides=self._flags)
        return time_step._replace(observation=collections.OrderedDict(pixels=frame))

    def reset(self):
        return self._with_frame(self._env.reset())

    def step(self, action):
        return self._with_frame(self._env.step(action))

    def observation_spec(self):
        return self._spec


class DMCWrapper(DMControlWrapper):
    """TorchRL's wrapper, also accepting the action-repeated env (it checks for dm_control types),
    and resumable mid-episode: the simulator's integration state, the task's random stream and
    the episode's step count are saved and restored."""

    def _check_kwargs(self, kwargs):
        if not isinstance(kwargs.get("env"), (ActionRepeat, Pixels)):
            raise TypeError("DMCWrapper wraps an ActionRepeat or Pixels env")

    def _control_env(self) -> control.Environment:
        env = self._env
        while not isinstance(env, control.Environment):   # below the pixel and repeat wrappers
            env = env._env
        return env

    def get_state(self) -> dict:
        env = self._control_env()
        return {"physics": mujoco_state(env.physics.model.ptr, env.physics.data.ptr),
                "random": env.task.random.get_state(), "step_count": env._step_count,
                "reset_next_step": env._reset_next_step}

    def set_state(self, state: dict) -> None:
        env = self._control_env()
        set_mujoco_state(env.physics.model.ptr, env.physics.data.ptr, state["physics"])
        env.task.random.set_state(state["random"])
        env._step_count, env._reset_next_step = state["step_count"], state["reset_next_step"]


class StateEnv(Resumable):
    """What `make` builds from state: TorchRL's wrapper under CatTensors and DoubleToFloat, with
    the training step written out. Their spec lookups and key walks cost more than cartpole's own
    step; here the same values (the observation's keys in CatTensors' sorted order, float32, the
    float32 reward, the wrapper's own reading of LAST) come from the dm_env step directly, bit
    for bit (tests/test_task_contract.py). Evaluation, resets and resume take TorchRL's path."""

    def _lean_step(self, tensordict):
        time_step = self.base_env._env.step(tensordict.get("action").numpy())
        observations, reward, terminated, truncated, _, _ = \
            self.base_env._output_transform(time_step)
        observation = np.concatenate([np.ravel(observations[key])
                                      for key in self.transform[0].in_keys])  # CatTensors' order
        return state_step(observation, reward, terminated, truncated)


TASKS = {f"{domain}_{task}": (domain, task) for domain, task in suite.ALL_TASKS}


def check(cfg) -> None:
    name = cfg["name"]
    if name not in TASKS:
        raise TaskConfigError(f"unknown DMC task {name!r}; valid: {', '.join(sorted(TASKS))}")
    if cfg["render"] not in render.PROFILES:
        raise TaskConfigError(f"unknown render profile {cfg['render']!r}; valid: "
                              f"{', '.join(render.PROFILES)}")
    for channel in ("depth", "segmentation"):
        if cfg.get(channel):
            raise TaskConfigError(f"task dmc/{name} has no {channel} channel: its camera gives RGB "
                                  f"only; valid: task.{channel}=false")
    if cfg["camera_id"] is not None:
        cameras = suite.load(*TASKS[name]).physics.model.ncam
        if not 0 <= int(cfg["camera_id"]) < cameras:
            raise TaskConfigError(f"task dmc/{name} has no camera {cfg['camera_id']}; valid: "
                                  f"{', '.join(map(str, range(cameras)))}")


def camera(cfg: dict) -> int:
    """The pixels' camera: `task.camera_id`, or DrQ-v2's choice (2 for quadruped, else 0)."""
    if cfg["camera_id"] is not None:
        return int(cfg["camera_id"])
    return 2 if TASKS[cfg["name"]][0] == "quadruped" else 0


def info(cfg: dict) -> TaskInfo:
    return default_info(cfg, OBS_MODES, has_success=False)   # DMC tasks have no success notion


def make(cfg, seed: int, evaluation: bool = False):
    cfg = plain(cfg)
    domain, task = TASKS[cfg["name"]]
    control_env = suite.load(domain, task, task_kwargs={"random": seed})
    # dm_control sets an episode's length in seconds when it builds the env and checks a step
    # count against it: setting the count makes `max_episode_steps` the length in training as in
    # evaluation (by default the suite's own: 1000 simulator steps; lqr's are unbounded)
    control_env._step_limit = float(int(cfg["max_episode_steps"]) * int(cfg["action_repeat"]))
    env = ActionRepeat(control_env, int(cfg["action_repeat"]))
    if cfg["obs"] == "fixed":
        # Model-side settings must precede the first render, which creates the GL context.
        render.apply_to_model(env.physics.model.ptr, cfg["render"], int(cfg["image_size"]))
        env = Pixels(env, int(cfg["image_size"]), camera(cfg),
                     render.render_flag_overrides(cfg["render"]))
    wrapped = DMCWrapper(env)
    if cfg["obs"] == "fixed":
        out = Stacked(wrapped, int(cfg["frame_stack"]),
                      transforms=[PermuteTransform((-1, -3, -2), in_keys=["pixels"])])  # HWC -> CHW
    else:
        state_keys = list(wrapped.observation_spec.keys())
        out = StateEnv(wrapped, [CatTensors(in_keys=state_keys, out_key="observation",
                                            del_keys=True), DoubleToFloat()])
    out.set_seed(seed)
    return out
