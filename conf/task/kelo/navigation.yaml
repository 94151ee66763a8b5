# KELO navigation (whole_body_manipulation_thesis §IV-B, eq. 7, Tables IV-V).
defaults:
  - /task/kelo/base@_here_
  - _self_
name: navigation
goal_distance: 6.0           # a goal 6 m away at a random bearing, from a random yaw
max_episode_steps: 1200      # T_limit = 12 s at 10 ms per agent step
eval_max_episode_steps: 1200
eval_cases:                  # Table V: goals 5 m away, the robot at the origin facing +x
  g5_0: [5.0, 0.0]
  g0_5: [0.0, 5.0]
  g4.2_4.2: [4.2, 4.2]
  g-4.2_4.2: [-4.2, 4.2]
reward:                      # eq. (7)
  goal_radius: 0.02
  goal_reward: 20.0
  look_ahead: 10.0           # d_LA: also the normaliser of d_g in the observation
  wander_penalty: -20.0
metrics: [peak_deviation, time_to_goal, trajectory_length, final_distance]
metric_goals: {return_mean: max, success_rate: max, peak_deviation: min, time_to_goal: min,
               trajectory_length: min, final_distance: min}
final_metric: return_mean
# Table V's time, path length and peak deviation are those of the runs that reached the goal
arrival_metrics: [peak_deviation, time_to_goal, trajectory_length]
# Env (agent) steps. The thesis's PPO-tanh needed 12M (Table IV); PPO-tanh here reaches every goal
# by ~50k (kelo_probe runs), so `cpu` gives 100k, far under the issue's 2.4M ceiling.
budgets:
  smoke: {total_steps: 300, eval_every: 150, eval_episodes: 4, train_log_every: 100}
  cpu: {total_steps: 100000, eval_every: 20000, eval_episodes: 4, train_log_every: 4000}
  paper: {total_steps: 12000000, eval_every: 200000, eval_episodes: 40, train_log_every: 20000}
