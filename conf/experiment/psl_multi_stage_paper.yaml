# @package _global_
# PSL's multi-stage numbers (the project page) at the paper's settings (§D.3.2): PSL's Learning
# module is DrQ-v2 on the wrist camera, 84x84, action repeat 1, DrQ-v2's defaults with the "medium"
# schedule and a 750k replay, 25 learner steps per stage; E2E is DrQ-v2 on the fixed camera with
# action repeat 2 (§E); 1M agent steps (budget=paper), 3 seeds. GPU work: one DrQ-v2 update (batch
# 256, 84x84) takes 0.32 s on this machine's 2 CPU cores (bf16), an update every 2 agent steps: 1M
# steps is ~44 h per run on CPU; no GPU rate is measured yet (no device was lent).
# The CPU version is psl_multi_stage. Run it on a cluster, or at smoke length anywhere, with
#   python -m bench.reproduce experiment=psl_multi_stage_paper hydra/launcher=slurm
#   python -m bench.reproduce experiment=psl_multi_stage_paper budget=smoke
defaults:
  - override /budget: paper

name: psl_multi_stage_paper
algo:
  stddev_schedule: linear(1.0,0.1,500000)   # "medium" (§D.3.2)
  buffer_size: 750000                       # transitions, on disk (§D.3.2: 750k, not 1M)

hydra:
  sweeper:
    params:
      task: robosuite/nut_assembly_round,robosuite/nut_assembly_square,robosuite/nut_assembly,robosuite/pick_place_can_bread,robosuite/pick_place_cereal_milk,kitchen/ms3,kitchen/ms4,kitchen/ms5
      seed: 0,1,2

sweeps:
  - {task.method: psl, task.obs: wrist, algo: drqv2}
  - {algo: drqv2, task.obs: fixed, task.action_repeat: 2}

table:
  - {task: robosuite/nut_assembly_round, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-NutRound, metric: success_rate}}
  - {task: robosuite/nut_assembly_round, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/nut_assembly_round, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: robosuite/nut_assembly_square, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-NutSquare, metric: success_rate}}
  - {task: robosuite/nut_assembly_square, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/nut_assembly_square, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: robosuite/nut_assembly, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-NutAssembly, metric: success_rate}}
  - {task: robosuite/nut_assembly, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/nut_assembly, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: robosuite/pick_place_can_bread, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-CanBread, metric: success_rate}}
  - {task: robosuite/pick_place_can_bread, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/pick_place_can_bread, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: robosuite/pick_place_cereal_milk, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_project_page, table: main, method: PSL, task: RS-CerealMilk, metric: success_rate}}
  - {task: robosuite/pick_place_cereal_milk, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/pick_place_cereal_milk, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: kitchen/ms3, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_project_page, table: main, method: PSL, task: K-MS-3, metric: success_rate}}
  - {task: kitchen/ms3, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/ms3, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: kitchen/ms4, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_project_page, table: main, method: PSL, task: K-MS-4, metric: success_rate}}
  - {task: kitchen/ms4, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/ms4, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: kitchen/ms5, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_project_page, table: main, method: PSL, task: K-MS-5, metric: success_rate}}
  - {task: kitchen/ms5, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/ms5, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
