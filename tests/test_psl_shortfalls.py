"""Each PSL run short of the target success is named with its cause from its own final episodes:
the Sequencing module failing, the last stage's vision check ending episodes the task had not
succeeded in, or else the learner; and the tasks a PSL row meets are counted by IQM over >= 3
seeds."""
import pandas as pd

from bench.reference import check_ends_episodes, shortfall_cause, shortfalls
from bench.reproduce import shortfalls_markdown


def final(success, held, seq_failed=0.0, stages=1):
    metrics = {"success_rate": success, "seq_failed": seq_failed, "stages_completed": held}
    metrics.update({f"stage_{k}_done": 1.0 for k in range(1, stages)})
    metrics[f"stage_{stages}_done"] = held
    return metrics


def test_each_cause_from_a_final_evaluation():
    assert shortfall_cause(final(1.0, 1.0), 0.9) == "met"
    assert shortfall_cause(final(0.9, 0.0), 0.9) == "met"          # succeeded, check missed
    assert shortfall_cause(final(0.0, 1.0, seq_failed=0.2), 0.9) == "Sequencing"
    assert shortfall_cause(final(0.0, 1.0), 0.9) == "termination check"
    assert shortfall_cause(final(0.3, 0.2), 0.9) == "learning"       # held less than it succeeded
    assert shortfall_cause(final(0.0, 0.0), 0.9) == "learning"
    # a multi-stage plan: its last stage's check, not the earlier ones
    assert shortfall_cause(final(0.0, 0.0, stages=3), 0.9) == "learning"
    assert shortfall_cause(final(0.2, 0.6, stages=3), 0.9) == "termination check"
    # the stage ran on past its check (until the task's success or its horizon): not the check's
    assert shortfall_cause(final(0.0, 1.0), 0.9, check_ends=False) == "learning"


def test_a_run_ends_its_episodes_at_the_check_unless_its_config_runs_the_stage_on(tmp_path):
    def record(name, psl):
        (tmp_path / name).mkdir()
        (tmp_path / name / "config.yaml").write_text(
            "task:\n  psl:\n" + "".join(f"    {k}: {v}\n" for k, v in psl.items()))
        return tmp_path / name
    assert check_ends_episodes(record("plain", {"end_at_last_stage": "true",
                                                "last_stage_until_success": "false"}))
    assert not check_ends_episodes(record("until", {"end_at_last_stage": "true",
                                                    "last_stage_until_success": "true"}))
    assert not check_ends_episodes(record("horizon", {"end_at_last_stage": "false"}))
    assert check_ends_episodes(tmp_path / "no_record")   # the env's defaults
    (tmp_path / "no_psl").mkdir()
    (tmp_path / "no_psl" / "config.yaml").write_text("task:\n  name: lift\n")
    assert check_ends_episodes(tmp_path / "no_psl")


def test_a_check_held_in_a_run_whose_stage_ran_on_is_the_learners_shortfall(tmp_path):
    (tmp_path / "config.yaml").write_text("task:\n  psl:\n    last_stage_until_success: true\n")
    runs = runs_frame([("kitchen/kettle", "v", 0, "completed", final(0.0, 1.0))])
    runs["run_dir"] = str(tmp_path)
    spec = {"task": "kitchen/kettle", "algo": "sac", "variant": "v", "metric": "success_rate",
            "label": "PSL (SAC, local state)"}
    assert list(shortfalls(runs, "x", [spec], 0.9).cause) == ["learning"]


def runs_frame(rows):
    # run folders that cannot exist: no eval.csv, so no history (the last test writes some)
    return pd.DataFrame([{"run_dir": f"/nonexistent-run/r{i}", "task": task, "algo": "sac",
                          "seed": seed,
                          "status": status, "experiment": "x", "variant": variant,
                          "final_metrics": metrics}
                         for i, (task, variant, seed, status, metrics) in enumerate(rows)])


