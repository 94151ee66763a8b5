"""One verdict rule for every output, on small synthetic records: a test per defect found in the
committed tables (per-case goals, curve references, variant and training rows, one-seed verdicts,
runs that never arrived, unlike protocols, experiments pooled twice)."""
import json
import math
from pathlib import Path

import pandas as pd
import pytest
import torch
from tensordict import TensorDict

from bench import leaderboard, reproduce
from bench.reference import curve_at, load_paper_table, reference
from bench.runner import evaluate
from bench.stats import load_runs, verdict
from tasks.base import TaskInfo

SAC_40K = "budget.eval_every=10000,budget.total_steps=40000"
NAVIGATION_GOALS = {"return_mean": "max", "success_rate": "max", "time_to_goal": "min",
                    "trajectory_length": "min", "peak_deviation": "min"}


def write_run(root: Path, experiment: str, task: str, algo: str, seed: int, final: dict, *,
              variant: str = "", goals=None, arrival_metrics=(), arrived_if="success_rate",
              train: dict | None = None, eval_frames=None) -> None:
    run = root / experiment / task / algo / (f"{variant}seed_{seed}" if variant else
                                             f"seed_{seed}")
    run.mkdir(parents=True)
    steps = 1000
    rows = [{**final, "frames": f, "env_steps": f} for f in (eval_frames or [0, steps])]
    pd.DataFrame(rows).to_csv(run / "eval.csv", index=False)
    if train:
        pd.DataFrame(train).to_csv(run / "train.csv", index=False)
    (run / "summary.json").write_text(json.dumps({
        "status": "completed", "task": task, "algo": algo, "seed": seed, "budget": "cpu",
        "experiment": experiment, "variant": variant, "final_metric": "return_mean",
        "final_metrics": {"episodes": 3, **final}, "metric_goals": goals or {},
        "arrival_metrics": list(arrival_metrics), "arrived_if": arrived_if,
        "env_steps": rows[-1]["env_steps"], "frames": rows[-1]["frames"], "wall_s": 1.0}))


def navigation_run(root, algo, seed, time_to_goal, variant="", train_return=None,
                   task="kelo/navigation"):
    arrived = not math.isnan(time_to_goal)
    train = ({"env_steps": [50_000, 100_000], "updates": [1, 2],
              "episode_return": [0.0, train_return]} if train_return is not None else None)
    write_run(root, "wbm_tab4_5", task, algo, seed,
              {"return_mean": 20.0, "success_rate@g5_0": float(arrived),
               "time_to_goal@g5_0": time_to_goal}, variant=variant, goals=NAVIGATION_GOALS,
              arrival_metrics=("peak_deviation", "time_to_goal", "trajectory_length"),
              train=train)


def board_row(board, **match):
    rows = board
    for key, value in match.items():
        rows = rows[rows[key] == value]
    assert len(rows) == 1, f"{len(rows)} rows match {match}"
    return rows.iloc[0]


def test_a_per_case_metric_has_the_goal_of_its_metric(tmp_path):
    # Table V's time to (5, 0): ours 7.2-8.5 s against the thesis's 4.89 s is worse, not better
    for seed, seconds in enumerate([7.2, 7.5, 8.5]):
        navigation_run(tmp_path, "ppo", seed, seconds)
    runs = load_runs(tmp_path)
    board = leaderboard.leaderboard(runs)
    row = board_row(board, algo="ppo", metric="time_to_goal@g5_0")
    assert row.goal == "min" and row.paper_value == pytest.approx(4.89)
    assert row.verdict == "worse"
    table = reproduce.experiment_table("wbm_tab4_5", runs)
    assert board_row(table, algo="ppo", metric="time_to_goal@g5_0").verdict == "worse"


def test_a_run_that_never_arrived_has_no_time_to_goal(tmp_path):
    for seed, seconds in enumerate([5.0, 5.1, float("nan")]):
        navigation_run(tmp_path, "ppo", seed, seconds)
    row = board_row(leaderboard.leaderboard(load_runs(tmp_path)), algo="ppo",
                    metric="time_to_goal@g5_0")
    assert row.n_seeds == 2 and row.arrival == pytest.approx(2 / 3, abs=1e-4)
    assert row.iqm == pytest.approx(5.05)
    assert row.verdict == "indicative"   # two runs with a time: a number, not a verdict


