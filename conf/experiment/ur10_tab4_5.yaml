# @package _global_
# ur10_space_assembly_thesis Tab. 4-5 (§4.3-4.6): tabular Q-learning vs DQN on reach, DQN on
# pick-and-place, each beside the random floor, 5 seeds; under the thesis's protocol (one fixed
# target per seed, `*_fixed`) and on held-out targets (a new target every training episode,
# scored on 20 fixed unseen ones). 60 runs: ~44 min on 2 cores (the cores busy 2303 s and 2645 s,
# measured at b6c9179). Run it with
#   python -m bench.reproduce experiment=ur10_tab4_5 hydra/launcher=local
defaults:
  - override /budget: cpu

name: ur10_tab4_5

hydra:
  sweeper:
    params:
      task: ur10/reach_fixed,ur10/pick_place_fixed,ur10/reach,ur10/pick_place
      algo: random,qlearning,dqn
      seed: 0,1,2,3,4

# Rows of results/tables/ur10_tab4_5.{csv,md}: our metric beside the paper's value.
table:
  - {task: ur10/reach_fixed, algo: random, metric: steps_to_target,
     paper: {source: ur10_thesis, table: "4.3.3", method: Untrained, task: reach, metric: steps_to_target}}
  - {task: ur10/reach_fixed, algo: qlearning, metric: steps_to_target,
     paper: {source: ur10_thesis, table: "4-5", method: Q-Learning, task: reach, metric: steps_to_target}}
  - {task: ur10/reach_fixed, algo: dqn, metric: steps_to_target,
     paper: {source: ur10_thesis, table: "4-5", method: Deep Q-Learning, task: reach, metric: steps_to_target}}
  - {task: ur10/reach_fixed, algo: dqn, metric: optimal_steps}
  - {task: ur10/pick_place_fixed, algo: random, metric: steps_to_complete}
  - {task: ur10/pick_place_fixed, algo: qlearning, metric: steps_to_complete}
  - {task: ur10/pick_place_fixed, algo: dqn, metric: steps_to_complete,
     paper: {source: ur10_thesis, table: "4.6", method: Deep Q-Learning, task: pick-and-place, metric: steps_to_complete}}
  - {task: ur10/pick_place_fixed, algo: dqn, metric: optimal_steps}
  - {task: ur10/reach, algo: random, metric: steps_to_target,
     paper: {source: ur10_thesis, table: "4.3.3", method: Untrained, task: reach, metric: steps_to_target}}
  - {task: ur10/reach, algo: qlearning, metric: steps_to_target,
     paper: {source: ur10_thesis, table: "4-5", method: Q-Learning, task: reach, metric: steps_to_target}}
  - {task: ur10/reach, algo: dqn, metric: steps_to_target,
     paper: {source: ur10_thesis, table: "4-5", method: Deep Q-Learning, task: reach, metric: steps_to_target}}
  - {task: ur10/reach, algo: dqn, metric: optimal_steps}
  - {task: ur10/pick_place, algo: random, metric: steps_to_complete}
  - {task: ur10/pick_place, algo: qlearning, metric: steps_to_complete}
  - {task: ur10/pick_place, algo: dqn, metric: steps_to_complete,
     paper: {source: ur10_thesis, table: "4.6", method: Deep Q-Learning, task: pick-and-place, metric: steps_to_complete}}
  - {task: ur10/pick_place, algo: dqn, metric: optimal_steps}
