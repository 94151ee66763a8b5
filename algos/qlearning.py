"""Tabular Q-learning (ur10_space_assembly_thesis, Algorithm 1 and §3.5, §3.7.2, §4.3).

A zero-initialised table over (discrete state, action), updated at every step with the Bellman
equation and a constant learning rate (alpha = 0.5, "a good balance between stochastic and
deterministic environments"); epsilon-greedy exploration whose epsilon decays by a constant factor
after each episode (§3.5.3, §4.3.2). Algorithm 1 prints "if eps < U(0,1) then random", the
inverse of its own text; we explore with probability eps, as the text says.
"""
from __future__ import annotations

import torch
from tensordict import TensorDictBase
from torchrl.data import Categorical

from algos import Algorithm, discrete_actions, episodes_ended


class QLearning(Algorithm):
    frames_per_batch = 1  # the table is updated after every step, as in Algorithm 1

    def __init__(self, n_states: int, n_actions: int, alpha: float, gamma: float,
                 eps_init: float, eps_decay: float, eps_min: float):
        self.q = torch.zeros(n_states, n_actions, dtype=torch.float64)
        self.alpha, self.gamma = alpha, gamma
        self.eps, self.eps_decay, self.eps_min = eps_init, eps_decay, eps_min
        self.episodes = 0
        # states with a non-zero row, kept per update (a scan of the whole table each step cost
        # milliseconds on the assembly's 84k x 41 table; only the updated row can change)
        self.visited = torch.zeros(n_states, dtype=torch.bool)

    def greedy(self, state: torch.Tensor) -> torch.Tensor:
        """argmax with ties broken uniformly: a zero table must not always pick action 0."""
        values = self.q[state]
        best = torch.nonzero(values == values.max()).flatten()
        return best[torch.randint(len(best), ())]

    def act(self, td, explore: bool):
        state = td["state_index"]
        if explore and torch.rand(()) < self.eps:
            td["action"] = torch.randint(self.q.shape[1], ())
        else:
            td["action"] = self.greedy(state)
        return td

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        for transition in batch.reshape(-1).unbind(0):
            s, a = transition["state_index"], transition["action"]
            s_next = transition["next", "state_index"]
            reward = float(transition["next", "reward"])
            bootstrap = (0.0 if bool(transition["next", "terminated"])
                         else float(self.q[s_next].max()))
            td_error = reward + self.gamma * bootstrap - float(self.q[s, a])
            self.q[s, a] += self.alpha * td_error
            self.visited[s] = bool((self.q[s] != 0).any())
            self.updates += 1
        for _ in range(episodes_ended(batch)):
            self.episodes += 1
            self.eps = max(self.eps_min, self.eps * self.eps_decay)
        return {"td_error": abs(td_error), "epsilon": self.eps,
                "q_visited": float(self.visited.float().mean())}

    def state_dict(self):
        return {"q": self.q.clone(), "counters": (self.eps, self.episodes, self.updates)}

    def load_state_dict(self, state):
        self.q = state["q"].clone()
        self.visited = (self.q != 0).any(dim=1)
        self.eps, self.episodes, self.updates = state["counters"]


def incompatibility(observation_spec, action_spec):
    if "state_index" not in observation_spec or \
            not isinstance(observation_spec["state_index"], Categorical):
        return "a Q-table needs a discrete state (`state_index`), which the task does not provide"
    return discrete_actions(action_spec)


def build(cfg, observation_spec, action_spec, workdir=None):
    return QLearning(n_states=observation_spec["state_index"].space.n,
                     n_actions=action_spec.space.n,
                     alpha=cfg["alpha"], gamma=cfg["gamma"], eps_init=cfg["eps_init"],
                     eps_decay=cfg["eps_decay"], eps_min=cfg["eps_min"])
