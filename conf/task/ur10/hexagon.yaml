# UR10 hexagon assembly (thesis §4.6.2, Fig. 4-17): six magnetic balls on the table, picked and
# placed one by one at the six vertices of a hexagon; a stage per pick and per place. The thesis
# shows a picture and prints no number. Its protocol, as for pick_place_fixed: one fixed layout
# (the balls drawn from the seed), learned and tested; Q-learning's table indexes pose x stage.
defaults:
  - /task/ur10/pick_place@_here_
  - _self_
name: hexagon
stages: 12                   # six balls, each picked then placed
train_targets: eval_set
n_eval_targets: 1
eval_seed: ${seed}
max_episode_steps: 300       # 25 actions a stage
trace_evaluations: final     # the final evaluation's paths only (Fig. 4-17), ...
trace_step: 5                # ... every 5th step
hexagon:
  # The thesis's grid has 47 collision-free tool tips over the table within the catch radius of a
  # ball's height, so no hexagon has all six vertices within 20 mm of one: each vertex's goal is
  # the nearest such tip, and `shape_error` reports how far the placed balls end from the true
  # vertices. This placement is the best of a search over sizes 0.12-0.40 m, centres on a 1 cm
  # grid and rotations in 1 deg steps (the largest vertex-to-goal distance: 4.4 cm, at 0.30 m;
  # 7.0 cm at the best 0.12 m one, the size of the thesis's mirror).
  center: [-0.86, -0.01]
  circumradius: 0.30
  rotation_deg: 1
  ball_separation: 0.08      # balls start this far from each other and from every vertex [m]
metrics: [steps_to_complete, balls_placed, steps_per_ball, shape_error, optimal_steps]
metric_goals: {steps_to_complete: min, balls_placed: max, steps_per_ball: min, shape_error: min,
               optimal_steps: min, success_rate: max, return_mean: max}
arrival_metrics: [shape_error]   # over the episodes that placed all six
final_metric: balls_placed
budgets:
  smoke: {total_steps: 600, eval_every: 300, eval_episodes: 1, train_log_every: 100}
  cpu: {total_steps: 200000, eval_every: 5000, eval_episodes: 1, train_log_every: 1000}
  paper: {total_steps: 200000, eval_every: 5000, eval_episodes: 1, train_log_every: 1000}
