"""The runner end to end at smoke budgets: every task x algo, the record, determinism, resume."""
import functools
import json
import os
import signal
import time
from pathlib import Path

import pandas as pd
import pytest
import torch

import algos
from bench import plots, pretrained, runner
from bench.config import options, task_specs, validate
from bench.record import CHECKPOINT, EVAL_COLUMNS
from bench.reliability import KILL_RUNS, with_values
from tests.conftest import ForkedCli, compose_cfg, in_fork, run_cli, saved_after_evaluations


@functools.cache
def _specs(task: str) -> tuple:
    name, *extra = task.split()
    return task_specs(compose_cfg(f"task={name}", *extra).task)


@functools.cache
def _needs_runs(algo: str) -> bool:
    """An algorithm over finished runs that its config must name (the KELO hierarchy over
    pretrained levels, PSL's chaining): tested with such runs in test_kelo and test_psl_env."""
    return any(not run for run, _ in pretrained.roles(compose_cfg(f"algo={algo}").algo).values())


def _can_act(task: str, algo: str) -> bool:
    """Pairs the suite refuses (Q-tables or DQN on continuous actions) are tested in
    test_bad_input. Decided from the task's specs, one build per task: a config check of every
    pair composes each (~2 min in each test process); each pair's test runs the full check."""
    return not _needs_runs(algo) and not algos.module(algo).incompatibility(*_specs(task))


MANIPULATION = ("robosuite", "metaworld", "kitchen", "obstructed")
TASK_CONFIGS = [t for t in options("task") if not t.endswith("/base")]
# Smoke runs check the pipeline, not learning: episodes cut short where a family's are long (a
# KELO navigation evaluation is 4 episodes of up to 1200 steps, 48x a 300-step smoke run: at 50
# steps each, the evaluations still play all 4 goals) and the manipulation suites'
# (renderer-bound, 40-55 ms an image) at 3 steps, over 6 training steps.
SHORT_EPISODES = {"kelo": "task.max_episode_steps=100 task.eval_max_episode_steps=50",
                  # UR10's reach and pick-and-place evaluations: 3 episodes of <= 50 steps; one
                  "ur10": "budget.eval_episodes=1",
                  # DMC's and gym's episodes run 500 and 1000 steps, and each evaluation plays one
                  **{family: "task.max_episode_steps=100" for family in ("dmc", "gym")},
                  **{family: "task.horizon=3 budget.total_steps=6 budget.eval_every=6"
                     for family in MANIPULATION}}


# DrQ-v2's 1024-unit actor and critics (the official size) cost ~2 s of orthogonal init (QR) a
# build, more than a smoke run's ten steps: the same code at 64 units.
SMOKE_ALGO_OVERRIDES = {"drqv2": ("algo.hidden_dim=64",)}


def _short(task: str) -> str:
    return f"{task} {SHORT_EPISODES.get(task.split('/')[0], '')}".strip()


# DMC from pixels at 20-step episodes over 40 steps: each step renders a frame (~20 ms, half of
# it dm_control making a camera for it) and runs the encoder on it.
PIXEL_DMC = "dmc/cartpole_swingup task.max_episode_steps=20 budget.total_steps=40 task.obs=fixed"
SMOKE_TASKS = ([_short(t) for t in TASK_CONFIGS if not t.startswith(MANIPULATION)]
               + [PIXEL_DMC])
# CleanRL's presets are options of sac.py and ppo.py: one task each, not every task again.
PRESETS = {"sac_cleanrl": "ur10/reach_continuous", "ppo_cleanrl": "dmc/cartpole_swingup"}
PAIRS = [(task, algo) for task in SMOKE_TASKS for algo in options("algo")
         if algo not in PRESETS and _can_act(task, algo)]
