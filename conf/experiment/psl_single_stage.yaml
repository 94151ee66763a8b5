# @package _global_
# PSL appendix Fig. C.2: the 11 single-stage tasks (plan length 1: RS-Lift, RS-Door,
# MW-Disassemble, K-Microwave, K-Slide, K-Light, K-Burner, K-Kettle, OS-Lift, OS-Push,
# OS-Assembly), PSL vs E2E; the paper: asymptotic success 1.0 on all 11 (PSL with DrQ-v2 on the wrist camera). At budget=cpu:
# PSL with SAC on its local state (`PSL (SAC, local state)`) and E2E with SAC on the task's state,
# 20k agent steps (the suites' cpu budget), 3 seeds: 66 runs. A PSL run took 33 min (OS-Lift) to
# 55 min (RS-Door) on one core with both cores busy (2-core EPYC), OS-Assembly 80-97 min (its
# Sequencing plans past the wall at every reset, 2-5 s): the env renders its two calibrated
# views at every learner step for the stage check and the local state, ~50 ms each under
# llvmpipe. The pixel version is psl_single_stage_paper. Run it with
#   python -m bench.reproduce experiment=psl_single_stage hydra/launcher=local
# What the runs show (the table has every number, and ends with each shortfall's cause):
# - K-Slide is 1.0 on 3 of 3 seeds (first at >= 0.9 after 608, 619 and 850 trials; E2E 0.0).
# - The default (temperature from 1.0) finds no success in any evaluation on RS-Lift, RS-Door,
#   MW-Disassemble, K-Microwave, K-Light, K-Kettle, OS-Lift and OS-Push, 3 seeds each (13-27 min
#   a run on one core); K-Burner ends 0.0, 1.0, 0.0 (seed 1 from its 8th evaluation, 766 trials).
# - SAC's temperature from 0.01 instead of SB3's 1.0 (an entropy bonus of ~1 is ten times these
#   suites' reward a step) lets the Kitchen learner find its sparse reward: K-Light, K-Burner and
#   K-Kettle succeed in some evaluation on 3 of 3 seeds (first by 7.5k-20k), but the policy comes
#   and goes, and a final evaluation (10 episodes from nearly the same start, the policy's mean) is
#   one draw of it: K-Light ends 0.0, 0.0, 1.0, K-Burner 0.0 x3, K-Kettle 1.0, 0.0, 0.0,
#   K-Microwave 0.0 x3 (never in an evaluation).
# - K-Kettle's seeds 1-2 and K-Burner's seed 2 end where the kettle's push or the knob's turn,
#   seen from vision, held before Kitchen counted the success. Run on until the task's success
#   (psl.last_stage_until_success) both end 1.0, 0.0, 0.0 again (K-Kettle succeeds in 3-4 of its 9
#   evaluations on each seed, K-Burner in 3, 0 and 2): the false holds are gone, the come and go
#   remains.
# - With LayerNorm critics and the last stage run to its horizon RS-Lift ends 0.6, 0.5, 0.0 and
#   OS-Push 0.6, 0.7, 0.0; RS-Door 0.0 (2 seeds), OS-Lift 0.0 (1). OS-Assembly ends 1.0 on 2 of 3
#   seeds though its place check held in none of those episodes (stricter than the suite's
#   success: each ran its 25 steps and the success counted).
# - Kitchen's evaluations are one outcome ten times: FrankaKitchen resets to the same state (its
#   noise is only added to observations, which the adapter leaves out), the Sequencing module
#   moves the arm to the same pose, and the policy's mean acts, so all 535 Kitchen evaluation
#   rows of the psl_* records (PSL and E2E) have a return std of 0 and a success of 0 or 1. A
#   Kitchen seed's final success is one episode; its training episodes (sampled actions) say
#   more: K-Kettle from 0.01 ends 1.0, 0.0, 0.0 while its last training episodes succeed at 0.62,
#   0.55, 0.51.
# - Each stage check takes its threshold from its suite's success condition, per object in
#   conf/psl/plans/ (the generic 0.3 rad, 5 cm and 2 cm lift had ended Kitchen, Obstructed and
#   Disassemble episodes before the suite counted the stage). The kettle's push counts only forward
#   (§D.3.1), a knob's turn is its bar's principal axis, OS-Assembly's empty hole is seen by its
#   floor.
defaults:
  - override /budget: cpu

