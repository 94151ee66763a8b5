"""A uniform transition replay on preallocated tensors, for the state-based off-policy learners.

Written by hand rather than TorchRL's ReplayBuffer(LazyTensorStorage): on these CPUs TorchRL's
buffer spent ~0.5 ms extending by one transition and ~0.3 ms sampling a batch (TensorDict
validation on every call), a quarter of a DQN step at the thesis's one update per step; here both
are a few tensor copies.

FrameReplay is DrQ-v2's pixel replay: each frame stored once, on disk (numpy memmap under the run
directory). TorchRL's replay buffers store what they are given (the stacked observation, twice
per transition), so the episode-aware frame stacking and n-step gathering are written here, as
the official code does in its loader.
"""
from __future__ import annotations

import mmap
from pathlib import Path

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase


class TransitionReplay:
    """A ring buffer of `capacity` transitions holding `keys` of a runner batch (nested keys as
    tuples, e.g. ("next", "observation")). `sample` draws uniformly with replacement from the
    global torch generator (seeded by the runner) and returns a TensorDict of those keys."""

    def __init__(self, capacity: int, batch_size: int, keys):
        self.capacity, self.batch_size, self.keys = int(capacity), int(batch_size), tuple(keys)
        self.storage: dict | None = None   # allocated on the first extend, from its shapes
        self.cursor, self.size = 0, 0

    def __len__(self) -> int:
        return self.size

    def extend(self, batch: TensorDictBase) -> None:
        """Append every transition of `batch` (any batch shape: it is flattened)."""
        flat = batch.reshape(-1)[-self.capacity:]   # more than fits: the newest
        values = {key: flat.get(key) for key in self.keys}
        if self.storage is None:
            self.storage = {key: torch.empty((self.capacity, *value.shape[1:]), dtype=value.dtype)
                            for key, value in values.items()}
        n = flat.shape[0]
        at = (self.cursor + torch.arange(n)) % self.capacity if n > 1 else self.cursor
        for key, value in values.items():
            self.storage[key][at] = value if n > 1 else value[0]
        self.cursor = (self.cursor + n) % self.capacity
        self.size = min(self.size + n, self.capacity)

    def sample(self, batch_size: int | None = None) -> TensorDict:
        index = torch.randint(self.size, (batch_size or self.batch_size,))
        batch = TensorDict(batch_size=index.shape)
        for key, tensor in self.storage.items():
            batch.set(key, tensor[index])
        return batch

    def state_dict(self) -> dict:
        # only the filled part: a checkpoint of a fresh 1M-transition buffer stays small
        filled = None if self.storage is None else {
            key: tensor[:self.size].clone() for key, tensor in self.storage.items()}
        return {"storage": filled, "cursor": self.cursor, "size": self.size}

    def load_state_dict(self, state: dict) -> None:
        self.cursor, self.size = state["cursor"], state["size"]
        self.storage = None
        if state["storage"] is not None:
            self.storage = {}
            for key, filled in state["storage"].items():
                self.storage[key] = torch.empty((self.capacity, *filled.shape[1:]),
                                                dtype=filled.dtype)
                self.storage[key][:self.size] = filled


RELEASE_EVERY = 1000   # frames written between two releases of the replay's mapped pages


