# UR10 pick-and-place (thesis §4.6): reach the ball, attach it within the catch radius (magnet on),
# carry it to the goal, release within the same radius (magnet off). Two reaches in sequence.
defaults:
  - /task/ur10/reach@_here_
  - _self_
name: pick_place
stages: 2
max_episode_steps: 100       # two reaches
goal_separation: 0.25        # goal at least this far from the ball [m]
metrics: [steps_to_complete, optimal_steps]
metric_goals: {steps_to_complete: min, optimal_steps: min, success_rate: max, return_mean: max}
final_metric: steps_to_complete
budgets:
  smoke: {total_steps: 300, eval_every: 150, eval_episodes: 3, train_log_every: 100}
  cpu: {total_steps: 40000, eval_every: 2000, eval_episodes: 20, train_log_every: 250}
  paper: {total_steps: 100000, eval_every: 2000, eval_episodes: 20, train_log_every: 250}
