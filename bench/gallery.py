"""plots/README.md: every figure of the three works, in the papers' order, beside what this suite
regenerates for it (written by `bench.plots` after the figures).

Each entry gives the paper's figure, one line on what it shows, our images (embedded, relative to
the plots folder, so they show on a code host), how ours differs (budget, seeds, axes) and the
command that regenerates it. An image the records at hand did not produce is named with the
command that would; a figure the suite cannot make yet says why.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from bench.record import atomic_write

REGENERATE = "python -m bench.plots"
UR10_TAB4_5, WBM_TAB4_5, WBM_TAB6_7, WBM_TAB8_9 = (
    f"python -m bench.reproduce experiment={name}"
    for name in ("ur10_tab4_5", "wbm_tab4_5", "wbm_tab6_7", "wbm_tab8_9"))


@dataclass(frozen=True)
class Figure:
    work: str
    number: str
    title: str
    shows: str                      # the paper's figure, in one line
    images: tuple[str, ...] = ()    # ours, relative to the plots folder
    ours: str = ""                  # how ours differs
    run: str = ""                   # the command that makes its records
    missing: str = ""               # why the suite does not make it yet


UR10 = "UR10 space-assembly thesis"
WBM = "Whole-body manipulation thesis (KELO + FR3)"
PSL = "Plan-Seq-Learn appendix"
UR10_CURVES = "Curves are evaluations (IQM over 5 seeds, 95% CI band) against env steps and, " \
              "below, against training episodes (the thesis's axis), not the thesis's single " \
              "training run."
FIGURES = (
    Figure(UR10, "Fig. 4-6", "Workspace map of the UR",
           "the tip positions the §4.2.1 joint grid reaches over the table",
           ("ur10/workspace_map.png",),
           "The same grid on our arm model (DH from the thesis), top view: every collision-free "
           "grid pose's tip, and those that catch a ball placed in the target region (where "
           "our tasks' targets can be). From the config, no runs.",
           "none (drawn from conf/task/ur10/reach.yaml)"),
    Figure(UR10, "Fig. 4-7", "Training after 1000 Episodes",
           "Q-learning's steps per training episode over 1000 episodes (~25 at the end)",
           ("ur10_tab4_5/ur10_reach_fixed_curves.png", "ur10_tab4_5/ur10_reach_curves.png"),
           f"Q-learning and DQN on the thesis's protocol (one fixed target) and on held-out "
           f"targets. {UR10_CURVES}",
           UR10_TAB4_5),
    Figure(UR10, "Fig. 4-8", "Comparison after training",
           "100 exploiting episodes of the trained Q-table vs an untrained robot (22.52 vs 32.34 "
           "steps)",
           ("ur10_tab4_5/paper_vs_ours.png",),
           "Bars of every Tab. 4-5 row beside the thesis's numbers (IQM, 95% CI, 5 seeds).",
           UR10_TAB4_5),
    Figure(UR10, "Fig. 4-11", "Evaluation of the agent for reach",
           "DQN's (a) steps per episode and (b) Keras 'accuracy' over 200 episodes",
           ("ur10_tab4_5/ur10_reach_fixed_curves.png",),
           f"(a) only: {UR10_CURVES} Keras's accuracy of a Q-value regression measures nothing "
           "the task asks for; what tracks the network's fit, the TD loss, is in each run's "
           "train.csv.",
           UR10_TAB4_5),
    Figure(UR10, "Fig. 4-12", "Tip pose",
           "the tip's positions in episodes 0, 100 and 200 of DQN's training",
           ("ur10_tab4_5/ur10_reach_fixed_tip_paths.png",),
           "DQN on the thesis's protocol (`ur10/reach_fixed`, lowest seed): the greedy policy's "
           "evaluation episode nearest training episodes 0, 100 and 200, each after the one "
           "before (ours is at the optimum within ~350 episodes, evaluated every 1000 steps), "
           "where the thesis drew its exploring training episodes.",
           UR10_TAB4_5),
    Figure(UR10, "Fig. 4-13", "Comparison after training",
           "steps to the target of the trained DQN vs an untrained robot over 100 episodes (~3 vs "
           "> 30)",
           ("ur10_tab4_5/paper_vs_ours.png",),
           "The same bars as Fig. 4-8: DQN's and the random policy's rows.",
           UR10_TAB4_5),
    Figure(UR10, "Fig. 4-14", "Steps to reach the target",
           "renders of the arm at each of the three joint moves of the optimal path",
           ("ur10/optimal_path.png",),
           "Our MuJoCo model of the arm along the grid's fewest-actions path (BFS) to the thesis "
           "protocol's target of seed 0: four moves there, where the thesis's target took three.",
           "none (drawn from conf/task/ur10/reach_fixed.yaml)"),
    Figure(UR10, "Fig. 4-16", "Evaluation of the agent for pick and place",
           "DQN's steps per episode and accuracy over 500 pick-and-place episodes",
           ("ur10_tab4_5/ur10_pick_place_fixed_curves.png",
            "ur10_tab4_5/ur10_pick_place_curves.png"),
           f"Steps only, as Fig. 4-11. {UR10_CURVES}",
           UR10_TAB4_5),
    Figure(UR10, "Fig. 4-17", "Assembly of hexagons with the magnetic balls",
           "six balls placed one by one at a hexagon's vertices",
           ("ur10_hexagon/ur10_hexagon_assembly.png", "ur10_hexagon/ur10_hexagon_curves.png"),
           "`ur10/hexagon` on the thesis's grid: the final evaluation's tool path per algorithm "
           "(lowest seed) over the true hexagon and the goals the grid can release a ball at "
           "(the nearest catching tip, up to 4.4 cm off a vertex); balls placed against env "
           "steps and episodes, 5 seeds. The thesis's figure is a photograph-like render of one "
           "assembly and gives no number.",
           "python -m bench.reproduce experiment=ur10_hexagon hydra/launcher=local"),
    Figure(WBM, "Fig. 7a", "Navigation, passive wheel control",
           "training return of PPO-linear, PPO-tanh and SAC-tanh (5 runs, 95% CI)",
           ("wbm_tab4_5/kelo_navigation_curves.png",),
           "Final-policy evaluations against env steps (IQM over 5 seeds, 95% CI), at <= 1% of the "
           "thesis's steps; the training return the thesis plots is each run's train.csv "
           "`episode_return`.",
           WBM_TAB4_5),
    Figure(WBM, "Fig. 7b", "Navigation, active wheel control",
           "training return of PPO with 4 and 8 wheel-speed actions, linear and tanh heads",
           ("wbm_tab4_5/kelo_navigation_active4_curves.png",
            "wbm_tab4_5/kelo_navigation_active8_curves.png"),
           "As Fig. 7a.",
           WBM_TAB4_5),
    Figure(WBM, "Fig. 7c", "Manipulation",
           "training return of position vs velocity control",
           ("wbm_tab6_7/kelo_manipulation_curves.png",
            "wbm_tab6_7/kelo_manipulation_velocity_curves.png"),
           "Evaluations against env steps, 3 seeds (the thesis: 5).",
           WBM_TAB6_7),
    Figure(WBM, "Fig. 7d", "Whole-body manipulation",
           "each level's training return, HRL from scratch vs over pre-trained levels",
           ("wbm_tab8_9/kelo_whole_body_level_returns.png",
            "wbm_tab8_9/kelo_whole_body_curves.png"),
           "Each level's training return (train.csv, as the HRL learners log it) against env "
           "steps, per method, IQM over seeds (3 from scratch, 2 over pre-trained levels); then "
           "the whole task's evaluations. At 200k env steps, the thesis's 95M-110M.",
           WBM_TAB8_9),
    Figure(WBM, "Fig. 8", "Trajectories to goals at different angles",
           "PPO's and SAC's base paths to four goals, against the straight line",
           ("wbm_tab4_5/kelo_navigation_trajectories.png",),
           "The final policy's evaluation paths of every seed.",
           WBM_TAB4_5),
    Figure(WBM, "Fig. 9", "Position vs velocity control for manipulation",
           "sample end-effector paths and the joint positions over time",
           ("wbm_tab6_7/kelo_manipulation_trajectories.png",
            "wbm_tab6_7/kelo_manipulation_velocity_trajectories.png",
            "wbm_tab6_7/joint_positions.png"),
           "The final policy's evaluation: end-effector paths of every trial, then the moved "
           "joints and the distance to the target over time (seed 0, the first 4 of 20 trials).",
           WBM_TAB6_7),
    Figure(WBM, "Fig. 10", "HRL agents for whole-body manipulation",
           "end-effector paths from 2.5 m, pre-trained levels vs from scratch",
           ("wbm_tab8_9/kelo_whole_body_trajectories.png",),
           "The final policy's evaluation paths of every seed.",
           WBM_TAB8_9),
    Figure(PSL, "Fig. C.1", "Camera view learning performance ablation",
           "RS-Can success against trials from wrist, fixed and wrist+fixed views (wrist 4x and "
           "3x faster)",
           ("psl_camera_ablation/robosuite_pick_place_can_curves.png",),
           "Success against trials, per view.",
           "python -m bench.reproduce experiment=psl_camera_ablation hydra/launcher=slurm"),
    Figure(PSL, "Fig. C.2", "Single stage results",
           "success against trials on the 11 single-stage tasks, PSL vs the baselines (1.0 on "
           "all 11)",
           ("psl_single_stage/robosuite_lift_curves.png",),
           "PSL (SAC, local state) and E2E (SAC, state) at budget=cpu, 3 seeds; one figure per "
           "task that has run, under plots/psl_single_stage/.",
           "python -m bench.reproduce experiment=psl_single_stage hydra/launcher=local"),
    Figure(PSL, "Fig. C.3", "Meta-World two-stage learning curves",
           "success against trials on MW-BinPick, MW-Assembly, MW-Hammer",
           tuple(f"psl_tab_c2/metaworld_{task}_curves.png"
                 for task in ("bin_picking", "assembly", "hammer")),
           "PSL (SAC, local state) and E2E (SAC, state) at 20k learner steps, 3 seeds, against "
           "env steps and (PSL) trials; the paper's learner is DrQ-v2 from pixels.",
           "python -m bench.reproduce experiment=psl_tab_c2 hydra/launcher=local"),
    Figure(PSL, "Fig. C.4", "PSL bad plans",
           "success against trials with a wrong plan, beside the right plan and E2E",
           tuple(f"psl_bad_plan/metaworld_{task}_curves.png"
                 for task in ("bin_picking", "assembly", "hammer")),
           "PSL with `plan.corrupt=wrong_object`, beside Table C.2's runs.",
           "python -m bench.reproduce experiment=psl_bad_plan hydra/launcher=local"),
    Figure(PSL, "Fig. C.5", "Ablating camera views for baselines",
           "E2E and RAPS with and without the local view on RS-Lift, RS-Door, RS-Can, "
           "RS-NutRound",
           ("psl_baseline_views/robosuite_lift_curves.png",),
           "E2E (DrQ-v2) only: RAPS is not part of this suite; one figure per task under "
           "plots/psl_baseline_views/.",
           "python -m bench.reproduce experiment=psl_baseline_views hydra/launcher=slurm"),
)


def _entry(figure: Figure, out: Path) -> list[str]:
    lines = [f"### {figure.number}: {figure.title}", "", f"*Paper:* {figure.shows}.", ""]
    if figure.missing:
        return [*lines, f"*Ours:* {figure.missing}.", ""]
    made = [image for image in figure.images if (out / image).exists()]
    lines += [f"![{figure.number}, ours]({image})" for image in made]
    if made:
        lines.append("")
    lines.append(f"*Ours:* {figure.ours}")
    absent = [image for image in figure.images if image not in made]
    if absent:
        lines.append(f"Not made yet, for want of its runs' records: {', '.join(absent)}.")
    lines += ["", f"Runs: `{figure.run}`; figures: `{REGENERATE}`.", ""]
    return lines


def write_gallery(out: Path) -> Path:
    """plots/README.md for the figures under `out`; returns its path."""
    intro = ("Every figure of the three works, in the papers' order, beside the one this suite "
             f"regenerates (`{REGENERATE}` writes this page).")
    lines = ["# Figures", "", intro, ""]
    for work in dict.fromkeys(figure.work for figure in FIGURES):
        lines += [f"## {work}", ""]
        for figure in FIGURES:
            if figure.work == work:
                lines += _entry(figure, out)
    path = Path(out) / "README.md"
    atomic_write(path, "\n".join(lines).rstrip() + "\n")
    return path
