"""PPO's input standardisation and reward clipping (algos/ppo.py)."""
import pandas as pd
import pytest
import torch
from tensordict import TensorDict
from torchrl.data import Bounded, Categorical, Composite, Unbounded

import algos
import algos.ppo as ppo_module
from algos.ppo import RunningNorm
from tests.conftest import compose_cfg


def _ppo(*overrides):
    cfg = compose_cfg("task=kelo/manipulation", "algo=ppo", "algo.frames_per_batch=64",
                      "algo.minibatch_size=32", "algo.epochs=1", *overrides)
    spec = Composite(observation=Unbounded(shape=(3,)))
    return algos.build(cfg.algo, spec, Categorical(4, shape=(), dtype=torch.int64))


def _batch(n=64, seed=0):
    g = torch.Generator().manual_seed(seed)
    obs = (torch.randn(n + 1, 3, generator=g) * torch.tensor([1.0, 10.0, 0.01])
           + torch.tensor([5.0, -3.0, 0.5]))
    reward = torch.randn(n, 1, generator=g) * 50.0
    done = torch.zeros(n, 1, dtype=torch.bool)
    done[-1] = True
    return TensorDict({"observation": obs[:-1], "next": TensorDict(
        {"observation": obs[1:], "reward": reward, "done": done, "terminated": done.clone()},
        [n])}, [n])


def test_running_statistics_equal_the_moments_of_all_batches_seen():
    norm, seen = RunningNorm(3), []
    for seed in range(3):
        batch = _batch(50 + 10 * seed, seed)["observation"]
        norm.update(batch)
        seen.append(batch)
    seen = torch.cat(seen)
    torch.testing.assert_close(norm.mean, seen.mean(0))
    torch.testing.assert_close(norm.var, seen.var(0, unbiased=False), rtol=1e-4, atol=1e-7)
    standardised = norm(seen)
    torch.testing.assert_close(standardised.mean(0)[:2], torch.zeros(2), atol=1e-4, rtol=0)
    torch.testing.assert_close(standardised.std(0, unbiased=False)[:2], torch.ones(2), atol=1e-2,
                               rtol=0)


def test_the_policy_acts_on_standardised_observations_and_keeps_the_raw_ones():
    ppo = _ppo("algo.obs_norm=true")
    batch = _batch()
    td = TensorDict({"observation": batch["observation"][0]}, [])
    ppo.act(td.clone(), explore=False)                     # before any update: identity
    for _ in range(2):
        step = ppo.act(batch.exclude("next").clone(), explore=True)
        batch["action"], batch["action_log_prob"] = step["action"], step["action_log_prob"]
        raw = batch["observation"].clone()
        ppo.update(batch)
        torch.testing.assert_close(batch["observation"], raw)    # the collected batch is untouched
    torch.testing.assert_close(ppo.obs_norm.mean, batch["observation"].mean(0))
    acted = ppo.act(td.clone(), explore=False)
    assert acted["observation"].equal(td["observation"])
    logits = ppo.actor.module[0](
        TensorDict({"observation": ppo.obs_norm(td["observation"])}, []))["logits"]
    torch.testing.assert_close(acted["logits"], logits)
    # A saved policy carries its statistics.
    restored = _ppo("algo.obs_norm=true")
    restored.load_state_dict(ppo.state_dict())
    torch.testing.assert_close(restored.obs_norm.var, ppo.obs_norm.var)
    torch.testing.assert_close(restored.act(td.clone(), explore=False)["logits"], acted["logits"])


def test_rewards_are_clipped_for_learning_only(monkeypatch):
    ppo = _ppo("algo.reward_clip=1.0")
    batch = _batch()
    batch["action"] = torch.zeros(64, dtype=torch.int64)
    batch["action_log_prob"] = torch.full((64,), -1.386)
    seen = {}
    advantage = ppo.advantage

    def spy(td):
        seen["reward"] = td["next", "reward"].clone()
        return advantage(td)

    monkeypatch.setattr(ppo, "advantage", spy)
    original = batch["next", "reward"].clone()
    ppo.update(batch)
    torch.testing.assert_close(seen["reward"], original.clamp(-1.0, 1.0))
    assert seen["reward"].abs().max() == 1.0 and original.abs().max() > 1.0
    torch.testing.assert_close(batch["next", "reward"], original)


# --- CleanRL's options (conf/algo/ppo_cleanrl.yaml) -------------------------------------------
def _cleanrl_ppo(*overrides):
    cfg = compose_cfg("task=ur10/reach_continuous", "algo=ppo_cleanrl", "algo.frames_per_batch=64",
                      "algo.minibatch_size=32", "algo.epochs=1", "budget.total_steps=256",
                      *overrides)
    spec = Composite(observation=Unbounded(shape=(3,)))
    return algos.build(cfg.algo, spec, Bounded(-1.0, 1.0, shape=(2,)))


