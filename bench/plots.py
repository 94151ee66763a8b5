"""python -m bench.plots [--records DIR] [--out DIR]

Regenerates every figure from run records: for each experiment and task, learning curves of its
final metric and success rate, one per config (IQM over seeds with 95% bootstrap bands; x = env
steps, and where the paper counts episodes, PSL's trials and the UR10 thesis's episodes, also
training episodes), and for each experiment with a paper table, ours-vs-paper bars.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure  # not pyplot: no backend or global figure state to set up

from bench.config import ToolParser, compose_config
from bench.gallery import write_gallery
from bench.record import TRAJECTORIES
from bench.reference import (
    PROJECT_ROOT,
    compare,
    experiment_tables,
    load_paper_table,
    official_curve,
    runs_of,
)
from bench.stats import (
    curve_estimates,
    load_curves,
    load_runs,
    read_table,
    records_line,
    variant_overrides,
)


def _slug(text: str) -> str:
    return text.replace("/", "_")


def _save(fig, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    return path


def _iqm_band(ax, x, curves: np.ndarray, label: str) -> None:
    """A curve of the IQM over runs (runs x points) with its 95% CI as a band."""
    iqm, low, high = curve_estimates(curves)
    line, = ax.plot(x, iqm, label=label)
    ax.fill_between(x, low, high, color=line.get_color(), alpha=0.2, linewidth=0)


def curve_labels(experiment: str) -> dict[tuple, str]:
    """(task, algo, variant) -> the label the experiment's table gives those runs, so that two
    configs of one algorithm (PSL's SAC and E2E's SAC) are two curves, named as in the table."""
    labels = {}
    for spec in experiment_tables().get(experiment, []):
        variant = spec.get("variant", "")
        key = variant if isinstance(variant, str) else tuple(sorted(variant.items()))
        labels.setdefault((spec["task"], spec["algo"], key), spec.get("label", spec["algo"]))
    return labels


def _label(labels: dict, task: str, algo: str, variant: str) -> str:
    overrides = variant_overrides(variant)
    for (t, a, key), label in labels.items():
        matches = key == variant if isinstance(key, str) else \
            {k: str(v) for k, v in key}.items() <= overrides.items()
        if (t, a) == (task, algo) and matches:
            return label
    return f"{algo} ({variant})" if variant else algo


def learning_curves(runs: pd.DataFrame, out_dir: Path) -> list[Path]:
    """One figure per experiment x task: a curve per config (algo and variant), IQM over seeds
    with its 95% band, of the final metric and success rate against env steps; PSL runs (their
    records have `stages_completed`) get a second row against training episodes, the "trials"
    of PSL's figures, where its learner steps are the env steps; UR10 runs too (the thesis
    counts episodes)."""
    written = []
    # Interrupted runs (to be resumed) are curves too, up to where they stopped.
    drawn = runs[runs.status.isin(["completed", "interrupted"])]
    for (experiment, task), group in drawn.groupby(["experiment", "task"]):
        readable = [(d, t) for d in group.run_dir
                    if (t := read_table(Path(d) / "eval.csv")) is not None and len(t)]
        if not readable:
            continue
        group = group[group.run_dir.isin([d for d, _ in readable])]
        first_eval = readable[0][1]
        metrics = [group.final_metric.iloc[0]]
        if first_eval.get("success_rate", pd.Series(dtype=float)).notna().any():  # NaN: no notion
            metrics.append("success_rate")
        if metrics[0] == "success_rate":   # scored by success (manipulation): the return beside it
            metrics[1:] = ["return_mean"]
        # With action repeat, x is frames: the unit the DrQ-v2 curves (and DMC papers) use.
        xs = ["frames" if (first_eval.frames != first_eval.env_steps).any() else "env_steps"]
        psl = any("stages_completed" in t.columns for _, t in readable)
        if psl or task.startswith("ur10/"):   # PSL counts trials, the UR10 thesis episodes
            xs.append("episodes")
        labels = curve_labels(experiment)
        fig = Figure(figsize=(5.5 * len(metrics), 4 * len(xs)))
        axes = fig.subplots(len(xs), len(metrics), squeeze=False)
        for row, x in enumerate(xs):
            for ax, metric in zip(axes[row], metrics):
                for (algo, variant), of_config in group.groupby(["algo", "variant"]):
                    curves, steps = load_curves(of_config.run_dir, metric, x)
                    if curves is None:
                        continue
                    stopped = (of_config.status == "interrupted").sum()
                    note = f", {stopped} interrupted" if stopped else ""
                    name = _label(labels, task, algo, variant)
                    _iqm_band(ax, steps, curves, f"{name} (n={len(curves)}{note})")
                if metric in ("steps_to_target", "steps_to_complete") and "optimal_steps" in \
                        first_eval.columns:
                    optimal, steps = load_curves(group.run_dir, "optimal_steps")
                    ax.axhline(optimal.mean(), color="k", linestyle=":", label="optimal (mean)")
                if metric == "return_mean" and task.startswith("dmc/") \
                        and "drqv2" in set(group.algo):
                    _official_drqv2(ax, task.split("/", 1)[1], up_to=first_eval.frames.max())
                ax.set_xlabel({"episodes": "trials (training episodes)" if psl
                               else "training episodes",
                               "env_steps": "env steps (PSL: learner steps)"
                               if psl else "env steps"}.get(x, x.replace("_", " ")))
                ax.set_ylabel(f"{metric} (IQM, 95% CI)")
                ax.grid(alpha=0.3)
                ax.legend(fontsize=8)
        fig.suptitle(f"{experiment}: {task}")
        fig.tight_layout()
        written.append(_save(fig, out_dir / experiment / f"{_slug(task)}_curves.png"))
    return written


def workspace_map(out_dir: Path) -> list[Path]:
    """UR10 Fig. 4-6: where the thesis's joint grid puts the tool tip, seen from above the table;
    the tips at a ball's height (within the catch radius) over the target region are where the
    UR10 tasks' targets can be. From the task config and the arm model alone, no records."""
    from tasks import plain
    from tasks.ur10_model import TargetSampler, grid_world
    cfg = plain(compose_config("task=ur10/reach").task)
    world = grid_world(cfg)
    table, region = cfg["geometry"]["table"], np.array(cfg["target_region"])
    catching = TargetSampler(world, cfg).catching_ee
    catching = catching[((catching[:, :2] >= region[:, 0]) & (catching[:, :2] <= region[:, 1]))
                        .all(axis=1)]
    free = world.ee[~world.collides]
    fig = Figure(figsize=(6, 7))
    ax = fig.subplots()
    for (x0, x1), (y0, y1), style in ((table["x"], table["y"], {"color": "0.5", "lw": 1.5}),
                                      (*region, {"color": "tab:blue", "lw": 1, "ls": "--"})):
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], **style)
    ax.scatter(free[:, 0], free[:, 1], s=2, c="0.75",
               label=f"collision-free grid poses ({len(free)} of {world.n_states})")
    ax.scatter(catching[:, 0], catching[:, 1], s=6, c="tab:red",
               label=f"catching a ball placed in the target region ({len(catching)})")
    ax.plot([], [], color="tab:blue", ls="--", label="where targets are placed")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title("UR10 workspace map (tool tip, top view)")
    fig.tight_layout()
    return [_save(fig, out_dir / "ur10" / "workspace_map.png")]


