# @package _global_
# PSL appendix Table C.2 and Fig. C.3 (Meta-World two-stage: bin picking, assembly, hammer) at
# budget=cpu: PSL with the CPU-feasible learner, SAC on PSL's local state (`PSL (SAC, local
# state)`; the paper's PSL is DrQ-v2 on the wrist camera: psl_tab_c2_paper), beside E2E (SAC on
# the task's state vector, the same 20k agent steps) and the SayCan-style baseline (scripted
# skills behind the same Plan and Sequencing modules, as psl_saycan_all, with 3 seeds here), 3 seeds
# each. RAPS and TAMP are the paper's numbers only. PSL runs twice: at §D.3.2's 25 actions a stage
# of one control step, and at the official code's Meta-World episode (2 control steps an action,
# 50 actions a stage). On one core here a PSL run takes 12-33 min, 13-35 min at 2 control steps.
# Run it with
#   python -m bench.reproduce experiment=psl_tab_c2 hydra/launcher=local
# What the runs show (the table has every number):
# - At §D.3.2's 25 actions a stage of one control step: Assembly 0.0 on 3 seeds (no grasp
#   confirmed from vision), Hammer 0.8, 0.6, 0.0 (seed 2 grasps in 10 of 10 but drives no nail
#   home); with 50 such actions a stage Assembly 0.0 on 3 (one seed solved 10 of 10 at 15k
#   learner steps and lost it).
# - At the official code's Meta-World episode (2 control steps an action, 50 a stage) Hammer
#   succeeds in 3, 7 and 10 of 10 final episodes (peaks 0.8, 0.7, 1.0), Assembly grasps in 10 of
#   10 but places in 0-1. Assembly at 60k actions grasps in 10 of 10 from 17.5k to 40k, loses the
#   grasp by 45k and ends at 0.0.
# - Why Assembly's place fails (seed 0's final policy, 3 episodes): after the grasp and the
#   Sequencing move the wrench's ring hangs 0.1 cm from the peg's axis, 3.4 cm above its top, and
#   straight down succeeds in 4-7 actions (scripted, 3 of 3 seeds), but the policy carries the
#   wrench up and away (+34-43 cm in x): Meta-World pays 8.7-9.0 an action for the first steps up,
#   3.7-4.4 for the three down before 20 at success. With the fixed-length episode (the last stage
#   runs on, a success paying 20 an action while it lasts) 0.0 on 3 seeds, and with rewards x0.1
#   (the critic's loss had gone from ~5 to 100-750 after the first successes) 0.0 on 3.
# - The place check from vision held in 9 of 10 episodes that had not succeeded (fixed length,
#   seed 0, 10k): it asks for the wrench's points' mean within 5 cm of the peg's, where Meta-World
#   wants the ring within 2 cm of the peg's axis and below its top (not changed: it moves every
#   Assembly record).
# - Hammer's push stage ends at Meta-World's own 9 cm of nail travel, seen at the nail's rear face
#   (§D.3.1 takes thresholds from the success condition): at the generic 5 cm of its points' mean
#   the stage ended the episode with the nail ~7 cm in (3 seeds: 0.2, 0.1, 0.6). Sequencing plans
#   from the arm's joints taken inside their limits (a learned grasp leaves the Sawyer 4-7 mrad
#   past a soft stop, where planning failed in 3-4 of 10 episodes).
# - SayCan-style skills: 0.64-0.80 on BinPick (the paper 1.0); Assembly's grasp but never the
#   place (its skill library cannot put the wrench on the peg: 0.0, the paper 0.5); Hammer's grasp,
#   the nail home in 4-16% of episodes (the paper 1.0).
defaults:
  - override /budget: cpu

name: psl_tab_c2
# the issue's bar (success >= 0.9): the table's last section names each PSL run's shortfall
# with its cause (bench.reproduce)
shortfalls_below: 0.9
budget:
  total_steps: 20000        # agent steps (the Meta-World tasks' cpu budget); PSL's are learner steps
  eval_every: 2500
  eval_episodes: 10

hydra:
  sweeper:
    params:
      task: metaworld/bin_picking,metaworld/assembly,metaworld/hammer
      seed: 0,1,2

