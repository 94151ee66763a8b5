# @package _global_
# PSL appendix Fig. C.4: PSL trained with a wrong plan on the three Table C.2 tasks, beside
# correct-plan PSL and E2E (their rows read psl_tab_c2's runs: nothing is run twice). The wrong
# plan sends the Sequencing module to another object of the scene at every stage
# (plan.corrupt=wrong_object, fixed by the plan's seed: the "moves the robot to the wrong object"
# failure of §B.3); the appendix says only that the plan was incorrect. At budget=cpu: SAC on
# PSL's local state, 20k learner steps, 3 seeds (9 runs, ~1 h on 2 cores). Run it with
#   python -m bench.reproduce experiment=psl_bad_plan hydra/launcher=local
defaults:
  - override /budget: cpu

name: psl_bad_plan
task:
  method: psl
  obs: local_state
plan:
  corrupt: wrong_object
budget:
  total_steps: 20000
  eval_every: 2500
  eval_episodes: 10

hydra:
  sweeper:
    params:
      task: metaworld/bin_picking,metaworld/assembly,metaworld/hammer
      algo: sac
      seed: 0,1,2

table:
  - {task: metaworld/bin_picking, algo: sac, label: "PSL, wrong plan (SAC, local state)", metric: success_rate}
  - {task: metaworld/assembly, algo: sac, label: "PSL, wrong plan (SAC, local state)", metric: success_rate}
  - {task: metaworld/hammer, algo: sac, label: "PSL, wrong plan (SAC, local state)", metric: success_rate}
  - {task: metaworld/bin_picking, algo: sac, label: "PSL, wrong plan (SAC, local state)", metric: success_rate,
     reach: converged, x: episodes}
  - {task: metaworld/assembly, algo: sac, label: "PSL, wrong plan (SAC, local state)", metric: success_rate,
     reach: converged, x: episodes}
  - {task: metaworld/hammer, algo: sac, label: "PSL, wrong plan (SAC, local state)", metric: success_rate,
     reach: converged, x: episodes}
  - {experiment: psl_tab_c2, task: metaworld/bin_picking, algo: sac, variant: "task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state)", metric: success_rate}
  - {experiment: psl_tab_c2, task: metaworld/assembly, algo: sac, variant: "task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state)", metric: success_rate}
  - {experiment: psl_tab_c2, task: metaworld/hammer, algo: sac, variant: "task.method=psl,task.obs=local_state",
     label: "PSL (SAC, local state)", metric: success_rate}
  - {experiment: psl_tab_c2, task: metaworld/bin_picking, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {experiment: psl_tab_c2, task: metaworld/assembly, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
  - {experiment: psl_tab_c2, task: metaworld/hammer, algo: sac, label: "E2E (SAC, state)", metric: success_rate}
