# @package _global_
# PSL's E2E baseline (appendix §E, §D.3.2): DrQ-v2 from the fixed camera at 84x84, action repeat 2
# (E2E's best), the "medium" exploration schedule (sigma 1.0 -> 0.1 over 500k steps), a 750k replay
# buffer, at budget=paper (1M agent steps: the appendix gives no E2E step count). Needs a GPU and
# days; at budget=smoke it runs anywhere:
#   python -m bench.reproduce experiment=psl_e2e_pixels_paper hydra/launcher=slurm
#   python -m bench.reproduce experiment=psl_e2e_pixels_paper budget=smoke
# On a 2-core CPU one DrQ-v2 update takes ~0.5 s: 1M steps would be ~3 days per run.
defaults:
  - override /budget: paper

name: psl_e2e_pixels_paper
task:
  obs: fixed
  action_repeat: 2
algo:
  stddev_schedule: linear(1.0,0.1,500000)
  buffer_size: 750000

hydra:
  sweeper:
    params:
      task: metaworld/assembly,metaworld/bin_picking,metaworld/hammer,robosuite/lift,robosuite/door,robosuite/pick_place_can,robosuite/nut_assembly_round,kitchen/microwave,kitchen/ms3,obstructed/lift,obstructed/push,obstructed/assembly
      algo: drqv2
      seed: 0,1,2

table:
  - {task: metaworld/bin_picking, algo: drqv2, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: drqv2, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: drqv2, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-Hammer, metric: success_rate}}