# PSL first (the paper's 25 learner steps per stage; then 50 on assembly: Meta-World's
# hand moves at most 1 cm and its fingers take ~15 steps to close, so the scripted skills need
# ~25-30 steps for a grasp alone), then SayCan (one evaluation each), then E2E.
sweeps:
  - {task.method: psl, task.obs: local_state, algo: sac}
  - {task.method: psl, task.obs: local_state, algo: sac, psl.stage_horizon: 50,
     task: metaworld/assembly}
  # the official code's Meta-World episode (launch_scripts/psl_metaworld.py: action_repeat=2,
  # path_length=200: 100 learner actions of 2 control steps for the two stages), where §D.3.2's
  # 25 actions of one step leave Meta-World's hand 25 cm and its fingers ~10 steps for a grasp
  - {task.method: psl, task.obs: local_state, algo: sac, psl.control_steps: 2, psl.stage_horizon: 50}
  # ... and with its fixed-length episode: the last stage runs to its horizon (the official code
  # ends an episode only at its path length, success or not)
  - {task.method: psl, task.obs: local_state, algo: sac, psl.control_steps: 2, psl.stage_horizon: 50,
     psl.end_at_last_stage: "False"}
  # ... and on assembly with SAC's rewards scaled by 0.1 (its critic's loss went from ~5 to
  # 100-750 within 2k updates of the first successes at 10 a step)
  - {task.method: psl, task.obs: local_state, algo: sac, psl.control_steps: 2, psl.stage_horizon: 50,
     psl.end_at_last_stage: "False", algo.reward_scale: 0.1, task: metaworld/assembly}
  # ... and on assembly for 60k learner actions (~80 min on one core here)
  - {task.method: psl, task.obs: local_state, algo: sac, psl.control_steps: 2, psl.stage_horizon: 50,
     budget.total_steps: 60000, task: metaworld/assembly}
  # ... and on hammer with RS-Lift's best learner setting (psl_single_stage): SAC's temperature
  # from 0.01 and LayerNorm critics
  - {task.method: psl, task.obs: local_state, algo: sac, psl.control_steps: 2, psl.stage_horizon: 50,
     algo.alpha_init: 0.01, algo.critic_layer_norm: "True", task: metaworld/hammer}
  - {algo: saycan, task.method: psl, task.obs: local_state, plan.prompt: skills,
     psl.stage_horizon: 50, budget.total_steps: 1, budget.eval_every: 1, budget.eval_episodes: 50}
  - {algo: sac}

table_files:
  psl_c2: [C.2]
  psl_fig_c3: [C.3]