def optimal_path_renders(out_dir: Path) -> list[Path]:
    """UR10 Fig. 4-14: the arm at each move of the fewest-actions path to the thesis protocol's
    target (`ur10/reach_fixed`, seed 0), rendered from our MuJoCo model. From the config and the
    grid's BFS, no records: it is what a policy that scores the optimum does."""
    from tasks.ur10 import make
    from tasks.ur10_model import JOINT_NAMES, ArmModel
    env = make(compose_config("task=ur10/reach_fixed").task, 0, evaluation=True)
    env.reset()
    world, ball = env.world, env.objective()
    path = world.shortest_path(env.ep.pose, world.catch_states(ball, env.catch_radius))
    arm = ArmModel(env.cfg["geometry"], tuple(env.cfg["held_joints"].values()))
    poses = [(None, env.ep.pose)] + path
    images = arm.render([world.angles(pose) for _, pose in poses], ball)
    fig = Figure(figsize=(3.2 * len(poses), 3.6))
    axes = fig.subplots(1, len(poses), squeeze=False)[0]
    for k, (ax, (action, pose), image) in enumerate(zip(axes, poses, images)):
        ax.imshow(image)
        ax.set_axis_off()
        if action is None:
            ax.set_title("start", fontsize=9)
        else:
            joint = int(np.searchsorted(np.cumsum(world.shape), action, side="right"))
            ax.set_title(f"move {k}: {JOINT_NAMES[joint]} to {world.angles(pose)[joint]:.2f} rad",
                         fontsize=9)
    fig.suptitle(f"ur10/reach_fixed (seed 0): the optimal path, {len(path)} moves "
                 "(BFS on the grid); the red ball is the target", fontsize=9)
    fig.tight_layout()
    return [_save(fig, out_dir / "ur10" / "optimal_path.png")]


