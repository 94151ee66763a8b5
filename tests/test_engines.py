"""Sweeps on real engines (Ray, submitit: SLURM's code path without a cluster) and runs mirrored
to trackers (W&B offline, TensorBoard). Their packages are extras (`.[ray,slurm,wandb,
tensorboard]`): a newcomer without them sees these skipped with the install line; CI installs
them (.ci/run), and there a missing one fails instead of skipping."""
import importlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from tests.conftest import ROOT, run_cli


def need(module: str, extra: str):
    try:
        return importlib.import_module(module)
    except ImportError:
        if os.environ.get("CI") == "true":
            raise
        pytest.skip(f"{module} is not installed: pip install -e '.[{extra}]'")


def _sweep_in_a_fresh_interpreter(launcher: str, sweep: Path, *extra: str):
    """Engines start workers of their own (Ray's raylet, submitit's job processes): the driver
    runs as a user's would, in a new interpreter, not in a fork of the test process."""
    return subprocess.run(
        [sys.executable, "-m", "bench.train", "-m", f"hydra/launcher={launcher}", *extra,
         "budget=smoke", "algo=dqn", "seed=0,1", "progress=false", f"hydra.sweep.dir={sweep}"],
        cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT), "HYDRA_FULL_ERROR": "0"},
        capture_output=True, text=True, timeout=600, check=False)


@pytest.mark.extended
@pytest.mark.slow
@pytest.mark.parametrize("launcher,module,extra,options", [
    ("ray", "hydra_plugins.hydra_ray_launcher", "ray",
     ["+hydra.launcher.ray.init.num_cpus=2", "+hydra.launcher.ray.init.include_dashboard=false"]),
    ("submitit_local", "hydra_plugins.hydra_submitit_launcher", "slurm",
     ["hydra.launcher.timeout_min=10"]),
])
def test_a_sweep_through_an_engine_writes_records_the_leaderboard_reads(tmp_path, launcher,
                                                                        module, extra, options):
    need(module, extra)
    sweep = tmp_path / "sweep"
    result = _sweep_in_a_fresh_interpreter(launcher, sweep, *options)
    assert result.returncode == 0, result.stderr[-3000:]
    summaries = sorted(sweep.rglob("summary.json"))
    assert [s.parent.name for s in summaries] == ["seed_0", "seed_1"]
    for summary in summaries:
        record = json.loads(summary.read_text())
        assert record["status"] == "completed" and record["env_steps"] == 300
        assert len(pd.read_csv(summary.parent / "eval.csv")) == 3

    board = tmp_path / "leaderboard.csv"
    read = run_cli("bench.leaderboard", "--records", str(sweep), "--out", str(board))
    assert read.returncode == 0, read.stderr
    assert "(2 records read, 0 skipped)" in read.stdout
    row = pd.read_csv(board).set_index("metric").loc["steps_to_target"]
    assert row.n_seeds == 2 and row.algo == "dqn" and row.task == "ur10/reach_fixed"


def _record_without_clocks(run: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    return (pd.read_csv(run / "eval.csv").drop(columns=["wall_s"]),
            pd.read_csv(run / "train.csv").drop(columns=["fps"]))


SMOKE = ["task=ur10/reach_continuous", "algo=sac", "budget=smoke", "algo.learning_starts=128",
         "algo.batch_size=32", "progress=false"]


@pytest.mark.extended
def test_tensorboard_gets_every_eval_scalar_and_the_record_is_unchanged(tmp_path):
    need("tensorboard", "tensorboard")
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator
    for name, logger in (("plain", "csv"), ("tb", "tensorboard")):
        result = run_cli("bench.train", *SMOKE, f"logger={logger}",
                         f"hydra.run.dir={tmp_path / name}")
        assert result.returncode == 0, result.stderr[-2000:]
    (events,) = (tmp_path / "tb" / "tensorboard").rglob("events.out.tfevents.*")
    scalars = EventAccumulator(str(events.parent)).Reload()
    evals = pd.read_csv(tmp_path / "tb" / "eval.csv")
    logged = scalars.Scalars("eval/return_mean")
    assert [e.step for e in logged] == evals.env_steps.tolist()
    assert [e.value for e in logged] == pytest.approx(evals.return_mean.tolist(), rel=1e-6)
    assert "train/loss_qvalue" in scalars.Tags()["scalars"]
    for plain, mirrored in zip(_record_without_clocks(tmp_path / "plain"),
                               _record_without_clocks(tmp_path / "tb")):
        pd.testing.assert_frame_equal(plain, mirrored)


@pytest.mark.extended
def test_wandb_offline_writes_its_run_folder_and_the_record_is_unchanged(tmp_path):
    need("wandb", "wandb")
    mirrors = (("plain", ["logger=csv"]), ("wb", ["logger=wandb", "logger.mode=offline"]))
    for name, logger in mirrors:
        result = run_cli("bench.train", *SMOKE, *logger, f"hydra.run.dir={tmp_path / name}")
        assert result.returncode == 0, result.stderr[-2000:]
    # one W&B run per run folder, its id kept there: a resumed run logs into the run it started
    run_id = (tmp_path / "wb" / "wandb" / "run_id").read_text()
    (offline,) = (tmp_path / "wb" / "wandb").rglob(f"offline-run-*-{run_id}")
    assert (offline / f"run-{run_id}.wandb").stat().st_size > 0   # what `wandb sync` uploads
    for plain, mirrored in zip(_record_without_clocks(tmp_path / "plain"),
                               _record_without_clocks(tmp_path / "wb")):
        pd.testing.assert_frame_equal(plain, mirrored)
