"""Statistics against hand-computed values; leaderboard, tables and plots from a fixture of
records."""
import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from bench import leaderboard, plots, reproduce
from bench.stats import estimate, verdict


def test_iqm_and_mean_match_hand_computed_values():
    est = estimate([1.0, 2.0, 3.0, 4.0, 100.0])
    assert est.n == 5
    assert est.iqm == pytest.approx(3.0)     # 25% trimmed from each end of 5 runs: mean of 2,3,4
    assert est.mean == pytest.approx(22.0)
    est = estimate([1, 2, 3, 4, 5, 6, 7, 8])
    assert est.iqm == pytest.approx(4.5)     # mean of 3,4,5,6


def test_ci_of_identical_runs_is_a_point():
    est = estimate([3.0] * 5)
    assert est.iqm_ci == (3.0, 3.0) and est.mean_ci == (3.0, 3.0)


def test_mean_ci_matches_the_normal_approximation():
    scores = np.array([0.0, 1.0] * 100)     # mean 0.5, standard error 0.5 / sqrt(200)
    est = estimate(scores, reps=4000)
    half_width = 1.96 * 0.5 / np.sqrt(200)
    assert est.mean_ci[0] == pytest.approx(0.5 - half_width, abs=0.01)
    assert est.mean_ci[1] == pytest.approx(0.5 + half_width, abs=0.01)
    assert est.iqm_ci[0] <= est.iqm <= est.iqm_ci[1]


def test_bootstrap_is_reproducible():
    assert estimate([1, 5, 2, 8, 3]) == estimate([1, 5, 2, 8, 3])


def test_estimate_is_rliables_stratified_bootstrap():
    from rliable import library as rly
    from rliable import metrics as rly_metrics

    def aggregates(x):
        return np.array([rly_metrics.aggregate_iqm(x), rly_metrics.aggregate_mean(x)])

    rng = np.random.default_rng(7)
    for n in (1, 2, 3, 5, 8, 13):
        scores = rng.normal(size=n) * 10
        np.random.seed(0)   # rliable draws from the global RNG; ours from its own, seeded alike
        point, interval = rly.get_interval_estimates({"runs": scores.reshape(-1, 1)}, aggregates,
                                                     reps=2000)
        est = estimate(scores)
        ours = [est.iqm, est.mean, *est.iqm_ci, *est.mean_ci]
        theirs = [*point["runs"], interval["runs"][0, 0], interval["runs"][1, 0],
                  interval["runs"][0, 1], interval["runs"][1, 1]]
        assert ours == pytest.approx(theirs, abs=1e-9)


def test_verdicts():
    assert verdict("min", 3.0, (2.5, 3.5), n=3) == "reproduced"
    assert verdict("min", 3.0, (1.0, 2.0), n=3) == "better"
    assert verdict("min", 3.0, (4.0, 5.0), n=5) == "worse"
    assert verdict("max", 0.9, (0.95, 1.0), n=3) == "better"
    assert verdict("max", 0.9, (0.1, 0.2), n=3) == "worse"
    assert verdict("max", None, (0.1, 0.2), n=3) == "no_reference"
    # fewer than 3 seeds: shown, never a verdict, however close
    assert verdict("max", 0.9, (0.9, 0.9), n=2) == "indicative"
    assert verdict("max", 0.9, None, n=0) == "not_run"
    assert verdict("max", 0.9, (0.9, 0.9), n=5, comparable=False) == "not_comparable"
    # a declared mismatch that no run has a value for yet (runs interrupted or never run)
    assert verdict("max", 0.9, None, n=0, comparable=False) == "not_run"
    # an interval reference: overlap reproduces, clear of it on one side does not
    assert verdict("max", 10.0, (7.0, 8.5), n=3, paper_interval=(8.0, 12.0)) == "reproduced"
    assert verdict("max", 10.0, (12.5, 13.0), n=3, paper_interval=(8.0, 12.0)) == "better"
    assert verdict("min", 10.0, (12.5, 13.0), n=3, paper_interval=(8.0, 12.0)) == "worse"