def _official_drqv2(ax, dmc_task: str, up_to: int) -> None:
    """The official DrQ-v2 seeds of this task: their mean and min-max band, in frames."""
    curve = official_curve(dmc_task)
    if curve is None:
        return
    by_frame = curve[curve.frame <= up_to].groupby("frame").episode_reward
    mean, low, high = by_frame.mean(), by_frame.min(), by_frame.max()
    ax.plot(mean.index, mean, color="0.3", linestyle="--",
            label=f"DrQ-v2 official (mean, min-max of {curve.seed.nunique()} seeds)")
    ax.fill_between(mean.index, low, high, color="0.5", alpha=0.15, linewidth=0)


def paper_bars(runs: pd.DataFrame, out_dir: Path) -> list[Path]:
    """Ours (IQM, 95% CI) beside the paper value for every table row; one panel per metric, since
    a table may mix returns, rates and metres."""
    written, paper_table = [], load_paper_table()
    for experiment, rows in experiment_tables().items():
        panels: dict[str, list] = {}
        for spec in rows:
            row = compare(runs_of(runs, experiment, spec), spec, paper_table)
            if not row["n_seeds"]:
                continue
            at = f" @ {spec['frame']}" if "frame" in spec else ""
            metric, _, case = spec["metric"].partition("@")
            label = (f"{spec['task']}\n{row['label']}" + (f"\n{case}" if case else "")
                     + f"\nn={row['n_seeds']}")
            panels.setdefault(metric + at, []).append((label, row))
        if not panels:
            continue
        width = max(len(bars) for bars in panels.values())
        fig = Figure(figsize=(max(5, 1.6 * width), 3.6 * len(panels)))
        axes = fig.subplots(len(panels), 1, squeeze=False)
        for ax, (metric, bars) in zip(axes[:, 0], panels.items()):
            for i, (label, row) in enumerate(bars):
                iqm, paper = row["iqm"], row["paper_value"]
                ax.bar(i, iqm, color="tab:blue", alpha=0.8,
                       label="ours (IQM, 95% CI)" if i == 0 else None)
                ax.errorbar(i, iqm, yerr=[[iqm - row["ci_low"]], [row["ci_high"] - iqm]],
                            color="k", capsize=4)
                if paper is not None:
                    first = "paper" not in ax.get_legend_handles_labels()[1]
                    ax.scatter(i, paper, marker="D", color="tab:red", zorder=3,
                               label="paper" if first else None)
            ax.set_xticks(range(len(bars)), [b[0] for b in bars], fontsize=7)
            ax.set_ylabel(metric)
            ax.grid(axis="y", alpha=0.3)
            ax.legend(fontsize=8)
        axes[0, 0].set_title(f"{experiment}: ours vs paper")
        fig.tight_layout()
        written.append(_save(fig, out_dir / experiment / "paper_vs_ours.png"))
    return written


