# @package _global_
# PSL appendix Fig. C.2 (the 11 single-stage tasks) at the paper's settings (§D.3.2): PSL's Learning
# module is DrQ-v2 on the wrist camera, 84x84, action repeat 1, DrQ-v2's defaults with the "medium"
# schedule and a 750k replay, 25 learner steps per stage; E2E is DrQ-v2 on the fixed camera with
# action repeat 2 (§E); 1M agent steps (budget=paper), 3 seeds. GPU work: one DrQ-v2 update (batch
# 256, 84x84) takes 0.32 s on this machine's 2 CPU cores (bf16), an update every 2 agent steps: 1M
# steps is ~44 h per run on CPU; no GPU rate is measured yet (no device was lent).
# The CPU version is psl_single_stage. Run it on a cluster, or at smoke length anywhere, with
#   python -m bench.reproduce experiment=psl_single_stage_paper hydra/launcher=slurm
#   python -m bench.reproduce experiment=psl_single_stage_paper budget=smoke
defaults:
  - override /budget: paper

name: psl_single_stage_paper
algo:
  stddev_schedule: linear(1.0,0.1,500000)   # "medium" (§D.3.2)
  buffer_size: 750000                       # transitions, on disk (§D.3.2: 750k, not 1M)

hydra:
  sweeper:
    params:
      task: robosuite/lift,robosuite/door,metaworld/disassemble,kitchen/microwave,kitchen/slide_cabinet,kitchen/light_switch,kitchen/top_left_burner,kitchen/kettle,obstructed/lift,obstructed/push,obstructed/assembly
      seed: 0,1,2

sweeps:
  - {task.method: psl, task.obs: wrist, algo: drqv2}
  - {algo: drqv2, task.obs: fixed, task.action_repeat: 2}

table:
  - {task: robosuite/lift, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/lift, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/lift, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: robosuite/door, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: robosuite/door, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: robosuite/door, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: metaworld/disassemble, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: metaworld/disassemble, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: metaworld/disassemble, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: kitchen/microwave, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/microwave, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/microwave, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: kitchen/slide_cabinet, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/slide_cabinet, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/slide_cabinet, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: kitchen/light_switch, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/light_switch, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/light_switch, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: kitchen/top_left_burner, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/top_left_burner, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/top_left_burner, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: kitchen/kettle, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: kitchen/kettle, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: kitchen/kettle, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: obstructed/lift, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/lift, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/lift, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: obstructed/push, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/push, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/push, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
  - {task: obstructed/assembly, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2-text, method: PSL, task: single-stage (11 tasks), metric: asymptotic_success_rate}}
  - {task: obstructed/assembly, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: obstructed/assembly, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate}