def _write_run(root: Path, task, algo, seed, steps_to_target, status="completed"):
    run = root / "ur10_tab4_5" / task / algo / f"seed_{seed}"
    run.mkdir(parents=True)
    curve = [50.0, 20.0, steps_to_target]
    pd.DataFrame({"frames": [0, 100, 200], "env_steps": [0, 100, 200], "updates": [0, 50, 150],
                  "episodes": [0, 4, 9], "wall_s": [0, 1, 2], "return_mean": [-5, 0, 5],
                   "return_std": [0, 1, 1], "success_rate": [0, 0.5, 1.0],
                   "ep_len_mean": [50, 20, 3],
                  "n_episodes": [20] * 3, "steps_to_target": curve,
                  "optimal_steps": [3.0] * 3}).to_csv(run / "eval.csv", index=False)
    final = {"env_steps": 200, "episodes": 9, "success_rate": 1.0, "return_mean": 5.0,
             "steps_to_target": steps_to_target, "optimal_steps": 3.0}
    summary = {"status": status, "task": task, "algo": algo, "seed": seed, "budget": "cpu",
               "experiment": "ur10_tab4_5", "final_metric": "steps_to_target",
               "final_metrics": final if status == "completed" else {},
               "metric_goals": {"steps_to_target": "min", "optimal_steps": "min",
                                "success_rate": "max", "return_mean": "max"},
               "env_steps": 200, "wall_s": 2.0}
    if status != "completed":
        summary["error"] = "RuntimeError: boom"
    (run / "summary.json").write_text(json.dumps(summary))


@pytest.fixture
def records(tmp_path):
    root = tmp_path / "records"
    for seed, value in enumerate([3.0, 3.0, 4.0, 3.0, 3.0]):
        _write_run(root, "ur10/reach", "dqn", seed, value)
    for seed, value in enumerate([28.0, 29.0, 30.0]):
        _write_run(root, "ur10/reach", "random", seed, value)
    _write_run(root, "ur10/reach", "dqn", 5, 0.0, status="failed")
    return root


def test_leaderboard_from_records(records, tmp_path):
    out = tmp_path / "leaderboard.csv"
    assert leaderboard.main(["--records", str(records), "--out", str(out)]) == 0
    # and again over its own output (the committed leaderboard is rewritten in place)
    assert leaderboard.main(["--records", str(records), "--out", str(out)]) == 0
    board = pd.read_csv(out)
    for column in ("task", "algo", "metric", "n_seeds", "iqm", "mean", "ci_low", "ci_high",
                   "env_steps", "wall_s", "paper_value", "paper_source", "verdict", "n_failed"):
        assert column in board.columns
    board = board[board.task == "ur10/reach"]   # the table's other rows were not run here
    row = board[(board.algo == "dqn") & (board.metric == "steps_to_target")].iloc[0]
    assert row.n_seeds == 5 and row.n_failed == 1
    assert row.iqm == pytest.approx(3.0) and row["mean"] == pytest.approx(3.2)
    assert row.paper_value == 3.0 and "Tab. 4-5" in row.paper_source
    assert row.verdict == "reproduced"
    floor = board[(board.algo == "random") & (board.metric == "steps_to_target")].iloc[0]
    # with 3 runs a 25% trim removes none: the IQM is the mean
    assert floor.paper_value == pytest.approx(32.34) and floor.iqm == pytest.approx(29.0)
    assert floor.verdict == "better"   # fewer steps than the thesis's untrained robot


# figures drawn with matplotlib (4-6 s a test): beyond the fast tier
@pytest.mark.extended
def test_reproduction_table_from_records(records, tmp_path):
    root = tmp_path
    assert reproduce.main(["experiment=ur10_tab4_5", "--no-run", "--root", str(root),
                           "--plots", str(tmp_path / "plots")]) == 0
    table = pd.read_csv(root / "tables" / "ur10_tab4_5.csv")
    dqn = table[(table.algo == "dqn") & (table.metric == "steps_to_target") &
                (table.task == "ur10/reach")].iloc[0]
    assert dqn.paper_value == 3 and dqn.n_seeds == 5 and dqn.n_failed == 1
    assert dqn.verdict == "reproduced"
    markdown = (root / "tables" / "ur10_tab4_5.md").read_text()
    assert ("| ur10/reach | dqn | steps_to_target | final evaluation "
            "| 3 (ur10_thesis Tab. 4-5 (Deep Q-Learning)) | 3.00 [3.00, 3.67] | 3.20 | 5 | 1 |  "
            "| 200 / – | reproduced |") in markdown
    assert (root / "leaderboard.csv").exists()


