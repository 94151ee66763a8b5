"""Hierarchical RL for whole-body manipulation (whole_body_manipulation_thesis §IV-D,
Algorithms 1-2).

A high-level discrete policy picks an option, a level: navigation (0) or manipulation (1); the
chosen low-level policy then acts for `n_low` agent steps or until the episode ends. The task
declares its levels through its specs, which is all this module knows of it: the high level's
observation `obs_high` and, per level, an observation `obs_<level>`, a reward `reward_<level>` and
an action `action_<level>`, with a `level` input saying which level commands (the task applies
that level's action and holds the other still; -1, as a reset leaves it: no level yet). A level
that learns is a PPO learner of algos/ppo.py (the thesis's 2 x 64 MLPs).

- `algo=hrl_joint` (Algorithm 2): all three levels learn from scratch. The low levels learn from
  the steps they acted, on their own rewards (eq. 12 for navigation, eq. 9 for manipulation), each
  run of an option cut as its own trajectory; the high level learns one transition per option,
  rewarded `reward_weights.nav` x the navigation rewards or `reward_weights.man` x the
  manipulation rewards summed over it (0.3 / 0.7).
- `algo=hrl_pretrained` (Algorithm 1): the low levels are the policies of finished runs
  (`algo.nav_run`, `algo.man_run`: run folders; `PRETRAINED` names the task each must have trained
  on), rebuilt and loaded by bench.pretrained, frozen; the high level decides every step
  (`n_low: 1`) and is paid eq. (12) or eq. (9).

The option being run travels in the tensordict (the `level` input, `hrl_steps_left`), not in this
object, so training and evaluation streams never share it and a checkpointed carry resumes it.
"""
from __future__ import annotations

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Categorical, Composite, Unbounded

from algos import AlgoConfigError, Algorithm
from algos.ppo import PPO

LEVELS = ("nav", "man")   # the task's level numbers: navigation 0, manipulation 1
NAV, MAN = 0, 1
LEVEL_KEYS = {"hrl_high": "obs_high", "hrl_nav": "obs_nav", "hrl_man": "obs_man"}
# The finished runs `algo=hrl_pretrained` freezes as its low levels (`algo.<role>`: a run folder),
# and the task each must have trained on.
PRETRAINED = {"nav_run": "kelo/navigation", "man_run": "kelo/manipulation"}
ROLE_LEVELS = {"nav_run": "nav", "man_run": "man"}


def _obs_spec(n: int) -> Composite:
    return Composite(observation=Unbounded(shape=(n,), dtype=torch.float32))


def _frozen(role: str, build_policy, cfg, observation_spec, action_spec) -> Algorithm:
    """A finished run's policy as a level, once it is seen to act in the level's spaces."""
    policy = build_policy()
    probe = TensorDict({"observation": observation_spec["observation"].zero()}, batch_size=[])
    try:
        with torch.random.fork_rng():   # a probe, not a draw of the run's random stream
            action = policy.act(probe, explore=False)["action"]
        fits = action.shape == action_spec.shape and action_spec.is_in(action)
        reason = None if fits else f"its actions have shape {tuple(action.shape)}, the level's " \
                                   f"{tuple(action_spec.shape)}"
    except RuntimeError as error:   # e.g. an observation of another size
        reason = str(error).splitlines()[0]
    if reason:
        raise AlgoConfigError(f"algo.{role}={cfg[role]}: its policy does not fit this task's "
                              f"{ROLE_LEVELS[role]} level ({reason})")
    return policy