def trajectory_plots(runs: pd.DataFrame, out_dir: Path) -> list[Path]:
    """Top views of the final evaluation's paths (the whole-body thesis's Figs. 8 and 10): the
    base for navigation tasks, the end effector (and the base, dashed) otherwise; one panel per
    algorithm, its lowest seed."""
    written = []
    traced = runs[[(Path(d) / TRAJECTORIES).exists() for d in runs.run_dir]] if len(runs) else runs
    for (experiment, task), group in traced.groupby(["experiment", "task"]):
        if task.startswith("ur10/"):
            continue   # an arm on a fixed base: `assembly_plots`
        algos = sorted(group.algo.unique())
        fig = Figure(figsize=(5 * len(algos), 4.6))
        axes = fig.subplots(1, len(algos), squeeze=False)
        for ax, algo in zip(axes[0], algos):
            run = group[group.algo == algo].sort_values("seed").iloc[0]
            paths = read_table(Path(run.run_dir) / TRAJECTORIES)
            if paths is None or paths.empty:
                continue
            navigation = task.split("/", 1)[1].startswith("navigation")
            for (episode, case), path in paths.groupby(["episode", "case"], dropna=False):
                name = case if isinstance(case, str) else f"episode {episode}"
                x, y = ("base_x", "base_y") if navigation else ("ee_x", "ee_y")
                line, = ax.plot(path[x], path[y], label=name, linewidth=1.2)
                if not navigation:
                    ax.plot(path.base_x, path.base_y, color=line.get_color(), linestyle="--",
                            linewidth=0.8)
                ax.scatter(path.goal_x.iloc[0], path.goal_y.iloc[0], marker="*", s=90,
                           color=line.get_color())
                ax.plot([path[x].iloc[0], path.goal_x.iloc[0]],
                        [path[y].iloc[0], path.goal_y.iloc[0]],
                        color=line.get_color(), linestyle=":", linewidth=0.6)
            drawn = "base" if navigation else "end effector (base dashed)"
            ax.set_title(f"{algo} (seed {run.seed}): {drawn}")
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(alpha=0.3)
            if paths.episode.nunique() <= 8:
                ax.legend(fontsize=7)
        fig.suptitle(f"{experiment}: {task}, final evaluation\n(straight line dotted, goal *)",
                     fontsize=9)
        fig.tight_layout()
        written.append(_save(fig, out_dir / experiment / f"{_slug(task)}_trajectories.png"))
    return written


# the arm joints a KELO trace keeps (the ones the manipulation policies move), as it names them
TRACED_JOINTS = {"q1": "joint 1", "q2": "joint 2", "q4": "joint 4"}
SUCCESS_RADIUS = 0.035   # Table VII's success (m), dotted on the distance panels


def joint_plots(runs: pd.DataFrame, out_dir: Path, episodes: int = 4) -> list[Path]:
    """WBM Fig. 9: the moved joints' positions and the end effector's distance to the target over
    time in the final evaluation, one column per task of an experiment (position vs velocity
    control side by side), its first algorithm's lowest seed, its first `episodes` trials."""
    written = []
    traced = runs[[(Path(d) / TRAJECTORIES).exists() for d in runs.run_dir]] if len(runs) else runs
    for experiment, group in traced.groupby("experiment"):
        columns = {}
        for task, of_task in group.groupby("task"):
            run = of_task.sort_values(["algo", "seed"]).iloc[0]
            paths = read_table(Path(run.run_dir) / TRAJECTORIES)
            if paths is not None and set(TRACED_JOINTS) <= set(paths.columns):
                columns[task] = (run, paths[paths.episode < episodes])
        if not columns:
            continue
        rows = [*TRACED_JOINTS, "distance"]
        fig = Figure(figsize=(5 * len(columns), 2.2 * len(rows)))
        axes = fig.subplots(len(rows), len(columns), squeeze=False, sharex="col")
        for col, (task, (run, paths)) in enumerate(columns.items()):
            for episode, path in paths.groupby("episode"):
                distance = np.linalg.norm(path[["ee_x", "ee_y", "ee_z"]].to_numpy()
                                          - path[["goal_x", "goal_y", "goal_z"]].to_numpy(), axis=1)
                for ax, row in zip(axes[:, col], rows):
                    ax.plot(path.time, distance if row == "distance" else path[row],
                            linewidth=1, label=f"trial {episode}")
            axes[0, col].set_title(f"{task}: {run.algo} (seed {run.seed})", fontsize=9)
            for ax, row in zip(axes[:, col], rows):
                ax.set_ylabel(TRACED_JOINTS.get(row, "EE to target (m)") +
                              (" (rad)" if row in TRACED_JOINTS else ""), fontsize=8)
                ax.grid(alpha=0.3)
            axes[-1, col].axhline(SUCCESS_RADIUS, color="0.4", linestyle=":", linewidth=0.8)
            axes[-1, col].set_xlabel("time (s)")
            axes[0, col].legend(fontsize=7)
        fig.suptitle(f"{experiment}: the moved joints and the distance to the target over time, "
                     "final evaluation (Table VII's 0.035 m dotted)", fontsize=9)
        fig.tight_layout()
        written.append(_save(fig, out_dir / experiment / "joint_positions.png"))
    return written


