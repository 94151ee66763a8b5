"""bench.perf --quick writes its table: every check, both rates, ratio and target per row; ours is
measured through the seams, and the simulators are bench/baselines.py's alone."""
import ast
import platform
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from tests.conftest import ROOT, run_cli

SIMULATORS = {"mujoco", "dm_control", "dm_env", "gymnasium", "gymnasium_robotics", "robosuite",
              "metaworld", "stable_baselines3"}


def imported_modules(path) -> set[str]:
    """Every module a source file imports, at any depth (lazy imports included)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            names.add(node.module)
    return names


def test_only_baselines_imports_simulators():
    for path in sorted((ROOT / "bench").glob("*.py")):
        if path.name != "baselines.py":
            simulators = {name.split(".")[0] for name in imported_modules(path)} & SIMULATORS
            assert not simulators, f"bench/{path.name} imports {sorted(simulators)}"


def test_perf_reaches_ours_only_through_the_seams():
    # tasks.make / tasks.plain and algos.build: no family module, no algorithm's internals
    internals = {name for name in imported_modules(ROOT / "bench" / "perf.py")
                 if name.startswith(("tasks.", "algos."))}
    assert not internals


def test_p1_loops_draw_their_actions_before_the_clock_starts(monkeypatch):
    # a draw through TorchRL's spec costs a third of HalfCheetah's step: timed, it was ours alone
    import gymnasium

    import tasks
    from bench import baselines, perf
    cfg = perf._task("gym/half_cheetah")
    env = tasks.make(cfg, seed=0)
    ours, theirs = perf._ours(env, 5), baselines.gym_steps(cfg, 5)
    draws, spec_rand, box_sample = [], type(env.action_spec).rand, gymnasium.spaces.Box.sample

    def counted(side, draw):
        return lambda *args, **kwargs: draws.append(side) or draw(*args, **kwargs)
    monkeypatch.setattr(type(env.action_spec), "rand", counted("ours", spec_rand))
    monkeypatch.setattr(gymnasium.spaces.Box, "sample", counted("gym", box_sample))
    ours()
    theirs()
    assert draws == []


@pytest.mark.extended
@pytest.mark.slow
def test_perf_quick_writes_csv_and_markdown(tmp_path, monkeypatch):
    temp = tmp_path / "tmp"   # the run's temporary folder: what it leaves there, it leaves anywhere
    temp.mkdir()
    monkeypatch.setenv("TMPDIR", str(temp))
    # on every core's thread: in a fork of a pytest worker it once hung past 600 s (29 s alone)
    result = run_cli("bench.perf", "--quick", "--out", str(tmp_path), timeout=600, fresh=True)
    assert result.returncode == 0, result.stderr[-2000:]
    assert not list(temp.glob("SB3-*")), "SB3's learn() left its logger's folders behind"
    table = pd.read_csv(tmp_path / "perf.csv")
    assert {"P1", "P2", "P3", "P4"} <= set(table.check)
    assert {"ur10", "dmc", "gym"} <= set(table[table.check == "P1"].family)
    assert (table.baseline_rate > 0).all() and (table.ours_rate > 0).all()
    assert np.allclose(table.ratio, table.ours_rate / table.baseline_rate, rtol=1e-3)
    assert table.target.notna().all()
    assert (tmp_path / "perf.md").read_text().startswith("# bench.perf")
    replay = table[table.check == "P4"].iloc[0]   # the peak RSS of the replay's own process
    assert replay.at_most and replay.unit == "GiB" and 0.1 < replay.ours_rate < 64


def test_a_limit_is_met_at_or_under_it_and_a_rate_at_or_over_its_target():
    from bench.perf import Row, to_frame
    rows = [Row("P4", "psl", "replay", "", "limit", 4.0, "peak RSS", rss, "GiB", 1.0, at_most=True)
            for rss in (1.3, 4.0, 4.5)]
    rows += [Row("P1", "ur10", "reach", "state", "raw", 100.0, "ours", rate, "steps/s")
             for rate in (95.0, 80.0)]
    assert to_frame(rows).met.tolist() == [True, True, False, True, False]


HEAP_CHECK = """
import sys
from pathlib import Path
import torch
import algos

def heap():   # the brk heap, from /proc/self/maps (one or more lines: a madvise splits it)
    bounds = [int(bound, 16) for line in Path("/proc/self/maps").read_text().splitlines()
              if line.endswith("[heap]") for bound in line.split()[0].split("-")]
    return (min(bounds), max(bounds)) if bounds else (0, 0)

if sys.argv[1] == "retain":
    algos.retain_freed_memory()
block = torch.ones(1 << 26)   # 256 MiB of float32
low, high = heap()
from_heap = low <= block.data_ptr() < high
del block
print(from_heap, heap()[1] >= high)   # not trimmed (reading the maps may grow it)
"""


# two fresh interpreters (torch and TorchRL imported in each: ~12 s): beyond the fast tier
@pytest.mark.extended
@pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="glibc's malloc only")
def test_a_large_block_comes_from_the_heap_and_stays_there_when_freed():
    """After algos.retain_freed_memory (each training run and bench.perf call it) a 256 MiB block
    comes from the heap, not a fresh mapping (glibc's default past its <= 32 MiB mmap threshold,
    unmapped again at its free), and freeing it does not shrink the heap: the next request can
    take the same pages without faulting them in (0 faults in a fresh process, 65k by default; a
    small object allocated in between can split the freed block, so that count is not asserted).
    In a fresh process each, as a training run starts: a test worker's heap has a history."""
    def check(mode):
        out = subprocess.run([sys.executable, "-c", HEAP_CHECK, mode], cwd=ROOT, check=True,
                             capture_output=True, text=True).stdout.split()
        return out == ["True", "True"]
    assert check("retain") and not check("default")