def test_records_from_before_the_arrival_rule_are_left_out_of_an_arrival_metric(tmp_path):
    # HRL-pretrained's seeds 0-1 averaged the path length over every episode; seed 2 over the
    # episodes that reached: pooling the three would set two protocols in one number
    for seed, (length, reached) in enumerate([(9.0, 0.4), (8.0, 0.2), (2.0, 0.6)]):
        write_run(tmp_path, "wbm_tab8_9", "kelo/whole_body", "hrl_pretrained", seed,
                  {"ee_trajectory_length": length, "final_error": 0.1, "reached": reached},
                  arrival_metrics=("ee_trajectory_length",), arrived_if="reached")
        if seed < 2:   # an old record: its summary has no arrival declaration at all
            summary = tmp_path / "wbm_tab8_9/kelo/whole_body/hrl_pretrained" / f"seed_{seed}" \
                / "summary.json"
            old = json.loads(summary.read_text())
            del old["arrival_metrics"], old["arrived_if"]
            summary.write_text(json.dumps(old))
    table = reproduce.experiment_table("wbm_tab8_9", load_runs(tmp_path))
    path = board_row(table, label="HRL-pretrained", metric="ee_trajectory_length")
    assert path.n_seeds == 1 and path.iqm == pytest.approx(2.0)
    assert path.arrival == pytest.approx(0.6) and path.verdict == "indicative"
    assert "2 of 3 runs left out" in path.note
    error = board_row(table, label="HRL-pretrained", metric="final_error")
    assert error.n_seeds == 3 and "left out" not in error.note   # every episode, in every record


class _TwoCaseEnv:
    """Episodes alternate between case 0 (arrives at t=5 s) and case 1 (times out at 12 s)."""

    def set_seed(self, seed):
        self.episode = 0

    def rollout(self, max_steps, policy, break_when_any_done):
        case, self.episode = self.episode % 2, self.episode + 1
        arrived, n = case == 0, 3
        success = torch.zeros(n, 1, dtype=torch.bool)
        success[-1] = arrived
        return TensorDict({"next": TensorDict({
            "reward": torch.ones(n, 1), "success": success,
            "time_to_goal": torch.full((n, 1), 5.0 if arrived else 12.0),
            "final_distance": torch.full((n, 1), 0.0 if arrived else 2.0),
            "case": torch.full((n, 1), case)}, [n])}, [n])


def test_evaluation_averages_arrival_metrics_over_the_episodes_that_arrived():
    info = TaskInfo(name="kelo/navigation", metrics=("time_to_goal", "final_distance"),
                    arrival_metrics=("time_to_goal",), cases=("near", "far"))
    row = evaluate(_TwoCaseEnv(), info, algo=None, n_episodes=4, seed=0)
    assert row["success_rate"] == 0.5
    assert row["time_to_goal"] == 5.0 and row["time_to_goal@near"] == 5.0
    assert math.isnan(row["time_to_goal@far"])      # never arrived: no time to goal
    assert row["final_distance"] == 1.0             # not an arrival metric: every episode


def test_variant_and_training_rows_carry_their_paper_values(tmp_path):
    for seed in range(3):
        navigation_run(tmp_path, "sac", seed, 6.0 + seed, variant=SAC_40K, train_return=20.0)
    board = leaderboard.leaderboard(load_runs(tmp_path))
    timed = board_row(board, algo="sac", variant=SAC_40K, metric="time_to_goal@g5_0")
    assert timed.paper_value == pytest.approx(5.6) and timed.verdict == "worse"
    trained = board_row(board, algo="sac", variant=SAC_40K, metric="episode_return")
    assert trained.paper_value == pytest.approx(21.9) and trained.protocol == "training average"
    assert trained.paper_protocol == "training average"
    assert trained.verdict == "reproduced"           # 20 inside 21.9 +- 14.1
    assert trained.budget_fraction == pytest.approx(1000 / 20e6)


def test_one_seed_inside_a_wide_spread_is_indicative(tmp_path):
    navigation_run(tmp_path, "ppo", 0, 9.0, task="kelo/navigation_active4", train_return=-6.33)
    row = board_row(leaderboard.leaderboard(load_runs(tmp_path)), task="kelo/navigation_active4",
                    algo="ppo", metric="episode_return")
    assert row.paper_value == pytest.approx(12.1) and row.n_seeds == 1
    assert row.verdict == "indicative"