class FrameReplay:
    """Frames stored once, in time order; stacks and n-step returns are gathered at sampling.

    Slot p (absolute position; memmap row p % capacity) holds the frame seen after step p, the
    action that led to it (zeros at an episode's first frame), its reward and discount
    (0 on termination), and the position where its episode started.

    `sampling="episodes"` is the official loader's: a completed episode uniformly, then a step of
    it with all n steps ahead inside it (never the episode in progress, never a start in an
    episode's last n-1 steps). `sampling="steps"` draws any stored step with a next step, the
    episode in progress included, and cuts the n-step return at an episode's end."""

    SAMPLINGS = ("episodes", "steps")

    def __init__(self, directory: Path, capacity: int, frame_shape, action_dim: int,
                 frame_stack: int, nstep: int, gamma: float, sampling: str = "episodes"):
        if sampling not in self.SAMPLINGS:
            raise ValueError(f"sampling={sampling!r}; valid: {', '.join(self.SAMPLINGS)}")
        directory.mkdir(parents=True, exist_ok=True)
        self.capacity, self.frame_stack, self.nstep, self.gamma = (capacity, frame_stack, nstep,
                                                                   gamma)
        self.sampling = sampling
        self.episodes: list[tuple[int, int]] = []   # completed episodes: [start, end) positions
        self.size = 0  # positions written so far (absolute)
        mode = "r+" if (directory / "frames.u8").exists() else "w+"

        def array(name, dtype, shape):
            return np.memmap(directory / name, dtype=dtype, mode=mode, shape=(capacity, *shape))
        self.frames = array("frames.u8", np.uint8, frame_shape)
        self.actions = array("actions.f32", np.float32, (action_dim,))
        self.rewards = array("rewards.f32", np.float32, ())
        self.discounts = array("discounts.f32", np.float32, ())
        self.starts = array("starts.i64", np.int64, ())
        self._episode_start = 0

    def add_first(self, frame: np.ndarray) -> None:
        self._episode_start = self.size
        self._write(frame, np.zeros(self.actions.shape[1:], np.float32), 0.0, 1.0)

    def add(self, frame, action, reward: float, discount: float) -> None:
        self._write(frame, action, reward, discount)

    def end_episode(self) -> None:
        self.episodes.append((self._episode_start, self.size))

    def _write(self, frame, action, reward, discount):
        row = self.size % self.capacity
        self.frames[row], self.actions[row] = frame, action
        self.rewards[row], self.discounts[row], self.starts[row] = (reward, discount,
                                                                    self._episode_start)
        self.size += 1
        if self.size % RELEASE_EVERY == 0:
            self._release_frames()

    def _release_frames(self):
        """Unmap the frame pages this process has touched. The data stays in the file (and the
        kernel's page cache); only the process's resident set shrinks. Without it, a 750k-frame
        replay's 16 GB of pages written and sampled would all count against the process."""
        self.frames._mmap.madvise(mmap.MADV_DONTNEED)

    def __len__(self):
        return min(self.size, self.capacity)

    def _stack(self, positions: np.ndarray) -> np.ndarray:
        """[B, frame_stack * C, H, W]: each episode's first frame repeats before it (as reset
        does)."""
        oldest = max(0, self.size - self.capacity)
        floor = np.maximum(self.starts[positions % self.capacity], oldest)
        offsets = np.arange(self.frame_stack - 1, -1, -1)
        stacked = np.maximum(positions[:, None] - offsets[None, :], floor[:, None])
        frames = self.frames[stacked % self.capacity]           # [B, K, C, H, W]
        return frames.reshape(len(positions), -1, *frames.shape[-2:])

    def _sampleable_episodes(self) -> np.ndarray:
        """[E, 2] start, end of the completed episodes still whole in storage and longer than n
        steps (the oldest are overwritten first, and drop out as the official buffer's do)."""
        oldest = max(0, self.size - self.capacity)
        while self.episodes and self.episodes[0][0] < oldest:
            self.episodes.pop(0)
        spans = np.asarray(self.episodes, dtype=np.int64).reshape(-1, 2)
        return spans[spans[:, 1] - spans[:, 0] > self.nstep]

    def can_sample(self) -> bool:
        if self.sampling == "episodes":
            return len(self._sampleable_episodes()) > 0
        return self.size - max(0, self.size - self.capacity) > self.nstep + 1

    def _draw_from_episodes(self, batch_size, generator) -> np.ndarray:
        spans = self._sampleable_episodes()
        if not len(spans):
            raise RuntimeError("replay holds no completed episode longer than n-step needs")
        chosen = spans[torch.randint(len(spans), (batch_size,), generator=generator).numpy()]
        starts_per_episode = chosen[:, 1] - self.nstep - chosen[:, 0]   # t in [start, end-1-n]
        offset = (torch.rand(batch_size, generator=generator, dtype=torch.float64).numpy()
                  * starts_per_episode).astype(np.int64)
        return chosen[:, 0] + offset

    def _draw_steps(self, batch_size, generator) -> np.ndarray:
        oldest = max(0, self.size - self.capacity)
        low, high = oldest, self.size - 1 - self.nstep   # keep n steps of lookahead stored
        if high < low:
            raise RuntimeError("replay holds fewer steps than n-step needs")
        t = np.empty(batch_size, np.int64)
        todo = np.arange(batch_size)
        while len(todo):
            draw = torch.randint(low, high + 1, (len(todo),), generator=generator).numpy()
            valid = self.starts[(draw + 1) % self.capacity] == self.starts[draw % self.capacity]
            t[todo[valid]] = draw[valid]
            todo = todo[~valid]
        return t

    def sample(self, batch_size: int, generator: torch.Generator | None = None):
        """A batch of (obs, action, n-step reward, discount, obs n steps on), drawn as `sampling`
        says; with "steps" the n-step return stops early at an episode's end (termination:
        discount 0, time limit: bootstrap)."""
        t = (self._draw_from_episodes if self.sampling == "episodes"
             else self._draw_steps)(batch_size, generator)
        ahead = t[:, None] + np.arange(1, self.nstep + 1)[None, :]                # [B, n]
        same_episode = self.starts[ahead % self.capacity] == self.starts[t % self.capacity][:, None]
        in_reach = np.cumprod(same_episode, axis=1).astype(bool)
        last = ahead[np.arange(batch_size), in_reach.sum(1) - 1]
        reward, discount = np.zeros(batch_size, np.float32), np.ones(batch_size, np.float32)
        for k in range(self.nstep):
            rows = ahead[:, k] % self.capacity
            live = in_reach[:, k]
            reward += live * discount * self.rewards[rows]
            discount = np.where(live, discount * self.gamma * self.discounts[rows], discount)
        batch = (torch.from_numpy(self._stack(t)),
                 torch.from_numpy(self.actions[(t + 1) % self.capacity]),
                 torch.from_numpy(reward)[:, None], torch.from_numpy(discount)[:, None],
                 torch.from_numpy(self._stack(last)))
        self._release_frames()   # the batch is a copy: the pages it was read from can go
        return batch

    def flush(self):
        for array in (self.frames, self.actions, self.rewards, self.discounts, self.starts):
            array.flush()

    def state_dict(self):
        self.flush()  # frames live on disk; the checkpoint keeps where to continue
        return {"size": self.size, "episode_start": self._episode_start,
                "episodes": list(self.episodes)}

    def load_state_dict(self, state):
        self.size, self._episode_start = state["size"], state["episode_start"]
        self.episodes = [tuple(e) for e in state.get("episodes", [])]