class Hierarchical(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec, pretrained: dict):
        self.n_low = int(cfg["n_low"])
        self.weights = (float(cfg["reward_weights"]["nav"]), float(cfg["reward_weights"]["man"]))
        self.idle_action = action_spec.zero()   # the flat action: unused while a level commands
        self.high = PPO(cfg["high"], _obs_spec(observation_spec["obs_high"].shape[-1]),
                        Categorical(len(LEVELS), shape=(), dtype=torch.int64))
        nav_obs, man_obs = (_obs_spec(observation_spec[key].shape[-1])
                            for key in ("obs_nav", "obs_man"))
        nav_space, man_space = observation_spec["action_nav"], observation_spec["action_man"]
        # Frozen low levels when the config names their runs (`hrl_pretrained`).
        self.pretrained = all(role in cfg for role in PRETRAINED)
        if self.pretrained:
            if set(pretrained) != set(PRETRAINED):
                raise AlgoConfigError(f"algo={cfg['name']} needs the policies of its finished "
                                      f"runs ({', '.join(PRETRAINED)}), loaded by bench.pretrained")
            self.nav = _frozen("nav_run", pretrained["nav_run"], cfg, nav_obs, nav_space)
            self.man = _frozen("man_run", pretrained["man_run"], cfg, man_obs, man_space)
        else:
            self.nav = PPO(cfg["low"], nav_obs, nav_space)
            self.man = PPO(cfg["low"], man_obs, man_space)
        self.frames_per_batch = int(cfg["frames_per_batch"])
        # The high-level transition of an option still running at a batch end, and the high,
        # nav and man returns of the episode running then.
        self._open_option = None
        self._episode_sums = [0.0, 0.0, 0.0]
        self.updates = 0

    # ------------------------------------------------------------------------------------ act
    def act(self, td: TensorDictBase, explore: bool) -> TensorDictBase:
        steps_left = td.get("hrl_steps_left", None)
        # Decide afresh at an episode's start (no level yet), and when the option has run out.
        decide = steps_left is None or int(td["level"]) < 0 or int(steps_left) <= 0
        # Every level acts at every step, the unused ones too: each step's tensordict then holds
        # the same keys, so the runner can stack the batch (three 2 x 64 MLPs cost less than a
        # physics step).
        levels = {}
        for key, learner in (("hrl_high", self.high), ("hrl_nav", self.nav), ("hrl_man", self.man)):
            frozen = self.pretrained and learner is not self.high
            sub = TensorDict({"observation": td[LEVEL_KEYS[key]]}, batch_size=[])
            levels[key] = learner.act(sub, explore=explore and not frozen)
        option = levels["hrl_high"]["action"].reshape(1) if decide else td["level"]
        td.update(levels)
        td["level"] = option   # the task applies that level's action and holds the other still
        td["action_nav"] = levels["hrl_nav"]["action"]
        td["action_man"] = levels["hrl_man"]["action"]
        td["action"] = self.idle_action.clone()
        td["hrl_decision"] = torch.tensor([decide])
        td["hrl_steps_left"] = torch.tensor([(self.n_low if decide else int(steps_left)) - 1])
        return td

    # --------------------------------------------------------------------------------- update
    def update(self, batch: TensorDictBase) -> dict[str, float]:
        metrics = self._level_returns(batch)
        option = batch["level"].reshape(-1)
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
        option = batch["level"].reshape(-1)
        nav = torch.where(option == NAV, batch["next", "reward_nav"].reshape(-1), 0.0).double()
        man = torch.where(option == MAN, batch["next", "reward_man"].reshape(-1), 0.0).double()
        rewards = torch.stack([self.weights[NAV] * nav + self.weights[MAN] * man, nav, man], -1)
        finished, start = [], 0
        for end in batch["next", "done"].reshape(-1).nonzero().flatten().tolist():
            episode = rewards[start:end + 1].sum(0)
            finished.append([s + float(r) for s, r in zip(self._episode_sums, episode)])
            self._episode_sums, start = [0.0, 0.0, 0.0], end + 1
        running = rewards[start:].sum(0)
        self._episode_sums = [s + float(r) for s, r in zip(self._episode_sums, running)]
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
        rewards = torch.where(batch["level"] == NAV,
                              self.weights[NAV] * batch["next", "reward_nav"],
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
        return {"high": self.high.state_dict(), "nav": self.nav.state_dict(),
                "man": self.man.state_dict(), "open_option": self._open_option,
                "episode_sums": self._episode_sums}

    def load_state_dict(self, state):
        for key in ("high", "nav", "man"):
            getattr(self, key).load_state_dict(state[key])
        self._open_option = state["open_option"]
        self._episode_sums = state.get("episode_sums", [0.0, 0.0, 0.0])
        self.updates = self.high.updates + self.nav.updates + self.man.updates


def incompatibility(observation_spec, action_spec):
    needed = ["obs_high", *(f"{kind}_{level}" for kind in ("obs", "reward", "action")
                            for level in LEVELS), "level"]
    missing = [key for key in needed if key not in observation_spec]
    if missing:
        return f"it needs a task with levels: per-level observations, rewards and actions " \
               f"({', '.join(missing)} missing)"
    return None


def build(cfg, observation_spec, action_spec, workdir=None, pretrained=None):
    return Hierarchical(cfg, observation_spec, action_spec, pretrained or {})