PAIRS += [(_short(task), algo) for algo, task in PRESETS.items()]
# The manipulation suites' E2E baselines on every task (PSL appendix §E): SAC from state, DrQ-v2
# from the wrist and fixed cameras; every other algorithm on one task of each suite.
PAIRS += [(_short(task), "sac") for task in TASK_CONFIGS if task.startswith(MANIPULATION)]
PAIRS += [(f"{_short(task)} task.obs=wrist+fixed", "drqv2") for task in TASK_CONFIGS
          if task.startswith(MANIPULATION)]
PAIRS += [(_short(task), algo)
          for task in ("robosuite/lift", "metaworld/assembly", "kitchen/ms3", "obstructed/push")
          for algo in options("algo")
          if algo not in ("sac", "drqv2", *PRESETS) and _can_act(task, algo)]
# PSL's env under its learners: SAC on the local state, DrQ-v2 on the wrist camera (PSL's own).
# One task of each suite, each learner, at 5-step stages over 10 steps (each episode's reset runs
# the Sequencing: vision, IK and a motion plan); learning across a kill is test_killed_run's.
PSL_TASKS = ("robosuite/lift", "metaworld/assembly", "kitchen/microwave", "obstructed/push")
PSL_SHORT = "psl.stage_horizon=5 budget.total_steps=10 budget.eval_every=10"
PAIRS += [(f"{task} task.method=psl task.obs={obs} {PSL_SHORT}", algo) for task in PSL_TASKS
          for obs, algo in (("local_state", "sac"), ("wrist", "drqv2"))]


def train(run_dir: Path, *overrides, timeout=600):
    return run_cli("bench.train", *overrides, "progress=false", f"hydra.run.dir={run_dir}",
                   timeout=timeout)


def _pair_id(task: str, algo: str) -> str:
    """The task, the options that make the pair (not the ones that shorten it) and the algo."""
    shortening = ("budget.", "task.horizon=", "task.max_episode_steps=",
                  "task.eval_max_episode_steps=", "psl.stage_horizon=")
    return " ".join(o for o in task.split() if not o.startswith(shortening)) + f"-{algo}"


@pytest.mark.parametrize("task,algo", [
    pytest.param(task, algo, id=_pair_id(task, algo),
                 marks=[pytest.mark.slow] if "task.method=psl" in task or algo == "drqv2" else [])
    for task, algo in PAIRS])
def test_every_task_and_algo_at_smoke_budget(tmp_path, task, algo):
    """The run's config check and the runner, as `bench.train` calls them (the command line
    around them is the same for every pair: the tests below run it). The check runs here, and
    builds the task for its specs once per test process; the run in a fork, which reuses that
    build's compiled scene."""
    task, *extra = task.split()
    cfg = compose_cfg(f"task={task}", f"algo={algo}", "budget=smoke", "progress=false", *extra,
                      *SMOKE_ALGO_OVERRIDES.get(algo, ()))
    validate(cfg)
    summary = in_fork(runner.train, cfg, tmp_path / "run")
    assert summary["status"] == "completed", summary.get("traceback")
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["status"] == "completed"
    assert (summary["task"], summary["algo"]) == (task, algo)
    assert summary["env_steps"] == cfg.budget.total_steps
    assert summary["final_metric"] in summary["final_metrics"]
    evaluations = pd.read_csv(tmp_path / "run" / "eval.csv")
    assert evaluations.env_steps.iloc[[0, -1]].tolist() == [0, cfg.budget.total_steps]


def test_the_command_line_runs_a_pair_and_prints_its_summary_line(tmp_path):
    result = train(tmp_path / "run", "task=ur10/reach", "algo=dqn", "budget=smoke")
    assert result.returncode == 0, result.stderr[-2000:]
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["status"] == "completed"
    assert result.stdout.strip().splitlines()[-1].startswith("completed: ur10/reach dqn seed=0")


