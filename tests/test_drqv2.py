"""DrQ-v2's parts against hand-computed values: augmentation, n-step replay, schedules, noise."""
import numpy as np
import pytest
import torch
import torch.nn.functional as F

from algos.drqv2 import random_shift, stddev_schedule, truncated_normal_sample
from algos.replay import FrameReplay


def test_random_shift_keeps_shape_and_moves_at_most_pad_pixels():
    torch.manual_seed(0)
    images = torch.randint(0, 256, (64, 6, 20, 20), dtype=torch.uint8)
    shifted = random_shift(images, pad=4)
    assert shifted.shape == images.shape and shifted.dtype == images.dtype
    padded = F.pad(images, (4, 4, 4, 4), mode="replicate")
    seen = set()
    for image, source in zip(shifted, padded):
        offsets = [(dy, dx) for dy in range(9) for dx in range(9)
                   if torch.equal(source[:, dy:dy + 20, dx:dx + 20], image)]
        assert offsets, "every output is the input moved by an integer offset within +-4 px"
        seen.add(offsets[0])
    assert len(seen) > 10  # offsets vary per image


def test_stddev_schedule_endpoints():
    assert stddev_schedule("linear(1.0,0.1,100000)", 0) == pytest.approx(1.0)
    assert stddev_schedule("linear(1.0,0.1,100000)", 50000) == pytest.approx(0.55)
    assert stddev_schedule("linear(1.0,0.1,100000)", 100000) == pytest.approx(0.1)
    assert stddev_schedule("linear(1.0, 0.1, 500000)", 10**7) == pytest.approx(0.1)
    assert stddev_schedule(0.2, 123) == 0.2
    with pytest.raises(ValueError):
        stddev_schedule("cosine(1,0)", 0)


def test_truncated_normal_sample_clips_noise_and_bounds_actions():
    torch.manual_seed(0)
    mu = torch.zeros(10000, 2, requires_grad=True)
    action = truncated_normal_sample(mu, std=1.0, clip=0.3)
    assert action.abs().max() <= 0.3 + 1e-6
    action.sum().backward()
    assert torch.equal(mu.grad, torch.ones_like(mu))  # straight-through gradient to the mean
    wide = truncated_normal_sample(torch.full((10000, 1), 0.9), std=1.0, clip=None)
    assert wide.max() < 1.0 and wide.min() > -1.0


def _replay(tmp_path, nstep=3, gamma=0.9, stack=3, sampling="steps"):
    return FrameReplay(tmp_path / "replay", capacity=100, frame_shape=(1, 2, 2), action_dim=1,
                       frame_stack=stack, nstep=nstep, gamma=gamma, sampling=sampling)


def _frame(position):  # each frame carries its slot position, so a sample says where it came from
    return np.full((1, 2, 2), position, np.uint8)


def test_official_sampling_draws_completed_episodes_with_all_n_steps_inside(tmp_path):
    """The official loader: a completed episode uniformly, then a start with n steps ahead in
    it; the episode in progress is never drawn."""
    replay, gamma = _replay(tmp_path, sampling="episodes"), 0.9
    assert not replay.can_sample()
    replay.add_first(_frame(0))
    for p in range(1, 5):                                   # episode 1: slots 0-4 (4 steps)
        replay.add(_frame(p), np.array([p / 10], np.float32), float(p), 1.0)
    assert not replay.can_sample()                          # still in progress
    replay.end_episode()
    replay.add_first(_frame(5))
    for p in range(6, 16):                                  # episode 2: slots 5-15 (10 steps)
        replay.add(_frame(p), np.array([p / 10], np.float32), 1.0,
                   discount=0.0 if p == 15 else 1.0)
    replay.end_episode()
    replay.add_first(_frame(16))                            # episode 3: in progress
    for p in range(17, 30):
        replay.add(_frame(p), np.zeros(1, np.float32), 100.0, 1.0)
    assert replay.can_sample()

    torch.manual_seed(0)
    obs, action, reward, discount, next_obs = replay.sample(4000)
    t = obs[:, -1, 0, 0].long().numpy()
    assert set(t) == {0, 1} | set(range(5, 13))             # never the last n-1 starts, nor 16+
    assert 0.45 < np.isin(t, [0, 1]).mean() < 0.55          # each episode half the draws
    last = next_obs[:, -1, 0, 0].long().numpy()
    assert (last == t + 3).all()                            # always the full n steps ahead
    assert action[:, 0].numpy() == pytest.approx((t + 1) / 10)   # the action taken from t
    in_first = t < 5
    expected = np.where(in_first, (t + 1) + gamma * (t + 2) + gamma ** 2 * (t + 3),
                        1 + gamma + gamma ** 2)
    assert reward[:, 0].numpy() == pytest.approx(expected, rel=1e-6)
    terminal = t == 12                                      # its third step is the termination
    assert discount[terminal, 0].numpy() == pytest.approx(0.0)
    assert discount[~terminal, 0].numpy() == pytest.approx(gamma ** 3, rel=1e-6)