def _linear_layers(module):
    return [m for m in module.modules() if isinstance(m, torch.nn.Linear)]


def test_cleanrl_policy_is_orthogonal_with_a_state_independent_log_std():
    ppo = _cleanrl_ppo()
    actor_layers = _linear_layers(ppo.actor)
    critic_layers = _linear_layers(ppo.loss.critic_network)
    for layers, output_gain in ((actor_layers, 0.01), (critic_layers, 1.0)):
        for layer in layers:
            gain = output_gain if layer is layers[-1] else 2 ** 0.5
            w = layer.weight.detach()
            rows = min(w.shape)   # an orthogonal matrix times the gain: W W^T = gain^2 I
            gram = w @ w.T if w.shape[0] <= w.shape[1] else w.T @ w
            torch.testing.assert_close(gram, gain ** 2 * torch.eye(rows), atol=1e-5, rtol=0)
            assert not layer.bias.detach().any()
    assert actor_layers[-1].out_features == 2          # the mean only: the scale is a parameter
    out = ppo.actor(TensorDict({"observation": torch.randn(5, 3)}, [5]))
    torch.testing.assert_close(out["scale"], torch.ones(5, 2))   # exp(0) for every state


def _continuous_batch(n=64, reward=1.0, done_at=()):
    done = torch.zeros(n, 1, dtype=torch.bool)
    done[list(done_at)] = True
    return TensorDict({"observation": torch.randn(n, 3), "action": torch.zeros(n, 2),
                       "action_log_prob": torch.zeros(n),
                       "next": TensorDict({"observation": torch.randn(n, 3),
                                           "reward": torch.full((n, 1), reward), "done": done,
                                           "terminated": done.clone()}, [n])}, [n])


def test_rewards_are_scaled_by_the_running_std_of_the_discounted_return(monkeypatch):
    ppo, gamma = _cleanrl_ppo(), 0.99
    seen = []
    advantage = ppo.advantage

    def spy(td):
        seen.append(td["next", "reward"].clone())
        return advantage(td)

    monkeypatch.setattr(ppo, "advantage", spy)
    ppo.update(_continuous_batch(done_at=(31,)))
    torch.testing.assert_close(seen[0], torch.ones(64, 1))   # no statistics yet: unscaled
    returns, g = [], 0.0                                      # the first batch's returns
    for t in range(64):
        g = g * gamma + 1.0
        returns.append(g)
        g = 0.0 if t == 31 else g
    ppo.update(_continuous_batch())
    expected = 1.0 / (torch.tensor(returns).var(unbiased=False) + 1e-8).sqrt()
    torch.testing.assert_close(seen[1], torch.full((64, 1), float(expected)), rtol=1e-5, atol=0)


def test_the_learning_rate_falls_linearly_to_zero_over_the_run():
    ppo = _cleanrl_ppo()           # 256 steps, 64 per batch
    lrs = []
    for _ in range(4):
        ppo.update(_continuous_batch())
        lrs.append(ppo.optimizer.param_groups[0]["lr"])
    assert lrs == [3e-4 * f for f in (1.0, 0.75, 0.5, 0.25)]


# --- the loss written out on tensors (algos/ppo.py: PPO.losses) --------------------------------
LOSS_CASES = {
    "tanh, bounds (-1, 1)": ("algo=ppo", Bounded(-1.0, 1.0, shape=(2,))),
    "tanh, other bounds, entropy bonus": ("algo=ppo", Bounded(-0.5, 2.0, shape=(2,)),
                                          "algo.entropy_coeff=0.01"),
    "linear": ("algo=ppo_linear", Bounded(-1.0, 1.0, shape=(2,)), "algo.entropy_coeff=0.01"),
    "cleanrl (state-independent scale, value clipping)": ("algo=ppo_cleanrl",
                                                          Bounded(-1.0, 1.0, shape=(2,))),
    "discrete": ("algo=ppo", Categorical(4, shape=(), dtype=torch.int64),
                 "algo.entropy_coeff=0.01"),
}


