task:
  family: kelo
  name: whole_body
  obs: state
  base_control: passive
  arm_control: position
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
  - ee_trajectory_length
  - collision
  metric_goals:
    return_mean: max
    success_rate: max
    reached: max
    final_error: min
    collision: min
    ee_trajectory_length: min
  final_metric: final_error
  max_episode_steps: 2000
  eval_max_episode_steps: 2000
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
    look_ahead: 10.0
    wander_distance: 5.0
    wander_penalty: -20.0
  budgets:
    smoke:
      total_steps: 300
      eval_every: 150
      eval_episodes: 1
      train_log_every: 100
    cpu:
      total_steps: 200000
      eval_every: 50000
      eval_episodes: 5
      train_log_every: 4000
    paper:
      total_steps: 95000000
      eval_every: 1000000
      eval_episodes: 20
      train_log_every: 100000
  start:
    max_distance: 2.5
    clearance: 0.05
    lateral: 0.8
    yaw: 0.5
  eval_cases:
    d2.5: 2.5
  arrival_metrics:
  - ee_trajectory_length
  arrived_if: reached
algo:
  high:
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
    frames_per_batch: 2048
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
  low:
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
    frames_per_batch: 2048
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
  name: hrl_joint
  n_low: 20
  reward_weights:
    nav: 0.3
    man: 0.7
  frames_per_batch: 4000
  reward_clip: 1.0
  obs_norm: true
  entropy_coeff: 0.01
budget:
  name: cpu
  total_steps: 200000
  eval_every: 50000
  eval_episodes: 5
  train_log_every: 4000
logger:
  name: csv
name: wbm_tab8_9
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
- algo: hrl_pretrained
  algo.nav_run: results/runs/wbm_tab4_5/kelo/navigation/ppo/seed_4
  algo.man_run: results/runs/wbm_tab6_7/kelo/manipulation/ppo/seed_4
- algo: hrl_joint,ppo
table_files:
  wbm_tab8:
  - VIII
  wbm_tab9:
  - IX
table:
- task: kelo/whole_body
  algo: hrl_pretrained
  label: HRL-pretrained high level
  metric: high_return
  from: train
  paper:
    source: wbm_thesis
    table: VIII
    method: HRL high-level (pre-trained low-level)
    task: whole-body
    metric: average_return
- task: kelo/whole_body
  algo: hrl_joint
  label: HRL-multiagent high level
  metric: high_return
  from: train
  paper:
    source: wbm_thesis
    table: VIII
    method: HRL high-level (multi-agent)
    task: whole-body
    metric: average_return
- task: kelo/whole_body
  algo: hrl_joint
  label: HRL-multiagent manipulation
  metric: man_return
  from: train
  paper:
    source: wbm_thesis
    table: VIII
    method: HRL manipulation (multi-agent)
    task: whole-body
    metric: average_return
- task: kelo/whole_body
  algo: hrl_joint
  label: HRL-multiagent navigation
  metric: nav_return
  from: train
  paper:
    source: wbm_thesis
    table: VIII
    method: HRL navigation (multi-agent)
    task: whole-body
    metric: average_return
- task: kelo/whole_body
  algo: hrl_pretrained
  label: HRL-pretrained
  metric: ee_trajectory_length
  paper:
    source: wbm_thesis
    table: IX
    method: HRL-pretrained
    task: whole-body
    metric: trajectory_length_m
- task: kelo/whole_body
  algo: hrl_joint
  label: HRL-multiagent
  metric: ee_trajectory_length
  paper:
    source: wbm_thesis
    table: IX
    method: HRL-multiagent
    task: whole-body
    metric: trajectory_length_m
- task: kelo/whole_body
  algo: hrl_pretrained
  label: HRL-pretrained
  metric: final_error
  paper:
    source: wbm_thesis
    table: IX
    method: HRL-pretrained
    task: whole-body
    metric: avg_error_m
- task: kelo/whole_body
  algo: hrl_joint
  label: HRL-multiagent
  metric: final_error
  paper:
    source: wbm_thesis
    table: IX
    method: HRL-multiagent
    task: whole-body
    metric: avg_error_m
- task: kelo/whole_body
  algo: ppo
  label: flat PPO
  metric: final_error
  in_table: IX
- task: kelo/whole_body
  algo: hrl_pretrained
  label: HRL-pretrained
  metric: reached
  in_table: IX
- task: kelo/whole_body
  algo: hrl_joint
  label: HRL-multiagent
  metric: reached
  in_table: IX
- task: kelo/whole_body
  algo: ppo
  label: flat PPO
  metric: reached
  in_table: IX
