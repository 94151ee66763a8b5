"""The Task contract: the one way a task family becomes a TorchRL env.

A family module (`tasks/<family>.py`, registered in `tasks.FAMILIES`) exposes
    OBS_MODES                      the observation modes it builds (`task.obs`)
    make(cfg, seed, evaluation)    the env: training, or its evaluation twin (held-out episodes)
    check(cfg)                     optional: raise TaskConfigError for what it cannot build
    info(cfg) -> TaskInfo          optional: what the runner may know of the task (default below)
and the env it returns, whatever it wraps, keeps this contract:
    - specs pass TorchRL's `check_env_specs`; every step has done / terminated / truncated;
    - `success` (bool) at every step when `TaskInfo.has_success`, each of `TaskInfo.metrics`,
      `case` (int, the evaluation case) when `TaskInfo.cases`, `trace` (floats named by
      `TaskInfo.trace_columns`) when it has trace columns;
    - `get_state()` / `set_state(state)` resume it exactly mid-episode (after `set_state`, the
      next step is the one the saved env would have taken).
A hand-written task subclasses `Task` and writes its dynamics only; `Resumable` keeps a wrapped
env under TorchRL transforms resumable, `Stacked` gives any env a frame stack that resumes with it;
`VectorTask` steps copies of one as a batch.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import CatFrames, EnvBase, SerialEnv, TransformedEnv


@dataclass(frozen=True)
class TaskInfo:
    """What the runner and the records know of a task: nothing else is read from the env."""
    name: str                               # "<family>/<task>"
    metrics: tuple[str, ...]                # per-step keys whose value at episode end is a metric
    metric_goals: dict = field(default_factory=dict)   # metric -> "max" | "min"
    # metrics that only mean something for an episode that arrived (time to goal, path length):
    # averaged over the episodes whose `arrived_if` metric is 1 only, NaN when none did
    arrival_metrics: tuple[str, ...] = ()
    arrived_if: str = "success_rate"
    final_metric: str = "return_mean"
    obs_modes: tuple[str, ...] = ("state",)
    action_repeat: int = 1                  # simulator control steps per agent step
    eval_max_steps: int = 1000              # agent steps an evaluation episode may take
    has_success: bool = True                # False: success_rate is NaN (DMC, gym), not a made-up 0
    cases: tuple[str, ...] = ()             # named evaluation cases, cycled in order
    trace_columns: tuple[str, ...] = ()     # per-step positions kept from the final evaluation
    trace_every_eval: bool = False          # ... and from the first episode of every other one
    trace_step: int = 5                     # steps between two kept positions (and the last)


def default_info(cfg: dict, obs_modes, **declared) -> TaskInfo:
    """A task's info from its config's declared keys; a family adds what only it knows."""
    fields = {"name": f"{cfg['family']}/{cfg['name']}", "metrics": tuple(cfg.get("metrics") or ()),
                  "metric_goals": dict(cfg.get("metric_goals") or {}),
                  "arrival_metrics": tuple(cfg.get("arrival_metrics") or ()),
                  "arrived_if": str(cfg.get("arrived_if", "success_rate")),
                  "final_metric": str(cfg.get("final_metric", "return_mean")),
                  "obs_modes": tuple(obs_modes),
                  "action_repeat": int(cfg.get("action_repeat", 1)),
                  "trace_every_eval": cfg.get("trace_evaluations", "final") == "all",
                  "trace_step": int(cfg.get("trace_step", 5)),
                  "eval_max_steps": int(cfg.get("eval_max_episode_steps")
                                        or cfg["max_episode_steps"])}
    return TaskInfo(**{**fields, **declared})


# ----------------------------------------------------------------------------- spec shorthands
def flag(n: int = 1) -> Categorical:
    return Categorical(2, shape=(n,), dtype=torch.bool)


def vector(n: int | tuple = 1) -> Unbounded:
    return Unbounded(shape=(n,) if isinstance(n, int) else n, dtype=torch.float32)


def integer(n: int | tuple = 1) -> Unbounded:
    return Unbounded(shape=(n,) if isinstance(n, int) else n, dtype=torch.int64)


def box(low, high) -> Bounded:
    low, high = (torch.as_tensor(low, dtype=torch.float32),
                 torch.as_tensor(high, dtype=torch.float32))
    return Bounded(low, high, shape=low.shape, dtype=torch.float32)


DONE_KEYS = ("done", "terminated", "truncated")


class LeanStep:
    """TorchRL's `step`, `step_mdp` and `maybe_reset` in one pass, for the training loop's every
    step, in an env whose `_lean_step(tensordict)` returns the step's outputs whole: every output
    and done key in its spec's shape and dtype, the reward among them. A `Task`'s `_step` does,
    and so does a TransformedEnv's over such a base env. EnvBase's path checks, reshapes and
    walks keys around that; this gives the same transition and carry, key for key and bit for
    bit (tests/test_task_contract.py holds the two side by side). An episode's end takes
    TorchRL's own reset path."""

    def _lean_step(self, tensordict):
        return self._step(tensordict)

    def step_and_maybe_reset(self, tensordict):
        out = self._lean_step(tensordict)
        # step_mdp: the policy's keys and the action stay, the step's outputs but its reward come
        # in (sub-tensordicts copied, as step_mdp copies them)
        carry = {key: value.copy() if isinstance(value, TensorDictBase) else value
                 for key, value in tensordict.items() if key != "next" and key not in out}
        carry.update((key, value) for key, value in out.items() if key != "reward")
        carry = TensorDict._new_unsafe(carry, batch_size=tensordict.batch_size)
        tensordict._set_str("next", out, validated=True, inplace=False, non_blocking=False)
        if out._get_str("done", None).any():
            carry = self.maybe_reset(carry)
        return tensordict, carry