# the levels of the whole-body thesis's HRL agents, as `algos.hierarchical` logs their returns
LEVEL_RETURNS = {"high_return": "high level", "nav_return": "navigation level",
                 "man_return": "manipulation level"}


def level_returns(runs: pd.DataFrame, out_dir: Path, points: int = 25) -> list[Path]:
    """WBM Fig. 7d: each level's training return (the hierarchical learners log it per batch in
    train.csv, over the episodes that ended in it), one panel a level, a curve per method: IQM
    over seeds with its 95% CI, each seed's logged points interpolated onto `points` shared env
    steps (a batch that ended no episode logs none)."""
    written = []
    drawn = runs[runs.status.isin(["completed", "interrupted"])] if len(runs) else runs
    for (experiment, task), group in drawn.groupby(["experiment", "task"]):
        logged = {d: t for d in group.run_dir
                  if (t := read_table(Path(d) / "train.csv")) is not None
                  and "high_return" in t.columns}
        if not logged:
            continue
        fig = Figure(figsize=(5 * len(LEVEL_RETURNS), 4))
        axes = fig.subplots(1, len(LEVEL_RETURNS), squeeze=False)[0]
        for ax, (column, level) in zip(axes, LEVEL_RETURNS.items()):
            for (algo, variant), of_config in group[group.run_dir.isin(logged)].groupby(
                    ["algo", "variant"]):
                series = [logged[d][["env_steps", column]].dropna() for d in of_config.run_dir]
                series = [s for s in series if len(s) > 1]
                if not series:
                    continue
                grid = np.linspace(max(s.env_steps.iloc[0] for s in series),
                                   min(s.env_steps.iloc[-1] for s in series), points)
                curves = np.stack([np.interp(grid, s.env_steps, s[column]) for s in series])
                name = f"{algo} ({variant})" if variant else algo
                _iqm_band(ax, grid, curves, f"{name} (n={len(curves)})")
            ax.set_title(level, fontsize=9)
            ax.set_xlabel("env steps")
            ax.set_ylabel("training return (IQM, 95% CI)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fig.suptitle(f"{experiment}: {task}, each level's training return")
        fig.tight_layout()
        written.append(_save(fig, out_dir / experiment / f"{_slug(task)}_level_returns.png"))
    return written


def tip_paths(runs: pd.DataFrame, out_dir: Path,
              at_episodes: tuple[int, ...] = (0, 100, 200)) -> list[Path]:
    """UR10 Fig. 4-12: the tool tip's path at three points of DQN's training (the thesis: training
    episodes 0, 100 and 200), from the evaluation nearest each, on the thesis's protocol
    (`ur10/reach_fixed`, lowest seed); one 3-D panel each, the target ball marked."""
    written = []
    geometry = compose_config("task=ur10/reach_fixed").task.geometry
    ball_z = geometry.table.top + geometry.ball_radius
    picked = runs[(runs.task == "ur10/reach_fixed") & (runs.algo == "dqn")] if len(runs) else runs
    for experiment, group in picked.groupby("experiment"):
        run = group.sort_values("seed").iloc[0]
        paths = read_table(Path(run.run_dir) / TRAJECTORIES)
        if paths is None or "train_episodes" not in paths.columns:
            continue
        paths = paths[paths.episode == 0]
        evaluations = paths.groupby("env_steps").train_episodes.first()
        fig = Figure(figsize=(4.2 * len(at_episodes), 4.2))
        at = -1
        for k, wanted in enumerate(at_episodes):
            # the nearest evaluation after the last one shown (ours takes fewer episodes than 200
            # and its evaluations are 1000 steps apart: two wanted counts may share the nearest)
            later = evaluations[evaluations.index > at]
            at = int((later - wanted).abs().idxmin()) if len(later) else at
            path = paths[paths.env_steps == at]
            ax = fig.add_subplot(1, len(at_episodes), k + 1, projection="3d")
            ax.plot(path.ee_x, path.ee_y, path.ee_z, marker=".", linewidth=1)
            ax.scatter(path.goal_x.iloc[0], path.goal_y.iloc[0], ball_z, color="tab:red", s=40,
                       label="target")
            ax.set_title(f"after {int(evaluations[at])} training episodes ({at} steps): "
                         f"{int(path.step.max())} actions", fontsize=8)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.set_zlabel("z (m)")
        fig.suptitle(f"{experiment}: ur10/reach_fixed, DQN seed {run.seed}: the tool tip in the "
                     "greedy policy's evaluation episode, step by step (the target in red)",
                     fontsize=9)
        fig.tight_layout()
        written.append(_save(fig, out_dir / experiment / "ur10_reach_fixed_tip_paths.png"))
    return written


def assembly_plots(runs: pd.DataFrame, out_dir: Path) -> list[Path]:
    """UR10 Fig. 4-17: the hexagon assembly seen from above, one panel per algorithm (its lowest
    seed's final evaluation): the true hexagon, the goals the grid can release a ball at, the
    balls where they start, and the tool tip's path coloured by the ball it is busy with."""
    from tasks.ur10 import make
    written = []
    traced = runs[[(Path(d) / TRAJECTORIES).exists() for d in runs.run_dir]] if len(runs) else runs
    for (experiment, task), group in traced[traced.task == "ur10/hexagon"].groupby(
            ["experiment", "task"]):
        algos = sorted(group.algo.unique())
        fig = Figure(figsize=(4.6 * len(algos), 4.8))
        axes = fig.subplots(1, len(algos), squeeze=False)
        for ax, algo in zip(axes[0], algos):
            run = group[group.algo == algo].sort_values("seed").iloc[0]
            # the seed's layout, as its evaluation drew it
            env = make(compose_config(f"task={task}", f"seed={run.seed}").task, run.seed,
                       evaluation=True)
            ring = np.vstack([env.vertices, env.vertices[:1]])
            ax.plot(ring[:, 0], ring[:, 1], color="0.4", linestyle="--", label="hexagon")
            ax.scatter(env.hexagon[:, 0], env.hexagon[:, 1], marker="s", s=40, facecolor="none",
                       edgecolor="tab:green", label="goals (nearest catching tip)")
            balls = env.cases[0][0::2]
            ax.scatter(balls[:, 0], balls[:, 1], color=[f"C{i}" for i in range(6)], s=30,
                       label="balls (start; a colour a ball)")
            path = read_table(Path(run.run_dir) / TRAJECTORIES)
            if path is not None and len(path):
                for ball, leg in path.groupby(path.stage // 2):
                    ax.plot(leg.ee_x, leg.ee_y, linewidth=1, marker=".", color=f"C{int(ball) % 10}")
                placed = int(path.stage.max()) // 2
                ax.set_title(f"{algo} (seed {run.seed}): {placed} of 6 placed", fontsize=9)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(alpha=0.3)
        axes[0, 0].legend(fontsize=7, loc="lower left")
        fig.suptitle(f"{experiment}: {task}, final evaluation (tool tip, top view)", fontsize=9)
        fig.tight_layout()
        written.append(_save(fig, out_dir / experiment / f"{_slug(task)}_assembly.png"))
    return written


def main(argv=None) -> int:
    parser = ToolParser(description=__doc__.splitlines()[0])
    parser.add_argument("--records", type=Path, default=PROJECT_ROOT / "results" / "records")
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "plots")
    args = parser.parse_args(argv)
    runs = load_runs(args.records) if args.records.is_dir() else pd.DataFrame()
    if runs.empty:
        print(f"error: no run records (summary.json) under {args.records}", file=sys.stderr)
        return 2
    parser.writable(args.out, "--out")
    written = (learning_curves(runs, args.out) + paper_bars(runs, args.out)
               + trajectory_plots(runs, args.out) + joint_plots(runs, args.out)
               + level_returns(runs, args.out)
               + tip_paths(runs, args.out)
               + assembly_plots(runs, args.out)
               + workspace_map(args.out) + optimal_path_renders(args.out))
    for path in written:
        print(f"wrote {path}")
    print(f"plots: {len(written)} figures, indexed in {write_gallery(args.out)}; "
          f"{records_line(runs)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