# figures drawn with matplotlib (4-6 s a test): beyond the fast tier
@pytest.mark.extended
def test_plots_from_records(records, tmp_path):
    out = tmp_path / "plots"
    assert plots.main(["--records", str(records), "--out", str(out)]) == 0
    curves = out / "ur10_tab4_5" / "ur10_reach_curves.png"
    bars = out / "ur10_tab4_5" / "paper_vs_ours.png"
    for path in (curves, bars):
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 10_000
    # the gallery: every figure of the three works in the papers' order, ours embedded where
    # these records made it, and a reason or the missing image's name where they did not
    from bench.gallery import FIGURES
    gallery = (out / "README.md").read_text()
    headings = [line[4:].split(":")[0] for line in gallery.splitlines() if line.startswith("### ")]
    assert headings == [figure.number for figure in FIGURES]
    embedded = re.findall(r"!\[[^]]*\]\(([^)]+)\)", gallery)
    assert {"ur10_tab4_5/ur10_reach_curves.png", "ur10_tab4_5/paper_vs_ours.png",
            "ur10/workspace_map.png", "ur10/optimal_path.png"} <= set(embedded)   # the last two
    # from the config and the arm model alone: no records
    assert all((out / image).exists() for image in embedded)
    for figure in FIGURES:
        entry = gallery.split(f"### {figure.number}:")[1].split("\n### ")[0]
        assert figure.missing in entry if figure.missing else all(
            f"]({image})" in entry or image in entry.split("Not made yet")[-1]
            for image in figure.images)


def test_leaderboard_without_records_is_a_clean_error(tmp_path, capsys):
    assert leaderboard.main(["--records", str(tmp_path / "none")]) == 2
    assert capsys.readouterr().err.startswith("error: no records folder")


def test_a_table_row_takes_the_runs_of_its_own_variant():
    from bench.stats import runs_for_row
    runs = pd.DataFrame({"task": ["t", "t", "t", "u"], "algo": ["a", "a", "a", "a"],
                         "variant": ["", "budget.total_steps=5", "", ""]})
    assert runs_for_row(runs, {"task": "t", "algo": "a"}).index.tolist() == [0, 2]
    row = {"task": "t", "algo": "a", "variant": "budget.total_steps=5"}
    assert runs_for_row(runs, row).index.tolist() == [1]
    only_variants = runs.assign(variant="budget=smoke")   # e.g. a whole experiment at smoke budget
    assert runs_for_row(only_variants, {"task": "t", "algo": "a"}).index.tolist() == [0, 1, 2]


def test_a_table_row_never_pools_the_seeds_of_two_variants():
    from bench.stats import one_variant, runs_for_row
    runs = pd.DataFrame({"task": ["t"] * 3, "algo": ["a"] * 3,
                         "variant": ["task.method=psl", "psl.stage_horizon=50,task.method=psl",
                                     "task.method=psl"]})
    exact = {"task": "t", "algo": "a", "variant": "task.method=psl"}
    assert one_variant(runs_for_row(runs, exact), exact).index.tolist() == [0, 2]
    for row in ({**exact, "variant": {"task.method": "psl"}}, {"task": "t", "algo": "a"}):
        with pytest.raises(ValueError, match="matches runs of 2 variants"):
            one_variant(runs_for_row(runs, row), row)


def test_experiments_list_their_sweeps():
    from bench.reference import experiment_sweeps
    assert experiment_sweeps("ur10_tab4_5") == []          # one sweep, from hydra.sweeper.params
    sweeps = experiment_sweeps("wbm_tab4_5")
    assert any(s["algo"] == "ppo,ppo_linear" and "kelo/navigation_active4" in s["task"]
               and s["seed"] == "0,1,2,3,4" for s in sweeps)
    assert any(s["algo"] == "sac" and "budget.total_steps" in s for s in sweeps)


def _write_whole_body_run(root: Path, algo: str, seed: int, high_returns):
    run = root / "wbm_tab8_9" / "kelo" / "whole_body" / algo / f"seed_{seed}"
    run.mkdir(parents=True)
    steps = [20000 * (i + 1) for i in range(len(high_returns))]
    pd.DataFrame({"env_steps": steps, "updates": steps, "high_return": high_returns,
                  "nav_return": [1.0] * len(steps), "man_return": [2.0] * len(steps)}
                 ).to_csv(run / "train.csv", index=False)
    final = {"frames": steps[-1], "env_steps": steps[-1], "updates": steps[-1], "episodes": 9,
             "wall_s": 1.0,
             "return_mean": 1.0, "return_std": 0.0, "success_rate": 0.0, "ep_len_mean": 2000.0,
             "n_episodes": 5, "final_error": 0.5 + seed, "ee_trajectory_length": 2.0,
             "reached": 0.0}
    pd.DataFrame([{**final, "frames": 0, "env_steps": 0, "episodes": 0}, final]).to_csv(
        run / "eval.csv", index=False)
    (run / "summary.json").write_text(json.dumps(
        {"status": "completed", "task": "kelo/whole_body", "algo": algo, "seed": seed,
         "budget": "cpu",
         "experiment": "wbm_tab8_9", "final_metric": "final_error", "final_metrics": final,
         "metric_goals": {"final_error": "min"}, "env_steps": steps[-1], "wall_s": 1.0}))


