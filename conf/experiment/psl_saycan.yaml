# @package _global_
# The SayCan-style baseline (PSL appendix §E.4; algos/saycan.py): the Plan module's skill-library
# prompt (plans cached in conf/psl/plans: the paper prints none), the Sequencing module from
# vision, and scripted skills in place of a learner, evaluated over 50 episodes per task (as the
# appendix evaluates its TAMP/SayCan rows) on Table C.2's three Meta-World tasks; every other task
# with a plan is in psl_saycan_all (10 episodes each: what one session's CPU time gives). Nothing is trained: the
# record is one evaluation (algos.Algorithm.learns = False). One seed: its episodes are the
# sample, so no verdict is earned (n = 1 seed). The skills get 50 steps per stage, not PSL's 25
# learner steps (Meta-World's hand moves at most 1 cm per step). Only Table C.2 prints SayCan
# numbers (MW-BinPick 1.0, MW-Assembly 0.5 ± .08, MW-Hammer 1.0). Run it with
#   python -m bench.reproduce experiment=psl_saycan hydra/launcher=local
defaults:
  - override /budget: cpu

name: psl_saycan
task:
  method: psl
  obs: local_state
plan:
  prompt: skills
psl:
  stage_horizon: 50
budget:
  total_steps: 1          # unused: a scripted policy is evaluated once
  eval_every: 1
  eval_episodes: 50

hydra:
  sweeper:
    params:
      task: metaworld/bin_picking,metaworld/assembly,metaworld/hammer
      algo: saycan
      seed: 0

table:
  - {task: metaworld/assembly, algo: saycan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-Assembly, metric: success_rate}}
  - {task: metaworld/bin_picking, algo: saycan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-BinPick, metric: success_rate}}
  - {task: metaworld/hammer, algo: saycan, metric: success_rate,
     paper: {source: psl_appendix, table: C.2, method: SayCan, task: MW-Hammer, metric: success_rate}}
  - {task: metaworld/assembly, algo: saycan, metric: stages_completed}
  - {task: metaworld/bin_picking, algo: saycan, metric: stages_completed}
  - {task: metaworld/hammer, algo: saycan, metric: stages_completed}
