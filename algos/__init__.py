"""TorchRL algorithms, one module per algorithm, behind one small interface.

A module (registered in `ALGOS`) exposes what the runner and the config check use:
    build(cfg, observation_spec, action_spec, workdir, pretrained) -> Algorithm
        specs of one env (also under vectorised collection); `workdir`: the run directory, for
        what an algorithm keeps on disk (DrQ-v2's frame replay); `pretrained`: for each role in
        PRETRAINED, a function that builds the frozen policy of a finished run (`bench.pretrained`;
        called where the level is built, so the run's random stream is the same), or {}.
    incompatibility(observation_spec, action_spec) -> str | None
        why it cannot act in these spaces (None: it can); the config check lists those that can.
    check(cfg)                  optional: reject bad settings (AlgoConfigError) before a run.
    VECTOR_ENVS = True          optional: it learns from a [num_envs, time] batch (num_envs > 1).
    PRETRAINED = {role: task}   optional: the finished runs it needs (`algo.<role>`: run folder)
                                and the task each must have trained on.
The `Algorithm` it builds: `act`, `update`, `state_dict` / `load_state_dict`, and the class
fields `frames_per_batch`, `updates`, `learns`, `resolved` (below). On-policy vs off-policy, replay,
schedules: all the algorithm's business, not the runner's.
"""
from __future__ import annotations

# torchrl's envs import mujoco, whose GL backend is fixed at that import: tasks sets the headless
# default (MUJOCO_GL=egl) first, so `import algos` before `tasks` (as conftest does) renders.
import tasks  # noqa: F401

# isort: split
import ctypes
import ctypes.util
import functools
import importlib
import math
import platform
from collections.abc import Mapping
from types import MappingProxyType

import torch
from tensordict import TensorDictBase
from torchrl.data import Categorical
from torchrl.modules.distributions.utils import safetanh_noeps

ALGOS = {"random": "algos.random_policy", "qlearning": "algos.qlearning", "dqn": "algos.dqn",
         "sac": "algos.sac", "sac_cleanrl": "algos.sac", "ppo": "algos.ppo",
         "ppo_linear": "algos.ppo", "ppo_cleanrl": "algos.ppo", "drqv2": "algos.drqv2",
         "hrl_joint": "algos.hierarchical", "hrl_pretrained": "algos.hierarchical",
         "saycan": "algos.saycan", "psl_chain": "algos.psl_chain"}


class AlgoConfigError(ValueError):
    """The algorithm is unknown or cannot act in the task's spaces."""


class Algorithm:
    """What the runner drives: act, learn from collected frames, save and restore."""

    # Transitions the runner collects between two calls to `update`, over all envs of a batch
    # (TorchRL's collector calls them frames; in run records, frames are env steps x action repeat).
    frames_per_batch: int = 1
    updates: int = 0           # learner updates so far (gradient steps, or table updates)
    learns: bool = True        # False for a scripted policy: its record is one evaluation
    # settings its config leaves to the machine ("auto"), as chosen here: the run's summary keeps
    # them, since the same config can run differently elsewhere (DrQ-v2's precision)
    resolved: Mapping[str, str] = MappingProxyType({})

    def act(self, td: TensorDictBase, explore: bool) -> TensorDictBase:
        raise NotImplementedError

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        """Learn from `batch` (transitions with a "next" sub-tensordict); returns scalars to log."""
        raise NotImplementedError

    def state_dict(self) -> dict:
        return {}

    def load_state_dict(self, state: dict) -> None:
        pass


def module(name: str):
    if name not in ALGOS:
        raise AlgoConfigError(f"unknown algo {name!r}; valid: {', '.join(sorted(ALGOS))}")
    return importlib.import_module(ALGOS[name])


def build(cfg, observation_spec, action_spec, workdir=None, pretrained=None) -> Algorithm:
    mod = module(cfg["name"])
    reason = mod.incompatibility(observation_spec, action_spec)
    if reason:
        raise AlgoConfigError(f"algo {cfg['name']} cannot run this task: {reason}")
    if hasattr(mod, "PRETRAINED"):
        return mod.build(cfg, observation_spec, action_spec, workdir=workdir,
                         pretrained=pretrained or {})
    return mod.build(cfg, observation_spec, action_spec, workdir=workdir)