def test_record_schema(tmp_path):
    run = tmp_path / "run"
    assert train(run, "budget=smoke").returncode == 0
    assert {p.name for p in run.iterdir()} >= {"config.yaml", "eval.csv", "train.csv",
                                               "summary.json", "checkpoint"}
    eval_csv = pd.read_csv(run / "eval.csv")
    assert list(eval_csv.columns[:len(EVAL_COLUMNS)]) == list(EVAL_COLUMNS)
    assert {"steps_to_target", "optimal_steps"} <= set(eval_csv.columns)
    assert (eval_csv.frames == eval_csv.env_steps).all()  # action_repeat 1
    assert eval_csv.env_steps.tolist() == [0, 150, 300]
    summary = json.loads((run / "summary.json").read_text())
    for key in ("status", "task", "algo", "seed", "budget", "final_metrics", "env_steps", "wall_s",
                "versions", "git_commit"):
        assert key in summary
    assert summary["final_metrics"]["steps_to_target"] == eval_csv.steps_to_target.iloc[-1]
    assert {"torch", "torchrl", "tensordict", "mujoco"} <= set(summary["versions"])
    # which processor and kernel path made the numbers (a replay elsewhere may differ in them)
    assert summary["machine"]["cpu"]
    assert summary["machine"]["torch_cpu_capability"] == torch.backends.cpu.get_cpu_capability()
    assert "env_steps" in pd.read_csv(run / "train.csv").columns
    # rerunning a completed run changes nothing
    before = (run / "eval.csv").read_text()
    assert train(run, "budget=smoke").returncode == 0
    assert (run / "eval.csv").read_text() == before


def test_ur10_traces_the_tip_at_every_evaluation_for_fig_4_12(tmp_path):
    run = tmp_path / "run"
    assert train(run, "task=ur10/reach_fixed", "algo=dqn", "budget=smoke").returncode == 0
    paths = pd.read_csv(run / "trajectories.csv")
    evaluations = pd.read_csv(run / "eval.csv")
    assert sorted(paths.env_steps.unique()) == evaluations.env_steps.tolist()   # every one
    assert (paths.groupby("env_steps").episode.max() == 0).all()   # its first episode
    first = paths[paths.env_steps == 0]
    assert first.step.tolist() == list(range(1, len(first) + 1))   # every step of it
    assert len(first) == evaluations.ep_len_mean.iloc[0]
    assert (paths.groupby("env_steps").train_episodes.first().values
            == evaluations.episodes.values).all()
    from bench.stats import load_runs
    written = plots.tip_paths(load_runs(tmp_path), tmp_path / "plots", at_episodes=(0, 1))
    assert [p.name for p in written] == ["ur10_reach_fixed_tip_paths.png"]


def _eval_without_wall(run: Path) -> pd.DataFrame:
    return pd.read_csv(run / "eval.csv").drop(columns=["wall_s"])


@pytest.mark.parametrize("algo", ["dqn", "qlearning", "random"])
def test_same_seed_same_eval_csv(tmp_path, algo):
    overrides = [f"algo={algo}", "budget=smoke", "budget.total_steps=650", "budget.eval_every=325",
                 "algo.learning_starts_batches=2" if algo == "dqn" else "seed=3"]
    for name in ("a", "b"):
        assert train(tmp_path / name, *overrides).returncode == 0
    pd.testing.assert_frame_equal(_eval_without_wall(tmp_path / "a"),
                                  _eval_without_wall(tmp_path / "b"))
    other = train(tmp_path / "c", *[o for o in overrides if not o.startswith("seed=")], "seed=1")
    assert other.returncode == 0
    assert not _eval_without_wall(tmp_path / "c").equals(_eval_without_wall(tmp_path / "a")) or \
        algo == "qlearning"  # an untrained greedy table can score identically across seeds


