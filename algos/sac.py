"""Soft Actor-Critic (Haarnoja et al. 2018, "SAC and applications") on TorchRL.

A tanh-squashed Gaussian actor, twin Q-networks with Polyak-averaged targets, and automatic
entropy tuning towards -|A|; random actions until `learning_starts`, then `updates_per_step`
gradient steps per collected frame (SB3 defaults in conf/algo/sac.yaml). CleanRL's variant
(conf/algo/sac_cleanrl.yaml) differs in three settings offered here: `q_lr` / `alpha_lr` (1e-3),
`policy_frequency` (2: the actor and temperature step twice every second Q step, after it) and
`log_std_bounds` ([-5, 2]: the log-std head squashed by tanh into them, where TorchRL's default
maps it through a biased softplus).

The networks are TorchRL's MLP; the loss is TorchRL's SACLoss (v2) and the action distribution
its TanhNormal, written out on plain tensors: on these CPUs (2 threads, batch 256, 256x256 nets)
an update took 10.5 ms through SACLoss (functional parameter swaps, vmap over TensorDicts,
distribution objects) and takes 7.8 ms here, of which ~2.8 ms are the matmuls. The arithmetic is
SACLoss's, op for op and draw for draw, so a seeded run gives the numbers it gave with SACLoss
(tests/test_sac.py holds the two side by side).
"""
from __future__ import annotations

import math

import torch
from tensordict import TensorDictBase
from tensordict.nn import NormalParamExtractor
from torchrl.data import Bounded
from torchrl.modules import MLP

from algos import Algorithm, TanhGaussian, load_optimizers, polyak
from algos.replay import TransitionReplay

STORED_KEYS = ("observation", "action", ("next", "observation"), ("next", "reward"),
               ("next", "terminated"))
TWIN = 2   # Q-networks; the target is the smaller of their estimates


VECTOR_ENVS = True  # acts on a batch of envs (num_envs > 1); replay flattens it


class BoundedLogStd(torch.nn.Module):
    """(loc, scale) with log(scale) = tanh(x) mapped onto [low, high], as CleanRL's actor."""

    def __init__(self, low: float, high: float):
        super().__init__()
        self.low, self.high = float(low), float(high)

    def forward(self, x):
        loc, log_std = x.chunk(2, -1)
        log_std = self.low + 0.5 * (self.high - self.low) * (torch.tanh(log_std) + 1.0)
        return loc, log_std.exp()


def twin_parameters(q_net: torch.nn.Module) -> dict[str, torch.nn.Parameter]:
    """TWIN copies of `q_net`'s parameters stacked on a leading dim, each redrawn uniformly between
    the min and max of the one network's init: TorchRL's SACLoss starts its Q-networks so, and
    starting them the same keeps the records made with it reproducible."""
    return {name: torch.nn.Parameter(param.detach().expand(TWIN, *param.shape).clone()
                                     .uniform_(param.min().item(), param.max().item()))
            for name, param in q_net.named_parameters()}