@pytest.mark.parametrize("size", [32, 1])
@pytest.mark.parametrize("case", list(LOSS_CASES))
def test_the_loss_is_torchrls_clipppoloss_to_the_last_bit(case, size):
    """PPO.losses against ClipPPOLoss on one minibatch of a trained-on batch, from the same random
    state: every term and every gradient equal, not close. A minibatch of one sample (a level of
    the hierarchy that acted once in a batch) has no advantage std: ClipPPOLoss leaves its
    advantage as it is, where standardising it gave NaN and ended a run as diverged."""
    algo, action_spec, *overrides = LOSS_CASES[case]
    cfg = compose_cfg("task=ur10/reach_continuous", algo, "algo.frames_per_batch=64",
                      "algo.minibatch_size=32", "algo.epochs=2", "algo.clip_epsilon=0.1",
                      *overrides)
    torch.manual_seed(0)
    ppo = algos.build(cfg.algo, Composite(observation=Unbounded(shape=(3,))), action_spec)
    batch = _continuous_batch(done_at=(20, 63))
    batch["next", "reward"] = torch.randn(64, 1)
    acted = ppo.act(batch.exclude("next", "action", "action_log_prob").clone(), explore=True)
    batch["action"], batch["action_log_prob"] = acted["action"], acted["action_log_prob"]
    ppo.update(batch)                   # the policy moves off the acting one: ratios != 1, clips
    with torch.no_grad():
        ppo.advantage(batch)
    index = torch.randperm(64)[:size]
    results = []
    for compute in (lambda: ppo.loss(batch[index]),
                    lambda: ppo.losses({k: batch.get(k)[index] for k in ppo_module.LOSS_KEYS})):
        torch.manual_seed(1)
        losses = compute()
        ppo.optimizer.zero_grad()
        (losses["loss_objective"] + losses["loss_critic"] + losses["loss_entropy"]).backward()
        results.append(({k: losses[k].detach() for k in ("loss_objective", "loss_critic",
                                                         "loss_entropy", "entropy")},
                        [p.grad.clone() for p in ppo.loss.parameters()]))
    (reference, reference_grads), (ours, our_grads) = results
    for key, value in reference.items():
        assert torch.equal(ours[key], value), (key, ours[key], value)
    assert all(torch.equal(a, b) for a, b in zip(our_grads, reference_grads, strict=True))
    assert all(value.isfinite().all() for value in ours.values())
    assert reference["loss_objective"] != 0 and any(g.abs().sum() > 0 for g in our_grads)


# --- algo.compile: the loss and the draw through torch.compile, Adam fused ---------------------
@pytest.mark.extended
def test_the_compiled_loss_is_the_eager_loss_up_to_rounding():
    """Under algo.compile the same minibatch gives the eager terms and gradients to float
    rounding (the draws differ: inductor has its own random numbers; the entropy's weight is 0
    here), and the compiled draw acts inside the bounds."""
    cfg = compose_cfg("task=ur10/reach_continuous", "algo=ppo", "algo.compile=true")
    spec, action_spec = Composite(observation=Unbounded(shape=(3,))), Bounded(-0.5, 2.0, (2,))
    torch.manual_seed(0)
    ppo = algos.build(cfg.algo, spec, action_spec)
    assert ppo.optimizer.defaults["fused"] and ppo.minibatch_losses is not ppo.losses
    batch = _continuous_batch(done_at=(20, 63))
    acted = ppo.act(batch.exclude("next", "action", "action_log_prob").clone(), explore=True)
    assert action_spec.is_in(acted["action"]) and acted["action_log_prob"].isfinite().all()
    batch["action"], batch["action_log_prob"] = acted["action"], acted["action_log_prob"] - 0.1
    with torch.no_grad():
        ppo.advantage(batch)
    minibatch = {k: batch.get(k)[:32] for k in ppo_module.LOSS_KEYS}
    results = []
    for compute in (ppo.losses, ppo.minibatch_losses):
        losses = compute(minibatch)
        ppo.optimizer.zero_grad()
        (losses["loss_objective"] + losses["loss_critic"] + losses["loss_entropy"]).backward()
        results.append(([losses[k].detach() for k in ("loss_objective", "loss_critic")],
                        [p.grad.clone() for p in ppo.parameters]))
    (eager, eager_grads), (ours, our_grads) = results
    torch.testing.assert_close(ours, eager, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(our_grads, eager_grads, rtol=1e-4, atol=1e-6)
    assert eager[0] != 0 and any(g.abs().sum() > 0 for g in our_grads)


@pytest.mark.extended
def test_a_compiled_run_is_seeded(tmp_path):
    """Two compiled runs of one seed write the same eval.csv, each in a fresh interpreter (the
    second finds the first's kernels in inductor's cache): compiled kernels are deterministic."""
    from tests.conftest import run_cli
    evals = []
    for name in ("a", "b"):
        result = run_cli("bench.train", "task=gym/half_cheetah", "algo=ppo", "algo.compile=true",
                         "budget=smoke", "budget.total_steps=256", "budget.eval_every=128",
                         "budget.eval_episodes=1", "task.max_episode_steps=64",
                         "algo.frames_per_batch=64", "algo.epochs=2", "progress=false",
                         f"hydra.run.dir={tmp_path / name}", fresh=True)
        assert result.returncode == 0, result.stderr[-2000:]
        evals.append(pd.read_csv(tmp_path / name / "eval.csv").drop(columns=["wall_s"]))
    assert len(evals[0]) == 3 and evals[0]["updates"].iloc[-1] > 0
    pd.testing.assert_frame_equal(*evals)