RESUMABLE = {
    # What bench.reliability kills at random times, at half its length: each kill (after the
    # second evaluation) still lands with learning under way, and half the steps are half the
    # test (bench.reliability runs them 4x longer: a kill anywhere in learning).
    "dqn": with_values(KILL_RUNS["dqn"], {"budget.total_steps": 600, "budget.eval_every": 150}),
    "sac": with_values(KILL_RUNS["sac"], {"budget.total_steps": 400, "budget.eval_every": 100,
                                          "algo.learning_starts": 128}),
    "ppo": with_values(KILL_RUNS["ppo"], {"budget.total_steps": 600, "budget.eval_every": 150,
                                          "algo.frames_per_batch": 75}),
    # DrQ-v2's replay samples completed episodes only: 50-step ones, learning from the second
    "drqv2": [*with_values(KILL_RUNS["drqv2"], {"budget.total_steps": 200,
                                                "budget.eval_every": 50,
                                                "algo.num_seed_frames": 120,
                                                "algo.num_expl_steps": 20}),
              "task.max_episode_steps=50"],
    # PSL: killed mid-stage (episodes are 25-50 learner steps), the stage index, its start pose
    # and the Sequencing state come back from the checkpoint
    "psl_sac": ["task=metaworld/assembly", "task.method=psl", "task.obs=local_state",
                "algo=sac", "budget.total_steps=150", "budget.eval_every=50",
                "budget.eval_episodes=1", "algo.learning_starts=32", "algo.batch_size=32"],
    # three learners, an option running across the kill, and a high-level transition left open
    # at a batch end
    "hrl_joint": ["task=kelo/whole_body", "task.max_episode_steps=120",
                  "task.eval_max_episode_steps=120", "algo=hrl_joint",
                  "budget.total_steps=600", "budget.eval_every=150", "budget.eval_episodes=1",
                  "algo.frames_per_batch=75", "algo.n_low=7", "algo.low.epochs=2",
                  "algo.high.epochs=2"],
}


@pytest.mark.slow
@pytest.mark.parametrize("algo", list(RESUMABLE))
def test_killed_run_resumes_to_the_same_eval_csv(tmp_path, algo):
    overrides = [*RESUMABLE[algo], "budget=smoke"]
    assert train(tmp_path / "whole", *overrides).returncode == 0

    killed = tmp_path / "killed"
    process = ForkedCli("bench.train", *overrides, "progress=false", f"hydra.run.dir={killed}")
    deadline = time.time() + 300
    while time.time() < deadline and process.poll() is None:
        if saved_after_evaluations(killed, 2):   # the second after step 0
            process.send_signal(signal.SIGKILL)  # no chance to save anything on the way out
            break
        time.sleep(0.05)
    process.wait()
    assert process.returncode == -signal.SIGKILL, "the run finished before it could be killed"
    assert not (killed / "summary.json").exists() or \
        json.loads((killed / "summary.json").read_text())["status"] != "completed"
    # the checkpoint it resumes from was written with learning under way
    assert torch.load(killed / CHECKPOINT, weights_only=False)["counters"]["updates"] > 0

    resumed = train(killed, *overrides)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    pd.testing.assert_frame_equal(_eval_without_wall(killed),
                                  _eval_without_wall(tmp_path / "whole"))
    train_whole = pd.read_csv(tmp_path / "whole" / "train.csv").drop(columns=["fps"])
    train_resumed = pd.read_csv(killed / "train.csv").drop(columns=["fps"])
    pd.testing.assert_frame_equal(train_resumed, train_whole)
    assert json.loads((killed / "summary.json").read_text())["updates"] > 0


