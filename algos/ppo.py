"""PPO with a clipped surrogate (Schulman et al. 2017) on TorchRL.

GAE advantages, a clipped policy ratio, an entropy bonus and a value loss, over `epochs` passes of
minibatches of each collected batch. `obs_norm: true` standardises observations by running
statistics of every batch learned from, as most PPO implementations do for MuJoCo; `reward_clip: c`
learns from rewards clipped to [-c, c] (Mnih et al. 2015), so that rare large terminal rewards do
not drown a small dense one in the critic's error (the run still reports the task's rewards).
Continuous actions use a Gaussian head, tanh-squashed into the action bounds
(`policy_output: tanh`) or unsquashed and clipped by the env (`linear`; the whole-body thesis
compares both); discrete actions use a categorical head.

CleanRL's `ppo_continuous_action.py` (conf/algo/ppo_cleanrl.yaml) is these options: `init:
orthogonal` (gain sqrt 2 for hidden layers, 0.01 for the policy's output, 1 for the value's),
`log_std: state_independent` (a learned vector, exp-mapped, started at 0), `clip_value` (the
value loss of the more pessimistic of the clipped and unclipped predictions), `value_coeff:
0.25` (CleanRL's 0.5 x 0.5 MSE; TorchRL's l2 is the plain MSE), `anneal_lr_steps` (the learning
rate falls linearly to 0 over that many env steps) and `reward_norm` (rewards divided by the
running standard deviation of the discounted return, then clipped to +-10, as gymnasium's
NormalizeReward and TransformReward do in CleanRL's env), with Adam's `adam_eps` 1e-5.

The loss is TorchRL's ClipPPOLoss, which holds the parameters (and the checkpoint's layout), but
its terms are computed on plain tensors (`losses`): through ClipPPOLoss a minibatch of 64 cost
~7 ms of TensorDict machinery (functional parameter swaps, distribution objects, keyed lookups)
around ~0.1 ms of arithmetic. The ops are its ops in its order, draws included (the Monte-Carlo
entropy of the tanh head), so a seeded run gives the numbers it gave; tests/test_ppo.py holds the
two side by side. `compile: true` runs `losses` and the draw through torch.compile and Adam fused
(algos.compiled): a seeded run of its own, not eager's numbers.
"""
from __future__ import annotations

import torch
from tensordict import TensorDictBase
from tensordict.nn import (
    AddStateIndependentNormalScale,
    InteractionType,
    NormalParamExtractor,
    TensorDictModule,
)
from torchrl.data import Bounded, Categorical
from torchrl.modules import MLP, IndependentNormal, ProbabilisticActor, TanhNormal, ValueOperator
from torchrl.objectives import ClipPPOLoss
from torchrl.objectives.value import GAE

from algos import Algorithm, TanhGaussian, adam, compiled

# What a minibatch of the loss reads, from the collected batch and GAE's outputs
LOSS_KEYS = ("observation", "action", "action_log_prob", "advantage", "value_target",
             "state_value")
ADVANTAGE_EPS = torch.finfo(torch.float).resolution   # ClipPPOLoss's floor on the advantage std


class _CategoricalFromLogits(torch.distributions.Categorical):
    def __init__(self, logits):
        super().__init__(logits=logits)

    @property
    def deterministic_sample(self):
        return self.probs.argmax(-1)


def _mlp(cfg, in_features: int, out_features: int, output_gain: float) -> MLP:
    net = MLP(in_features=in_features, out_features=out_features, num_cells=list(cfg["hidden"]),
              activation_class=getattr(torch.nn, cfg["activation"]))
    if cfg.get("init", "default") == "orthogonal":
        layers = [m for m in net.modules() if isinstance(m, torch.nn.Linear)]
        for layer in layers:
            torch.nn.init.orthogonal_(layer.weight,
                                      output_gain if layer is layers[-1] else 2 ** 0.5)
            torch.nn.init.zeros_(layer.bias)
    return net


