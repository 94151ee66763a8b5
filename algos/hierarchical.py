"""Hierarchical RL for whole-body manipulation (whole_body_manipulation_thesis §IV-D, Algorithms 1-2).

A high-level discrete policy picks an option, navigation (0) or manipulation (1); the chosen
low-level policy then acts for `n_low` agent steps or until the episode ends, on its own
observation (`obs_nav`, `obs_man` of `kelo/whole_body`). Every level is a PPO learner of
algos/ppo.py (the thesis's 2 x 64 MLPs).

- `algo=hrl_joint` (Algorithm 2): all three levels learn from scratch. The low levels learn from
  the steps they acted, on their own rewards (eq. 12 for navigation, eq. 9 for manipulation), each
  run of an option cut as its own trajectory; the high level learns one transition per option,
  rewarded `reward_weights.nav` x the navigation rewards or `reward_weights.man` x the
  manipulation rewards summed over it (0.3 / 0.7).
- `algo=hrl_pretrained` (Algorithm 1): the low levels are the policies of finished
  `kelo/navigation` and `kelo/manipulation` runs (`algo.nav_run`, `algo.man_run`: run folders),
  frozen; the high level decides every step (`n_low: 1`) and is paid eq. (12) or eq. (9).

The option being run travels in the tensordict (`hrl_option`, `hrl_steps_left`), not in this
object, so training and evaluation streams never share it and a checkpointed carry resumes it.
"""
from __future__ import annotations

from pathlib import Path

import torch
from omegaconf import OmegaConf
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded

from algos import AlgoConfigError, Algorithm
from algos.ppo import PPO
from bench.record import RunRecord

NAV, MAN = 0, 1
LEVEL_KEYS = {"hrl_high": "obs_high", "hrl_nav": "obs_nav", "hrl_man": "obs_man"}


def _obs_spec(n: int) -> Composite:
    return Composite(observation=Unbounded(shape=(n,), dtype=torch.float32))