def test_training_rows_average_the_last_tenth_and_tables_split_by_paper_table(tmp_path):
    from bench.stats import load_runs, table_row_values
    root = tmp_path / "records"
    # 20 logged rows: the last 10% of the steps are the last two (380k and 400k).
    for seed in (0, 1):
        _write_whole_body_run(root, "hrl_pretrained", seed, [0.0] * 18 + [10.0 + seed, 20.0 + seed])
    runs = load_runs(root)
    spec = {"task": "kelo/whole_body", "algo": "hrl_pretrained", "metric": "high_return",
            "from": "train"}
    assert sorted(table_row_values(runs, spec)) == [15.0, 16.0]
    assert reproduce.main(["experiment=wbm_tab8_9", "--no-run", "--tables-only",   # tables alone
                           "--root", str(tmp_path), "--plots", str(tmp_path / "plots")]) == 0
    tables = tmp_path / "tables"
    whole, viii, ix = (pd.read_csv(tables / f"{name}.csv")
                       for name in ("wbm_tab8_9", "wbm_tab8", "wbm_tab9"))
    assert len(viii) + len(ix) == len(whole)
    assert set(viii.metric.str.split(" ").str[0]) == {"high_return", "man_return", "nav_return"}
    assert "final_error" in set(ix.metric)
    assert "high_return" not in set(ix.metric.str.split(" ").str[0])
    high = viii[viii.label == "HRL-pretrained high level"].iloc[0]
    assert high.n_seeds == 2 and high.paper_value == pytest.approx(14.3)
    assert high.verdict == "indicative" and high.protocol == "training average"
    assert high["mean"] == pytest.approx(15.5)
    assert (tables / "wbm_tab8.md").read_text().startswith("# wbm_tab8: ours vs paper")


def test_level_returns_interpolate_each_seeds_logged_points(records, tmp_path):
    """WBM Fig. 7d from train.csv: a batch that ended no episode logs no level return (NaN)."""
    from bench.stats import load_runs
    for seed, offset in enumerate([0.0, 10.0, 20.0]):
        run = records / "ur10_tab4_5" / "ur10/reach" / "dqn" / f"seed_{seed}"
        pd.DataFrame({"env_steps": [0, 100, 200, 300], "updates": [0, 1, 2, 3],
                      "high_return": [offset, np.nan, offset + 2, offset + 3],
                      "nav_return": [1.0, 2.0, np.nan, 4.0],
                      "man_return": [0.0, 0.0, 1.0, 1.0]}).to_csv(run / "train.csv", index=False)
    written = plots.level_returns(load_runs(records), tmp_path, points=4)
    assert [p.name for p in written] == ["ur10_reach_level_returns.png"]   # dqn only: random
    assert written[0].read_bytes()[:4] == b"\x89PNG"                          # logs no levels


def test_joint_plots_set_each_control_mode_beside_the_other(records, tmp_path):
    """WBM Fig. 9 from the KELO trace's `time` and joint columns: one figure per experiment, a
    column per task; records without a joint trace draw nothing."""
    from bench.stats import load_runs
    assert plots.joint_plots(load_runs(records), tmp_path) == []
    _write_run(records, "ur10/reach_fixed", "dqn", 0, 3.0)
    time = np.arange(1, 6) * 0.05
    for task in ("ur10/reach", "ur10/reach_fixed"):
        run = records / "ur10_tab4_5" / task / "dqn" / "seed_0"
        pd.DataFrame({"episode": [0] * 5, "case": [""] * 5, "step": range(5, 30, 5),
                      "base_x": 0.0, "base_y": 0.0, "ee_x": 0.7, "ee_y": 0.0, "ee_z": 0.6,
                      "goal_x": 0.8, "goal_y": 0.1, "goal_z": 0.437, "time": time,
                      "q1": time, "q2": -time, "q4": -2 + time}).to_csv(run / "trajectories.csv",
                                                                        index=False)
    written = plots.joint_plots(load_runs(records), tmp_path)
    assert [p.relative_to(tmp_path).as_posix() for p in written] == [
        "ur10_tab4_5/joint_positions.png"]
    assert written[0].read_bytes()[:4] == b"\x89PNG"
