# Pick-and-place under the thesis's protocol (§4.6): one fixed ball and goal, learned and tested.
# Each seed draws its own pair.
defaults:
  - /task/ur10/pick_place@_here_
  - _self_
name: pick_place_fixed
train_targets: eval_set
n_eval_targets: 1
eval_seed: ${seed}
budgets:
  smoke: {total_steps: 300, eval_every: 150, eval_episodes: 1, train_log_every: 100}
  cpu: {total_steps: 40000, eval_every: 1000, eval_episodes: 1, train_log_every: 250}
  paper: {total_steps: 100000, eval_every: 2000, eval_episodes: 1, train_log_every: 250}
