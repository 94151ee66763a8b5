task:
  family: kelo
  name: navigation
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
  - peak_deviation
  - time_to_goal
  - trajectory_length
  - final_distance
  metric_goals:
    return_mean: max
    success_rate: max
    peak_deviation: min
    time_to_goal: min
    trajectory_length: min
    final_distance: min
  final_metric: return_mean
  goal_distance: 6.0
  max_episode_steps: 1200
  eval_max_episode_steps: 1200
  eval_cases:
    g5_0:
    - 5.0
    - 0.0
    g0_5:
    - 0.0
    - 5.0
    g4.2_4.2:
    - 4.2
    - 4.2
    g-4.2_4.2:
    - -4.2
    - 4.2
  reward:
    goal_radius: 0.02
    goal_reward: 20.0
    look_ahead: 10.0
    wander_penalty: -20.0
  arrival_metrics:
  - peak_deviation
  - time_to_goal
  - trajectory_length
  budgets:
    smoke:
      total_steps: 300
      eval_every: 150
      eval_episodes: 4
      train_log_every: 100
    cpu:
      total_steps: 100000
      eval_every: 20000
      eval_episodes: 4
      train_log_every: 4000
    paper:
      total_steps: 12000000
      eval_every: 200000
      eval_episodes: 40
      train_log_every: 20000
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
  entropy_coeff: 0.0
  value_coeff: 0.5
  frames_per_batch: 4000
  epochs: 10
  minibatch_size: 500
  max_grad_norm: 0.5
  obs_norm: false
  reward_clip: null
  init: default
  log_std: state_dependent
  clip_value: null
  anneal_lr_steps: null
  reward_norm: false
  adam_eps: 1.0e-08
budget:
  name: cpu
  total_steps: 100000
  eval_every: 20000
  eval_episodes: 4
  train_log_every: 4000
logger:
  name: csv
name: wbm_tab4_5
seed: 3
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
- task: kelo/navigation,kelo/navigation_active4,kelo/navigation_active8
  algo: ppo,ppo_linear
  seed: 0,1,2,3,4
- task: kelo/navigation
  algo: sac
  budget.total_steps: 40000
  budget.eval_every: 10000
  seed: 0,1,2,3,4
table_files:
  wbm_tab4:
  - IV
  wbm_tab5:
  - V
table:
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: episode_return
  from: train
  paper:
    source: wbm_thesis
    table: IV
    method: PPO-tanh passive
    task: navigation
    metric: average_return
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: episode_return
  from: train
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: IV
    method: SAC-tanh passive
    task: navigation
    metric: average_return
- task: kelo/navigation
  algo: ppo_linear
  label: PPO-linear passive
  metric: episode_return
  from: train
  paper:
    source: wbm_thesis
    table: IV
    method: PPO-linear passive
    task: navigation
    metric: average_return
- task: kelo/navigation_active4
  algo: ppo
  label: PPO-tanh active-4
  metric: episode_return
  from: train
  paper:
    source: wbm_thesis
    table: IV
    method: PPO-tanh active-4
    task: navigation
    metric: average_return
- task: kelo/navigation_active8
  algo: ppo
  label: PPO-tanh active-8
  metric: episode_return
  from: train
  paper:
    source: wbm_thesis
    table: IV
    method: PPO-tanh active-8
    task: navigation
    metric: average_return
- task: kelo/navigation_active4
  algo: ppo_linear
  label: PPO-linear active-4
  metric: episode_return
  from: train
  paper:
    source: wbm_thesis
    table: IV
    method: PPO-linear active-4
    task: navigation
    metric: average_return
- task: kelo/navigation_active8
  algo: ppo_linear
  label: PPO-linear active-8
  metric: episode_return
  from: train
  paper:
    source: wbm_thesis
    table: IV
    method: PPO-linear active-8
    task: navigation
    metric: average_return
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: peak_deviation@g5_0
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (5;0)
    metric: peak_deviation_m
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: time_to_goal@g5_0
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (5;0)
    metric: time_s
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: trajectory_length@g5_0
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (5;0)
    metric: trajectory_length_m
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: peak_deviation@g0_5
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (0;5)
    metric: peak_deviation_m
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: time_to_goal@g0_5
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (0;5)
    metric: time_s
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: trajectory_length@g0_5
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (0;5)
    metric: trajectory_length_m
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: peak_deviation@g4.2_4.2
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (4.2;4.2)
    metric: peak_deviation_m
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: time_to_goal@g4.2_4.2
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (4.2;4.2)
    metric: time_s
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: trajectory_length@g4.2_4.2
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (4.2;4.2)
    metric: trajectory_length_m
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: peak_deviation@g-4.2_4.2
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (-4.2;4.2)
    metric: peak_deviation_m
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: time_to_goal@g-4.2_4.2
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (-4.2;4.2)
    metric: time_s
- task: kelo/navigation
  algo: ppo
  label: PPO-tanh passive
  metric: trajectory_length@g-4.2_4.2
  paper:
    source: wbm_thesis
    table: V
    method: PPO
    task: navigation goal (-4.2;4.2)
    metric: trajectory_length_m
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: peak_deviation@g5_0
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (5;0)
    metric: peak_deviation_m
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: time_to_goal@g5_0
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (5;0)
    metric: time_s
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: trajectory_length@g5_0
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (5;0)
    metric: trajectory_length_m
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: peak_deviation@g0_5
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (0;5)
    metric: peak_deviation_m
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: time_to_goal@g0_5
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (0;5)
    metric: time_s
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: trajectory_length@g0_5
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (0;5)
    metric: trajectory_length_m
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: peak_deviation@g4.2_4.2
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (4.2;4.2)
    metric: peak_deviation_m
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: time_to_goal@g4.2_4.2
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (4.2;4.2)
    metric: time_s
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: trajectory_length@g4.2_4.2
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (4.2;4.2)
    metric: trajectory_length_m
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: peak_deviation@g-4.2_4.2
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (-4.2;4.2)
    metric: peak_deviation_m
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: time_to_goal@g-4.2_4.2
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (-4.2;4.2)
    metric: time_s
- task: kelo/navigation
  algo: sac
  label: SAC-tanh passive
  metric: trajectory_length@g-4.2_4.2
  variant: budget.eval_every=10000,budget.total_steps=40000
  paper:
    source: wbm_thesis
    table: V
    method: SAC
    task: navigation goal (-4.2;4.2)
    metric: trajectory_length_m
