"""gym adapter: specs, its TaskInfo, and resume, mid-episode and of a killed run."""
import json
import signal
import time

import gymnasium
import numpy as np
import pandas as pd
import pytest
from torchrl.envs.utils import check_env_specs

import tasks
from tests.conftest import ForkedCli, compose_cfg, run_cli, saved_after_evaluations
from tests.test_dmc import resume_replays


def gym(name, *overrides):
    return compose_cfg(f"task=gym/{name}", *overrides).task


def test_specs_and_info():
    check_env_specs(tasks.make(gym("half_cheetah"), seed=0))
    info = tasks.info(gym("half_cheetah"))
    assert not info.has_success and info.eval_max_steps == 1000 and info.action_repeat == 1


@pytest.mark.parametrize("name,steps_before,steps_after", [
    ("half_cheetah", 990, 20),   # across TimeLimit's truncation at 1000 steps
    ("hopper", 30, 200)])        # across falls, and the reset noise drawn after each
def test_resume_mid_episode_replays_the_same_steps(name, steps_before, steps_after):
    assert resume_replays(gym(name), steps_before, steps_after)


def test_restored_physics_steps_bit_exactly():
    """`set_mujoco_state` keeps the saved contact-solver warm start (mj_forward overwrites it):
    otherwise a resumed HalfCheetah drifts by 1e-16 at once and visibly some 40 steps later."""
    import mujoco

    from tasks.base import mujoco_state, set_mujoco_state
    env = gymnasium.make("HalfCheetah-v5")
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(250):
        env.step(rng.uniform(-1, 1, 6))
    model, saved = env.unwrapped.model, env.unwrapped.data
    restored = mujoco.MjData(model)
    set_mujoco_state(model, restored, mujoco_state(model, saved))
    for action in rng.uniform(-1, 1, (100, 6)):
        for data in (saved, restored):
            data.ctrl[:] = action
            mujoco.mj_step(model, data, nstep=5)
        assert np.array_equal(saved.qpos, restored.qpos)
        assert np.array_equal(saved.qvel, restored.qvel)


@pytest.mark.slow
def test_killed_run_resumes_to_the_same_eval_csv(tmp_path):
    """SIGKILL once a checkpoint after the first evaluation is on disk, mid-episode (episodes are
    1000 steps) and before learning starts, then resume: the same eval.csv and train.csv as an
    uninterrupted run. (tests/test_runs.py checks the other families the same way.)"""
    overrides = ["task=gym/half_cheetah", "task.max_episode_steps=50", "algo=sac",
                 "budget=smoke", "budget.total_steps=500", "budget.eval_every=250",
                 "algo.learning_starts=256", "algo.batch_size=64", "progress=false"]
    whole, killed = tmp_path / "whole", tmp_path / "killed"
    assert run_cli("bench.train", *overrides, f"hydra.run.dir={whole}").returncode == 0
    process = ForkedCli("bench.train", *overrides, f"hydra.run.dir={killed}")
    deadline = time.time() + 300
    while time.time() < deadline and process.poll() is None:
        if saved_after_evaluations(killed, 1):   # the one at step 250: resume from there
            process.send_signal(signal.SIGKILL)  # no chance to save anything on the way out
            break
        time.sleep(0.05)
    process.wait()
    assert process.returncode == -signal.SIGKILL, "the run finished before it could be killed"

    resumed = run_cli("bench.train", *overrides, f"hydra.run.dir={killed}")
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert json.loads((killed / "summary.json").read_text())["status"] == "completed"
    for table, clock in (("eval.csv", "wall_s"), ("train.csv", "fps")):
        pd.testing.assert_frame_equal(pd.read_csv(killed / table).drop(columns=[clock]),
                                      pd.read_csv(whole / table).drop(columns=[clock]))