name: psl_single_stage
# the issue's target (>= 9 of the 11 at success >= 0.9): the table's last section names each
# PSL run's shortfall with its cause (bench.reproduce)
shortfalls_below: 0.9
budget:
  eval_episodes: 10

hydra:
  sweeper:
    params:
      task: robosuite/lift,robosuite/door,metaworld/disassemble,kitchen/microwave,kitchen/slide_cabinet,kitchen/light_switch,kitchen/top_left_burner,kitchen/kettle,obstructed/lift,obstructed/push,obstructed/assembly
      seed: 0,1,2

sweeps:
  - {task.method: psl, task.obs: local_state, algo: sac}
  # SAC's temperature from 0.01 (the rows at the end say why)
  - {task.method: psl, task.obs: local_state, algo: sac, algo.alpha_init: 0.01}
  # RS-Lift with its last stage run to the horizon (a lifted cube earns 1.0 a step while it
  # stays up, against ~0.5 for hovering by it: ended at the lift, the success's one step is all
  # the critic sees of it), SAC's temperature from 0.1 (from 1.0 a run is the plain one to the
  # bit until its first success)
  - {task.method: psl, task.obs: local_state, algo: sac, psl.end_at_last_stage: "False",
     algo.alpha_init: 0.1, task: robosuite/lift}
  # ... and RS-Lift with the temperature from 0.01 and a LayerNorm in the critics (algo.critic_layer_norm):
  # from 0.01 alone it lifted in 3 of 10 episodes at 7.5k and lost it by 10k
  - {task.method: psl, task.obs: local_state, algo: sac, algo.alpha_init: 0.01,
     algo.critic_layer_norm: "True", task: robosuite/lift}
  # K-Burner and K-Kettle from 0.01 with the last stage run on until the task's own success
  # (or the stage's horizon): from 0.01 their stage checks held before Kitchen counted the
  # success (the knob's estimated turn, the kettle's estimated push), which ended those
  # episodes as failures, in 4 of K-Burner's 27 evaluations (seed 2's final one among them)
  # and in K-Kettle seeds 1 and 2's final ones. Run on until the success, both end at 1.0,
  # 0.0, 0.0 (seeds 0-2): the learner's policy comes and goes, with no false hold to end it
  - {task.method: psl, task.obs: local_state, algo: sac, algo.alpha_init: 0.01,
     psl.last_stage_until_success: "True", task: kitchen/top_left_burner}
  - {task.method: psl, task.obs: local_state, algo: sac, algo.alpha_init: 0.01,
     psl.last_stage_until_success: "True", task: kitchen/kettle}
  # ... and with LayerNorm critics at 4 updates a learner step (the temperature from 1.0 then
  # falls 4x as fast; an update is ~10 ms beside a PSL step's ~80 ms of rendering)
  - {task.method: psl, task.obs: local_state, algo: sac, algo.critic_layer_norm: "True",
     algo.updates_per_step: 4, task: robosuite/lift}
  # ... and the temperature from 0.01 with LayerNorm critics and the last stage run to its
  # horizon: ended at the lift, no transition starts from a lifted state, so the critic only
  # ever extrapolates Q there
  - {task.method: psl, task.obs: local_state, algo: sac, algo.alpha_init: 0.01,
     algo.critic_layer_norm: "True", psl.end_at_last_stage: "False", task: robosuite/lift}
  # ... and the same on OS-Lift, the other lift
  - {task.method: psl, task.obs: local_state, algo: sac, algo.alpha_init: 0.01,
     algo.critic_layer_norm: "True", psl.end_at_last_stage: "False", task: obstructed/lift}
  # ... and on OS-Push and RS-Door (dense rewards; a pushed cube and an open door earn the
  # success reward at every step they stay so)
  - {task.method: psl, task.obs: local_state, algo: sac, algo.alpha_init: 0.01,
     algo.critic_layer_norm: "True", psl.end_at_last_stage: "False", task: obstructed/push}
  - {task.method: psl, task.obs: local_state, algo: sac, algo.alpha_init: 0.01,
     algo.critic_layer_norm: "True", psl.end_at_last_stage: "False", task: robosuite/door}
  - {algo: sac}

