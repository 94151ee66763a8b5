"""How well PSL's Plan and Sequencing modules work on each manipulation task, measured:

- pose estimation: the estimated position of every plan object (mean of its points, §D.2)
  against the centre of its geoms, over `--resets` seeded resets;
- stage termination from vision (§D.3.1) against the simulator's own stage flags, step by step,
  over scripted rollouts (the SayCan primitives of algos/saycan.py acting on §G's plan);
- motion planning through the suite's controller (`seq.mode=plan`): IK found, path found,
  planning time per stage, executed paths free of contacts with the scene;
- Sequencing time per stage (perception / IK / planning / execution) and PSL-env steps/s.

    python -m bench.psl_checks                     # every task of the four suites
    python -m bench.psl_checks --tasks robosuite/lift,kitchen/ms5 --resets 20 --episodes 10

Writes results/psl/sequencing.csv (one row per task), results/psl/poses.csv (one row per object and
reset) and results/tables/psl_sequencing.md. Rows of tasks not measured in this call are kept.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

import tasks
from bench.config import ToolParser, compose_config
from bench.record import atomic_write

FAMILIES = ("robosuite", "metaworld", "kitchen", "obstructed")
OUT = Path("results/psl")
TABLE = Path("results/tables/psl_sequencing.md")
SCRIPTED_STAGE_HORIZON = 50


def all_tasks() -> list[str]:
    from bench.config import options
    return [t for t in options("task") if t.split("/")[0] in FAMILIES and not t.endswith("/base")]


def make(task: str, *overrides):
    import algos
    # The scripted skills take longer than PSL's 25 learner steps per stage (Meta-World's hand
    # moves 1 cm per step): the stage horizon of the SayCan rows (conf/experiment/psl_saycan_all).
    cfg = compose_config(f"task={task}", "task.method=psl", "task.obs=local_state",
                         "algo=saycan", f"psl.stage_horizon={SCRIPTED_STAGE_HORIZON}", *overrides)
    env = tasks.make(cfg.task, seed=0)
    return env, algos.build(cfg.algo, env.observation_spec, env.action_spec)


def true_centre(scene, grounding: dict) -> np.ndarray:
    """Where an object truly is: the centre of the geoms the segmenter labels as it (a part's
    only, e.g. a handle), each weighted by the volume of its bounding box."""
    from tasks.psl.sequencing import object_geoms
    model, data = scene.model, scene.data
    geoms = [g for g in object_geoms(model, grounding)
             if model.geom_group[g] <= 2]   # the drawn ones
    volume = np.maximum(np.prod(2 * model.geom_size[geoms], axis=1), 1e-9)
    return (volume[:, None] * data.geom_xpos[geoms]).sum(axis=0) / volume.sum()


def measure_poses(env, task: str, resets: int) -> list[dict]:
    rows = []
    labels = dict.fromkeys(stage.object for stage in env.plan)
    for seed in range(resets):
        env.scene.reset(seed)
        seen = env.sequencer.snapshot()
        for label in labels:
            estimate = seen.position(label)
            truth = true_centre(env.scene, env.grounding[label])
            error = np.nan if estimate is None else 1000 * float(np.linalg.norm(estimate - truth))
            rows.append({"task": task, "object": label, "seed": seed,
                         "points": len(seen.points(label)), "error_mm": round(error, 2)})
    return rows


def rollouts(env, algo, episodes: int) -> dict:
    """Scripted episodes: the stage checks step by step, every Sequencing call, steps/s."""
    checks, calls, steps, started = [], [], 0, time.perf_counter()
    for _ in range(episodes):
        td = env.reset()
        calls.append(env.last_sequencing)
        while not td["done"].item():
            td = env.step(algo.act(td, explore=False))["next"]
            steps += 1
            if env.stage_check["simulator"] is not None and not env.ep.seq_failed:
                checks.append(env.stage_check)
            if env.last_sequencing is not calls[-1]:
                calls.append(env.last_sequencing)
    return {"checks": checks, "calls": calls, "steps": steps,
            "seconds": time.perf_counter() - started}


def summarise(task: str, poses: list[dict], teleport: dict, planned: dict) -> dict:
    errors = np.array([r["error_mm"] for r in poses], float)
    seen = errors[np.isfinite(errors)]
    agree = [c["vision"] == c["simulator"] for c in teleport["checks"]]
    calls = planned["calls"]
    seen_calls = [c for c in calls if "not seen" not in c["reason"]]
    ik = [c for c in seen_calls if c["reason"] != "no collision-free IK solution"]
    found = [c for c in ik if c["ok"]]
    planning = np.array([c["times"]["planning_s"] for c in ik if "planning_s" in c["times"]])
    executed = [c for c in found if c["steps"]]
    phases = {phase: np.mean([c["times"].get(f"{phase}_s", 0.0) for c in found])
              if found else np.nan for phase in ("perception", "ik", "planning", "execution")}
    return {
        "task": task, "pose_estimates": len(errors),
        "pose_unseen": int((~np.isfinite(errors)).sum()),
        "pose_median_mm": round(float(np.median(seen)), 1) if len(seen) else np.nan,
        "pose_p95_mm": round(float(np.percentile(seen, 95)), 1) if len(seen) else np.nan,
        "check_steps": len(agree),
        "check_agreement": round(float(np.mean(agree)), 4) if agree else np.nan,
        "vision_only": sum(c["vision"] and not c["simulator"] for c in teleport["checks"]),
        "simulator_only": sum(c["simulator"] and not c["vision"] for c in teleport["checks"]),
        "seq_calls": len(calls), "target_seen": round(len(seen_calls) / len(calls), 3),
        "ik_found": round(len(ik) / max(1, len(seen_calls)), 3),
        "path_found": round(len(found) / max(1, len(ik)), 3),
        "planning_median_s": round(float(np.median(planning)), 3) if len(planning) else np.nan,
        "planning_p95_s": round(float(np.percentile(planning, 95)), 3) if len(planning) else np.nan,
        "executed_contact_free": (round(np.mean([c["contacts"] == 0 for c in executed]), 3)
                                  if executed else np.nan),
        **{f"seq_{phase}_s": round(float(value), 3) for phase, value in phases.items()},
        "psl_steps_per_s": round(teleport["steps"] / max(teleport["seconds"], 1e-9), 1),
    }


def to_markdown(frame: pd.DataFrame) -> str:
    lines = ["# PSL Sequencing module, measured (`python -m bench.psl_checks`)", "",
             ("Pose error: estimated (mean of the object's points from the two calibrated views) "
              "vs the centre of the object's geoms (bounding-box volume weighted; a part's geoms "
              "only), over seeded resets. Stage checks: PSL's termination conditions from vision "
              "vs the simulator's stage flags, per learner step of scripted rollouts "
              "(seq.mode=teleport). Planning: seq.mode=plan, through the suite's controller; "
              "contact-free = no robot contact with anything but what it holds while executing."),
             "",
             "| " + " | ".join(frame.columns) + " |", "|" + "---|" * len(frame.columns)]
    lines += ["| " + " | ".join("" if pd.isna(v) else f"{v:g}" if isinstance(v, float) else str(v)
                                for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = ToolParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default="", help="comma-separated task names (default: all)")
    parser.add_argument("--resets", type=int, default=20)
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--out", default=str(OUT))
    args = parser.parse_args(argv)
    names = [t for t in args.tasks.split(",") if t] or all_tasks()
    unknown = sorted(set(names) - set(all_tasks()))
    if unknown or args.resets < 1 or args.episodes < 1:
        print(f"error: unknown task(s) {', '.join(unknown)}; "
              f"valid: {', '.join(all_tasks())}" if unknown
              else "error: --resets and --episodes must be >= 1", file=sys.stderr)
        return 2
    out = Path(args.out)
    summary_path, poses_path = out / "sequencing.csv", out / "poses.csv"
    empty = pd.DataFrame(columns=["task"])
    old_rows = pd.read_csv(summary_path) if summary_path.exists() else empty
    old_poses = pd.read_csv(poses_path) if poses_path.exists() else empty
    for task in names:   # each task's rows are written as soon as they are measured
        # each env closed once measured: unclosed, a PSL scene's renderers (~0.7 GB) are kept
        # for exit (tasks.render), and a run over every task grew past 15 GB
        env, algo = make(task, "seq.mode=teleport")
        poses = measure_poses(env, task, args.resets)
        teleport = rollouts(env, algo, args.episodes)
        env.close()
        env, algo = make(task, "seq.mode=plan")
        planned = rollouts(env, algo, args.episodes)
        env.close()
        row = pd.DataFrame([summarise(task, poses, teleport, planned)])
        print(row.to_string(index=False), flush=True)
        old_rows = pd.concat([old_rows[old_rows["task"] != task], row]).sort_values("task")
        old_poses = pd.concat([old_poses[old_poses["task"] != task], pd.DataFrame(poses)])
        atomic_write(summary_path, old_rows.to_csv(index=False))
        atomic_write(poses_path, old_poses.sort_values(["task", "seed"]).to_csv(index=False))
        atomic_write(out.parent / "tables" / TABLE.name, to_markdown(old_rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
