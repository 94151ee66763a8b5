"""Soft Actor-Critic (Haarnoja et al. 2018, "SAC and applications") on TorchRL.

A tanh-squashed Gaussian actor, twin Q-networks with Polyak-averaged targets, and automatic
entropy tuning towards -|A|; random actions until `learning_starts`, then `updates_per_step`
gradient steps per collected frame (SB3 / CleanRL defaults in conf/algo/sac.yaml).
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


class SAC(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec):
        obs_dim, act_dim = observation_spec["observation"].shape[-1], action_spec.shape[-1]
        hidden = list(cfg["hidden"])
        policy_net = torch.nn.Sequential(MLP(in_features=obs_dim, out_features=2 * act_dim,
                                             num_cells=hidden, activation_class=torch.nn.ReLU),
                                         NormalParamExtractor())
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
        self.optimizers = {
            "actor": torch.optim.Adam(self.loss.actor_network_params.values(True, True),
                                      lr=cfg["lr"]),
            "qvalue": torch.optim.Adam(self.loss.qvalue_network_params.values(True, True),
                                       lr=cfg["lr"]),
            "alpha": torch.optim.Adam([self.loss.log_alpha], lr=cfg["lr"]),
        }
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
            losses = self.loss(self.replay.sample())
            for optimizer in self.optimizers.values():
                optimizer.zero_grad()
            (losses["loss_actor"] + losses["loss_qvalue"] + losses["loss_alpha"]).backward()
            for optimizer in self.optimizers.values():
                optimizer.step()
            self.target_update.step()
            self.updates += 1
            metrics = {k: float(losses[k].detach()) for k in
                       ("loss_actor", "loss_qvalue", "loss_alpha", "alpha", "entropy")}
        return metrics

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
