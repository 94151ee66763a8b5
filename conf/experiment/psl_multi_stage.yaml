# @package _global_
# PSL's multi-stage numbers (the project page, a secondary source: RS-NutRound 0.98, RS-NutSquare
# 0.97, RS-NutAssembly 0.96, RS-CanBread 0.90, RS-CerealMilk 0.85, K-MS-3 1.0, K-MS-4 0.67, K-MS-5
# 0.67), PSL vs E2E, at budget=cpu: PSL with SAC on its local state (`PSL (SAC, local state)`)
# and E2E with SAC on the task's state, 20k agent steps (the suites' cpu budget), 3 seeds (48
# runs; measured on one core, a PSL run takes 16-19 min on robosuite and 22-26 min on Kitchen, an
# E2E run 7 min on K-MS-3: ~6 h with both cores). The pixel version is psl_multi_stage_paper.
# Run it with
#   python -m bench.reproduce experiment=psl_multi_stage hydra/launcher=local
# What the runs show: PSL (SAC, local state) completes no stage of the 8 tasks on any of 3 seeds
# (0.0 on all 24 runs; each reaches its first stage, the Sequencing module never fails; K-MS-4/5
# begin with the microwave and K-MS-3 with the kettle, 0.0 in single-stage at this config too). On
# K-MS-3 seed 0 the final policy pushes the kettle to Kitchen's own success in 10 of 10
# episodes (return 1.0), but the push check from vision (the kettle moved forward by the success's distance, §D.3.1) does
# not hold within the stage's 25 steps, so the plan goes no further; in single-stage K-Kettle the
# same check held before Kitchen's success. The check and Kitchen's 7-dof pose distance disagree
# both ways (not changed: it moves every Kitchen kettle record).
defaults:
  - override /budget: cpu

name: psl_multi_stage
# the issue's bar (success >= 0.9): the table's last section names each PSL run's shortfall
# with its cause (bench.reproduce)
shortfalls_below: 0.9
budget:
  eval_episodes: 10

hydra:
  sweeper:
    params:
      task: robosuite/nut_assembly_round,robosuite/nut_assembly_square,robosuite/nut_assembly,robosuite/pick_place_can_bread,robosuite/pick_place_cereal_milk,kitchen/ms3,kitchen/ms4,kitchen/ms5
      seed: 0,1,2

sweeps:
  - {task.method: psl, task.obs: local_state, algo: sac}
  - {algo: sac}

table:
  - {task: robosuite/nut_assembly_round, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-NutRound, metric: success_rate}}
  - {task: robosuite/nut_assembly_round, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: robosuite/nut_assembly_round, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/nut_assembly_round, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: robosuite/nut_assembly_square, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-NutSquare, metric: success_rate}}
  - {task: robosuite/nut_assembly_square, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: robosuite/nut_assembly_square, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/nut_assembly_square, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: robosuite/nut_assembly, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-NutAssembly, metric: success_rate}}
  - {task: robosuite/nut_assembly, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: robosuite/nut_assembly, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/nut_assembly, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: robosuite/pick_place_can_bread, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-CanBread, metric: success_rate}}
  - {task: robosuite/pick_place_can_bread, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: robosuite/pick_place_can_bread, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/pick_place_can_bread, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: robosuite/pick_place_cereal_milk, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-CerealMilk, metric: success_rate}}
  - {task: robosuite/pick_place_cereal_milk, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: robosuite/pick_place_cereal_milk, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/pick_place_cereal_milk, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: kitchen/ms3, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_project_page, table: main, method: PSL, task: K-MS-3, metric: success_rate}}
  - {task: kitchen/ms3, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: kitchen/ms3, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/ms3, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: kitchen/ms4, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_project_page, table: main, method: PSL, task: K-MS-4, metric: success_rate}}
  - {task: kitchen/ms4, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: kitchen/ms4, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/ms4, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: stages_completed}
  - {task: kitchen/ms5, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, comparable: false,
     note: "SAC on local state at 20k learner steps; the paper: DrQ-v2 on the wrist camera",
     paper: {source: psl_project_page, table: main, method: PSL, task: K-MS-5, metric: success_rate}}
  - {task: kitchen/ms5, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {task: kitchen/ms5, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/ms5, algo: sac, variant: {task.method: psl}, label: "PSL (SAC, local state)",
     metric: stages_completed}