def test_each_curve_point_has_the_official_mean_at_its_frame_and_that_means_ci(tmp_path):
    official_20k = curve_at({"task": "cartpole_balance", "frame": 20000})
    lowest = float(official_20k.min())
    for seed in range(3):   # every seed at the lowest official seed's score
        write_run(tmp_path, "drqv2_dmc_cpu", "dmc/cartpole_balance", "drqv2", seed,
                  {"return_mean": lowest}, goals={"return_mean": "max"},
                  eval_frames=[0, 20000, 40000])
    board = leaderboard.leaderboard(load_runs(tmp_path))
    for frame in (20000, 40000):
        row = board_row(board, protocol=f"evaluation at {frame} frames")
        official = curve_at({"task": "cartpole_balance", "frame": frame})
        assert row.paper_value == pytest.approx(official.mean())
        assert official.min() < row.paper_low < row.paper_high < official.max()
    # the lowest official seed is no longer "inside the reference": its mean's CI is the test
    row = board_row(board, protocol="evaluation at 20000 frames")
    assert row.verdict == "worse"


def test_unlike_protocols_are_not_comparable(tmp_path):
    for seed in range(3):
        write_run(tmp_path, "wbm_tab6_7", "kelo/manipulation", "ppo", seed,
                  {"return_mean": 37.9, "reached": 1.0}, goals={"return_mean": "max"})
    board = leaderboard.leaderboard(load_runs(tmp_path))
    row = board_row(board, task="kelo/manipulation", metric="return_mean",
                    paper_source="wbm_thesis Tab. VI (PPO position control)")
    # the thesis's Table VI is a training average; ours is the final evaluation
    assert row.protocol == "final evaluation" and row.paper_protocol == "training average"
    assert row.verdict == "not_comparable"


def test_two_experiments_that_ran_one_config_are_two_rows(tmp_path):
    for experiment in ("psl_e2e_state_cpu", "psl_tab_c2"):   # E2E SAC on assembly, in both
        for seed in range(3):
            write_run(tmp_path, experiment, "metaworld/assembly", "sac", seed,
                      {"return_mean": 1.0, "success_rate": 1.0}, goals={"success_rate": "max"})
    board = leaderboard.leaderboard(load_runs(tmp_path))
    rows = board[(board.task == "metaworld/assembly") & (board.metric == "success_rate")
                 & (board.n_seeds > 0)]
    assert sorted(rows.experiment) == ["psl_e2e_state_cpu", "psl_tab_c2"]
    assert set(rows.n_seeds) == {3}


def test_every_paper_value_in_a_table_is_in_the_leaderboard():
    """One mapping: the committed leaderboard has a row, with its paper value, for every row of
    every committed table that has runs (an experiment not run yet, a GPU one, has a table of
    `not_run` rows and no records for the leaderboard to read)."""
    root = Path(__file__).resolve().parents[1] / "results"
    board = pd.read_csv(root / "leaderboard.csv")
    keys = set(zip(board.task, board.algo, board.variant.fillna(""), board.metric,
                   board.protocol, board.paper_value.round(6)))
    for table in (root / "tables").glob("*.csv"):
        rows = pd.read_csv(table)
        assert "protocol" in rows, f"{table.name} is not a table of bench.reference.compare rows"
        ran = rows.n_seeds.gt(0) | ~rows.verdict.isin(["not_run", "reference_only"])
        for r in rows[rows.paper_value.notna() & ran].itertuples():
            variant = r.variant if isinstance(r.variant, str) else ""
            assert (r.task, r.algo, variant, r.metric, r.protocol,
                    round(r.paper_value, 6)) in keys, (table.name, r.task, r.algo, r.metric)