def _policy(cfg, obs_dim, action_spec) -> tuple[ProbabilisticActor, torch.nn.Module]:
    """The actor ClipPPOLoss scores, and its network (logits, or (loc, scale)) that acts."""
    if isinstance(action_spec, Categorical):
        net = _mlp(cfg, obs_dim, action_spec.space.n, output_gain=0.01)
        return ProbabilisticActor(TensorDictModule(net, in_keys=["observation"],
                                                   out_keys=["logits"]),
                                  in_keys=["logits"], spec=action_spec,
                                  distribution_class=_CategoricalFromLogits, return_log_prob=True,
                                  default_interaction_type=InteractionType.RANDOM), net
    act_dim = action_spec.shape[-1]
    if cfg.get("log_std", "state_dependent") == "state_independent":
        net = torch.nn.Sequential(_mlp(cfg, obs_dim, act_dim, output_gain=0.01),
                                  AddStateIndependentNormalScale(act_dim, scale_mapping="exp"))
    else:
        net = torch.nn.Sequential(_mlp(cfg, obs_dim, 2 * act_dim, output_gain=0.01),
                                  NormalParamExtractor())
    if cfg["policy_output"] == "tanh":
        distribution, kwargs = TanhNormal, {"low": action_spec.space.low,
                                            "high": action_spec.space.high}
    else:
        distribution, kwargs = IndependentNormal, {}
    return ProbabilisticActor(TensorDictModule(net, in_keys=["observation"],
                                               out_keys=["loc", "scale"]),
                              in_keys=["loc", "scale"], spec=action_spec,
                              distribution_class=distribution, distribution_kwargs=kwargs,
                              return_log_prob=True,
                              default_interaction_type=InteractionType.RANDOM), net


class RunningNorm(torch.nn.Module):
    """Observations standardised by the running mean and variance of all batches learned from.

    TorchRL's VecNorm does this as an env transform; here the statistics belong to the policy, so
    that a saved policy carries them wherever it is loaded (the pretrained levels of the hierarchy).
    They change only after an update, so a batch is learned from with the statistics it was
    collected under (the PPO ratio starts at 1)."""

    def __init__(self, dim: int):
        super().__init__()
        self.register_buffer("mean", torch.zeros(dim))
        self.register_buffer("var", torch.ones(dim))
        self.register_buffer("count", torch.tensor(0.0))

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        if self.count == 0:
            return obs
        # The floor on the spread keeps a near-constant input (a held joint's jitter) near zero
        # instead of blowing its noise up to unit scale.
        return ((obs - self.mean) / (self.var + 1e-4).sqrt()).clamp(-10.0, 10.0)

    def update(self, obs: torch.Tensor) -> None:
        """Merge a batch's moments into the running ones (Chan et al.'s parallel variance)."""
        obs = obs.reshape(-1, obs.shape[-1]).double()
        n, mean, var = obs.shape[0], obs.mean(0), obs.var(0, unbiased=False)
        total = self.count + n
        delta = mean - self.mean
        self.var.copy_((self.var * self.count + var * n + delta ** 2 * self.count * n / total)
                       / total)
        self.mean.copy_(self.mean + delta * n / total)
        self.count.copy_(total)


VECTOR_ENVS = True  # GAE runs along the last (time) dim of a [num_envs, time] batch