def discrete_actions(action_spec) -> str | None:
    """None if actions are one integer from a finite set, else why not."""
    if isinstance(action_spec, Categorical) and action_spec.shape == torch.Size([]):
        return None
    kind = "discrete" if isinstance(action_spec, Categorical) else "continuous"
    return f"it needs one discrete action; this task's actions are {kind}, shape " \
           f"{tuple(action_spec.shape)}"


def load_optimizers(optimizers: dict, states: dict) -> None:
    """Restore each named optimizer from a checkpoint's `{name: state_dict}`."""
    for name, optimizer in optimizers.items():
        optimizer.load_state_dict(states[name])


def episodes_ended(batch: TensorDictBase) -> int:
    return int(batch["next", "done"].sum())


def native_bf16(device: torch.device) -> bool:
    """Whether bf16 has hardware kernels here: a GPU that supports it, or a CPU whose oneDNN has
    bf16 ones (AVX512-BF16 or AMX). On an AVX2-only CPU (AMD EPYC here) bf16 convolutions are
    emulated: a batch-256 update took 20.5 s in bf16 against 2.9 s in fp32 on one thread."""
    if device.type == "cuda":
        return torch.cuda.is_bf16_supported()
    try:   # the only query torch offers for it (private, hence the fallback)
        return bool(torch.ops.mkldnn._is_mkldnn_bf16_supported())
    except (AttributeError, RuntimeError):
        return False


@functools.cache
def retain_freed_memory() -> None:
    """Make this process's malloc (glibc's) keep freed memory for the next allocation, as jemalloc
    and tcmalloc do (PyTorch's CPU tuning guide recommends them for this). By default glibc maps
    blocks past its dynamic mmap threshold (at most 32 MiB) afresh and hands freed heap tops back
    to the kernel, so a learner's large tensors come back as new zero-filled pages every update: a
    DrQ-v2 update at batch 256 took ~50k page faults and 0.43-0.63 s, against ~70 and 0.39 s with
    them kept. The arithmetic is the same. Elsewhere (no glibc) it does nothing."""
    if platform.libc_ver()[0] != "glibc":
        return
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
    except OSError:
        return
    m_trim_threshold, m_mmap_threshold = -1, -3   # malloc.h
    # blocks up to 1 GiB from the heap, reused; glibc before 2.35 refuses more than 32 MiB
    if not (libc.mallopt(m_mmap_threshold, 1 << 30) or libc.mallopt(m_mmap_threshold, 32 << 20)):
        return   # a fixed trim threshold alone would pin the mmap threshold at 128 KiB: worse
    libc.mallopt(m_trim_threshold, 1 << 30)    # freed memory back to the kernel past 1 GiB only


def compiled(fn, cfg):
    """`fn`, a learner's loss evaluation, through torch.compile (inductor) when the algo's
    `compile` is set: its forward and backward become a few fused kernels in place of hundreds of
    small ops (a PPO minibatch of 64 on a 2 x 64 MLP spent ~90% of its time outside its matmuls).
    The first call compiles (~5-25 s). Fused kernels round in their own order and inductor draws
    its own random numbers, so a compiled run is seeded and repeatable but not the eager run's
    numbers: off by default, so every committed record reruns from its command."""
    return torch.compile(fn) if cfg.get("compile", False) else fn


def adam(params, cfg, **settings) -> torch.optim.Adam:
    """Adam over `params`: one foreach call per step (the per-tensor loop's numbers, bit for bit),
    or under `compile` one fused kernel (~40% of foreach's time on PPO's 12 tensors; other
    rounding, like the compiled loss)."""
    mode = {"fused": True} if cfg.get("compile", False) else {"foreach": True}
    return torch.optim.Adam(params, **settings, **mode)


