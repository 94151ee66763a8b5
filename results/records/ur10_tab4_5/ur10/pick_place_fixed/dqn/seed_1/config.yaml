task:
  family: ur10
  name: pick_place_fixed
  stages: 2
  goal_separation: 0.25
  obs: state
  control: grid
  max_joint_step: 0.1
  train_targets: eval_set
  max_episode_steps: 100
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
  trace_evaluations: all
  trace_step: 1
  metrics:
  - steps_to_complete
  - optimal_steps
  metric_goals:
    steps_to_target: min
    optimal_steps: min
    success_rate: max
    return_mean: max
    steps_to_complete: min
  final_metric: steps_to_complete
  budgets:
    smoke:
      total_steps: 300
      eval_every: 150
      eval_episodes: 1
      train_log_every: 100
    cpu:
      total_steps: 40000
      eval_every: 1000
      eval_episodes: 1
      train_log_every: 250
    paper:
      total_steps: 100000
      eval_every: 2000
      eval_episodes: 1
      train_log_every: 250
algo:
  name: dqn
  hidden:
  - 256
  - 256
  lr: 0.001
  gamma: 0.95
  batch_size: 256
  learning_starts_batches: 8
  buffer_size: 100000
  updates_per_step: 1.0
  target_update: 0.005
  double_dqn: false
  grad_clip: 10.0
  eps_init: 1.0
  eps_decay: 0.97
  eps_min: 0.02
budget:
  name: cpu
  total_steps: 40000
  eval_every: 1000
  eval_episodes: 1
  train_log_every: 250
logger:
  name: csv
name: ur10_tab4_5
seed: 1
threads: 1
num_envs: 1
progress: false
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
  control_steps: 1
  rotation: true
  end_at_last_stage: true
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
table:
- task: ur10/reach_fixed
  algo: random
  metric: steps_to_target
  paper:
    source: ur10_thesis
    table: 4.3.3
    method: Untrained
    task: reach
    metric: steps_to_target
- task: ur10/reach_fixed
  algo: qlearning
  metric: steps_to_target
  paper:
    source: ur10_thesis
    table: 4-5
    method: Q-Learning
    task: reach
    metric: steps_to_target
- task: ur10/reach_fixed
  algo: dqn
  metric: steps_to_target
  paper:
    source: ur10_thesis
    table: 4-5
    method: Deep Q-Learning
    task: reach
    metric: steps_to_target
- task: ur10/reach_fixed
  algo: dqn
  metric: optimal_steps
- task: ur10/pick_place_fixed
  algo: random
  metric: steps_to_complete
- task: ur10/pick_place_fixed
  algo: qlearning
  metric: steps_to_complete
- task: ur10/pick_place_fixed
  algo: dqn
  metric: steps_to_complete
  paper:
    source: ur10_thesis
    table: '4.6'
    method: Deep Q-Learning
    task: pick-and-place
    metric: steps_to_complete
- task: ur10/pick_place_fixed
  algo: dqn
  metric: optimal_steps
- task: ur10/reach
  algo: random
  metric: steps_to_target
  paper:
    source: ur10_thesis
    table: 4.3.3
    method: Untrained
    task: reach
    metric: steps_to_target
- task: ur10/reach
  algo: qlearning
  metric: steps_to_target
  paper:
    source: ur10_thesis
    table: 4-5
    method: Q-Learning
    task: reach
    metric: steps_to_target
- task: ur10/reach
  algo: dqn
  metric: steps_to_target
  paper:
    source: ur10_thesis
    table: 4-5
    method: Deep Q-Learning
    task: reach
    metric: steps_to_target
- task: ur10/reach
  algo: dqn
  metric: optimal_steps
- task: ur10/pick_place
  algo: random
  metric: steps_to_complete
- task: ur10/pick_place
  algo: qlearning
  metric: steps_to_complete
- task: ur10/pick_place
  algo: dqn
  metric: steps_to_complete
  paper:
    source: ur10_thesis
    table: '4.6'
    method: Deep Q-Learning
    task: pick-and-place
    metric: steps_to_complete
- task: ur10/pick_place
  algo: dqn
  metric: optimal_steps
