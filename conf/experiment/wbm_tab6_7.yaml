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

hydra:
  sweeper:
    params:
      task: kelo/manipulation,kelo/manipulation_velocity
      algo: ppo
      seed: 0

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