def polyak(target_params: list, online_params: list, tau: float) -> None:
    """target <- (1 - tau) target + tau online, in one fused call over all parameters (TorchRL's
    SoftUpdate walks a TensorDict of them; torch's own EMA helpers use this same foreach op)."""
    with torch.no_grad():
        torch._foreach_lerp_(target_params, online_params, tau)


def safe_tanh(x: torch.Tensor) -> torch.Tensor:
    """TorchRL's safetanh_noeps (tanh kept off +-1, with tanh's gradient). Where no gradient is
    asked for (acting), its forward's two ops alone: the autograd Function around them costs
    more than they do on a single observation."""
    if x.requires_grad and torch.is_grad_enabled():
        return safetanh_noeps(x)
    limit = 1.0 - torch.finfo(x.dtype).resolution
    return x.tanh().clamp(-limit, limit)


class TanhGaussian:
    """TorchRL's TanhNormal (safe tanh, then an affine map onto the action bounds when they are
    not (-1, 1)) for drawing and scoring actions, written out on tensors: the same ops in the same
    order, so the numbers are its numbers, without its distribution objects (~0.2 ms each, more
    than a small actor network's forward pass)."""

    def __init__(self, action_spec):
        low, high = action_spec.space.low, action_spec.space.high
        self.squash = None if bool((low == -1).all() and (high == 1).all()) else \
            ((high + low) / 2, (high - low) / 2)

    def sample(self, loc: torch.Tensor, scale: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """An action drawn by reparameterisation and its log-probability (`rsample_and_log_prob`;
        even the order of the ops is its own: it fixes the order gradients are summed in)."""
        pre_tanh = loc + torch.empty_like(loc).normal_() * scale
        action = self._onto_bounds(safe_tanh(pre_tanh))
        return action, self._draw_log_prob(pre_tanh, loc, scale)

    def draw_log_prob(self, loc: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
        """The log-probability of `sample`'s draw (the same draw), without the action."""
        pre_tanh = loc + torch.empty_like(loc).normal_() * scale
        return self._draw_log_prob(pre_tanh, loc, scale)

    def _draw_log_prob(self, pre_tanh, loc, scale) -> torch.Tensor:
        return self._normal_log_prob(pre_tanh, loc, scale) - self._log_det(pre_tanh).sum(-1)

    def log_prob(self, loc: torch.Tensor, scale: torch.Tensor,
                 action: torch.Tensor) -> torch.Tensor:
        """The log-probability of a given action (`log_prob`: the bounds' map and the safe tanh
        inverted, the transforms' log-determinant subtracted, then the Normal's density). The
        action carries no gradient, so the inverse is its ops without their autograd Function."""
        squashed = action if self.squash is None else (action - self.squash[0]) / self.squash[1]
        limit = 1.0 - torch.finfo(squashed.dtype).resolution
        pre_tanh = squashed.clamp(-limit, limit).atanh()
        return (0.0 - self._log_det(pre_tanh).sum(-1)) + self._normal_log_prob(pre_tanh, loc,
                                                                               scale)

    @staticmethod
    def _normal_log_prob(x, loc, scale) -> torch.Tensor:
        """The diagonal Normal's log-density, summed over the action (torch's Normal.log_prob)."""
        return (-((x - loc) ** 2) / (2 * scale ** 2) - scale.log()
                - math.log(math.sqrt(2 * math.pi))).sum(-1)

    def _log_det(self, pre_tanh: torch.Tensor) -> torch.Tensor:
        """log |d action / d pre_tanh| per dimension: the tanh's, then the bounds' map."""
        log_det = 2.0 * (math.log(2.0) - pre_tanh - torch.nn.functional.softplus(-2.0 * pre_tanh))
        if self.squash is not None:
            log_det = log_det + self.squash[1].abs().log().expand(log_det.shape)
        return log_det

    def mode(self, loc: torch.Tensor) -> torch.Tensor:
        """The squashed mean (`deterministic_sample`)."""
        return self._onto_bounds(safe_tanh(loc))

    def _onto_bounds(self, action: torch.Tensor) -> torch.Tensor:
        return action if self.squash is None else self.squash[0] + self.squash[1] * action