table:
  - {task: robosuite/lift, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/lift, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: robosuite/lift, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/lift, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: robosuite/door, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/door, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: robosuite/door, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/door, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: metaworld/disassemble, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: metaworld/disassemble, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: metaworld/disassemble, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: metaworld/disassemble, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: kitchen/microwave, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/microwave, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: kitchen/microwave, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/microwave, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: kitchen/slide_cabinet, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/slide_cabinet, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: kitchen/slide_cabinet, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/slide_cabinet, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: kitchen/light_switch, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/light_switch, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: kitchen/light_switch, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/light_switch, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: kitchen/top_left_burner, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/top_left_burner, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: kitchen/top_left_burner, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/top_left_burner, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: kitchen/kettle, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/kettle, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: kitchen/kettle, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/kettle, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: obstructed/lift, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/lift, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: obstructed/lift, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/lift, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: obstructed/push, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/push, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: obstructed/push, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/push, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: obstructed/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/assembly, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: obstructed/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state", label: "PSL (SAC, local state)",
     metric: stages_completed}
  # SAC's temperature from 0.01, not SB3's 1.0: the suites' rewards are <= 1 a step (robosuite's
  # scaled dense reward, Kitchen's sparse one), below the entropy bonus of alpha ~ 1 (~4.6 nats a step);
  # at Adam's rate alpha falls below 0.05 only after ~10k updates, and the runs above first
  # succeed after 12.5k-20k learner steps.
  - {task: robosuite/lift, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/lift, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/door, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/door, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: metaworld/disassemble, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: metaworld/disassemble, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/microwave, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/microwave, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/slide_cabinet, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/slide_cabinet, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/light_switch, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/light_switch, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/top_left_burner, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/top_left_burner, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/kettle, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/kettle, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/lift, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/lift, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/push, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/push, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/assembly, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/assembly, algo: sac, variant: "algo.alpha_init=0.01,task.method=psl,task.obs=local_state", label: "PSL (SAC, local state, alpha from 0.01)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/lift, algo: sac, variant: "algo.alpha_init=0.1,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, last stage to its horizon, alpha from 0.1)", metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps, the last stage run to its 25 steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/lift, algo: sac, variant: "algo.alpha_init=0.1,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, last stage to its horizon, alpha from 0.1)", metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/lift, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics)", metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01, LayerNorm critics) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/lift, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics)", metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/top_left_burner, algo: sac, variant: "algo.alpha_init=0.01,psl.last_stage_until_success=True,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, last stage until the task's success)", metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps, the last stage run on until the task's own success; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/top_left_burner, algo: sac, variant: "algo.alpha_init=0.01,psl.last_stage_until_success=True,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, last stage until the task's success)", metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/kettle, algo: sac, variant: "algo.alpha_init=0.01,psl.last_stage_until_success=True,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, last stage until the task's success)", metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01) on local state at 20k learner steps, the last stage run on until the task's own success; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/kettle, algo: sac, variant: "algo.alpha_init=0.01,psl.last_stage_until_success=True,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, last stage until the task's success)", metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/lift, algo: sac, variant: "algo.critic_layer_norm=True,algo.updates_per_step=4,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, LayerNorm critics, 4 updates a step)", metric: success_rate, comparable: false,
     note: "SAC (LayerNorm critics, 4 updates a learner step) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/lift, algo: sac, variant: "algo.critic_layer_norm=True,algo.updates_per_step=4,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, LayerNorm critics, 4 updates a step)", metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/lift, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to its horizon)", metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01, LayerNorm critics, the last stage run to its horizon) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/lift, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to its horizon)", metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/lift, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to its horizon)", metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01, LayerNorm critics, the last stage run to its horizon) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/lift, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to its horizon)", metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/push, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to its horizon)", metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01, LayerNorm critics, the last stage run to its horizon) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/push, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to its horizon)", metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/door, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to its horizon)", metric: success_rate, comparable: false,
     note: "SAC (temperature from 0.01, LayerNorm critics, the last stage run to its horizon) on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/door, algo: sac, variant: "algo.alpha_init=0.01,algo.critic_layer_norm=True,psl.end_at_last_stage=False,task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state, alpha from 0.01, LayerNorm critics, last stage to its horizon)", metric: success_rate, reach: converged, x: episodes}
