# @package _global_
# Whole-body thesis Tables IV-V: navigation with passive (twist) and active (wheel) control,
# PPO-tanh, PPO-linear and SAC-tanh, on this suite's open KELO model (tasks/kelo_model.py), at a
# CPU budget. The networks and batch are the thesis's (Table II: 2 x 64, batch 4000). Run with
#   python -m bench.reproduce experiment=wbm_tab4_5
defaults:
  - override /budget: cpu

name: wbm_tab4_5
threads: 1
algo:
  hidden: [64, 64]           # Table II, every policy
  frames_per_batch: 4000     # PPO's batch (Table II); SAC learns every step and ignores it
  minibatch_size: 500        # PPO: 8 minibatches per epoch (the thesis does not give it)

hydra:
  sweeper:
    params:
      seed: 0,1

# One Hydra sweep is a cartesian product; these are the thesis's seven settings, 5 seeds each as
# the thesis averages 5 runs (Table II). SAC runs 40% of PPO's steps: it updates every step.
sweeps:
  - {task: "kelo/navigation,kelo/navigation_active4,kelo/navigation_active8",
     algo: "ppo,ppo_linear", seed: "0,1,2,3,4"}
  - {task: kelo/navigation, algo: sac, budget.total_steps: 40000, budget.eval_every: 10000,
     seed: "0,1,2,3,4"}

# Table IV is the thesis's training result: the average return of its training episodes (6 m
# goals at a random bearing, as ours). Ours is train.csv's episode_return over the last 10% of the
# steps. The final evaluation on Table V's four goals (5 and 5.94 m away) is in the leaderboard.
# One table file per thesis table (results/tables/<file>.{csv,md}), beside the experiment's own.
table_files:
  wbm_tab4: [IV]
  wbm_tab5: [V]
table:
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: episode_return, from: train,
     paper: {source: wbm_thesis, table: IV, method: PPO-tanh passive, task: navigation, metric: average_return}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: episode_return, from: train,
     variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: IV, method: SAC-tanh passive, task: navigation, metric: average_return}}
  - {task: kelo/navigation, algo: ppo_linear, label: PPO-linear passive, metric: episode_return, from: train,
     paper: {source: wbm_thesis, table: IV, method: PPO-linear passive, task: navigation, metric: average_return}}
  - {task: kelo/navigation_active4, algo: ppo, label: PPO-tanh active-4, metric: episode_return, from: train,
     paper: {source: wbm_thesis, table: IV, method: PPO-tanh active-4, task: navigation, metric: average_return}}
  - {task: kelo/navigation_active8, algo: ppo, label: PPO-tanh active-8, metric: episode_return, from: train,
     paper: {source: wbm_thesis, table: IV, method: PPO-tanh active-8, task: navigation, metric: average_return}}
  - {task: kelo/navigation_active4, algo: ppo_linear, label: PPO-linear active-4, metric: episode_return, from: train,
     paper: {source: wbm_thesis, table: IV, method: PPO-linear active-4, task: navigation, metric: average_return}}
  - {task: kelo/navigation_active8, algo: ppo_linear, label: PPO-linear active-8, metric: episode_return, from: train,
     paper: {source: wbm_thesis, table: IV, method: PPO-linear active-8, task: navigation, metric: average_return}}
  # Table V: the trained policies driven to four goals 5 m away (evaluation cases).
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "peak_deviation@g5_0",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (5;0)", metric: peak_deviation_m}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "time_to_goal@g5_0",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (5;0)", metric: time_s}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "trajectory_length@g5_0",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (5;0)", metric: trajectory_length_m}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "peak_deviation@g0_5",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (0;5)", metric: peak_deviation_m}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "time_to_goal@g0_5",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (0;5)", metric: time_s}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "trajectory_length@g0_5",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (0;5)", metric: trajectory_length_m}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "peak_deviation@g4.2_4.2",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (4.2;4.2)", metric: peak_deviation_m}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "time_to_goal@g4.2_4.2",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (4.2;4.2)", metric: time_s}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "trajectory_length@g4.2_4.2",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (4.2;4.2)", metric: trajectory_length_m}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "peak_deviation@g-4.2_4.2",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (-4.2;4.2)", metric: peak_deviation_m}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "time_to_goal@g-4.2_4.2",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (-4.2;4.2)", metric: time_s}}
  - {task: kelo/navigation, algo: ppo, label: PPO-tanh passive, metric: "trajectory_length@g-4.2_4.2",
     paper: {source: wbm_thesis, table: V, method: PPO, task: "navigation goal (-4.2;4.2)", metric: trajectory_length_m}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "peak_deviation@g5_0", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (5;0)", metric: peak_deviation_m}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "time_to_goal@g5_0", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (5;0)", metric: time_s}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "trajectory_length@g5_0", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (5;0)", metric: trajectory_length_m}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "peak_deviation@g0_5", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (0;5)", metric: peak_deviation_m}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "time_to_goal@g0_5", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (0;5)", metric: time_s}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "trajectory_length@g0_5", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (0;5)", metric: trajectory_length_m}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "peak_deviation@g4.2_4.2", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (4.2;4.2)", metric: peak_deviation_m}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "time_to_goal@g4.2_4.2", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (4.2;4.2)", metric: time_s}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "trajectory_length@g4.2_4.2", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (4.2;4.2)", metric: trajectory_length_m}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "peak_deviation@g-4.2_4.2", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (-4.2;4.2)", metric: peak_deviation_m}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "time_to_goal@g-4.2_4.2", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (-4.2;4.2)", metric: time_s}}
  - {task: kelo/navigation, algo: sac, label: SAC-tanh passive, metric: "trajectory_length@g-4.2_4.2", variant: "budget.eval_every=10000,budget.total_steps=40000",
     paper: {source: wbm_thesis, table: V, method: SAC, task: "navigation goal (-4.2;4.2)", metric: trajectory_length_m}}
