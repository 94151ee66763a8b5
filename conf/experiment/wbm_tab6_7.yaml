# @package _global_
# Whole-body thesis Tables VI-VII: reaching with the arm (joints 1, 2, 4, 27 discrete actions)
# under position and velocity control, PPO with the thesis's networks (Table II), at a CPU budget.
# Table VII's protocol: 20 trials, success = within 0.035 m in 10 s. Run with
#   python -m bench.reproduce experiment=wbm_tab6_7
defaults:
  - override /budget: cpu

name: wbm_tab6_7
threads: 1
algo:
  hidden: [64, 64]           # Table II
  frames_per_batch: 4000     # Table II
  minibatch_size: 500
  # Eq. (9) pays +-100 once and ~0.003 per step for closing in: the critic's error on the rare
  # +-100 drowns the dense term, and PPO learns only to keep clear of the table (0 of 20 reached
  # at 600k steps, reward unclipped). Learning from rewards clipped to [-1, 1], on standardised
  # inputs, with an entropy bonus, it reached 8 of 20 at 300k (kelo probes). Returns are eq. (9)'s.
  reward_clip: 1.0
  obs_norm: true
  entropy_coeff: 0.01

hydra:
  sweeper:
    params:
      algo: ppo

# 5 seeds of each, as the thesis averages 5 runs (Table II). One core a run, by host: position control
# 38-81 min, velocity control 16-41 min.
# Table VI is the thesis's training average; these records' final evaluations stand beside it
# as not_comparable (train.csv's episode_return, its protocol, is logged from the next rerun on).
sweeps:
  - {task: "kelo/manipulation,kelo/manipulation_velocity", seed: "0,1,2,3,4"}

# One table file per thesis table (results/tables/<file>.{csv,md}), beside the experiment's own.
table_files:
  wbm_tab6: [VI]
  wbm_tab7: [VII]
table:
  - {task: kelo/manipulation, algo: ppo, label: PPO position control, metric: return_mean,
     paper: {source: wbm_thesis, table: VI, method: PPO position control, task: manipulation, metric: average_return}}
  - {task: kelo/manipulation_velocity, algo: ppo, label: PPO velocity control, metric: return_mean,
     paper: {source: wbm_thesis, table: VI, method: PPO velocity control, task: manipulation, metric: average_return}}
  - {task: kelo/manipulation, algo: ppo, label: PPO position control, metric: reached,
     paper: {source: wbm_thesis, table: VII, method: PPO position control, task: manipulation, metric: success_rate}}
  - {task: kelo/manipulation_velocity, algo: ppo, label: PPO velocity control, metric: reached,
     paper: {source: wbm_thesis, table: VII, method: PPO velocity control, task: manipulation, metric: success_rate}}
  - {task: kelo/manipulation, algo: ppo, label: PPO position control, metric: collision,
     paper: {source: wbm_thesis, table: VII, method: PPO position control, task: manipulation, metric: collision_rate}}
  - {task: kelo/manipulation_velocity, algo: ppo, label: PPO velocity control, metric: collision,
     paper: {source: wbm_thesis, table: VII, method: PPO velocity control, task: manipulation, metric: collision_rate}}
  - {task: kelo/manipulation, algo: ppo, label: PPO position control, metric: final_error,
     paper: {source: wbm_thesis, table: VII, method: PPO position control, task: manipulation, metric: avg_error_m}}
  - {task: kelo/manipulation_velocity, algo: ppo, label: PPO velocity control, metric: final_error,
     paper: {source: wbm_thesis, table: VII, method: PPO velocity control, task: manipulation, metric: avg_error_m}}