table:
  # PSL: final success, per-stage success, and how fast it gets there (Fig. C.3's x-axes)
  - {task: metaworld/bin_picking, algo: sac, variant: "task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: sac, variant: "task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Hammer, metric: success_rate}}
  # the same with 50 learner steps per stage
  - {task: metaworld/assembly, algo: sac, variant: "psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, 50 steps/stage)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps, 50 per stage (the paper: 25); the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Assembly, metric: success_rate}}
  # with the official code's Meta-World episode: 2 control steps an action, 50 actions a stage
  - {task: metaworld/bin_picking, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner actions of 2 control steps, 50 per stage (the official code's Meta-World episode); the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner actions of 2 control steps, 50 per stage (the official code's Meta-World episode); the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner actions of 2 control steps, 50 per stage (the official code's Meta-World episode); the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Hammer, metric: success_rate}}
  - {task: metaworld/bin_picking, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner actions of 2 control steps, 50 per stage, the last stage run to its horizon (the official code's fixed-length Meta-World episode); the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner actions of 2 control steps, 50 per stage, the last stage run to its horizon (the official code's fixed-length Meta-World episode); the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner actions of 2 control steps, 50 per stage, the last stage run to its horizon (the official code's fixed-length Meta-World episode); the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Hammer, metric: success_rate}}
  - {task: metaworld/assembly, algo: sac, variant: "algo.reward_scale=0.1,psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length, rewards x0.1)", metric: success_rate, comparable: false,
     note: "as the fixed-length row, SAC learning from rewards x0.1; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/assembly, algo: sac, variant: "budget.total_steps=60000,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, 60k)", metric: success_rate, comparable: false,
     note: "SAC on local state at 60k learner actions of 2 control steps, 50 per stage (the official code's Meta-World episode); the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, alpha from 0.01, LayerNorm critics)", metric: success_rate, comparable: false,
     note: "as the official-episode row, SAC's temperature from 0.01 and LayerNorm critics; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Hammer, metric: success_rate}}
  # E2E at the same budget, from state (the paper's E2E is DrQ-v2 from the fixed camera)
  - {task: metaworld/bin_picking, algo: sac, label: "E2E (SAC, state)", metric: success_rate, comparable: false,
     note: "SAC on state at 20k steps; the paper: DrQ-v2 on the fixed camera",
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: sac, label: "E2E (SAC, state)", metric: success_rate, comparable: false,
     note: "SAC on state at 20k steps; the paper: DrQ-v2 on the fixed camera",
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: sac, label: "E2E (SAC, state)", metric: success_rate, comparable: false,
     note: "SAC on state at 20k steps; the paper: DrQ-v2 on the fixed camera",
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-Hammer, metric: success_rate}}
  - {task: metaworld/bin_picking, algo: saycan, variant: {plan.prompt: skills}, label: SayCan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: saycan, variant: {plan.prompt: skills}, label: SayCan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: saycan, variant: {plan.prompt: skills}, label: SayCan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-Hammer, metric: success_rate}}
  # RAPS (Dreamer over motion primitives) and TAMP (PDDLStream with the simulator's state) are not
  # part of this suite: the appendix took RAPS's numbers from its paper (§E.1), and TAMP needs a
  # hand-written problem file per task with privileged access to the simulator (§E.3)
  - {task: metaworld/bin_picking, algo: raps, label: RAPS, metric: success_rate,
     reference_only: "RAPS is not in this suite: the appendix copies its numbers from Dalal et al. 2021 (§E.1)",
     paper: {source: psl_appendix, table: C.2, method: RAPS, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: raps, label: RAPS, metric: success_rate,
     reference_only: "RAPS is not in this suite: the appendix copies its numbers from Dalal et al. 2021 (§E.1)",
     paper: {source: psl_appendix, table: C.2, method: RAPS, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: raps, label: RAPS, metric: success_rate,
     reference_only: "RAPS is not in this suite: the appendix copies its numbers from Dalal et al. 2021 (§E.1)",
     paper: {source: psl_appendix, table: C.2, method: RAPS, task: MW-Hammer, metric: success_rate}}
  - {task: metaworld/bin_picking, algo: tamp, label: TAMP, metric: success_rate,
     reference_only: "TAMP is not in this suite: PDDLStream with privileged simulator state and a problem file per task (§E.3)",
     paper: {source: psl_appendix, table: C.2, method: TAMP, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: tamp, label: TAMP, metric: success_rate,
     reference_only: "TAMP is not in this suite: PDDLStream with privileged simulator state and a problem file per task (§E.3)",
     paper: {source: psl_appendix, table: C.2, method: TAMP, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: tamp, label: TAMP, metric: success_rate,
     reference_only: "TAMP is not in this suite: PDDLStream with privileged simulator state and a problem file per task (§E.3)",
     paper: {source: psl_appendix, table: C.2, method: TAMP, task: MW-Hammer, metric: success_rate}}
  # Fig. C.3's two x-axes: trials (training episodes) and learner steps to 0.9 success; for E2E,
  # the steps to its own final success (the issue's target: PSL in <= 1/5 of those)
  - {task: metaworld/bin_picking, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, label: "E2E (SAC, state)", metric: success_rate, reach: final,
     x: env_steps, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stage_1_done, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, label: "E2E (SAC, state)", metric: success_rate, reach: final,
     x: env_steps, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stage_1_done, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, label: "E2E (SAC, state)", metric: success_rate, reach: final,
     x: env_steps, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stage_1_done, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, 50 steps/stage)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, 50 steps/stage)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "budget.total_steps=60000,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, 60k)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "budget.total_steps=60000,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, 60k)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/bin_picking, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/assembly, algo: sac, variant: "algo.reward_scale=0.1,psl.control_steps=2,psl.end_at_last_stage=False,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, fixed length, rewards x0.1)", metric: stage_1_done, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, alpha from 0.01, LayerNorm critics)", metric: success_rate, reach: converged, x: episodes, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, alpha from 0.01, LayerNorm critics)", metric: success_rate, reach: converged, x: env_steps, in_table: C.3}
  - {task: metaworld/hammer, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.control_steps=2,psl.stage_horizon=50,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, official MW episode, alpha from 0.01, LayerNorm critics)", metric: stage_1_done, in_table: C.3}
