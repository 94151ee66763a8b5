# @package _global_
# DrQ-v2 from pixels on DMC cartpole_balance at a CPU budget: 40k frames (20k agent steps at
# action repeat 2), against the official 10-seed curves (results/reference/drqv2_curves/), with
# the official settings: replay sampling of completed episodes (algo.sampling=episodes), the task's
# preset (conf/task/dmc/cartpole_balance.yaml), 10 evaluation episodes every 10k frames. On 2
# threads an update takes 0.32 s in bf16 on a CPU with bf16 kernels (~1 h a seed), 1.33 s in fp32
# on one without (an AVX2 AMD EPYC: ~3.3 h a seed; algo.precision=auto picks). Run it with
#   python -m bench.reproduce experiment=drqv2_dmc_cpu
defaults:
  - override /budget: cpu

name: drqv2_dmc_cpu
threads: 2
task:
  obs: fixed
budget:
  total_steps: 20000
  eval_every: 5000      # agent steps: 10k frames, as the official eval_every_frames
  eval_episodes: 10     # as the official eval

hydra:
  sweeper:
    params:
      task: dmc/cartpole_balance
      algo: drqv2
      seed: 0,1,2

# Points of the learning curve (from every run that reached them), against the official seeds at
# the same frame count. The committed seed 0 predates the official sampling (it sampled every
# stored step, algo.sampling=steps, and evaluated every 5k frames); seeds 0-2 on the official
# settings are still to run (the update rates above: ~1 h or ~3.3 h a seed).
table:
  - {task: dmc/cartpole_balance, algo: drqv2, metric: return_mean, frame: 20000,
     note: "seed 0 from algo.sampling=steps; rerun pending",
     paper: {source: drqv2_curves, task: cartpole_balance, frame: 20000}}
  - {task: dmc/cartpole_balance, algo: drqv2, metric: return_mean, frame: 40000,
     note: "seed 0 from algo.sampling=steps; rerun pending",
     paper: {source: drqv2_curves, task: cartpole_balance, frame: 40000}}
