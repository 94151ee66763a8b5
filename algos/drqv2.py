"""DrQ-v2 (Yarats et al. 2021, "Mastering Visual Continuous Control"), faithful to the paper's code.

A 4-layer, 32-channel conv encoder (trained by the critic only), LayerNorm+tanh trunks of 50
features, 1024-unit actor and twin critic; random-shift augmentation (pad 4); n-step returns;
truncated-normal exploration whose stddev follows a `linear(init, final, N)` schedule; uniform
random actions for the first `num_expl_steps`. The official code is fp32 on a GPU; here the
update runs channels-last, with an integer-shift augmentation that equals the official bilinear
one for integer shifts, under bf16 autocast where the hardware has bf16 kernels (`precision:
auto`, conf/algo/drqv2.yaml; the run's summary.json says which it used).

Replay (algos.replay.FrameReplay) stores each frame once, on disk: a 750k-transition PSL buffer
is 16 GB of frames, 48 GB if every stacked copy were kept.
"""
from __future__ import annotations

import contextlib
import math
import re
from pathlib import Path

import torch
from tensordict import TensorDictBase
from torch import nn
from torch.nn import functional as F
from torchrl.data import Bounded

from algos import AlgoConfigError, Algorithm, load_optimizers, native_bf16
from algos.replay import FrameReplay


def stddev_schedule(spec: str | float, step: int) -> float:
    """The official schedule strings: a constant, or `linear(init, final, duration)` in agent
    steps."""
    try:
        return float(spec)
    except ValueError:
        pass
    match = re.fullmatch(r"linear\(([^,]+),([^,]+),([^,]+)\)", str(spec).replace(" ", ""))
    if not match:
        raise ValueError(f"stddev_schedule {spec!r}: expected a number or linear(init,final,steps)")
    init, final, duration = (float(g) for g in match.groups())
    mix = min(max(step / duration, 0.0), 1.0)
    return (1.0 - mix) * init + mix * final


PRECISIONS = ("auto", "bf16", "fp32")


def check(cfg) -> None:
    """The exploration schedule is read at the first update: a typo must not wait for it."""
    try:
        stddev_schedule(cfg["stddev_schedule"], 0)
    except (ValueError, ZeroDivisionError):
        raise AlgoConfigError(f"algo.stddev_schedule must be a number or linear(init,final,steps)"
                              f", got {cfg['stddev_schedule']!r}") from None
    if cfg["precision"] not in PRECISIONS:
        raise AlgoConfigError(f"algo.precision must be one of {', '.join(PRECISIONS)}, got "
                              f"{cfg['precision']!r}")


def random_shift(images: torch.Tensor, pad: int) -> torch.Tensor:
    """Replicate-pad by `pad` and crop back at an integer offset in [-pad, pad] per image.

    The official version samples the same integer shifts through `grid_sample` (bilinear at
    pixel centres, so nothing is interpolated); slicing uint8 frames gives the same images at a
    fraction of the cost (one strided copy per image, no float grid)."""
    n, _, h, w = images.shape
    padded = F.pad(images, (pad, pad, pad, pad), mode="replicate")
    offsets = torch.randint(0, 2 * pad + 1, (n, 2)).tolist()
    shifted = torch.empty_like(images)
    for i, (dy, dx) in enumerate(offsets):
        shifted[i] = padded[i, :, dy:dy + h, dx:dx + w]
    return shifted


@contextlib.contextmanager
def single_thread(enabled: bool):
    """One image through the encoder is too small to share: with a second thread on a busy
    2-core machine acting went from 6 to 23 ms. The update keeps all threads."""
    threads = torch.get_num_threads()
    if enabled and threads > 1:
        torch.set_num_threads(1)
    try:
        yield
    finally:
        if torch.get_num_threads() != threads:
            torch.set_num_threads(threads)


@contextlib.contextmanager
def frozen(module: nn.Module):
    """The module's parameters out of the autograd graphs built inside: backward computes no
    gradients for them (the gradients through them, to their inputs, are unchanged)."""
    params = [p for p in module.parameters() if p.requires_grad]
    for p in params:
        p.requires_grad_(False)
    try:
        yield
    finally:
        for p in params:
            p.requires_grad_(True)


