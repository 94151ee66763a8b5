task:
  family: ur10
  name: hexagon_bars
  stages: 12
  goal_separation: 0.25
  obs: state
  control: continuous
  max_joint_step: 0.1
  train_targets: eval_set
  max_episode_steps: 600
  n_eval_targets: 1
  eval_seed: 1
  joint_grid:
    shoulder_pan:
    - 1.8
    - 1.56
    - 1.32
    - 1.08
    - 0.84
    - 0.6
    - 0.36
    - 0.12
    - -0.12
    - -0.36
    - -0.6
    - -0.84
    - -1.08
    - -1.32
    - -1.56
    - -1.8
    shoulder_lift:
    - -0.3
    - -0.4
    - -0.5
    - -0.6
    - -0.7
    - -0.8
    - -0.9
    - -1.1
    - -1.2
    - -1.3
    elbow:
    - 0.8
    - 0.935
    - 1.07
    - 1.205
    - 1.34
    - 1.475
    - 1.61
    - 1.745
    - 1.88
    - 2.015
    - 2.15
    wrist_1:
    - -0.5
    - -1.0
    - -1.5
    - -2.0
  held_joints:
    wrist_2: -1.5708
    wrist_3: 0.0
  start_pose:
  - -0.36
  - -0.9
  - 2.15
  - -1.0
  geometry:
    base_height: 0.95
    link_radius: 0.045
    tool_length: 0.05
    ball_radius: 0.02
    table:
      x:
      - -1.4
      - -0.12
      'y':
      - -1.3
      - 1.3
      top: 0.8
  target_region:
  - - -1.3
    - -0.25
  - - -1.2
    - 1.2
  reward:
    catch_radius: 0.02
    far_distance: 1.0
    reach_reward: 10.0
    place_reward: 20.0
    far_penalty: -1.0
    shaping: progress
  trace_evaluations: final
  trace_step: 5
  metrics:
  - steps_to_complete
  - bars_placed
  - stages_done
  - steps_per_ball
  - shape_error
  metric_goals:
    steps_to_target: min
    optimal_steps: min
    success_rate: max
    return_mean: max
    steps_to_complete: min
    balls_placed: max
    steps_per_ball: min
    shape_error: min
    bars_placed: max
    stages_done: max
  final_metric: bars_placed
  budgets:
    smoke:
      total_steps: 600
      eval_every: 300
      eval_episodes: 1
      train_log_every: 100
    cpu:
      total_steps: 40000
      eval_every: 5000
      eval_episodes: 1
      train_log_every: 1000
    paper:
      total_steps: 1000000
      eval_every: 10000
      eval_episodes: 1
      train_log_every: 1000
  hexagon:
    center:
    - -0.86
    - -0.01
    circumradius: 0.3
    rotation_deg: 1
    ball_separation: 0.08
  arrival_metrics:
  - shape_error
  bars:
    yaw_tolerance_deg: 10
    tilt_tolerance_deg: 30
    wrist_range:
      wrist_1:
      - -3.1416
      - 0.0
      wrist_2:
      - -3.1416
      - 0.0
      wrist_3:
      - -3.1416
      - 3.1416
algo:
  name: sac
  hidden:
  - 256
  - 256
  lr: 0.0003
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  buffer_size: 1000000
  learning_starts: 5000
  updates_per_step: 1.0
  alpha_init: 1.0
  q_lr: null
  alpha_lr: null
  policy_frequency: 1
  log_std_bounds: null
budget:
  name: cpu
  total_steps: 40000
  eval_every: 5000
  eval_episodes: 1
  train_log_every: 1000
logger:
  name: csv
name: ur10_hexagon
seed: 1
threads: 1
num_envs: 1
progress: true
plan:
  source: cached
  prompt: stages
  corrupt: null
  llm:
    url: https://api.openai.com/v1
    model: gpt-4
    api_key_env: OPENAI_API_KEY
    timeout_s: 60
    cache_dir: results/plans
seq:
  mode: teleport
  planner: bitstar
  max_checks: 20000
  camera_size: 128
  margin: 0.01
  approach_height: 0.08
  place_height: 0.08
  standoff: 0.08
  back_off:
  - 1.0
  - 1.5
  - 2.0
  waypoint_step: 0.1
  steps_per_waypoint: 10
  waypoint_tolerance: 0.01
psl:
  stage_horizon: 25
  lift: 0.02
  cage_margin: 0.01
  cage_points: 5
  place_radius: 0.05
  place_height: 0.04
  push_distance: 0.05
  slide_distance: 0.1
  turn_angle: 0.3
  metrics:
  - stages_reached
  - stages_completed
  - seq_failed
  - seq_steps
  - learner_steps
  - seq_contacts
sweeps:
- task: ur10/hexagon
  algo: random,qlearning,dqn
  seed: 0,1,2,3,4
- task: ur10/hexagon_bars
  algo: sac
  seed: 0,1,2
table:
- task: ur10/hexagon
  algo: random
  metric: balls_placed
  note: the thesis prints no number for the assembly (Fig. 4-17 is a picture)
- task: ur10/hexagon
  algo: qlearning
  metric: balls_placed
- task: ur10/hexagon
  algo: dqn
  metric: balls_placed
- task: ur10/hexagon
  algo: qlearning
  metric: success_rate
- task: ur10/hexagon
  algo: dqn
  metric: success_rate
- task: ur10/hexagon
  algo: qlearning
  metric: steps_per_ball
- task: ur10/hexagon
  algo: dqn
  metric: steps_per_ball
  note: against the grid's optimum, optimal_steps / 6
- task: ur10/hexagon
  algo: dqn
  label: grid optimum (per ball = /6)
  metric: optimal_steps
- task: ur10/hexagon
  algo: dqn
  metric: steps_to_complete
- task: ur10/hexagon
  algo: dqn
  metric: shape_error
  note: m, placed balls to the true vertices; the grid cannot place a ball nearer
    than 4.4 cm to some vertex
- experiment: ur10_tab4_5
  task: ur10/pick_place_fixed
  algo: dqn
  label: DQN, one ball (pick_place_fixed)
  metric: steps_to_complete
- task: ur10/hexagon_bars
  algo: sac
  label: SAC, bars (6 joints, heading within 10 deg)
  metric: bars_placed
- task: ur10/hexagon_bars
  algo: sac
  label: SAC, bars (6 joints, heading within 10 deg)
  metric: stages_done
  note: 'picks and places: a pick is a stage'
