"""Soft Actor-Critic (Haarnoja et al. 2018, "SAC and applications") on TorchRL.

A tanh-squashed Gaussian actor, twin Q-networks with Polyak-averaged targets, and automatic
entropy tuning towards -|A|; random actions until `learning_starts`, then `updates_per_step`
gradient steps per collected frame (SB3 defaults in conf/algo/sac.yaml). CleanRL's variant
(conf/algo/sac_cleanrl.yaml) differs in three settings offered here: `q_lr` / `alpha_lr` (1e-3),
`policy_frequency` (2: the actor and temperature step twice every second Q step, after it) and
`log_std_bounds` ([-5, 2]: the log-std head squashed by tanh into them, where TorchRL's default
maps it through a biased softplus).
"""
from __future__ import annotations

import torch
from tensordict import TensorDictBase
from tensordict.nn import (
    InteractionType,
    NormalParamExtractor,
    TensorDictModule,
    set_interaction_type,
)
from torchrl.data import Bounded
from torchrl.modules import MLP, ProbabilisticActor, TanhNormal, ValueOperator
from torchrl.objectives import SACLoss, SoftUpdate

from algos import Algorithm, load_optimizers
from algos.replay import TransitionReplay

STORED_KEYS = ("observation", "action", ("next", "observation"), ("next", "reward"),
               ("next", "done"), ("next", "terminated"))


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


class SAC(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec):
        obs_dim, act_dim = observation_spec["observation"].shape[-1], action_spec.shape[-1]
        hidden = list(cfg["hidden"])
        bounds = cfg.get("log_std_bounds")
        policy_net = torch.nn.Sequential(MLP(in_features=obs_dim, out_features=2 * act_dim,
                                             num_cells=hidden, activation_class=torch.nn.ReLU),
                                         BoundedLogStd(*bounds) if bounds
                                         else NormalParamExtractor())
        self.actor = ProbabilisticActor(
            TensorDictModule(policy_net, in_keys=["observation"], out_keys=["loc", "scale"]),
            in_keys=["loc", "scale"], spec=action_spec, distribution_class=TanhNormal,
            distribution_kwargs={"low": action_spec.space.low, "high": action_spec.space.high},
            default_interaction_type=InteractionType.RANDOM)
        q_net = MLP(in_features=obs_dim + act_dim, out_features=1, num_cells=hidden,
                    activation_class=torch.nn.ReLU)
        qvalue = ValueOperator(q_net, in_keys=["observation", "action"])

        self.loss = SACLoss(self.actor, qvalue, num_qvalue_nets=2, loss_function="l2",
                            alpha_init=float(cfg["alpha_init"]), target_entropy="auto",
                            action_spec=action_spec)
        self.loss.make_value_estimator(gamma=float(cfg["gamma"]))
        self.target_update = SoftUpdate(self.loss, tau=float(cfg["tau"]))
        lr = float(cfg["lr"])
        self.optimizers = {
            "actor": torch.optim.Adam(self.loss.actor_network_params.values(True, True), lr=lr),
            "qvalue": torch.optim.Adam(self.loss.qvalue_network_params.values(True, True),
                                       lr=float(cfg.get("q_lr") or lr)),
            "alpha": torch.optim.Adam([self.loss.log_alpha],
                                      lr=float(cfg.get("alpha_lr") or lr)),
        }
        self.policy_frequency = int(cfg.get("policy_frequency") or 1)
        self.replay = TransitionReplay(int(cfg["buffer_size"]), int(cfg["batch_size"]),
                                       STORED_KEYS)
        self.action_spec = action_spec
        self.learning_starts = int(cfg["learning_starts"])
        self.updates_per_step = float(cfg["updates_per_step"])
        self.transitions, self.updates, self._update_credit = 0, 0, 0.0

    def act(self, td, explore: bool):
        if explore and self.transitions < self.learning_starts:
            # uniform warm-up, as SB3 and CleanRL do
            td["action"] = self.action_spec.rand(td.batch_size)
            return td
        mode = InteractionType.RANDOM if explore else InteractionType.DETERMINISTIC
        with torch.no_grad(), set_interaction_type(mode):
            return self.actor(td)

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        self.replay.extend(batch)
        self.transitions += batch.numel()
        if self.transitions < self.learning_starts:
            return {}
        self._update_credit += self.updates_per_step * batch.numel()
        metrics = {}
        while self._update_credit >= 1:
            self._update_credit -= 1
            batch = self.replay.sample()
            if self.policy_frequency == 1:   # every network one step on one loss evaluation
                losses = self._step(batch, ("loss_actor", "loss_qvalue", "loss_alpha"),
                                    self.optimizers.values())
            else:                            # Q every step; actor and alpha delayed, after it
                losses = self._step(batch, ("loss_qvalue",), [self.optimizers["qvalue"]])
                if self.updates % self.policy_frequency == 0:
                    for _ in range(self.policy_frequency):
                        losses = self._step(batch, ("loss_actor", "loss_alpha"),
                                            [self.optimizers["actor"], self.optimizers["alpha"]])
            self.target_update.step()
            self.updates += 1
            metrics = {k: float(losses[k].detach()) for k in
                       ("loss_actor", "loss_qvalue", "loss_alpha", "alpha", "entropy")}
        return metrics

    def _step(self, batch, terms, optimizers):
        """One gradient step of `optimizers` on the sum of the SAC loss `terms`."""
        losses = self.loss(batch)
        for optimizer in self.optimizers.values():
            optimizer.zero_grad()
        sum(losses[term] for term in terms).backward()
        for optimizer in optimizers:
            optimizer.step()
        return losses

    def state_dict(self):
        return {"loss": self.loss.state_dict(), "replay": self.replay.state_dict(),
                "optimizers": {k: o.state_dict() for k, o in self.optimizers.items()},
                "target_update": self.target_update.state_dict(),
                "counters": (self.transitions, self.updates, self._update_credit)}

    def load_state_dict(self, state):
        self.loss.load_state_dict(state["loss"])
        self.replay.load_state_dict(state["replay"])
        load_optimizers(self.optimizers, state["optimizers"])
        self.target_update.load_state_dict(state["target_update"])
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
