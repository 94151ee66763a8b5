"""DQN (ur10_space_assembly_thesis §3.4, §4.4, Algorithms 2-4) on TorchRL.

An MLP Q-network, experience replay, a target network and Adam, as the thesis describes: batch 256,
replay starting once the memory holds 8 x batch transitions (§4.4.8), an MSE loss, and
epsilon-greedy exploration decayed by a constant factor after every episode.

The network is TorchRL's MLP; the replay is algos/replay.py's, and the update is written out on
plain tensors instead of TorchRL's DQNLoss / QValueActor / EGreedyModule: on these CPUs their
TensorDict plumbing cost ~6 ms per update and ~0.6 ms per action around ~2 ms of arithmetic
(cProfile of a `ur10/reach` run), and the thesis's one update per step makes that the whole run.
"""
from __future__ import annotations

import copy

import torch
from tensordict import TensorDictBase
from torchrl.modules import MLP

from algos import Algorithm, discrete_actions, episodes_ended, polyak
from algos.replay import TransitionReplay

STORED_KEYS = ("observation", "action", ("next", "observation"), ("next", "reward"),
               ("next", "terminated"))


class DQN(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec):
        obs_dim, self.n_actions = observation_spec["observation"].shape[-1], action_spec.space.n
        self.q_net = MLP(in_features=obs_dim, out_features=self.n_actions,
                         num_cells=list(cfg["hidden"]), activation_class=torch.nn.ReLU)
        self.target_net = copy.deepcopy(self.q_net).requires_grad_(False)
        # listed once: walking a module for its parameters costs more than a small net's update
        self.params, self.target_params = (list(self.q_net.parameters()),
                                           list(self.target_net.parameters()))
        self.optimizer = torch.optim.Adam(self.params, lr=float(cfg["lr"]), fused=True)
        self.replay = TransitionReplay(int(cfg["buffer_size"]), int(cfg["batch_size"]),
                                       STORED_KEYS)
        self.gamma, self.double_dqn = float(cfg["gamma"]), bool(cfg["double_dqn"])
        self.target_update, self.grad_clip = float(cfg["target_update"]), float(cfg["grad_clip"])
        self.learning_starts = int(cfg["learning_starts_batches"]) * int(cfg["batch_size"])
        self.updates_per_step = float(cfg["updates_per_step"])
        self.eps, self.eps_decay, self.eps_min = cfg["eps_init"], cfg["eps_decay"], cfg["eps_min"]
        self.episodes, self.updates, self._update_credit = 0, 0, 0.0

    def act(self, td, explore: bool):
        with torch.no_grad():
            action = self.q_net(td["observation"]).argmax(-1)
        if explore:  # epsilon-greedy: a uniform action with probability eps
            uniform = torch.rand(action.shape) < self.eps
            action = torch.where(uniform, torch.randint(self.n_actions, action.shape), action)
        td["action"] = action
        return td

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        self.replay.extend(batch)
        learning = len(self.replay) >= self.learning_starts
        for _ in range(episodes_ended(batch)):
            self.episodes += 1
            if learning:  # Algorithm 4 updates eps after the replay, i.e. once replay has begun
                self.eps = max(self.eps_min, self.eps * self.eps_decay)
        metrics = {"epsilon": self.eps}
        if not learning:
            return metrics
        self._update_credit += self.updates_per_step * batch.numel()
        while self._update_credit >= 1:
            self._update_credit -= 1
            loss, grad_norm = self.learn(self.replay.sample())
            self.updates += 1
            metrics.update(loss=loss, grad_norm=grad_norm)
        return metrics

    def learn(self, sample) -> tuple[float, float]:
        """One gradient step on the TD error of a sampled batch; then the target network."""
        obs, action = sample["observation"], sample["action"]
        next_obs, reward = sample["next", "observation"], sample["next", "reward"].squeeze(-1)
        alive = (~sample["next", "terminated"].squeeze(-1)).float()
        with torch.no_grad():
            next_q = self.target_net(next_obs)
            if self.double_dqn:   # the online network picks, the target network values
                best = self.q_net(next_obs).argmax(-1, keepdim=True)
                next_value = next_q.gather(-1, best).squeeze(-1)
            else:
                next_value = next_q.max(-1).values
            target = reward + self.gamma * alive * next_value
        q = self.q_net(obs).gather(-1, action.unsqueeze(-1)).squeeze(-1)
        loss = torch.nn.functional.mse_loss(q, target)
        self.optimizer.zero_grad()
        loss.backward()
        grad_norm = torch.nn.utils.clip_grad_norm_(self.params, self.grad_clip)
        self.optimizer.step()
        if self.target_update < 1:
            polyak(self.target_params, self.params, self.target_update)
        elif (self.updates + 1) % int(self.target_update) == 0:
            self.target_net.load_state_dict(self.q_net.state_dict())
        return float(loss.detach()), float(grad_norm)

    def state_dict(self):
        return {"q_net": self.q_net.state_dict(), "target_net": self.target_net.state_dict(),
                "optimizer": self.optimizer.state_dict(), "replay": self.replay.state_dict(),
                "counters": (self.eps, self.episodes, self.updates, self._update_credit)}

    def load_state_dict(self, state):
        self.q_net.load_state_dict(state["q_net"])
        self.target_net.load_state_dict(state["target_net"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.replay.load_state_dict(state["replay"])
        self.eps, self.episodes, self.updates, self._update_credit = state["counters"]


def incompatibility(observation_spec, action_spec):
    if "observation" not in observation_spec:
        return "it reads a flat `observation` vector, which the task does not provide"
    return discrete_actions(action_spec)


def build(cfg, observation_spec, action_spec, workdir=None):
    return DQN(cfg, observation_spec, action_spec)
