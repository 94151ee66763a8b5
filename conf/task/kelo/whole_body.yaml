# KELO whole-body manipulation (whole_body_manipulation_thesis §IV-D, eqs. 9-12, Tables VIII-IX).
defaults:
  - /task/kelo/manipulation@_here_
  - _self_
name: whole_body
max_episode_steps: 2000      # T_limit = 20 s
eval_max_episode_steps: 2000
start:                       # the base starts within 2.5 m of the table edge (§IV-D)
  max_distance: 2.5
  clearance: 0.05            # base front to table edge at the nearest start (m)
  lateral: 0.8               # |y| of the base at the start (m)
  yaw: 0.5                   # |yaw| at the start (rad)
eval_cases:                  # Table IX: the robot starts 2.5 m behind the target
  d2.5: 2.5
reward:                      # eq. (9) for the arm, eq. (12) for the base
  look_ahead: 10.0           # normaliser of d_g in the navigation observation
  wander_distance: 5.0       # d_limit of eq. (12) (the thesis gives no value)
  wander_penalty: -20.0
metrics: [reached, final_error, ee_trajectory_length, collision]
metric_goals: {return_mean: max, success_rate: max, reached: max, final_error: min,
               ee_trajectory_length: min, collision: min}
final_metric: final_error
# Table IX's path length is that of the episodes that reached the target (within 0.035 m)
arrival_metrics: [ee_trajectory_length]
arrived_if: reached
budgets:
  smoke: {total_steps: 300, eval_every: 150, eval_episodes: 1, train_log_every: 100}
  cpu: {total_steps: 200000, eval_every: 50000, eval_episodes: 5, train_log_every: 4000}
  paper: {total_steps: 95000000, eval_every: 1000000, eval_episodes: 20, train_log_every: 100000}