def test_nstep_return_and_frame_stack_match_a_hand_computed_episode(tmp_path):
    """sampling="steps": every stored step with a next step, the n-step return cut at the end."""
    replay, gamma = _replay(tmp_path), 0.9
    rewards = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]          # slot p's reward (p=0: the reset frame)
    replay.add_first(_frame(0))
    for p in range(1, 7):
        replay.add(_frame(p), np.array([p / 10], np.float32), rewards[p],
                   discount=0.0 if p == 6 else 1.0)        # the episode terminates at slot 6
    replay.add_first(_frame(7))                            # a new episode begins
    for p in range(8, 12):
        replay.add(_frame(p), np.array([p / 10], np.float32), 10.0, 1.0)

    torch.manual_seed(0)
    obs, action, reward, discount, next_obs = replay.sample(512)
    assert obs.shape == (512, 3, 2, 2) and next_obs.shape == (512, 3, 2, 2)
    starts = set()
    for o, a, r, d, n in zip(obs, action, reward, discount, next_obs):
        t = int(o[-1, 0, 0])
        starts.add(t)
        assert t not in (6, 11), "no sample starts at an episode's last stored step"
        episode_start = 0 if t < 7 else 7
        # the stack repeats the episode's first frame before it, as a reset does
        assert [int(v) for v in o[:, 0, 0]] == [max(t - 2, episode_start),
                                                max(t - 1, episode_start), t]
        assert float(a) == pytest.approx((t + 1) / 10)
        if t < 7:
            steps = [p for p in range(t + 1, min(t + 3, 6) + 1)]       # cut at the termination
            expected = sum(gamma ** k * rewards[p] for k, p in enumerate(steps))
            expected_discount = 0.0 if steps[-1] == 6 else gamma ** 3
        else:
            steps = list(range(t + 1, t + 4))
            expected, expected_discount = sum(gamma ** k * 10.0 for k in range(3)), gamma ** 3
        assert float(r) == pytest.approx(expected, rel=1e-6)
        assert float(d) == pytest.approx(expected_discount, rel=1e-6)
        assert int(n[-1, 0, 0]) == steps[-1]
    # every start with a next step in its episode and 3 steps of lookahead stored appears
    assert starts == {0, 1, 2, 3, 4, 5, 7, 8}


def test_replay_resumes_from_its_files(tmp_path):
    replay = _replay(tmp_path, sampling="episodes")
    replay.add_first(_frame(0))
    for p in range(1, 10):
        replay.add(_frame(p), np.zeros(1, np.float32), float(p), 1.0)
    replay.end_episode()
    state = replay.state_dict()
    reopened = _replay(tmp_path, sampling="episodes")
    reopened.load_state_dict(state)
    torch.manual_seed(1)
    first = replay.sample(32)
    torch.manual_seed(1)
    second = reopened.sample(32)
    for a, b in zip(first, second):
        assert torch.equal(a, b)


def test_a_saturated_actor_still_gets_gradients_under_bf16_autocast():
    """A bf16 tanh rounds to exactly 1 past |x| ~ 3 and its gradient to 0; the heads run in fp32."""
    from algos.drqv2 import Actor
    torch.manual_seed(0)
    actor = Actor(repr_dim=64, action_dim=1, feature_dim=8, hidden=16)
    actor.policy[-1].bias.data.fill_(4.0)                     # pre-tanh ~ 4: saturated
    with torch.autocast("cpu", dtype=torch.bfloat16):
        mu = actor(torch.randn(32, 64))
    assert mu.dtype == torch.float32 and (mu < 1.0).all()
    mu.sum().backward()
    assert actor.policy[-1].bias.grad.abs().item() > 0


@pytest.mark.parametrize("precision", ["fp32", "bf16"])
def test_the_actor_update_leaves_the_critic_and_all_numbers_as_an_unfrozen_one(
        tmp_path, monkeypatch, precision):
    """The actor's loss is backpropagated with the critic frozen (no critic gradients computed,
    since the critic's next update clears them unused): three updates give every network's
    parameters to the bit of the same updates with the critic's gradients computed."""
    import contextlib

    from torchrl.data import Bounded, Composite, Unbounded

    from algos import drqv2
    from bench.config import compose_config
    cfg = compose_config("task=dmc/cartpole_swingup", "task.obs=fixed", "algo=drqv2",
                         "algo.batch_size=8", f"algo.precision={precision}").algo
    observation_spec = Composite(pixels=Unbounded((9, 84, 84), dtype=torch.uint8))
    action_spec = Bounded(-1.0, 1.0, (1,))
    generator = torch.Generator().manual_seed(0)

    def frames():
        return torch.randint(0, 256, (8, 9, 84, 84), dtype=torch.uint8, generator=generator)
    batches = [(frames(), torch.rand(8, 1, generator=generator) * 2 - 1,
                torch.rand(8, 1, generator=generator), torch.ones(8, 1), frames())
               for _ in range(3)]

    def trained(frozen, workdir):
        monkeypatch.setattr(drqv2, "frozen", frozen)
        torch.manual_seed(0)
        agent = drqv2.build(cfg, observation_spec, action_spec, workdir=workdir)
        for batch in batches:
            agent.update_networks(*batch)
        return agent

    ours = trained(drqv2.frozen, tmp_path / "frozen")
    unfrozen = trained(lambda module: contextlib.nullcontext(), tmp_path / "unfrozen")
    # the critic's gradients: its own loss's alone, against those plus the actor loss's
    assert not all(torch.equal(a.grad, b.grad) for a, b in zip(ours.critic.parameters(),
                                                               unfrozen.critic.parameters()))
    for name in ("encoder", "actor", "critic", "critic_target"):
        for key, value in getattr(ours, name).state_dict().items():
            assert torch.equal(value, getattr(unfrozen, name).state_dict()[key]), (name, key)
    assert all(p.requires_grad for p in ours.critic.parameters())   # thawed after each update


def test_replay_rss_measures_and_cleans_up(tmp_path):
    from tests.conftest import run_cli
    result = run_cli("bench.replay_rss", "--transitions", "3000", "--dir", str(tmp_path))
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.startswith("3000 transitions: fill ") and "peak RSS" in result.stdout
    assert not list(tmp_path.iterdir())   # the replay it wrote is gone
    bad = run_cli("bench.replay_rss", "--transitions", "5")
    assert bad.returncode == 2
    assert bad.stderr.strip() == "error: --transitions must be >= 1000, got 5"
