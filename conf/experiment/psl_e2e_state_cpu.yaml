# @package _global_
# The E2E baseline from state at budget=cpu: SAC on one task of each of three PSL suites
# (robosuite Lift, Meta-World Assembly, Kitchen Microwave), 3 seeds of 30k agent steps each: what
# two shared CPU cores give inside one session (SAC updates run at ~35/s here). PSL's E2E is
# DrQ-v2 from pixels at 1M+ steps (appendix §E); no paper number is at this budget or input, so
# the table has no paper column. Run it with
#   python -m bench.reproduce experiment=psl_e2e_state_cpu hydra/launcher=local
defaults:
  - override /budget: cpu

name: psl_e2e_state_cpu
budget:
  total_steps: 30000
  eval_every: 2500
  eval_episodes: 5

hydra:
  sweeper:
    params:
      task: robosuite/lift,metaworld/assembly,kitchen/microwave
      algo: sac
      seed: 0,1,2

table:
  - {task: robosuite/lift, algo: sac, metric: success_rate}
  - {task: metaworld/assembly, algo: sac, metric: success_rate}
  - {task: kitchen/microwave, algo: sac, metric: success_rate}
  - {task: robosuite/lift, algo: sac, metric: return_mean}
  - {task: metaworld/assembly, algo: sac, metric: return_mean}
  - {task: kitchen/microwave, algo: sac, metric: return_mean}
