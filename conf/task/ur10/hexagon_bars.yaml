# UR10 hexagon of bars, beyond the thesis (§4.6.2: "the bars couldn't be added because the
# orientation has to be taken into account"): six bars picked by their middle and laid along the
# hexagon's edges, their heading within a tolerance; continuous control of all six joints (the
# wrist joints free), for SAC. A stage per pick and per place, as ur10/hexagon.
defaults:
  - /task/ur10/hexagon@_here_
  - _self_
name: hexagon_bars
control: continuous
max_joint_step: 0.1          # rad per step at |action| = 1, every joint
max_episode_steps: 600       # 50 steps a stage
bars:
  yaw_tolerance_deg: 10      # the bar's heading to the target's (modulo 180 deg)
  tilt_tolerance_deg: 30     # the magnet facing down to within this, to pick or place
  wrist_range:               # [rad]: wrist 1 wider than its grid (-2.0 to -0.5), where the
    wrist_1: [-3.1416, 0.0]  # magnet faces down over more of the table; the two the grid holds
    wrist_2: [-3.1416, 0.0]
    wrist_3: [-3.1416, 3.1416]
metrics: [steps_to_complete, bars_placed, stages_done, steps_per_ball, shape_error]
metric_goals: {steps_to_complete: min, bars_placed: max, stages_done: max, steps_per_ball: min,
               shape_error: min, success_rate: max, return_mean: max}
final_metric: bars_placed
budgets:
  smoke: {total_steps: 600, eval_every: 300, eval_episodes: 1, train_log_every: 100}
  cpu: {total_steps: 40000, eval_every: 5000, eval_episodes: 1, train_log_every: 1000}
  paper: {total_steps: 1000000, eval_every: 10000, eval_episodes: 1, train_log_every: 1000}
