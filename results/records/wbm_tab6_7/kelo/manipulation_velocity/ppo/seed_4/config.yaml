task:
  family: kelo
  name: manipulation_velocity
  obs: state
  base_control: passive
  arm_control: velocity
  control_frequency: 10
  settle_steps: 500
  arm_q0:
  - 0.0
  - 0.0
  - 0.0
  - -2.0
  - 0.0
  - 2.0
  - 0.785
  arm_selected_range:
    joint1:
    - -1.3
    - 1.3
    joint2:
    - 0.0
    - 1.6
    joint4:
    - -2.8
    - -0.16
  geometry:
    timestep: 0.001
    chassis_size:
    - 0.3
    - 0.25
    - 0.1
    chassis_mass: 50.0
    wheel_to_chassis: 0.05
    wheel_radius: 0.05
    module_x: 0.22
    module_y: 0.17
    caster_offset: 0.02
    hub_spacing: 0.07
    pivot_damping: 0.05
    wheel_kv: 5.0
    wheel_torque: 10.0
    twist_kv: 3000.0
    twist_kv_yaw: 300.0
    twist_force: 3000.0
    twist_torque: 300.0
    arm_mount:
    - 0.2
    - 0.0
    arm_kp: 4500.0
    arm_kv: 200.0
    arm_damping: 1.0
    position_step: 0.005
    joint_velocity: 0.5
    table:
      x: 0.36
      depth: 0.9
      width: 1.6
      height: 0.4
  metrics:
  - reached
  - final_error
  - collision
  metric_goals:
    return_mean: max
    success_rate: max
    reached: max
    final_error: min
    collision: min
  final_metric: reached
  max_episode_steps: 700
  eval_max_episode_steps: 1000
  target:
    radius:
    - 0.58
    - 0.68
    bearing: 1.2
    height: 0.437
  reward:
    target_radius: 0.01
    target_reward: 100.0
    collision_force: 50.0
    collision_penalty: -100.0
    success_radius: 0.035
  budgets:
    smoke:
      total_steps: 300
      eval_every: 150
      eval_episodes: 2
      train_log_every: 100
    cpu:
      total_steps: 500000
      eval_every: 250000
      eval_episodes: 20
      train_log_every: 20000
    paper:
      total_steps: 126000000
      eval_every: 1000000
      eval_episodes: 20
      train_log_every: 100000
algo:
  name: ppo
  hidden:
  - 64
  - 64
  activation: Tanh
  policy_output: tanh
  lr: 0.0003
  gamma: 0.99
  gae_lambda: 0.95
  clip_epsilon: 0.2
  entropy_coeff: 0.01
  value_coeff: 0.5
  frames_per_batch: 4000
  epochs: 10
  minibatch_size: 500
  max_grad_norm: 0.5
  obs_norm: true
  reward_clip: 1.0
  init: default
  log_std: state_dependent
  clip_value: null
  anneal_lr_steps: null
  reward_norm: false
  adam_eps: 1.0e-08
budget:
  name: cpu
  total_steps: 500000
  eval_every: 250000
  eval_episodes: 20
  train_log_every: 20000
logger:
  name: csv
name: wbm_tab6_7
seed: 4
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
sweeps:
- task: kelo/manipulation,kelo/manipulation_velocity
  seed: 0,1,2,3,4
table_files:
  wbm_tab6:
  - VI
  wbm_tab7:
  - VII
table:
- task: kelo/manipulation
  algo: ppo
  label: PPO position control
  metric: return_mean
  paper:
    source: wbm_thesis
    table: VI
    method: PPO position control
    task: manipulation
    metric: average_return
- task: kelo/manipulation_velocity
  algo: ppo
  label: PPO velocity control
  metric: return_mean
  paper:
    source: wbm_thesis
    table: VI
    method: PPO velocity control
    task: manipulation
    metric: average_return
- task: kelo/manipulation
  algo: ppo
  label: PPO position control
  metric: reached
  paper:
    source: wbm_thesis
    table: VII
    method: PPO position control
    task: manipulation
    metric: success_rate
- task: kelo/manipulation_velocity
  algo: ppo
  label: PPO velocity control
  metric: reached
  paper:
    source: wbm_thesis
    table: VII
    method: PPO velocity control
    task: manipulation
    metric: success_rate
- task: kelo/manipulation
  algo: ppo
  label: PPO position control
  metric: collision
  paper:
    source: wbm_thesis
    table: VII
    method: PPO position control
    task: manipulation
    metric: collision_rate
- task: kelo/manipulation_velocity
  algo: ppo
  label: PPO velocity control
  metric: collision
  paper:
    source: wbm_thesis
    table: VII
    method: PPO velocity control
    task: manipulation
    metric: collision_rate
- task: kelo/manipulation
  algo: ppo
  label: PPO position control
  metric: final_error
  paper:
    source: wbm_thesis
    table: VII
    method: PPO position control
    task: manipulation
    metric: avg_error_m
- task: kelo/manipulation_velocity
  algo: ppo
  label: PPO velocity control
  metric: final_error
  paper:
    source: wbm_thesis
    table: VII
    method: PPO velocity control
    task: manipulation
    metric: avg_error_m
