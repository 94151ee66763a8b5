"""DQN (ur10_space_assembly_thesis §3.4, §4.4, Algorithms 2-4) on TorchRL.

An MLP Q-network, experience replay, a target network and Adam, as the thesis describes: batch 256,
replay starting once the memory holds 8 x batch transitions (§4.4.8), an MSE loss, and
epsilon-greedy exploration decayed by a constant factor after every episode.
"""
from __future__ import annotations

import torch
from tensordict import TensorDictBase
from tensordict.nn import TensorDictModule, TensorDictSequential
from torchrl.data import LazyTensorStorage, ReplayBuffer
from torchrl.modules import MLP, EGreedyModule, QValueActor
from torchrl.objectives import DQNLoss, HardUpdate, SoftUpdate

from algos import Algorithm, discrete_actions, episodes_ended

STORED_KEYS = ("observation", "action", ("next", "observation"), ("next", "reward"),
               ("next", "done"), ("next", "terminated"))


class DQN(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec):
        obs_dim, n_actions = observation_spec["observation"].shape[-1], action_spec.space.n
        q_net = MLP(in_features=obs_dim, out_features=n_actions, num_cells=list(cfg["hidden"]),
                    activation_class=torch.nn.ReLU)
        self.actor = QValueActor(TensorDictModule(q_net, in_keys=["observation"],
                                                  out_keys=["action_value"]), spec=action_spec)
        self.exploration = EGreedyModule(action_spec, eps_init=cfg["eps_init"],
                                         eps_end=cfg["eps_min"])
        self.explore_policy = TensorDictSequential(self.actor, self.exploration)

        self.loss = DQNLoss(self.actor, loss_function="l2", delay_value=True,
                            double_dqn=bool(cfg["double_dqn"]), action_space=action_spec)
        self.loss.make_value_estimator(gamma=float(cfg["gamma"]))
        self.target_update = (
            HardUpdate(self.loss, value_network_update_interval=cfg["target_update"])
            if cfg["target_update"] >= 1 else SoftUpdate(self.loss, tau=cfg["target_update"]))
        self.optimizer = torch.optim.Adam(self.loss.parameters(), lr=cfg["lr"])
        self.replay = ReplayBuffer(storage=LazyTensorStorage(int(cfg["buffer_size"])),
                                   batch_size=int(cfg["batch_size"]))

        self.learning_starts = int(cfg["learning_starts_batches"]) * int(cfg["batch_size"])
        self.updates_per_step, self.grad_clip = float(cfg["updates_per_step"]), cfg["grad_clip"]
        self.eps, self.eps_decay, self.eps_min = cfg["eps_init"], cfg["eps_decay"], cfg["eps_min"]
        self.episodes, self.updates, self._update_credit = 0, 0, 0.0

    def act(self, td, explore: bool):
        with torch.no_grad():
            return self.explore_policy(td) if explore else self.actor(td)

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        self.replay.extend(batch.reshape(-1).select(*STORED_KEYS))
        learning = len(self.replay) >= self.learning_starts
        for _ in range(episodes_ended(batch)):
            self.episodes += 1
            if learning:  # Algorithm 4 updates eps after the replay, i.e. once replay has begun
                self.eps = max(self.eps_min, self.eps * self.eps_decay)
        self.exploration.eps.fill_(self.eps)
        metrics = {"epsilon": self.eps}
        if not learning:
            return metrics
        self._update_credit += self.updates_per_step * batch.numel()
        while self._update_credit >= 1:
            self._update_credit -= 1
            loss = self.loss(self.replay.sample())["loss"]
            self.optimizer.zero_grad()
            loss.backward()
            grad_norm = torch.nn.utils.clip_grad_norm_(self.loss.parameters(), self.grad_clip)
            self.optimizer.step()
            self.target_update.step()
            self.updates += 1
            metrics.update(loss=float(loss.detach()), grad_norm=float(grad_norm))
        return metrics

    def state_dict(self):
        return {"loss": self.loss.state_dict(), "optimizer": self.optimizer.state_dict(),
                "replay": self.replay.state_dict(),
                "target_update": self.target_update.state_dict(),
                "counters": (self.eps, self.episodes, self.updates, self._update_credit)}

    def load_state_dict(self, state):
        self.loss.load_state_dict(state["loss"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.replay.load_state_dict(state["replay"])
        self.target_update.load_state_dict(state["target_update"])
        self.eps, self.episodes, self.updates, self._update_credit = state["counters"]
        self.exploration.eps.fill_(self.eps)


def incompatibility(observation_spec, action_spec):
    if "observation" not in observation_spec:
        return "it reads a flat `observation` vector, which the task does not provide"
    return discrete_actions(action_spec)


def build(cfg, observation_spec, action_spec, workdir=None):
    return DQN(cfg, observation_spec, action_spec)
