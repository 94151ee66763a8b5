"""A uniform transition replay on preallocated tensors, for the state-based off-policy learners.

Written by hand rather than TorchRL's ReplayBuffer(LazyTensorStorage): on these CPUs TorchRL's
buffer spent ~0.5 ms extending by one transition and ~0.3 ms sampling a batch (TensorDict
validation on every call), a quarter of a DQN step at the thesis's one update per step; here both
are a few tensor copies. (DrQ-v2's pixel replay is its own, on disk: algos/drqv2.py.)
"""
from __future__ import annotations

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