def state_step(observation, reward: float, terminated: bool, truncated: bool) -> TensorDict:
    """A wrapped simulator's step as its TorchRL wrapper and DoubleToFloat give it: a float32
    observation vector and reward, and the three done flags (done = terminated or truncated)."""
    done, terminated, truncated = torch.tensor(
        [terminated or truncated, terminated, truncated]).split(1)
    return TensorDict._new_unsafe({
        "observation": torch.as_tensor(observation).to(torch.float32),
        "reward": torch.tensor([reward], dtype=torch.float32),
        "done": done, "terminated": terminated, "truncated": truncated},
        batch_size=torch.Size([]))


class Task(LeanStep, EnvBase):
    """A hand-written task as a TorchRL env. The base owns the episode clock, the horizon, action
    repeat, done / terminated / truncated, seeding, the evaluation cases and resume; a subclass
    writes its dynamics:

        outputs() -> {key: spec}      what each step reports (observations, metrics, flags)
        action_space() -> spec
        begin(case)                   start an episode: `case` is the evaluation case's value, or
                                      None (draw it from `self.rng`)
        advance(action) -> float      one control step (PSL's: psl.control_steps); its reward
        status() -> (success, terminated)   after each advance
        observe() -> {key: value}     every output's value now (numpy or Python scalars)
        sim_state() / restore_sim(s)  what lives outside `self.ep` (the simulator), for resume
        truncated() -> bool           optional: cut short now (default: at the horizon)

    Everything an episode keeps goes in `self.ep` (a plain namespace: attribute writes on an
    nn.Module cost ~20 us, a third of a fast task's step) and is saved with it. `trace()` gives
    the positions of `TaskInfo.trace_columns` when the task has them.
    """

    def __init__(self, cfg: dict, seed: int, *, horizon: int, action_repeat: int = 1,
                 cases: list | None = None, trace_columns: tuple[str, ...] = ()):
        super().__init__(batch_size=torch.Size([]))
        self.cfg, self.horizon, self.action_repeat = cfg, int(horizon), int(action_repeat)
        self.cases = list(cases or [])        # values cycled by reset, in order
        self.trace_columns = tuple(trace_columns)
        self.ep = SimpleNamespace(t=0, success=False, case=0)
        outputs = {"success": flag(), **self.outputs()}
        if self.cases:
            outputs["case"] = integer()
        if self.trace_columns:
            outputs["trace"] = vector(len(self.trace_columns))
        self.observation_spec = Composite(**outputs)
        self.action_spec = self.action_space()
        self.reward_spec = vector()
        self.done_spec = Composite(**{key: flag() for key in DONE_KEYS})
        # Each step fills one numpy buffer per dtype and splits it into per-key views: a tensor
        # per key (and a TensorDict built from them) would cost more than a fast task's physics.
        outputs.update(reward=vector(), **{key: flag() for key in DONE_KEYS})
        groups = {}
        for key, spec in outputs.items():
            groups.setdefault(spec.dtype, []).append((key, tuple(spec.shape)))
        self._layout = []
        for dtype, keys in groups.items():
            sizes = [int(np.prod(shape, dtype=np.int64)) for _, shape in keys]
            bounds = np.cumsum([0, *sizes]).tolist()
            self._layout.append((torch.empty((), dtype=dtype).numpy().dtype, sizes,
                                 [(key, torch.Size(shape), bounds[i], bounds[i + 1])
                                  for i, (key, shape) in enumerate(keys)]))
        self._set_seed(seed)

    # ------------------------------------------------------------------ what subclasses provide
    def outputs(self) -> dict:
        raise NotImplementedError

    def action_space(self):
        raise NotImplementedError

    def begin(self, case) -> None:
        raise NotImplementedError

    def advance(self, action: np.ndarray) -> float:
        raise NotImplementedError

    def status(self) -> tuple[bool, bool]:
        raise NotImplementedError

    def observe(self) -> dict:
        raise NotImplementedError

    def trace(self) -> np.ndarray:
        raise NotImplementedError

    def truncated(self) -> bool:
        """The episode is cut short now (checked after each control step and at reset): at the
        horizon; a task with limits of its own (PSL's stage horizon) overrides it."""
        return self.ep.t >= self.horizon

    def sim_state(self):
        return None

    def restore_sim(self, state) -> None:
        pass

    # ----------------------------------------------------------------------------- TorchRL API
    def _set_seed(self, seed):
        self.rng = np.random.default_rng(seed)
        self.cursor = 0   # re-seeding replays the same cases from the first
        return seed

    def _reset(self, tensordict=None, **kwargs):
        case = self.cursor % len(self.cases) if self.cases else 0
        self.cursor += 1
        self.ep = SimpleNamespace(t=0, success=False, case=case)
        self.begin(self.cases[case] if self.cases else None)
        return self._pack(None, terminated=False)

    def _step(self, tensordict):
        action = tensordict["action"].numpy()
        reward, terminated = 0.0, False
        for _ in range(self.action_repeat):
            reward += self.advance(action)
            self.ep.t += 1
            self.ep.success, terminated = self.status()
            if terminated or self.truncated():
                break
        return self._pack(reward, terminated)

    def _pack(self, reward, terminated: bool) -> TensorDict:
        ep = self.ep
        truncated = not terminated and self.truncated()
        values = self.observe()
        values.update(success=ep.success, case=ep.case, done=terminated or truncated,
                      terminated=terminated, truncated=truncated, reward=reward or 0.0)
        if self.trace_columns:
            values["trace"] = self.trace()
        out = {}
        for np_dtype, sizes, keys in self._layout:
            buffer = np.empty(sum(sizes), np_dtype)
            for key, _, start, stop in keys:   # observe() gives every output
                buffer[start:stop] = np.ravel(values[key])
            for (key, shape, _, _), piece in zip(keys, torch.from_numpy(buffer).split(sizes)):
                out[key] = piece if piece.shape == shape else piece.view(shape)
        if reward is None:   # a reset reports no reward
            del out["reward"]
        # every value is a fresh CPU tensor of the spec's shape: nothing for TensorDict to check
        return TensorDict._new_unsafe(out, batch_size=torch.Size([]))

    # --------------------------------------------------------------------------------- resume
    def get_state(self) -> dict:
        return {"rng": self.rng.bit_generator.state, "cursor": self.cursor,
                "episode": copy.deepcopy(vars(self.ep)), "sim": copy.deepcopy(self.sim_state())}

    def set_state(self, state: dict) -> None:
        self.rng.bit_generator.state = state["rng"]
        self.cursor = state["cursor"]
        self.ep = SimpleNamespace(**copy.deepcopy(state["episode"]))
        self.restore_sim(copy.deepcopy(state["sim"]))


