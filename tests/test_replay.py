"""algos/replay.py: the ring buffer keeps the newest transitions, samples only filled slots, and a
restored buffer samples what the saved one would have."""
import torch
from tensordict import TensorDict

from algos.replay import TransitionReplay

KEYS = ("observation", ("next", "reward"))


def batch(start: int, n: int) -> TensorDict:
    values = torch.arange(start, start + n, dtype=torch.float32)
    return TensorDict({"observation": values[:, None].repeat(1, 3),
                       "next": {"reward": values[:, None]}}, batch_size=[n])


def test_ring_buffer_keeps_the_newest_and_samples_only_them():
    replay = TransitionReplay(capacity=5, batch_size=64, keys=KEYS)
    replay.extend(batch(0, 3))
    replay.extend(batch(3, 1)[0])            # one transition, no batch dimension
    replay.extend(batch(4, 4).reshape(2, 2))  # [num_envs, time]: flattened
    assert len(replay) == 5
    drawn = replay.sample()
    assert set(drawn["observation"][:, 0].tolist()) <= {3.0, 4.0, 5.0, 6.0, 7.0}
    assert torch.equal(drawn["observation"][:, 0:1], drawn["next", "reward"])
    replay.extend(batch(100, 12))            # more than fits: the newest five
    assert set(replay.sample()["observation"][:, 0].tolist()) <= {107.0, 108.0, 109.0, 110.0,
                                                                  111.0}


def test_a_restored_buffer_continues_exactly():
    replay = TransitionReplay(capacity=8, batch_size=4, keys=KEYS)
    replay.extend(batch(0, 6))
    saved = replay.state_dict()
    generator_state = torch.get_rng_state()
    replay.extend(batch(6, 5))
    expected = replay.sample()

    restored = TransitionReplay(capacity=8, batch_size=4, keys=KEYS)
    restored.load_state_dict(saved)
    assert saved["storage"]["observation"].shape[0] == 6   # only the filled part is saved
    torch.set_rng_state(generator_state)
    restored.extend(batch(6, 5))
    got = restored.sample()
    assert all(torch.equal(got[key], expected[key]) for key in KEYS)
