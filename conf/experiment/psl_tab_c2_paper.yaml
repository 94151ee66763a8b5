# @package _global_
# PSL appendix Table C.2 and Fig. C.3 (Meta-World two-stage) at the paper's settings (§D.3.2): PSL's
# Learning module is DrQ-v2 on the wrist camera, 84x84, action repeat 1, DrQ-v2's defaults with the
# "medium" schedule and a 750k replay, 25 learner steps per stage; E2E is DrQ-v2 on the fixed camera
# with action repeat 2 (§E); 1M agent steps (budget=paper), 3 seeds. GPU work: one DrQ-v2 update
# (batch 256, 84x84) takes 0.32 s on this machine's 2 CPU cores (bf16), an update every 2 agent
# steps: 1M steps is ~44 h per run on CPU; no GPU rate is measured yet (no device was lent).
# The CPU version is psl_tab_c2. Run it on a cluster, or at smoke length anywhere, with
#   python -m bench.reproduce experiment=psl_tab_c2_paper hydra/launcher=slurm
#   python -m bench.reproduce experiment=psl_tab_c2_paper budget=smoke
defaults:
  - override /budget: paper

name: psl_tab_c2_paper
algo:
  stddev_schedule: linear(1.0,0.1,500000)   # "medium" (§D.3.2)
  buffer_size: 750000                       # transitions, on disk (§D.3.2: 750k, not 1M)

hydra:
  sweeper:
    params:
      task: metaworld/bin_picking,metaworld/assembly,metaworld/hammer
      seed: 0,1,2

sweeps:
  - {task.method: psl, task.obs: wrist, algo: drqv2}
  - {algo: drqv2, task.obs: fixed, task.action_repeat: 2}

table:
  - {task: metaworld/bin_picking, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/bin_picking, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: metaworld/bin_picking, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/assembly, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/assembly, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: metaworld/assembly, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/hammer, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: PSL, task: MW-Hammer, metric: success_rate}}
  - {task: metaworld/hammer, algo: drqv2, variant: {task.method: psl}, label: "PSL (DrQ-v2, wrist)",
     metric: success_rate, reach: converged, x: episodes}
  - {task: metaworld/hammer, algo: drqv2, variant: {task.obs: fixed}, label: "E2E (DrQ-v2, fixed)",
     metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: E2E, task: MW-Hammer, metric: success_rate}}
  # RAPS and TAMP: the paper's numbers only (see psl_tab_c2)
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
