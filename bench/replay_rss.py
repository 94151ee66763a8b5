"""python -m bench.replay_rss [--transitions N] [--dir DIR]

The memory a DrQ-v2 / PSL pixel replay costs the process: fills `algos.replay.FrameReplay` with N
transitions of 3x84x84 frames (PSL's buffer is 750k), samples 200 batches of 256, and prints the
process's peak and current resident set, the fill and sample times and the bytes on disk. The
replay is written under DIR (default: a temporary folder in the working directory; ~21 KB per
transition) and removed afterwards.
"""
from __future__ import annotations

import resource
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from algos.replay import FrameReplay
from bench.config import ToolParser

EPISODE = 500   # frames per episode written (a Meta-World episode's length)


def main(argv=None) -> int:
    parser = ToolParser(description=__doc__.splitlines()[0])
    parser.add_argument("--transitions", type=int, default=750_000)
    parser.add_argument("--dir", type=Path, default=Path.cwd())
    args = parser.parse_args(argv)
    if args.transitions < 1000:
        print(f"error: --transitions must be >= 1000, got {args.transitions}", file=sys.stderr)
        return 2
    root = Path(tempfile.mkdtemp(dir=args.dir, prefix="replay_rss_"))
    try:
        replay = FrameReplay(root, args.transitions, (3, 84, 84), action_dim=4, frame_stack=3,
                             nstep=3, gamma=0.99)
        frame = np.random.default_rng(0).integers(0, 255, (3, 84, 84), dtype=np.uint8)
        action = np.zeros(4, np.float32)
        start = time.perf_counter()
        for i in range(args.transitions):
            if i % EPISODE == 0:
                if i:
                    replay.end_episode()
                replay.add_first(frame)
            else:
                replay.add(frame, action, 0.0, 1.0)
        fill_s = time.perf_counter() - start
        start = time.perf_counter()
        for _ in range(200):
            replay.sample(256)
        sample_ms = (time.perf_counter() - start) / 200 * 1e3
        current = int(Path("/proc/self/statm").read_text().split()[1]) * 4096 / 2**30
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20
        disk = sum(f.stat().st_size for f in root.iterdir()) / 2**30
        print(f"{args.transitions} transitions: fill {fill_s:.0f} s, sample(256) "
              f"{sample_ms:.1f} ms, RSS now {current:.2f} GiB, peak RSS {peak:.2f} GiB, "
              f"on disk {disk:.1f} GiB")
    finally:
        shutil.rmtree(root)
    return 0


if __name__ == "__main__":
    sys.exit(main())
