# Hierarchical RL over frozen pretrained low levels (whole_body_manipulation_thesis Algorithm 1):
#   algo=hrl_pretrained algo.nav_run=<a kelo/navigation ppo run folder> algo.man_run=<a kelo/manipulation ppo run folder>
defaults:
  - /algo/hrl_joint@_here_
  - _self_
name: hrl_pretrained
n_low: 1                     # Algorithm 1 chooses at every step
reward_weights: {nav: 1.0, man: 1.0}   # eq. (12) when navigating, eq. (9) when manipulating
nav_run: null                # the finished runs whose policies are the frozen low levels
man_run: null                # (bench/pretrained.py loads them; PRETRAINED in algos/hierarchical.py)