def arm_command(index: torch.Tensor) -> torch.Tensor:
    """The 27 discrete manipulation actions as (-1 | 0 | 1) for joints 1, 2, 4 (tasks.kelo_fr3)."""
    index = index.long()
    return torch.stack([index // 9 % 3, index // 3 % 3, index % 3], -1).float() - 1.0


def _load_pretrained(run_dir: str, observation_spec, action_spec) -> PPO:
    """The PPO policy of a finished run (checked by `check`), from its checkpoint and its own
    algo config."""
    record = RunRecord(Path(run_dir))
    learner = PPO(OmegaConf.load(record.dir / "config.yaml").algo, observation_spec, action_spec)
    try:
        learner.load_state_dict(record.load_checkpoint()["algo"])
    except RuntimeError as error:
        raise AlgoConfigError(f"{run_dir}: its policy does not fit this task's spaces "
                              f"({str(error).splitlines()[0]})") from None
    return learner


PRETRAINED = {"nav_run": "kelo/navigation", "man_run": "kelo/manipulation"}


def check(cfg) -> None:
    """Reject run folders that cannot give a pretrained policy, before anything is written."""
    if cfg["name"] != "hrl_pretrained":
        return
    for key, task in PRETRAINED.items():
        run = cfg.get(key)
        needs = f"algo.{key} must be the folder of a ppo run on {task} (with config.yaml and a checkpoint)"
        if not run or not (Path(run) / "config.yaml").exists() or \
                not (Path(run) / "checkpoint" / "state.pt").exists():
            raise AlgoConfigError(f"{needs}; {run!r} is not")
        config = OmegaConf.load(Path(run) / "config.yaml")
        ran = f"{config.task.family}/{config.task.name}"
        if config.algo.name not in ("ppo", "ppo_linear") or ran != task or config.task.base_control != "passive":
            raise AlgoConfigError(f"{needs}, with base_control=passive; {run} is {config.algo.name} "
                                  f"on {ran} ({config.task.base_control})")


class Hierarchical(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec):
        self.n_low = int(cfg["n_low"])
        self.weights = (float(cfg["reward_weights"]["nav"]), float(cfg["reward_weights"]["man"]))
        nav_space = Bounded(-1.0, 1.0, shape=(3,), dtype=torch.float32)
        man_space = Categorical(27, shape=(), dtype=torch.int64)
        self.high = PPO(cfg["high"], _obs_spec(observation_spec["obs_high"].shape[-1]),
                        Categorical(2, shape=(), dtype=torch.int64))
        nav_obs, man_obs = (_obs_spec(observation_spec[k].shape[-1]) for k in ("obs_nav", "obs_man"))
        self.pretrained = cfg["name"] == "hrl_pretrained"
        if self.pretrained:
            self.nav = _load_pretrained(cfg["nav_run"], nav_obs, nav_space)
            self.man = _load_pretrained(cfg["man_run"], man_obs, man_space)
        else:
            self.nav, self.man = PPO(cfg["low"], nav_obs, nav_space), PPO(cfg["low"], man_obs, man_space)
        self.frames_per_batch = int(cfg["frames_per_batch"])
        self._open_option = None   # the high-level transition of an option still running at a batch end
        self._episode_sums = [0.0, 0.0, 0.0]   # high, nav, man returns of the episode running at a batch end
        self.updates = 0

    # ------------------------------------------------------------------------------------ act
    def act(self, td: TensorDictBase, explore: bool) -> TensorDictBase:
        steps_left = td.get("hrl_steps_left", None)
        decide = steps_left is None or bool(td["episode_step"].item() == 0) or int(steps_left) <= 0
        # Every level acts at every step, the unused ones too: each step's tensordict then holds the
        # same keys, so the runner can stack the batch (three 2 x 64 MLPs cost less than a physics step).
        levels = {}
        for key, learner in (("hrl_high", self.high), ("hrl_nav", self.nav), ("hrl_man", self.man)):
            frozen = self.pretrained and learner is not self.high
            sub = TensorDict({"observation": td[LEVEL_KEYS[key]]}, batch_size=[])
            levels[key] = learner.act(sub, explore=explore and not frozen)
        option = levels["hrl_high"]["action"].reshape(1) if decide else td["hrl_option"]
        base = levels["hrl_nav"]["action"] if int(option) == NAV else torch.zeros(3)
        arm = arm_command(levels["hrl_man"]["action"]) if int(option) == MAN else torch.zeros(3)
        td.update(levels)
        td["action"] = torch.cat([base, arm])
        td["hrl_option"] = option
        td["hrl_decision"] = torch.tensor([decide])
        td["hrl_steps_left"] = torch.tensor([(self.n_low if decide else int(steps_left)) - 1])
        return td

    # --------------------------------------------------------------------------------- update
    def update(self, batch: TensorDictBase) -> dict[str, float]:
        metrics = self._level_returns(batch)
        option = batch["hrl_option"].reshape(-1)
        done = batch["next", "done"].reshape(-1)
        decision = batch["hrl_decision"].reshape(-1)
        # An option's run ends at an episode end, at the next decision, or at the batch end
        # (where it bootstraps): each run is its own trajectory for the low level's GAE.
        run_ends = done.clone()
        run_ends[:-1] |= decision[1:] | (option[1:] != option[:-1])
        run_ends[-1] = True
        if not self.pretrained:
            for name, learner, level_option, reward_key in (("nav", self.nav, NAV, "reward_nav"),
                                                            ("man", self.man, MAN, "reward_man")):
                mask = option == level_option
                if mask.sum() >= 2:
                    low = self._level_batch(batch, mask, "hrl_" + name, LEVEL_KEYS["hrl_" + name],
                                            reward_key, run_ends)
                    metrics.update({f"{name}_{k}": v for k, v in learner.update(low).items()})
        high = self._option_transitions(batch)
        if high is not None and high.shape[0] >= 2:
            metrics.update({f"high_{k}": v for k, v in self.high.update(high).items()})
        self.updates = self.high.updates + self.nav.updates + self.man.updates
        return metrics

    def _level_returns(self, batch) -> dict[str, float]:
        """Table VIII: each level's return, averaged over the episodes that ended in this batch: the
        high level's (its weighted share of the chosen level's reward) and each low level's own
        rewards over the steps it acted."""
        option = batch["hrl_option"].reshape(-1)
        nav = torch.where(option == NAV, batch["next", "reward_nav"].reshape(-1), 0.0).double()
        man = torch.where(option == MAN, batch["next", "reward_man"].reshape(-1), 0.0).double()
        rewards = torch.stack([self.weights[NAV] * nav + self.weights[MAN] * man, nav, man], -1)
        finished, start = [], 0
        for end in batch["next", "done"].reshape(-1).nonzero().flatten().tolist():
            finished.append([s + float(r) for s, r in zip(self._episode_sums, rewards[start:end + 1].sum(0))])
            self._episode_sums, start = [0.0, 0.0, 0.0], end + 1
        self._episode_sums = [s + float(r) for s, r in zip(self._episode_sums, rewards[start:].sum(0))]
        if not finished:
            return {}
        means = torch.tensor(finished).mean(0).tolist()
        return dict(zip(("high_return", "nav_return", "man_return"), means))

    @staticmethod
    def _level_batch(batch, mask, level_key, obs_key, reward_key, run_ends) -> TensorDict:
        """The steps one low level acted, as a time-ordered batch of its own MDP."""
        level = batch[level_key][mask].clone()
        level["next"] = TensorDict({
            "observation": batch["next", obs_key][mask], "reward": batch["next", reward_key][mask],
            "terminated": batch["next", "terminated"][mask], "done": run_ends[mask].unsqueeze(-1),
        }, batch_size=level.batch_size)
        return level

    def _option_transitions(self, batch) -> TensorDict | None:
        """One high-level transition per option: the decision step's observation and action, the
        weighted rewards summed over the option, the observation when it ended."""
        rewards = torch.where(batch["hrl_option"] == NAV, self.weights[NAV] * batch["next", "reward_nav"],
                              self.weights[MAN] * batch["next", "reward_man"]).reshape(-1).tolist()
        decision = batch["hrl_decision"].reshape(-1).tolist()
        done = batch["next", "done"].reshape(-1).tolist()
        terminated = batch["next", "terminated"].reshape(-1).tolist()
        closed = []

        def close(next_obs, is_terminated: bool, is_done: bool):
            start, reward = self._open_option
            closed.append((start, reward, next_obs, is_terminated, is_done))
            self._open_option = None

        for i in range(batch.shape[0]):
            if decision[i]:
                if self._open_option is not None:   # cut by the decision: it continues from here
                    close(batch["obs_high"][i], False, False)
                self._open_option = [batch["hrl_high"][i].clone(), 0.0]
            self._open_option[1] += rewards[i]
            if done[i]:
                close(batch["next", "obs_high"][i], terminated[i], True)
        if not closed:
            return None
        high = torch.stack([start for start, *_ in closed])
        high["next"] = TensorDict({
            "observation": torch.stack([obs for _, _, obs, _, _ in closed]),
            "reward": torch.tensor([[r] for _, r, _, _, _ in closed], dtype=torch.float32),
            "terminated": torch.tensor([[t] for *_, t, _ in closed]),
            "done": torch.tensor([[d] for *_, d in closed]),
        }, batch_size=[len(closed)])
        return high

    # --------------------------------------------------------------------------------- resume
    def state_dict(self):
        return {"high": self.high.state_dict(), "nav": self.nav.state_dict(), "man": self.man.state_dict(),
                "open_option": self._open_option, "episode_sums": self._episode_sums}

    def load_state_dict(self, state):
        for key in ("high", "nav", "man"):
            getattr(self, key).load_state_dict(state[key])
        self._open_option = state["open_option"]
        self._episode_sums = state.get("episode_sums", [0.0, 0.0, 0.0])
        self.updates = self.high.updates + self.nav.updates + self.man.updates


def incompatibility(observation_spec, action_spec):
    needed = ("obs_high", "obs_nav", "obs_man", "reward_nav", "reward_man", "episode_step")
    missing = [key for key in needed if key not in observation_spec.keys()]
    if missing:
        return f"it needs a task with per-level observations and rewards ({', '.join(missing)}: kelo/whole_body)"
    if action_spec.shape != torch.Size([6]):
        return "it fills a base twist (3) and an arm command (3)"
    return None


def build(cfg, observation_spec, action_spec, workdir=None):
    return Hierarchical(cfg, observation_spec, action_spec)