class PPO(Algorithm):
    def __init__(self, cfg, observation_spec, action_spec):
        obs_dim = observation_spec["observation"].shape[-1]
        self.actor, self.policy_net = _policy(cfg, obs_dim, action_spec)
        self.discrete = isinstance(action_spec, Categorical)
        self.tanh = (TanhGaussian(action_spec)
                     if not self.discrete and cfg["policy_output"] == "tanh" else None)
        self.value_net = _mlp(cfg, obs_dim, 1, output_gain=1.0)
        critic = ValueOperator(self.value_net, in_keys=["observation"])
        self.advantage = GAE(gamma=float(cfg["gamma"]), lmbda=float(cfg["gae_lambda"]),
                             value_network=critic, average_gae=False)
        self.loss = ClipPPOLoss(self.actor, critic, clip_epsilon=float(cfg["clip_epsilon"]),
                                entropy_coeff=float(cfg["entropy_coeff"]),
                                critic_coeff=float(cfg["value_coeff"]), loss_critic_type="l2",
                                normalize_advantage=True, clip_value=cfg.get("clip_value"))
        self.lr = float(cfg["lr"])
        self.parameters = list(self.loss.parameters())
        self.optimizer = adam(self.parameters, cfg, lr=self.lr,
                              eps=float(cfg.get("adam_eps", 1e-8)))
        self.minibatch_losses = compiled(self.losses, cfg)
        self.draw = compiled(self._draw, cfg)
        self.anneal_lr_steps = cfg.get("anneal_lr_steps")
        self.gamma = float(cfg["gamma"])
        # the discounted return of each env so far, and its running spread (reward_norm)
        self.return_stats = RunningNorm(1) if cfg.get("reward_norm", False) else None
        self.running_return = None
        self.env_steps = 0
        self.frames_per_batch = int(cfg["frames_per_batch"])
        self.epochs, self.minibatch_size = int(cfg["epochs"]), int(cfg["minibatch_size"])
        self.max_grad_norm = float(cfg["max_grad_norm"])
        self.obs_norm = RunningNorm(obs_dim) if cfg.get("obs_norm", False) else None
        self.reward_clip = cfg.get("reward_clip", None)
        self.updates = 0

    def act(self, td, explore: bool):
        """The actor's draw (or its deterministic action) and the draw's log-probability, as the
        ProbabilisticActor gives them, to the bit: its TensorDict machinery cost ~1 ms a step,
        more than the env. Only the observation goes in standardised; `td` keeps the raw one."""
        obs = td["observation"] if self.obs_norm is None else self.obs_norm(td["observation"])
        with torch.no_grad():
            head, action, log_prob = self.draw(obs, explore)
        if self.discrete:
            td["logits"] = head
        else:
            td["loc"], td["scale"] = head
        td["action"] = action
        if log_prob is not None:
            td["action_log_prob"] = log_prob
        return td

    def _draw(self, obs: torch.Tensor, explore: bool):
        """The policy's head on `obs`, its action (drawn, or deterministic) and the draw's
        log-probability (None when not exploring)."""
        head = self.policy_net(obs)
        if self.tanh is not None:
            action, log_prob = (self.tanh.sample(*head) if explore
                                else (self.tanh.mode(head[0]), None))
        else:
            dist = _CategoricalFromLogits(head) if self.discrete else IndependentNormal(*head)
            action = (dist.rsample() if dist.has_rsample else dist.sample()) if explore \
                else dist.deterministic_sample
            log_prob = dist.log_prob(action) if explore else None
        return head, action, log_prob

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        raw = batch["observation"]
        batch = batch.clone(False)   # what the learner sees; the collected batch stays as it was
        if self.obs_norm is not None:
            for key in ("observation", ("next", "observation")):
                batch[key] = self.obs_norm(batch[key])
        if self.return_stats is not None:
            batch["next", "reward"] = self._normalised_rewards(batch)
        if self.reward_clip is not None:
            batch["next", "reward"] = batch["next", "reward"].clamp(-self.reward_clip,
                                                                    self.reward_clip)
        if self.anneal_lr_steps:
            for group in self.optimizer.param_groups:
                group["lr"] = self.lr * max(0.0, 1.0 - self.env_steps / self.anneal_lr_steps)
        self.env_steps += batch.numel()
        with torch.no_grad():
            self.advantage(batch)                   # time-ordered batch: GAE over its episodes
        data = {key: batch.get(key).flatten(0, batch.ndim - 1) for key in LOSS_KEYS}
        metrics = {}
        for _ in range(self.epochs):
            for index in torch.randperm(batch.numel()).split(self.minibatch_size):
                losses = self.minibatch_losses({key: value[index]
                                                for key, value in data.items()})
                loss = losses["loss_objective"] + losses["loss_critic"] + losses["loss_entropy"]
                self.optimizer.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(self.parameters, self.max_grad_norm)
                self.optimizer.step()
                self.updates += 1
                metrics = {k: float(losses[k].detach()) for k in
                           ("loss_objective", "loss_critic", "loss_entropy", "entropy")
                           if k in losses}
        if self.obs_norm is not None:
            self.obs_norm.update(raw)
        return metrics

    def losses(self, minibatch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """ClipPPOLoss's terms on a minibatch (`LOSS_KEYS`), in its order: the advantage
        standardised over the minibatch; the clipped surrogate of the ratio of the current to the
        acting policy; the entropy (analytic, or from one reparameterised draw for the tanh head,
        which has no closed form); the critic's squared error to GAE's value target (the more
        pessimistic of the clipped and unclipped predictions with `clip_value`). Each is its
        minibatch mean; the coefficients and clip bounds are ClipPPOLoss's own buffers."""
        reference = self.loss   # ClipPPOLoss: its coefficients and bounds
        advantage = minibatch["advantage"]
        if advantage.numel() > 1:   # as ClipPPOLoss: one sample has no std (a level of the
            # hierarchy that acted once in a batch leaves a one-sample last minibatch: NaN)
            advantage = (advantage - advantage.mean()) / advantage.std().clamp_min(ADVANTAGE_EPS)
        head = self.policy_net(minibatch["observation"])
        if self.tanh is not None:
            dist = None
            log_prob = self.tanh.log_prob(*head, minibatch["action"])
        else:
            dist = _CategoricalFromLogits(head) if self.discrete else IndependentNormal(*head)
            log_prob = dist.log_prob(minibatch["action"])
        log_weight = (log_prob - minibatch["action_log_prob"]).unsqueeze(-1)
        gain1 = log_weight.exp() * advantage
        gain2 = log_weight.clamp(*reference._clip_bounds).exp() * advantage
        gain = torch.stack([gain1, gain2], -1).min(dim=-1).values
        if dist is None:
            loc, scale = head
            entropy = -self.tanh.draw_log_prob(loc.unsqueeze(0), scale.unsqueeze(0)).mean(0)
        else:
            entropy = dist.entropy()
        entropy = entropy.unsqueeze(-1)
        value = self.value_net(minibatch["observation"])
        target = minibatch["value_target"]
        loss_value = torch.nn.functional.mse_loss(target, value, reduction="none")
        if reference.clip_value is not None:
            old_value = minibatch["state_value"]
            bound = reference.clip_value
            clipped = old_value + (value - old_value).clamp(-bound, bound)
            loss_value = torch.maximum(loss_value, torch.nn.functional.mse_loss(
                target, clipped, reduction="none"))
        return {"loss_objective": (-gain).mean(), "entropy": entropy.detach().mean(),
                "loss_entropy": (-reference.entropy_coeff * entropy).mean(),
                "loss_critic": (reference.critic_coeff * loss_value).mean()}

    def _normalised_rewards(self, batch) -> torch.Tensor:
        """Rewards over the running std of the discounted return (the statistics of the batches
        before this one; this batch's returns join them after), clipped to +-10."""
        reward = batch["next", "reward"]                 # [..., time, 1]
        done = batch["next", "done"].to(reward.dtype)
        if self.running_return is None:
            self.running_return = torch.zeros_like(reward[..., 0, :])
        returns = []
        for t in range(reward.shape[-2]):
            self.running_return = self.running_return * self.gamma + reward[..., t, :]
            returns.append(self.running_return)
            self.running_return = self.running_return * (1.0 - done[..., t, :])
        scaled = (reward / (self.return_stats.var + 1e-8).sqrt()).clamp(-10.0, 10.0)
        self.return_stats.update(torch.stack(returns, -2).reshape(-1, 1))
        return scaled

    def state_dict(self):
        return {"loss": self.loss.state_dict(), "optimizer": self.optimizer.state_dict(),
                "updates": self.updates, "env_steps": self.env_steps,
                "obs_norm": None if self.obs_norm is None else self.obs_norm.state_dict(),
                "return_stats": (None if self.return_stats is None
                                 else (self.return_stats.state_dict(), self.running_return))}

    def load_state_dict(self, state):
        self.loss.load_state_dict(state["loss"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.updates, self.env_steps = state["updates"], state.get("env_steps", 0)
        if self.obs_norm is not None:
            self.obs_norm.load_state_dict(state["obs_norm"])
        if self.return_stats is not None:
            stats, self.running_return = state["return_stats"]
            self.return_stats.load_state_dict(stats)


def incompatibility(observation_spec, action_spec):
    if "observation" not in observation_spec:
        return "it reads a flat `observation` vector, which the task does not provide"
    if isinstance(action_spec, Categorical) and action_spec.shape == torch.Size([]):
        return None
    if isinstance(action_spec, Bounded) and action_spec.dtype in (torch.float32, torch.float64):
        return None
    return "it needs one discrete action or bounded continuous actions"


def build(cfg, observation_spec, action_spec, workdir=None):
    return PPO(cfg, observation_spec, action_spec)