def test_shortfalls_list_psl_runs_only_with_their_causes_and_count_the_tasks_met():
    psl = "task.method=psl,task.obs=local_state"
    runs = runs_frame([
        ("kitchen/kettle", psl, 0, "completed", final(0.0, 1.0)),
        ("kitchen/kettle", psl, 1, "completed", final(1.0, 1.0)),
        ("kitchen/kettle", psl, 2, "failed", {}),                          # no final evaluation
        ("kitchen/kettle", "", 0, "completed", {"success_rate": 0.0}),     # E2E: not PSL's
        ("kitchen/slide_cabinet", psl, 0, "completed", final(0.0, 0.0, seq_failed=0.1)),
        ("kitchen/slide_cabinet", "skills", 0, "completed", final(0.0, 0.0)),   # SayCan: not PSL's
    ])
    specs = [{"task": t, "algo": "sac", "variant": v, "label": label, "metric": "success_rate"}
             for t in ("kitchen/kettle", "kitchen/slide_cabinet")
             for v, label in ((psl, "PSL (SAC, local state)"), ("", "E2E (SAC, state)"))]
    specs.append({**specs[0], "reach": "converged", "x": "episodes"})   # not a final-success row
    specs.append({"task": "kitchen/slide_cabinet", "algo": "sac", "variant": "skills",
                  "label": "SayCan", "metric": "success_rate"})
    specs.append({**specs[-1], "label": None})   # an unlabelled row: not PSL's either
    short = shortfalls(runs, "x", specs, 0.9)
    assert sorted(zip(short.task, short.seed, short.cause)) == [
        ("kitchen/kettle", 0, "termination check"), ("kitchen/kettle", 1, "met"),
        ("kitchen/slide_cabinet", 0, "Sequencing")]
    assert set(short.label) == {"PSL (SAC, local state)"}

    table = pd.DataFrame([
        {"task": "kitchen/kettle", "label": "PSL (SAC, local state)", "metric": "success_rate",
         "n_seeds": 3, "iqm": 0.95},
        {"task": "kitchen/slide_cabinet", "label": "PSL (SAC, local state)",
         "metric": "success_rate", "n_seeds": 2, "iqm": 1.0},            # too few seeds to count
        {"task": "kitchen/slide_cabinet", "label": "E2E (SAC, state)", "metric": "success_rate",
         "n_seeds": 3, "iqm": 1.0}])                                       # not PSL
    text = shortfalls_markdown(table, short, 0.9)
    assert "1 of 2 (kitchen/kettle)" in text
    assert "3, 2 short of it (Sequencing 1, termination check 1)" in text
    assert ("| kitchen/kettle | PSL (SAC, local state) | 0 | 0.00 | 1.00 | 0.00 "
            "| termination check |") in text
    assert "| 1 | 1.00" not in text   # the run that met it is counted, not listed


def test_a_shortfall_says_whether_an_earlier_evaluation_reached_the_bar(tmp_path):
    """Runs ending at 0.0 alike: one that succeeded in two earlier evaluations (the policy came
    and went), one that never did, one whose check held early (a termination-check shortfall
    that had also got there), one with a gap in its eval.csv, and runs without a history (no
    eval.csv, or one without successes): those say so and are not counted either way."""
    psl = "task.method=psl,task.obs=local_state"
    curves = {0: [0.0, 1.0, 0.9, 0.0], 1: [0.0, 0.2, 0.0], 2: [0.0, 1.0, 0.0],
              3: [0.0, None, 0.95, 0.5], 4: None, 5: "no successes"}
    runs = runs_frame([("kitchen/light_switch", psl, seed, "completed",
                        final(0.0, 1.0 if seed == 2 else 0.0)) for seed in curves])
    for seed, curve in curves.items():
        run = tmp_path / f"s{seed}"
        run.mkdir()
        if curve == "no successes":
            pd.DataFrame({"frames": [0], "env_steps": [0]}).to_csv(run / "eval.csv", index=False)
        elif curve is not None:
            pd.DataFrame({"frames": range(len(curve)), "env_steps": range(len(curve)),
                          "success_rate": curve}).to_csv(run / "eval.csv", index=False)
    runs["run_dir"] = [str(tmp_path / f"s{seed}") for seed in curves]
    spec = {"task": "kitchen/light_switch", "algo": "sac", "variant": psl,
            "label": "PSL (SAC, local state)", "metric": "success_rate"}
    short = shortfalls(runs, "x", [spec], 0.9).sort_values("seed")
    assert list(short.cause) == ["learning", "learning", "termination check"] + ["learning"] * 3
    assert list(short.best_success[:4]) == [1.0, 0.2, 1.0, 0.95]
    assert list(short.evals_met[:4]) == [2, 0, 1, 1] and list(short.evals[:4]) == [4, 3, 3, 3]
    assert short[["best_success", "evals_met", "evals"]].iloc[4:].isna().all().all()
    table = pd.DataFrame([{"task": "kitchen/light_switch", "label": "PSL (SAC, local state)",
                           "metric": "success_rate", "n_seeds": 3, "iqm": 0.0}])
    text = shortfalls_markdown(table, short, 0.9)
    assert ("Of the 6 shortfalls, 3 reached success >= 0.9 in an earlier evaluation and lost it "
            "by the final one (learning 2, termination check 1).") in text
    assert "| learning | 1.00 | 2 of 4 |" in text and "| learning | 0.20 | 0 of 3 |" in text
    assert "| learning | 0.95 | 1 of 3 |" in text                   # the gap is not an evaluation
    assert text.count("| learning |  | – |") == 2                     # no history to show