# ------------------------------------------------------------------------- MuJoCo snapshots
def mujoco_state(model, data) -> np.ndarray:
    """The full integration state (what mj_step reads): qpos, qvel, act, warm start, time, ..."""
    import mujoco
    kind = mujoco.mjtState.mjSTATE_INTEGRATION
    state = np.empty(mujoco.mj_stateSize(model, kind))
    mujoco.mj_getState(model, data, state, kind)
    return state


def set_mujoco_state(model, data, state: np.ndarray) -> None:
    import mujoco
    kind = mujoco.mjtState.mjSTATE_INTEGRATION
    mujoco.mj_setState(model, data, state, kind)
    mujoco.mj_forward(model, data)   # positions, contacts, ... for what reads them before a step
    # mj_forward leaves its own qacc as the solver's warm start: put the saved one back, or the
    # next contact solve starts elsewhere and the run drifts (1e-16 at once, visible in float32
    # observations some 40 steps later: tests/test_gym.py).
    mujoco.mj_setState(model, data, state, kind)


# --------------------------------------------------------------------------------- wrappers
class Resumable(LeanStep, TransformedEnv):
    """An env under TorchRL transforms, resumable mid-episode: the transforms' own state (a frame
    stack's buffer) is saved beside the base env's. A plain TransformedEnv cannot be: EnvBase's
    own `set_state` shadows the base env's. Attributes the transforms lack are the base env's."""

    def __init__(self, env, transforms=()):
        super().__init__(env)
        for transform in transforms:
            self.append_transform(transform)

    def get_state(self) -> dict:
        return {"env": self.base_env.get_state(),
                "transform": {k: v.clone() for k, v in self.transform.state_dict().items()}}

    def set_state(self, state: dict) -> None:
        self.reset()  # sizes the transforms' buffers; everything reset touched is overwritten below
        self.base_env.set_state(state["env"])
        self.transform.load_state_dict(state["transform"])

    def __getattr__(self, name):
        try:
            return super().__getattr__(name)
        except AttributeError:
            return getattr(self.base_env, name)


class Stacked(Resumable):
    """An env with a frame stack (TorchRL's CatFrames, after `transforms`) that resumes with it."""

    def __init__(self, env, frames: int, key: str = "pixels", transforms=()):
        super().__init__(env, [*transforms, CatFrames(N=int(frames), dim=-3, in_keys=[key])])


class VectorTask(SerialEnv):
    """`n` copies of one task stepped as a batch (seeds seed..seed+n-1), resumable: each copy's
    state is saved and restored."""

    def get_state(self) -> dict:
        return {"envs": [env.get_state() for env in self._envs]}

    def set_state(self, state: dict) -> None:
        self.reset()  # starts the copies and sizes the shared buffers
        for env, saved in zip(self._envs, state["envs"]):
            env.set_state(saved)