@pytest.mark.slow
def test_a_checkpoint_write_that_fails_midway_leaves_the_previous_one_to_resume(tmp_path,
                                                                               monkeypatch):
    """Disk full while the fourth checkpoint (300 steps) is being written: the write stops
    half-way, the run is recorded as failed, no temporary file is left, and the same command
    resumes from the third (200 steps, learning under way) to the uninterrupted run's eval.csv
    and train.csv."""
    import errno
    overrides = [*RESUMABLE["sac"], "budget=smoke"]
    assert train(tmp_path / "whole", *overrides).returncode == 0
    real_fdopen, writes = os.fdopen, []

    def disk_full_on_the_fourth_checkpoint(fd, *args, **kwargs):
        handle = real_fdopen(fd, *args, **kwargs)
        if os.readlink(f"/proc/self/fd/{fd}").split("/")[-1].startswith(".state.pt."):
            writes.append(fd)
            if len(writes) == 4:
                real_write = handle.write

                def write_half_then_fail(data):
                    real_write(data[: len(data) // 2])
                    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
                handle.write = write_half_then_fail
        return handle

    run = tmp_path / "run"
    with monkeypatch.context() as patch:   # the fork that runs the CLI inherits it
        patch.setattr(os, "fdopen", disk_full_on_the_fourth_checkpoint)
        failed = train(run, *overrides)
    assert failed.returncode == 1
    summary = json.loads((run / "summary.json").read_text())
    assert summary["status"] == "failed" and "No space left on device" in summary["error"]
    assert sorted(p.name for p in (run / "checkpoint").iterdir()) == ["state.pt"]
    state = torch.load(run / CHECKPOINT, weights_only=False)
    assert state["counters"]["env_steps"] == 200 and state["counters"]["updates"] > 0

    assert train(run, *overrides).returncode == 0
    pd.testing.assert_frame_equal(_eval_without_wall(run), _eval_without_wall(tmp_path / "whole"))
    pd.testing.assert_frame_equal(pd.read_csv(run / "train.csv").drop(columns=["fps"]),
                                  pd.read_csv(tmp_path / "whole" / "train.csv").drop(
                                      columns=["fps"]))


def test_interrupted_run_is_recorded_and_resumes(tmp_path):
    run = tmp_path / "run"
    overrides = ["algo=qlearning", "budget=smoke", "budget.total_steps=200000",
                 "budget.eval_every=1000"]
    process = ForkedCli("bench.train", *overrides, "progress=false", f"hydra.run.dir={run}")
    deadline = time.time() + 300
    while time.time() < deadline and not (run / "eval.csv").exists():
        time.sleep(0.05)
    time.sleep(1.0)
    process.send_signal(signal.SIGTERM)
    assert process.wait(timeout=120).returncode == 128 + signal.SIGTERM   # checkpointed, not done
    summary = json.loads((run / "summary.json").read_text())
    assert summary["status"] == "interrupted" and summary["signal"] == "SIGTERM"
    assert 0 < summary["env_steps"] < 200000


@pytest.mark.slow
def test_one_process_per_run_folder_and_a_killed_holder_does_not_block_its_resume(tmp_path):
    run = tmp_path / "run"
    overrides = ["algo=qlearning", "budget=smoke", "budget.total_steps=200000",
                 "budget.eval_every=1000", "progress=false", f"hydra.run.dir={run}"]
    first = ForkedCli("bench.train", *overrides)
    deadline = time.time() + 300
    while time.time() < deadline and not (run / "eval.csv").exists():
        time.sleep(0.05)
    second = run_cli("bench.train", *overrides)
    assert second.returncode == 2
    assert second.stderr.strip() == (f"error: {run} is in use by another run (pid {first.pid}); "
                                     "wait for it to end or give another folder")
    assert first.poll() is None                       # the holder runs on, untouched
    first.send_signal(signal.SIGKILL)
    first.wait()
    # the kernel freed the dead holder's lock: the same command resumes the run (stopped here
    # by SIGTERM once it is under way: interrupted, not refused)
    resumed = ForkedCli("bench.train", *overrides)
    lock = run / ".lock"
    while time.time() < deadline and lock.read_text().strip() != str(resumed.pid):
        time.sleep(0.05)
    time.sleep(1.0)
    resumed.send_signal(signal.SIGTERM)
    result = resumed.wait(timeout=120)
    assert result.returncode == 128 + signal.SIGTERM, result.stderr[-2000:]
    assert json.loads((run / "summary.json").read_text())["status"] == "interrupted"


def test_failed_run_in_a_sweep_is_recorded_and_the_sweep_goes_on(tmp_path):
    sweep = tmp_path / "sweep"
    result = run_cli("bench.train", "-m", "budget=smoke", "algo=random",
                     "task.reward.shaping=progress,no_such_shaping", "progress=false",
                     f"hydra.sweep.dir={sweep}")
    assert result.returncode == 0, result.stderr[-2000:]
    statuses = {p.parent.parent.name: json.loads(p.read_text())
                for p in sweep.rglob("summary.json")}
    assert len(statuses) == 2
    failed = [s for s in statuses.values() if s["status"] == "failed"]
    completed = [s for s in statuses.values() if s["status"] == "completed"]
    assert len(failed) == 1 and len(completed) == 1
    assert "no_such_shaping" in failed[0]["error"]

    board = tmp_path / "board.csv"
    assert run_cli("bench.leaderboard", "--records", str(sweep),
                   "--out", str(board)).returncode == 0
    rows = pd.read_csv(board, keep_default_na=False)
    # the two runs differ in config, so each is its own row: the failed one counts as a failure
    failed_row = rows[rows.variant.str.contains("no_such_shaping")]
    assert failed_row.n_failed.tolist() == [1] and failed_row.n_seeds.tolist() == [0]
    assert failed_row.verdict.tolist() == ["not_run"]
    assert failed_row.note.tolist() == ["no completed run"]
    completed_rows = rows[~rows.variant.str.contains("no_such_shaping")]
    assert (completed_rows.n_seeds == 1).all() and (completed_rows.n_failed == 0).all()


def test_single_failed_run_exits_nonzero_with_one_line(tmp_path):
    result = train(tmp_path / "run", "budget=smoke", "task.reward.shaping=no_such_shaping")
    assert result.returncode == 1
    assert "Traceback" not in result.stdout + result.stderr
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["status"] == "failed"


def test_an_experiment_names_its_runs_and_sets_its_budget():
    from tests.conftest import compose_cfg
    cfg = compose_cfg("experiment=ur10_tab4_5")
    assert cfg.name == "ur10_tab4_5" and cfg.budget.name == "cpu"
    assert compose_cfg("experiment=ur10_tab4_5", "budget=smoke").budget.name == "smoke"
    assert compose_cfg().name == "demo"


@pytest.mark.extended
@pytest.mark.slow
@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_vectorised_collection_steps_every_env(tmp_path, algo):
    extra = ["algo.frames_per_batch=400"] if algo == "ppo" else ["algo.learning_starts=400"]
    result = train(tmp_path / "run", "task=dmc/cartpole_swingup", f"algo={algo}", "budget=smoke",
                   "num_envs=4", "budget.total_steps=2400", "budget.eval_every=1200", *extra)
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["env_steps"] == 2400
    # 4 envs x 600 agent steps: each DMC episode is 500 agent steps, so 4 ended episodes
    assert summary["episodes"] == 4
    assert summary["updates"] > 0


def test_a_run_closes_the_envs_it_built(tmp_path, monkeypatch):
    """A sweep under the basic launcher runs job after job in one process: a run that left its
    envs open kept a PSL scene's renderers (~0.7 GB) to the end of the sweep."""
    import tasks
    from bench import runner
    built = []
    make = tasks.make

    def recording_make(*args, **kwargs):
        built.append(make(*args, **kwargs))
        return built[-1]

    monkeypatch.setattr(tasks, "make", recording_make)
    cfg = compose_cfg("task=ur10/reach", "algo=random", "budget=smoke")
    assert runner.train(cfg, tmp_path / "run")["status"] == "completed"
    assert len(built) == 2 and all(env.is_closed for env in built)   # training and evaluation
