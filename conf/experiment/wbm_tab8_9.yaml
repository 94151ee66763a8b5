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
  # Every PPO learner (the flat policy, each level of the hierarchy) learns as the manipulation
  # policies of wbm_tab6_7 do: rewards clipped to [-1, 1], standardised inputs, an entropy bonus.
  reward_clip: 1.0
  obs_norm: true
  entropy_coeff: 0.01
  high: {reward_clip: 1.0, obs_norm: true, entropy_coeff: 0.01}
  low: {reward_clip: 1.0, obs_norm: true, entropy_coeff: 0.01}

hydra:
  sweeper:
    params:
      task: kelo/whole_body
      seed: 0,1,2,3,4

# 5 seeds each, as the thesis averages 5 runs (Table II); one core a run, by host: HRL-pretrained
# 9-23 min, HRL-multiagent 18-42 min, flat PPO ~15 min. HRL-pretrained's seed k runs over its low
# levels' seed-k runs, whose checkpoints are not committed: rerun those first.
sweeps:
  - {algo: hrl_pretrained,
     algo.nav_run: "results/runs/wbm_tab4_5/kelo/navigation/ppo/seed_${seed}",
     algo.man_run: "results/runs/wbm_tab6_7/kelo/manipulation/ppo/seed_${seed}"}
  - {algo: "hrl_joint,ppo"}   # from scratch, hierarchical and flat

# Table VIII is each level's average training return (train.csv's high_return, nav_return,
# man_return: the mean over the last 10% of training); Table IX the final evaluation from 2.5 m.
# One table file per thesis table (results/tables/<file>.{csv,md}), beside the experiment's own.
table_files:
  wbm_tab8: [VIII]
  wbm_tab9: [IX]
table:
  - {task: kelo/whole_body, algo: hrl_pretrained, label: HRL-pretrained high level, metric: high_return, from: train,
     paper: {source: wbm_thesis, table: VIII, method: HRL high-level (pre-trained low-level), task: whole-body, metric: average_return}}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent high level, metric: high_return, from: train,
     paper: {source: wbm_thesis, table: VIII, method: HRL high-level (multi-agent), task: whole-body, metric: average_return}}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent manipulation, metric: man_return, from: train,
     paper: {source: wbm_thesis, table: VIII, method: HRL manipulation (multi-agent), task: whole-body, metric: average_return}}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent navigation, metric: nav_return, from: train,
     paper: {source: wbm_thesis, table: VIII, method: HRL navigation (multi-agent), task: whole-body, metric: average_return}}
  - {task: kelo/whole_body, algo: hrl_pretrained, label: HRL-pretrained, metric: ee_trajectory_length,
     paper: {source: wbm_thesis, table: IX, method: HRL-pretrained, task: whole-body, metric: trajectory_length_m}}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent, metric: ee_trajectory_length,
     paper: {source: wbm_thesis, table: IX, method: HRL-multiagent, task: whole-body, metric: trajectory_length_m}}
  - {task: kelo/whole_body, algo: hrl_pretrained, label: HRL-pretrained, metric: final_error,
     paper: {source: wbm_thesis, table: IX, method: HRL-pretrained, task: whole-body, metric: avg_error_m}}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent, metric: final_error,
     paper: {source: wbm_thesis, table: IX, method: HRL-multiagent, task: whole-body, metric: avg_error_m}}
  - {task: kelo/whole_body, algo: ppo, label: flat PPO, metric: final_error, in_table: IX}
  - {task: kelo/whole_body, algo: hrl_pretrained, label: HRL-pretrained, metric: reached, in_table: IX}
  - {task: kelo/whole_body, algo: hrl_joint, label: HRL-multiagent, metric: reached, in_table: IX}
  - {task: kelo/whole_body, algo: ppo, label: flat PPO, metric: reached, in_table: IX}