class SAC(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec):
        obs_dim, act_dim = observation_spec["observation"].shape[-1], action_spec.shape[-1]
        hidden = list(cfg["hidden"])
        bounds = cfg.get("log_std_bounds")
        self.policy_net = torch.nn.Sequential(
            MLP(in_features=obs_dim, out_features=2 * act_dim, num_cells=hidden,
                activation_class=torch.nn.ReLU),
            BoundedLogStd(*bounds) if bounds else NormalParamExtractor())
        # Optionally a LayerNorm (no affine) between each hidden layer of the Q-networks and its
        # ReLU, where DroQ and RLPD put theirs: it bounds how far Q can extrapolate when the
        # rewards jump (PSL's first successes: see reward_scale below).
        self.critic_layer_norm = bool(cfg.get("critic_layer_norm", False))
        self.q_net = MLP(in_features=obs_dim + act_dim, out_features=1, num_cells=hidden,
                         activation_class=torch.nn.ReLU,
                         **({"norm_class": torch.nn.LayerNorm,
                             "norm_kwargs": [{"normalized_shape": width,
                                              "elementwise_affine": False} for width in hidden]}
                            if self.critic_layer_norm else {}))
        self.q_params = twin_parameters(self.q_net)
        self.q_target = {name: param.detach().clone() for name, param in self.q_params.items()}
        self.q_layers = [name.removesuffix(".weight") for name in self.q_params
                         if name.endswith(".weight")]
        self.log_alpha = torch.nn.Parameter(torch.tensor(math.log(float(cfg["alpha_init"]))))
        self.target_entropy = -float(act_dim)
        self.gamma = float(cfg["gamma"])
        # Rewards are learnt from scaled by this (the record's returns stay the task's). Meta-World
        # pays 10 a step at success: on PSL MW-Assembly the critic's loss went from ~5 to 100-750
        # within 2k updates of the first successes (at 0.1 the grasp still came and went).
        self.reward_scale = float(cfg.get("reward_scale") or 1.0)
        self.polyak_weight = 1 - (1 - float(cfg["tau"]))   # SoftUpdate's, to the last bit
        lr = float(cfg["lr"])
        self.optimizers = {
            "actor": torch.optim.Adam(self.policy_net.parameters(), lr=lr, foreach=True),
            "qvalue": torch.optim.Adam(self.q_params.values(), lr=float(cfg.get("q_lr") or lr),
                                       foreach=True),
            "alpha": torch.optim.Adam([self.log_alpha], lr=float(cfg.get("alpha_lr") or lr),
                                      foreach=True),
        }
        self.policy_frequency = int(cfg.get("policy_frequency") or 1)
        self.replay = TransitionReplay(int(cfg["buffer_size"]), int(cfg["batch_size"]),
                                       STORED_KEYS)
        self.action_spec = action_spec
        self.tanh = TanhGaussian(action_spec)
        self.learning_starts = int(cfg["learning_starts"])
        self.updates_per_step = float(cfg["updates_per_step"])
        self.transitions, self.updates, self._update_credit = 0, 0, 0.0

    # ------------------------------------------------------------------------------ the actor
    def act(self, td, explore: bool):
        if explore and self.transitions < self.learning_starts:
            # uniform warm-up, as SB3 and CleanRL do
            td["action"] = self.action_spec.rand(td.batch_size)
            return td
        with torch.no_grad():
            loc, scale = self.policy_net(td["observation"])
            td["action"] = self.tanh.sample(loc, scale)[0] if explore else self.tanh.mode(loc)
        return td

    def twin_q(self, params: dict, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        """Both Q-networks' values, [TWIN, batch, 1]: `q_net`'s layers on stacked parameters in
        batched matmuls (what vmap over the network computes, bit for bit, at half its cost)."""
        x = torch.cat([obs, action], -1)
        for i, layer in enumerate(self.q_layers):
            x = torch.matmul(x, params[f"{layer}.weight"].transpose(-1, -2)) \
                + params[f"{layer}.bias"].unsqueeze(-2)
            if i < len(self.q_layers) - 1:
                if self.critic_layer_norm:
                    x = torch.nn.functional.layer_norm(x, x.shape[-1:])
                x = torch.relu(x)
        return x

    # ---------------------------------------------------------------------------- the learner
    def update(self, batch: TensorDictBase) -> dict[str, float]:
        self.replay.extend(batch)
        self.transitions += batch.numel()
        if self.transitions < self.learning_starts:
            return {}
        self._update_credit += self.updates_per_step * batch.numel()
        losses = None
        while self._update_credit >= 1:
            self._update_credit -= 1
            sample = self.replay.sample()
            if self.policy_frequency == 1:   # every network one step on one loss evaluation
                losses = self._step(sample, ("loss_actor", "loss_qvalue", "loss_alpha"),
                                    self.optimizers.values())
            else:                            # Q every step; actor and alpha delayed, after it
                losses = self._step(sample, ("loss_qvalue",), [self.optimizers["qvalue"]])
                if self.updates % self.policy_frequency == 0:
                    for _ in range(self.policy_frequency):
                        losses = self._step(sample, ("loss_actor", "loss_alpha"),
                                            [self.optimizers["actor"], self.optimizers["alpha"]])
            polyak(list(self.q_target.values()), list(self.q_params.values()), self.polyak_weight)
            self.updates += 1
        return {} if losses is None else {k: float(v.detach()) for k, v in losses.items()}

    def losses(self, sample) -> dict[str, torch.Tensor]:
        """SACLoss v2's terms on a sampled batch, in its order (the target's draw, then the
        actor's): each Q-network regresses on r + gamma (1 - terminated) (min target Q - alpha
        log pi) at the next state; the actor maximises min Q - alpha log pi through frozen Q
        parameters; the temperature moves log pi towards -|A|."""
        obs, action = sample["observation"], sample["action"]
        with torch.no_grad():
            alpha = self.log_alpha.exp()
            next_obs = sample["next", "observation"]
            next_action, next_log_prob = self.tanh.sample(*self.policy_net(next_obs))
            next_q = self.twin_q(self.q_target, next_obs, next_action)
            next_value = (next_q - alpha * next_log_prob.unsqueeze(-1)).min(0)[0]
            alive = (~sample["next", "terminated"]).int()
            reward = sample["next", "reward"] * self.reward_scale
            target = (reward + self.gamma * alive * next_value).squeeze(-1)
        q = self.twin_q(self.q_params, obs, action).squeeze(-1)
        loss_qvalue = torch.nn.functional.mse_loss(q, target.expand_as(q),
                                                   reduction="none").sum(0).mean()
        new_action, log_prob = self.tanh.sample(*self.policy_net(obs))
        frozen = {name: param.detach() for name, param in self.q_params.items()}
        min_q = self.twin_q(frozen, obs, new_action).min(0)[0].squeeze(-1)
        loss_actor = (alpha * log_prob - min_q).mean()
        loss_alpha = (-self.log_alpha * (log_prob.detach() + self.target_entropy)).mean()
        return {"loss_actor": loss_actor, "loss_qvalue": loss_qvalue, "loss_alpha": loss_alpha,
                "alpha": alpha, "entropy": -log_prob.detach().mean()}

    def _step(self, sample, terms, optimizers):
        """One gradient step of `optimizers` on the sum of the SAC loss `terms`."""
        losses = self.losses(sample)
        for optimizer in self.optimizers.values():
            optimizer.zero_grad()
        sum(losses[term] for term in terms).backward()
        for optimizer in optimizers:
            optimizer.step()
        return losses

    # ---------------------------------------------------------------------------------- resume
    def state_dict(self):
        return {"policy": self.policy_net.state_dict(),
                "q": {name: p.detach().clone() for name, p in self.q_params.items()},
                "q_target": {name: p.clone() for name, p in self.q_target.items()},
                "log_alpha": self.log_alpha.detach().clone(), "replay": self.replay.state_dict(),
                "optimizers": {k: o.state_dict() for k, o in self.optimizers.items()},
                "counters": (self.transitions, self.updates, self._update_credit)}

    def load_state_dict(self, state):
        if "loss" in state:
            raise ValueError("this SAC checkpoint holds a TorchRL SACLoss (written before "
                             "algos/sac.py wrote the loss out): rerun the run from its start")
        self.policy_net.load_state_dict(state["policy"])
        with torch.no_grad():
            for name, param in self.q_params.items():
                param.copy_(state["q"][name])
                self.q_target[name].copy_(state["q_target"][name])
            self.log_alpha.copy_(state["log_alpha"])
        self.replay.load_state_dict(state["replay"])
        load_optimizers(self.optimizers, state["optimizers"])
        self.transitions, self.updates, self._update_credit = state["counters"]


def incompatibility(observation_spec, action_spec):
    if "observation" not in observation_spec:
        return "it reads a flat `observation` vector, which the task does not provide"
    if (not isinstance(action_spec, Bounded)
            or action_spec.dtype not in (torch.float32, torch.float64)):
        return "it needs bounded continuous actions"
    return None


def build(cfg, observation_spec, action_spec, workdir=None):
    return SAC(cfg, observation_spec, action_spec)
