# KELO manipulation (whole_body_manipulation_thesis §IV-C, eq. 9, Tables VI-VII).
defaults:
  - /task/kelo/base@_here_
  - _self_
name: manipulation
# Position control moves a joint target by `geometry.position_step` per agent step. The thesis
# prints +-0.001 rad; at that step joint 1 turns at most 0.7 rad in the 700-step horizon, short of
# the +-1.2 rad bearings it samples, so the task could not be solved in its own time limit. We take
# 0.005 rad, the distance its velocity control covers per step (0.5 rad/s x 10 ms).
max_episode_steps: 700       # T_limit = 7 s
eval_max_episode_steps: 1000 # Table VII trials run up to 10 s
target:                      # Fig. 6: in front of the arm, on the plane 0.437 m above the floor
  radius: [0.58, 0.68]
  bearing: 1.2
  height: 0.437
reward:                      # eq. (9)
  target_radius: 0.01
  target_reward: 100.0
  # |F_EE| in N. The thesis's 200 N is a reading of its simulator. Here the arm's 87 N m joint
  # torque limits (Franka's) press the hand on the table with at most ~130 N, so 200 N would never
  # fire; the hand reads ~7 N in free motion. 50 N flags a press on the table or the robot.
  collision_force: 50.0
  collision_penalty: -100.0
  success_radius: 0.035      # Table VII's success
metrics: [reached, final_error, collision]
metric_goals: {return_mean: max, success_rate: max, reached: max, final_error: min, collision: min}
final_metric: reached
# Env steps: the thesis used 126M (Table VI); `cpu` is what fits a CPU session.
budgets:
  smoke: {total_steps: 300, eval_every: 150, eval_episodes: 2, train_log_every: 100}
  cpu: {total_steps: 1500000, eval_every: 250000, eval_episodes: 20, train_log_every: 20000}
  paper: {total_steps: 126000000, eval_every: 1000000, eval_episodes: 20, train_log_every: 100000}
