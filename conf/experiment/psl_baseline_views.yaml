# @package _global_
# PSL appendix Fig. C.5: the E2E baseline with and without the local (wrist) view, on RS-Lift,
# RS-Door, RS-Can and RS-NutRound: DrQ-v2 on the fixed camera vs wrist+fixed, action repeat 2
# (E2E's best, §D.3.2), the "medium" schedule, a 750k replay, budget=paper, 3 seeds. The paper:
# the local view does not improve E2E. Pixels only; GPU work (one DrQ-v2 update takes 0.32 s on 2
# CPU cores: 1M steps ~44 h per run; no GPU rate measured yet). Run it with
#   python -m bench.reproduce experiment=psl_baseline_views hydra/launcher=slurm
#   python -m bench.reproduce experiment=psl_baseline_views budget=smoke
defaults:
  - override /budget: paper

name: psl_baseline_views
task:
  action_repeat: 2
algo:
  stddev_schedule: linear(1.0,0.1,500000)
  buffer_size: 750000

hydra:
  sweeper:
    params:
      task: robosuite/lift,robosuite/door,robosuite/pick_place_can,robosuite/nut_assembly_round
      task.obs: fixed,wrist+fixed
      algo: drqv2
      seed: 0,1,2

table:
  - {task: robosuite/lift, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (fixed)", metric: success_rate}
  - {task: robosuite/lift, algo: drqv2, variant: {task.obs: wrist+fixed}, label: "E2E (wrist+fixed)", metric: success_rate}
  - {task: robosuite/door, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (fixed)", metric: success_rate}
  - {task: robosuite/door, algo: drqv2, variant: {task.obs: wrist+fixed}, label: "E2E (wrist+fixed)", metric: success_rate}
  - {task: robosuite/pick_place_can, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (fixed)", metric: success_rate}
  - {task: robosuite/pick_place_can, algo: drqv2, variant: {task.obs: wrist+fixed}, label: "E2E (wrist+fixed)", metric: success_rate}
  - {task: robosuite/nut_assembly_round, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (fixed)", metric: success_rate}
  - {task: robosuite/nut_assembly_round, algo: drqv2, variant: {task.obs: wrist+fixed}, label: "E2E (wrist+fixed)", metric: success_rate}