def test_a_printed_standard_deviation_is_set_against_as_the_ci_of_its_mean():
    """Thesis Tab. V prints mean ± sd of 10 trials: the verdict sets our CI against that mean's 95%
    CI (t(9) sd / sqrt(10) each side), not against the trials' spread; a ± whose kind the source
    does not state stays as printed, and numpy's population sd (CleanRL) is made a sample sd."""
    paper = pd.DataFrame([
        {"source": "s", "table": "V", "method": "PPO", "task": "t", "metric": "time_s",
         "value": 4.89, "pm": 0.16, "pm_kind": "sd", "pm_n": 10, "env_steps": None,
         "protocol": "final evaluation"},
        {"source": "s", "table": "IV", "method": "PPO", "task": "t", "metric": "time_s",
         "value": 4.89, "pm": 0.16, "pm_kind": None, "pm_n": None, "env_steps": None,
         "protocol": "final evaluation"},
        {"source": "s", "table": "C", "method": "PPO", "task": "t", "metric": "time_s",
         "value": 1442.64, "pm": 46.03, "pm_kind": "sd_pop", "pm_n": 3, "env_steps": None,
         "protocol": "final evaluation"}])

    def of(table):
        return reference({"source": "s", "table": table, "method": "PPO", "task": "t",
                          "metric": "time_s"}, paper)
    half = 2.2622 * 0.16 / math.sqrt(10)
    assert of("V").interval == pytest.approx((4.89 - half, 4.89 + half), abs=1e-4)
    assert of("IV").interval == pytest.approx((4.73, 5.05))
    assert "as printed" in of("IV").interval_kind and "CI of the mean" in of("V").interval_kind
    half = 4.3027 * 46.03 * math.sqrt(3 / 2) / math.sqrt(3)
    assert of("C").interval == pytest.approx((1442.64 - half, 1442.64 + half), abs=0.05)
    # ours overlaps the trials' spread but not the mean's CI: slower than the thesis, not a match
    ours = (5.01, 5.2)
    assert verdict("min", 4.89, ours, 3, of("V").interval) == "worse"
    assert verdict("min", 4.89, ours, 3, of("IV").interval) == "reproduced"


def test_a_reference_without_a_spread_is_a_point():
    ref = reference({"source": "ur10_thesis", "table": "4-5", "method": "Deep Q-Learning",
                     "task": "reach", "metric": "steps_to_target"}, load_paper_table())
    assert ref.value == 3 and ref.interval is None and ref.protocol == "final evaluation"
    assert ref.frames is None   # the thesis counts episodes there, not steps


def test_runs_outside_an_experiment_stand_beside_the_rows_of_their_config(tmp_path):
    """`make demo`'s one run (experiment "demo") gets the thesis's value, and one seed's verdict."""
    write_run(tmp_path, "demo", "ur10/reach_fixed", "dqn", 0, {"steps_to_target": 4.0},
              goals={"steps_to_target": "min"})
    board = leaderboard.leaderboard(load_runs(tmp_path))
    row = board_row(board, metric="steps_to_target")
    assert row.paper_value == 3 and row.verdict == "indicative"
    assert len(board) == 1    # no rows for the configs the demo did not run


# figures drawn with matplotlib (4-6 s a test): beyond the fast tier
@pytest.mark.extended
def test_damaged_records_are_skipped_with_one_line_each(tmp_path, capsys):
    from bench import plots
    for seed in range(3):
        navigation_run(tmp_path, "ppo", seed, 5.0 + seed, train_return=20.0)
    runs_dir = tmp_path / "wbm_tab4_5" / "kelo" / "navigation" / "ppo"
    truncated = runs_dir / "seed_0" / "summary.json"
    truncated.write_text(truncated.read_text()[:40])             # a run killed mid-write
    (runs_dir / "seed_1" / "eval.csv").write_text("")             # an empty table
    (runs_dir / "seed_2" / "train.csv").write_bytes(b"\x89PNG\x00\xff\xfe" * 20)   # not text
    out = tmp_path / "leaderboard.csv"
    assert leaderboard.main(["--records", str(tmp_path / "wbm_tab4_5"), "--out", str(out)]) == 0
    assert plots.main(["--records", str(tmp_path / "wbm_tab4_5"),
                       "--out", str(tmp_path / "plots")]) == 0
    err = capsys.readouterr()
    warnings = [line for line in err.err.splitlines() if line.startswith("warning: skipped")]
    assert len(warnings) == 3 and all(str(tmp_path) in line for line in warnings)
    assert "2 records read, 1 skipped" in err.out
    board = pd.read_csv(out)
    assert board_row(board, algo="ppo", metric="time_to_goal@g5_0").n_seeds == 2   # whole ones
    assert board_row(board, task="kelo/navigation", algo="ppo",
                     metric="episode_return").n_seeds == 1   # one readable train.csv
