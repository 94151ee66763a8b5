"""PSL's tables and figures from synthetic records: PSL and E2E runs of one algorithm are two rows
(and two curves), RAPS/TAMP are the paper's numbers marked reference only, and "how long to get
there" (trials or learner steps to 0.9 success; E2E's steps to its own final success) counts only
the runs that got there, with the fraction that did beside it."""
import json
from pathlib import Path

import pandas as pd
import pytest
from omegaconf import OmegaConf

from bench import leaderboard, plots, reproduce
from bench.reference import (
    experiment_config,
    experiment_tables,
    load_paper_table,
    reference,
)
from bench.stats import first_reaching, load_runs, variant_overrides
from tests.test_honest_numbers import board_row as row

pytestmark = pytest.mark.extended   # every PSL experiment's sweep at smoke budget, tabled

PSL = "task.method=psl,task.obs=local_state"


def write_run(root: Path, task: str, algo: str, seed: int, success: list[float], *,
              variant: str = "", episode_length: int = 50) -> None:
    run = root / "psl_tab_c2" / task / algo / (f"{variant}/seed_{seed}" if variant
                                               else f"seed_{seed}")
    run.mkdir(parents=True)
    steps = [1000 * i for i in range(len(success))]
    curve = pd.DataFrame({"frames": steps, "env_steps": steps,
                          "episodes": [s // episode_length for s in steps],
                          "success_rate": success, "return_mean": success,
                          "stages_completed": [2 * s for s in success]})
    curve.to_csv(run / "eval.csv", index=False)
    final = curve.iloc[-1].to_dict()
    (run / "summary.json").write_text(json.dumps({
        "status": "completed", "task": task, "algo": algo, "seed": seed, "budget": "cpu",
        "experiment": "psl_tab_c2", "variant": variant, "final_metric": "success_rate",
        "final_metrics": final, "metric_goals": {"success_rate": "max", "return_mean": "max"},
        "env_steps": steps[-1], "frames": steps[-1], "wall_s": 1.0}))


@pytest.fixture
def runs(tmp_path):
    for seed in range(3):
        # PSL gets to 0.9 at 2k learner steps (40 trials) in seeds 0-1; seed 2 never does
        psl = [0.0, 0.5, 1.0, 1.0] if seed < 2 else [0.0, 0.2, 0.6, 0.8]
        write_run(tmp_path, "metaworld/assembly", "sac", seed, psl, variant=PSL)
        # E2E, 500-step episodes, reaches its own final 0.4 at 3k steps
        write_run(tmp_path, "metaworld/assembly", "sac", seed, [0.0, 0.0, 0.2, 0.4],
                  episode_length=500)
        # PSL with 50 learner steps per stage: its own rows, never mixed into the 25-step ones
        write_run(tmp_path, "metaworld/assembly", "sac", seed, [0.0, 0.0, 0.1],
                  variant=f"psl.stage_horizon=50,{PSL}")
        # PSL on hammer never gets to 0.9
        write_run(tmp_path, "metaworld/hammer", "sac", seed, [0.0, 0.1, 0.2], variant=PSL)
    return load_runs(tmp_path)


def test_psl_and_e2e_of_one_algorithm_are_two_rows(runs):
    table = reproduce.experiment_table("psl_tab_c2", runs)
    psl = row(table, task="metaworld/assembly", label="PSL (SAC, local state)",
              metric="success_rate")
    e2e = row(table, task="metaworld/assembly", label="E2E (SAC, state)", metric="success_rate")
    longer = row(table, task="metaworld/assembly", label="PSL (SAC, local state, 50 steps/stage)",
                 metric="success_rate")
    assert psl.n_seeds == e2e.n_seeds == longer.n_seeds == 3
    assert longer["mean"] == pytest.approx(0.1)
    assert psl["mean"] == pytest.approx((1.0 + 1.0 + 0.8) / 3) and e2e["mean"] == pytest.approx(0.4)
    assert psl.paper_value == 1.0 and e2e.paper_value == 0.4
    # the paper's PSL and E2E learn from pixels with DrQ-v2: declared not comparable
    assert e2e.verdict == psl.verdict == "not_comparable" and "DrQ-v2" in psl.note


def test_raps_and_tamp_are_reference_only_with_the_reason(runs):
    table = reproduce.experiment_table("psl_tab_c2", runs)
    for method in ("RAPS", "TAMP"):
        r = row(table, task="metaworld/hammer", label=method)
        assert r.verdict == "reference_only" and r.n_seeds == 0
        assert "not in this suite" in r.note and pd.notna(r.paper_value)
    board = leaderboard.leaderboard(runs)
    assert (board.verdict == "reference_only").sum() == 6


def test_time_to_reach_counts_the_runs_that_got_there(runs):
    table = reproduce.experiment_table("psl_tab_c2", runs)
    trials = row(table, task="metaworld/assembly", label="PSL (SAC, local state)",
                 metric="episodes to success_rate >= 0.9")
    steps = row(table, task="metaworld/assembly", label="PSL (SAC, local state)",
                metric="env_steps to success_rate >= 0.9")
    assert trials.n_seeds == steps.n_seeds == 2 and trials.arrival == pytest.approx(2 / 3)
    assert trials["mean"] == 40 and steps["mean"] == 2000 and trials.goal == "min"
    e2e = row(table, task="metaworld/assembly", label="E2E (SAC, state)",
              metric="env_steps to success_rate >= final")
    assert e2e["mean"] == 3000 and e2e.arrival == 1.0
    never = row(table, task="metaworld/hammer", label="PSL (SAC, local state)",
                metric="episodes to success_rate >= 0.9")
    assert never.verdict == "no_reference" and never.n_seeds == 0 and never.arrival == 0.0
    assert never.note == "no run got there"
    unrun = row(table, task="metaworld/bin_picking", label="PSL (SAC, local state)",
                metric="episodes to success_rate >= 0.9")
    assert unrun.verdict == "not_run" and unrun.n_seeds == 0


def test_first_reaching():
    curve = pd.DataFrame({"env_steps": [0, 10, 20], "episodes": [0, 1, 2],
                          "success_rate": [0.0, 0.95, 0.5]})
    assert first_reaching(curve, "success_rate", 0.9, "episodes") == 1
    assert first_reaching(curve, "success_rate", "final", "env_steps") == 10
    assert first_reaching(curve, "success_rate", 1.0, "env_steps") is None
    flat = curve.assign(success_rate=0.0)
    assert first_reaching(flat, "success_rate", "final", "env_steps") is None   # learned nothing
    assert variant_overrides("algo.hidden=[64,64],task.method=psl") == \
        {"algo.hidden": "[64,64]", "task.method": "psl"}


def test_psl_curves_are_drawn_per_config_against_trials_too(runs, tmp_path):
    labels = plots.curve_labels("psl_tab_c2")
    assert plots._label(labels, "metaworld/assembly", "sac", PSL) == "PSL (SAC, local state)"
    assert plots._label(labels, "metaworld/assembly", "sac", "") == "E2E (SAC, state)"
    written = plots.learning_curves(runs, tmp_path / "plots")
    assert [p.name for p in written] == ["metaworld_assembly_curves.png",
                                         "metaworld_hammer_curves.png"]


PSL_EXPERIMENTS = sorted(name for name in experiment_tables() if name.startswith("psl_"))


@pytest.mark.parametrize("name", PSL_EXPERIMENTS)
def test_every_psl_row_has_its_paper_value_and_a_sweep_that_runs_it(name):
    """A row of a PSL table names a paper value that exists and a config (task, algo, variant)
    that one of the experiment's sweeps (or the experiment it names) runs: a typo would
    otherwise be a row that says `not_run` forever."""
    paper_table = load_paper_table()
    for spec in experiment_tables()[name]:
        if spec.get("paper"):
            assert reference(spec["paper"], paper_table) is not None
        if spec.get("reference_only"):
            continue
        cfg = experiment_config(spec.get("experiment", name))
        variant = spec.get("variant") or {}
        if isinstance(variant, str):   # an exact override string, as Hydra names the run
            variant = variant_overrides(variant)
        wanted = {"task": spec["task"], "algo": spec["algo"], **variant}
        assert any(_sweep_runs(cfg, sweep, wanted) for sweep in cfg.get("sweeps") or [{}]), \
            (name, spec)


def _sweep_runs(cfg, sweep, wanted: dict) -> bool:
    """Whether one sweep of an experiment runs the config `wanted` names: each key's values are
    the sweep's, else the experiment's swept ones, else its config's."""
    params = cfg.hydra.sweeper.params
    for key, value in wanted.items():
        values = sweep.get(key) or params.get(key) or OmegaConf.select(cfg, key)
        if str(value) not in str(values).split(","):
            return False
    return True
