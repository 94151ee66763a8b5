# KELO manipulation with joint-velocity control (+-0.5 rad/s on joints 1, 2, 4; Tables VI-VII).
defaults:
  - /task/kelo/manipulation@_here_
  - _self_
name: manipulation_velocity
arm_control: velocity
# A third of the position-control run's steps at budget=cpu: what fitted the session it was run in.
budgets:
  cpu: {total_steps: 500000, eval_every: 250000, eval_episodes: 20, train_log_every: 20000}
