# @package _global_
# SAC and PPO from state against published numbers: gymnasium HalfCheetah-v5 at 100k steps and
# DMC cartpole_swingup (state) at 100k simulator steps = 50k agent steps at action repeat 2 (the
# tasks' budget=cpu), 3 seeds (SAC: ~19 min a seed on cartpole_swingup, ~47 min on HalfCheetah,
# on one core here; PPO 3-6 min). Published values at these step counts are
# rare; the table pairs each run with the nearest citable one (see `table:`). Run it with
#   python -m bench.reproduce experiment=state_control_cpu
defaults:
  - override /budget: cpu

name: state_control_cpu

hydra:
  sweeper:
    params:
      task: gym/half_cheetah,dmc/cartpole_swingup
      algo: sac,ppo
      seed: 0,1,2

# Only CURL's State SAC is published at our step count (100k simulator steps on DMC). The
# HalfCheetah and PPO references in results/reference/paper_tables.csv are at 1M steps, ten times
# our budget: they are context for the note, not rows with a verdict.
table:
  - {task: dmc/cartpole_swingup, algo: sac, metric: return_mean,
     paper: {source: curl_2020, table: "1", method: State SAC, task: cartpole_swingup, metric: return_mean}}
  - {task: dmc/cartpole_swingup, algo: ppo, metric: return_mean}
  - {task: gym/half_cheetah, algo: sac, metric: return_mean}
  - {task: gym/half_cheetah, algo: ppo, metric: return_mean}