def orthogonal_init(module: nn.Module) -> None:
    if isinstance(module, nn.Linear):
        nn.init.orthogonal_(module.weight.data)
        module.bias.data.fill_(0.0)
    elif isinstance(module, nn.Conv2d):
        nn.init.orthogonal_(module.weight.data, nn.init.calculate_gain("relu"))
        module.bias.data.fill_(0.0)


class Encoder(nn.Module):
    def __init__(self, channels: int, image_size: int):
        super().__init__()
        self.convnet = nn.Sequential(nn.Conv2d(channels, 32, 3, stride=2), nn.ReLU(),
                                     nn.Conv2d(32, 32, 3, stride=1), nn.ReLU(),
                                     nn.Conv2d(32, 32, 3, stride=1), nn.ReLU(),
                                     nn.Conv2d(32, 32, 3, stride=1), nn.ReLU())
        side = (image_size - 3) // 2 + 1 - 6
        self.repr_dim = 32 * side * side
        self.apply(orthogonal_init)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """uint8 frames in; the official `obs / 255 - 0.5` is folded into the first conv
        (exactly: W/255 and b - 0.5 sum W), which saves two float passes over the batch."""
        dtype = torch.get_autocast_dtype(obs.device.type) if torch.is_autocast_enabled(
            obs.device.type) else torch.float32
        # the cast first, then the layout: one pass converting 9-channel uint8 frames straight to
        # channels-last took 16 ms a batch of 256, the two passes 6 ms (the same tensor)
        x = obs.to(dtype).contiguous(memory_format=torch.channels_last)
        first = self.convnet[0]
        x = F.relu(F.conv2d(x, first.weight / 255.0,
                            first.bias - 0.5 * first.weight.sum(dim=(1, 2, 3)), stride=2))
        return self.convnet[2:](x).flatten(1)


class Trunk(nn.Module):
    """Linear -> LayerNorm -> tanh to `feature_dim`. Only the (large) linear runs under autocast:
    the norm, the tanh and everything after run in fp32, since a bf16 tanh rounds to exactly 1
    beyond |x| ~ 3 and its gradient to 0, which froze a bf16 actor at a saturated action."""

    def __init__(self, repr_dim: int, feature_dim: int):
        super().__init__()
        self.linear, self.norm = nn.Linear(repr_dim, feature_dim), nn.LayerNorm(feature_dim)

    def forward(self, features):
        h = self.linear(features).float()
        with torch.autocast(h.device.type, enabled=False):
            return torch.tanh(self.norm(h))


def mlp(in_dim: int, hidden: int, out_dim: int) -> nn.Module:
    return nn.Sequential(nn.Linear(in_dim, hidden), nn.ReLU(), nn.Linear(hidden, hidden),
                         nn.ReLU(), nn.Linear(hidden, out_dim))


def fp32(module: nn.Module, *inputs):
    """Run `module` in fp32 even inside an autocast region (heads whose outputs need precision:
    Q-values of ~100 have a resolution of 0.5 in bf16)."""
    with torch.autocast(inputs[0].device.type, enabled=False):
        return module(*(x.float() for x in inputs))


class Actor(nn.Module):
    def __init__(self, repr_dim, action_dim, feature_dim, hidden):
        super().__init__()
        self.trunk = Trunk(repr_dim, feature_dim)
        self.policy = mlp(feature_dim, hidden, action_dim)
        self.apply(orthogonal_init)

    def forward(self, features) -> torch.Tensor:
        """The mean action in [-1, 1]; exploration noise of the scheduled stddev is added by
        `truncated_normal_sample`."""
        return torch.tanh(fp32(self.policy, self.trunk(features)))


class Critic(nn.Module):
    def __init__(self, repr_dim, action_dim, feature_dim, hidden):
        super().__init__()
        self.trunk = Trunk(repr_dim, feature_dim)
        self.q1 = mlp(feature_dim + action_dim, hidden, 1)
        self.q2 = mlp(feature_dim + action_dim, hidden, 1)
        self.apply(orthogonal_init)

    def forward(self, features, action):
        h = torch.cat([self.trunk(features), action.float()], dim=-1)
        return fp32(self.q1, h), fp32(self.q2, h)


