# @package _global_
# Whole-body thesis Tables VIII-IX: whole-body reaching with the hierarchy over frozen pretrained
# policies (Algorithm 1), the hierarchy trained from scratch (Algorithm 2), and a flat PPO policy
# over base + arm, at a CPU budget. The pretrained low levels are the seed-matched PPO runs of
# wbm_tab4_5 (navigation) and wbm_tab6_7 (position-control manipulation): run those first.
#   python -m bench.reproduce experiment=wbm_tab8_9
defaults:
  - override /budget: cpu

name: wbm_tab8_9
threads: 1
algo:
  frames_per_batch: 4000     # Table II

hydra:
  sweeper:
    params:
      task: kelo/whole_body
      seed: 0

sweeps:
  - {algo: hrl_pretrained,
     algo.nav_run: "results/runs/wbm_tab4_5/kelo/navigation/ppo/seed_${seed}",
     algo.man_run: "results/runs/wbm_tab6_7/kelo/manipulation/ppo/seed_${seed}"}
  - {algo: "hrl_joint,ppo"}

# Our return is the episode's flat reward (eq. 9 plus eq. 12's penalties), the same for every
# policy; the thesis's Table VIII reports each level's own return, so only Table IX is compared.
table:
  - {task: kelo/whole_body, algo: hrl_pretrained, label: HRL-pretrained, metric: ee_trajectory_length,
     paper: {source: wbm_thesis, table: IX, method: HRL-pretrained, task: whole-body, metric: trajectory_length_m}}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent, metric: ee_trajectory_length,
     paper: {source: wbm_thesis, table: IX, method: HRL-multiagent, task: whole-body, metric: trajectory_length_m}}
  - {task: kelo/whole_body, algo: hrl_pretrained, label: HRL-pretrained, metric: final_error,
     paper: {source: wbm_thesis, table: IX, method: HRL-pretrained, task: whole-body, metric: avg_error_m}}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent, metric: final_error,
     paper: {source: wbm_thesis, table: IX, method: HRL-multiagent, task: whole-body, metric: avg_error_m}}
  - {task: kelo/whole_body, algo: ppo, label: flat PPO, metric: final_error}
  - {task: kelo/whole_body, algo: hrl_pretrained, label: HRL-pretrained, metric: reached}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent, metric: reached}
  - {task: kelo/whole_body, algo: ppo, label: flat PPO, metric: reached}
