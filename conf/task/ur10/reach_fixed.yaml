# The thesis's own protocol for Tab. 4-5: one fixed target, learned and tested (its DQN's input is
# the 4 joint angles only, §4.4.1, so its target cannot have moved). Each seed draws its own target.
defaults:
  - /task/ur10/reach@_here_
  - _self_
name: reach_fixed
train_targets: eval_set
n_eval_targets: 1
eval_seed: ${seed}
budgets:
  smoke: {total_steps: 300, eval_every: 150, eval_episodes: 1, train_log_every: 100}
  cpu: {total_steps: 30000, eval_every: 1000, eval_episodes: 1, train_log_every: 250}
  paper: {total_steps: 50000, eval_every: 1000, eval_episodes: 1, train_log_every: 250}