def truncated_normal_sample(mu: torch.Tensor, std: float, clip: float | None) -> torch.Tensor:
    """The official `TruncatedNormal.sample(clip)`: Gaussian noise clipped to ±clip, the action
    clamped into (-1, 1) with the gradient passed straight through to the mean."""
    noise = torch.randn_like(mu) * std
    if clip is not None:
        noise = noise.clamp(-clip, clip)
    action = mu + noise
    clamped = action.clamp(-1.0 + 1e-6, 1.0 - 1e-6)
    return action - action.detach() + clamped.detach()


class DrQV2(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec, workdir: Path | None):
        self.device = torch.device("cuda" if cfg["device"] == "auto" and torch.cuda.is_available()
                                   else ("cpu" if cfg["device"] == "auto" else cfg["device"]))
        pixels = observation_spec["pixels"]
        self.frame_stack = int(cfg["frame_stack"])
        channels, image_size = pixels.shape[-3], pixels.shape[-1]
        action_dim = action_spec.shape[-1]
        self.low = action_spec.space.low.to(self.device)
        self.high = action_spec.space.high.to(self.device)

        self.encoder = Encoder(channels, image_size).to(self.device,
                                                        memory_format=torch.channels_last)
        repr_dim = self.encoder.repr_dim
        sizes = (repr_dim, action_dim, int(cfg["feature_dim"]), int(cfg["hidden_dim"]))
        self.actor, self.critic = Actor(*sizes).to(self.device), Critic(*sizes).to(self.device)
        self.critic_target = Critic(*sizes).to(self.device)
        self.critic_target.load_state_dict(self.critic.state_dict())
        self.optimizers = {name: torch.optim.Adam(net.parameters(), lr=float(cfg["lr"]))
                           for name, net in (("encoder", self.encoder), ("actor", self.actor),
                                             ("critic", self.critic))}

        precision = cfg["precision"]
        if precision == "auto":
            precision = "bf16" if native_bf16(self.device) else "fp32"
        self.autocast_dtype = {"bf16": torch.bfloat16, "fp32": None}[precision]
        self.resolved = {"precision": precision, "device": self.device.type}
        self.batch_size, self.pad = int(cfg["batch_size"]), int(cfg["augment_pad"])
        self.gamma, self.tau = float(cfg["gamma"]), float(cfg["critic_target_tau"])
        self.update_every, self.stddev_clip = (int(cfg["update_every_steps"]),
                                               float(cfg["stddev_clip"]))
        self.schedule, self.num_expl_steps = cfg["stddev_schedule"], int(cfg["num_expl_steps"])
        self.seed_steps = int(cfg["num_seed_frames"]) // int(cfg["action_repeat"])
        self.frames_per_batch = self.update_every  # one update per `update_every` agent steps

        replay_dir = (Path(workdir) if workdir else Path(cfg["replay_dir"])) / "replay"
        self.replay = FrameReplay(replay_dir, int(cfg["buffer_size"]),
                                  (channels // self.frame_stack, image_size, image_size),
                                  action_dim, self.frame_stack, int(cfg["nstep"]), self.gamma,
                                  str(cfg.get("sampling", "episodes")))
        self.steps, self.updates, self._episode_open = 0, 0, False

    # --- acting -----------------------------------------------------------------------------
    def _scale(self, action):  # policies act in [-1, 1]; the task may have other bounds
        return self.low + (action + 1.0) * 0.5 * (self.high - self.low)

    def act(self, td: TensorDictBase, explore: bool) -> TensorDictBase:
        obs = td["pixels"].to(self.device)
        batched = obs.dim() == 4
        with torch.no_grad(), self._autocast(), single_thread(self.device.type == "cpu"):
            mu = self.actor(self.encoder(obs if batched else obs[None]))
        if not explore:
            action = mu
        elif self.steps < self.num_expl_steps:
            action = torch.empty_like(mu).uniform_(-1.0, 1.0)
        else:  # acting samples without clipping the noise, as the official agent does
            action = truncated_normal_sample(mu, stddev_schedule(self.schedule, self.steps), None)
        action = self._scale(action if batched else action[0])
        td["action"] = action.to(td.device)
        return td

    def _autocast(self):
        return torch.autocast(self.device.type, dtype=self.autocast_dtype,
                              enabled=self.autocast_dtype is not None)

    # --- learning ---------------------------------------------------------------------------
    def update(self, batch: TensorDictBase) -> dict[str, float]:
        self._store(batch)
        if self.steps < self.seed_steps or not self.replay.can_sample():
            return {}
        obs, action, reward, discount, next_obs = (x.to(self.device, non_blocking=True)
                                                   for x in self.replay.sample(self.batch_size))
        metrics = self.update_networks(obs, action, reward, discount, next_obs)
        self.updates += 1
        return metrics

    def _store(self, batch: TensorDictBase):
        """Keep the newest frame of each stacked observation; -1 of `action` as in [-1, 1]."""
        channels = batch["pixels"].shape[-3] // self.frame_stack
        low, span = self.low.cpu(), (self.high - self.low).cpu()
        for transition in batch.reshape(-1).unbind(0):
            if not self._episode_open:
                self.replay.add_first(transition["pixels"][-channels:].numpy())
            next_td = transition["next"]
            unscaled = 2.0 * (transition["action"] - low) / span - 1.0
            self.replay.add(next_td["pixels"][-channels:].numpy(), unscaled.numpy(),
                            float(next_td["reward"]), 1.0 - float(next_td["terminated"]))
            self._episode_open = not bool(next_td["done"])
            if not self._episode_open:
                self.replay.end_episode()
            self.steps += 1

    def update_networks(self, obs, action, reward, discount, next_obs) -> dict[str, float]:
        std = stddev_schedule(self.schedule, self.steps)
        obs, next_obs = random_shift(obs, self.pad), random_shift(next_obs, self.pad)
        with self._autocast():
            features = self.encoder(obs)
            with torch.no_grad():
                next_features = self.encoder(next_obs)
                next_action = truncated_normal_sample(self.actor(next_features), std,
                                                      self.stddev_clip)
                target_q1, target_q2 = self.critic_target(next_features, next_action)
                target_q = reward + discount * torch.min(target_q1, target_q2)
            q1, q2 = self.critic(features, action)
        critic_loss = F.mse_loss(q1, target_q) + F.mse_loss(q2, target_q)
        self.optimizers["encoder"].zero_grad(set_to_none=True)
        self.optimizers["critic"].zero_grad(set_to_none=True)
        critic_loss.backward()
        self.optimizers["critic"].step()
        self.optimizers["encoder"].step()

        # The actor learns from detached features: the encoder is the critic's alone. The
        # critic's own gradients of this loss would be cleared unused by its next update (as in
        # the official code): frozen, they are not computed (~5% of an update).
        with self._autocast(), frozen(self.critic):
            policy_action = truncated_normal_sample(self.actor(features.detach()), std,
                                                    self.stddev_clip)
            actor_q1, actor_q2 = self.critic(features.detach(), policy_action)
        actor_loss = -torch.min(actor_q1, actor_q2).mean()
        self.optimizers["actor"].zero_grad(set_to_none=True)
        actor_loss.backward()
        self.optimizers["actor"].step()

        with torch.no_grad():
            for param, target in zip(self.critic.parameters(), self.critic_target.parameters()):
                target.lerp_(param, self.tau)
        return {"critic_loss": float(critic_loss.detach()),
                "actor_loss": float(actor_loss.detach()),
                "critic_q": float(q1.detach().mean()), "target_q": float(target_q.mean()),
                "stddev": std}

    # --- checkpointing ----------------------------------------------------------------------
    def state_dict(self):
        return {"nets": {name: getattr(self, name).state_dict()
                         for name in ("encoder", "actor", "critic", "critic_target")},
                "optimizers": {k: o.state_dict() for k, o in self.optimizers.items()},
                "replay": self.replay.state_dict(),
                "counters": (self.steps, self.updates, self._episode_open)}

    def load_state_dict(self, state):
        for name, net_state in state["nets"].items():
            getattr(self, name).load_state_dict(net_state)
        load_optimizers(self.optimizers, state["optimizers"])
        self.replay.load_state_dict(state["replay"])
        self.steps, self.updates, self._episode_open = state["counters"]


def incompatibility(observation_spec, action_spec):
    if "pixels" not in observation_spec:
        return "it learns from pixels (`pixels`, frames stacked on channels); use task.obs=fixed " \
               "or another pixel mode"
    if not isinstance(action_spec, Bounded) or not math.prod(action_spec.shape) \
            or action_spec.dtype not in (torch.float32, torch.float64):
        return "it needs bounded continuous actions"
    return None


def build(cfg, observation_spec, action_spec, workdir=None):
    return DrQV2(cfg, observation_spec, action_spec, workdir)
